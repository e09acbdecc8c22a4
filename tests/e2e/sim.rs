//! `star sim` end to end: real SUMO on a tiny generated grid, the dispatcher and policy on
//! loopback gRPC, transitions in SQLite and Postgres, events on a real Redis stream; the
//! limits, bad inputs, fleet starts and idle modes.
use crate::common::Bounded as _;
use crate::common::{self, SMALL_FLEET, real_data, report, star};
use star_domain as d;
use star_storage::Store;
use std::path::Path;
use std::process::Command;

/// Plans meet W and T exactly; measured times may not, because a simulated taxi does not
/// drive the plan's travel times exactly. The planner expects the mean wait at each signal
/// (red²/2·cycle) and the live speed of each edge, and is unbiased on average (on this grid:
/// +1 s at pickups, +13 s at drop-offs over a 150 s horizon), but one leg can be up to ~100 s
/// late when a taxi catches every red light, accelerates out of every stop and boards
/// passengers. When a vehicle is already late the dispatcher keeps its passengers and plans
/// them as early as still possible, so the lateness of two legs can add up. The largest
/// excess measured over seven seeds of this scenario was 236 s; 240 s is the tolerance.
const SIMULATION_TOLERANCE_S: f64 = 240.0;

/// (request, wait, planned wait, ride, direct, detour) rows of trips.csv, the detour being
/// ride − the free-flow direct time the dispatcher's limit T is planned against (trips.csv's
/// own delay column is against SUMO's direct-trip estimate).
fn trips(out: &Path) -> Vec<(String, f64, Option<f64>, Option<f64>, f64, Option<f64>)> {
    let text = std::fs::read_to_string(out.join("trips.csv")).unwrap();
    let number = |s: &str| (!s.is_empty()).then(|| s.parse::<f64>().unwrap());
    text.lines()
        .skip(1)
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            (
                f[0].to_owned(),
                f[1].parse().unwrap(),
                number(f[2]),
                number(f[3]),
                f[4].parse().unwrap(),
                number(f[3]).map(|ride| ride - f[5].parse::<f64>().unwrap()),
            )
        })
        .collect()
}

#[test]
fn requests_are_served_within_the_limits_and_logged_to_sqlite() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path();
    let output = star(out, &[SMALL_FLEET.as_slice(), &["--policy", "ha"]].concat());
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        stdout.contains("service rate"),
        "the metrics table is printed: {stdout}"
    );

    let r = report(out);
    let m = &r["metrics"];
    let received = m["requests_received"].as_u64().unwrap();
    let served = m["requests_served"].as_u64().unwrap();
    assert!(
        received >= 15,
        "30 min at 60/h (×1.4 at 8 am) gives requests, got {received}"
    );
    assert!(served > 0, "nobody was served: {r}");
    // The work limits, not the clock, ended every solve: the run is reproducible.
    assert_eq!(r["dispatch_timed_out"].as_u64(), Some(0), "{r}");
    // Peak memory of the loop's process and of its SUMO (a real SUMO holds a network: MiBs).
    for process in ["loop_mib", "sumo_mib"] {
        let mib = r["peak_rss_mib"][process].as_f64();
        assert!(mib.is_some_and(|m| m > 1.0), "peak_rss_mib.{process}: {r}");
    }
    assert!(
        stdout.contains("MiB (SUMO)"),
        "the peak memory is printed: {stdout}"
    );
    let rate = m["service_rate"].as_f64().unwrap();
    assert!((rate - served as f64 / received as f64).abs() < 1e-9);
    assert!(m["co2_per_passenger_kg"].as_f64().unwrap() > 0.0);
    assert!(m["average_travel_distance_km"].as_f64().unwrap() > 0.0);
    // Every gram of the fleet's CO2 is booked to one duty; `ha` moves vehicles, and a
    // served passenger was both driven to and carried.
    let share = |k: &str| m[k].as_f64().unwrap_or_else(|| panic!("{k} in {m}"));
    let duties = [
        "occupied_co2_share",
        "to_pickup_co2_share",
        "rebalancing_co2_share",
        "idle_co2_share",
    ];
    let total: f64 = duties.iter().map(|k| share(k)).sum();
    assert!((total - 1.0).abs() < 1e-9, "CO2 shares sum to {total}: {m}");
    assert!(
        share("occupied_co2_share") > 0.0 && share("to_pickup_co2_share") > 0.0,
        "{m}"
    );
    // Pooling takes two: never a single pooled passenger, never more than were served.
    let pooled = (share("pooled_share") * served as f64).round() as u64;
    assert!(
        pooled != 1 && pooled <= served,
        "{pooled} pooled of {served}"
    );

    let rows = trips(out);
    assert_eq!(rows.len() as u64, served);
    for (id, wait, planned_wait, ride, direct, delay) in &rows {
        let planned_wait = planned_wait.expect("served requests were assigned");
        assert!(
            planned_wait <= 180.0 + 1e-6,
            "{id}: the dispatcher planned a wait of {planned_wait} s"
        );
        assert!(
            *wait >= 0.0 && *wait <= 180.0 + SIMULATION_TOLERANCE_S,
            "{id} waited {wait} s"
        );
        if let (Some(ride), Some(delay)) = (ride, delay) {
            assert!(
                *direct > 0.0 && *ride > 0.0,
                "{id}: ride {ride}, direct {direct}"
            );
            assert!(
                *delay <= 300.0 + SIMULATION_TOLERANCE_S,
                "{id} was delayed {delay} s"
            );
        }
    }
    let steps = std::fs::read_to_string(out.join("steps.csv")).unwrap();
    assert_eq!(
        steps.lines().count(),
        1 + 20,
        "one row per 90 s step of 30 min"
    );
    let svg = std::fs::read_to_string(out.join("steps.svg")).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("service rate"),
        "the time series is plotted"
    );

    // The embedded default store: the run's transitions in SQLite.
    let run = d::RunId(r["run"].as_str().unwrap().to_owned());
    let rt = tokio::runtime::Runtime::new().unwrap();
    let (transitions, volumes) = rt.block_on(async {
        let store = Store::connect(&format!("sqlite://{}", out.join("star.sqlite").display()))
            .await
            .unwrap();
        (
            store.transitions(&run).await.unwrap(),
            store.region_volumes(&run).await.unwrap(),
        )
    });
    assert_eq!(
        transitions.len(),
        19,
        "one transition per step after the first"
    );
    assert_eq!(volumes.len(), 20);
    assert!(volumes.iter().all(|v| v.volumes.len() == 13));
    assert!(
        volumes.iter().any(|v| v.volumes.iter().sum::<f64>() > 0.0),
        "vehicles are counted per region"
    );
    let t = &transitions[5];
    assert!(t.reward.service_rate > 0.0 && t.reward.service_rate <= 1.0);
    assert!((t.reward.total - (0.5 * t.reward.idle + 0.5 * t.reward.service_rate)).abs() < 1e-9);
    // The fleet's own vehicles are logged per region apart from h_t (which leaves them out).
    for t in &transitions {
        assert_eq!(t.state.fleet_per_km.len(), 13, "step {}", t.step);
        assert!(
            t.state
                .fleet_per_km
                .iter()
                .all(|d| d.is_finite() && *d >= 0.0)
        );
    }
    assert!(
        transitions
            .iter()
            .any(|t| t.state.fleet_per_km.iter().sum::<f64>() > 0.0),
        "the fleet is somewhere"
    );
    // Every action names a vehicle observed in the state it was taken in.
    for t in &transitions {
        for a in &t.actions {
            assert!(
                t.state.observations.iter().any(|o| o.vehicle == a.vehicle),
                "step {}: {a:?} without an observation",
                t.step
            );
            assert!(a.region < 13);
        }
    }
}

#[test]
fn a_run_whose_dispatch_ran_out_of_time_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path();
    // A 1 ms budget runs out before the solver's work limits on every call with work to do.
    let output = star(
        out,
        &[
            SMALL_FLEET.as_slice(),
            &["--policy", "none", "--dispatch-budget-ms", "1"],
        ]
        .concat(),
    );
    let r = report(out);
    let timed_out = r["dispatch_timed_out"].as_u64().unwrap();
    assert!(timed_out > 0, "{r}");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        stdout.contains(&format!("{timed_out} dispatch calls ran out of time")),
        "{stdout}"
    );
    // Out of time or not, every plan kept the limits.
    for (id, _, planned_wait, ..) in trips(out) {
        let planned_wait = planned_wait.expect("served requests were assigned");
        assert!(
            planned_wait <= 180.0 + 1e-6,
            "{id}: planned wait {planned_wait} s"
        );
    }
}

#[test]
fn a_request_no_vehicle_can_reach_within_w_is_rejected_and_removed_with_postgres_and_redis() {
    let database = std::env::var("DATABASE_URL")
        .unwrap_or_else(|_| "postgres://postgres@127.0.0.1:5432/postgres".into());
    let redis = std::env::var("REDIS_URL").unwrap_or_else(|_| "redis://127.0.0.1:6379".into());
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path();
    // One taxi and a 20 s wait limit: most pickups are out of reach.
    star(
        out,
        &[
            "--fleet",
            "1",
            "--max-wait",
            "20",
            "--requests-per-hour",
            "60",
            "--background-per-hour",
            "0",
            "--policy",
            "none",
        ],
    );
    let r = report(out);
    let m = &r["metrics"];
    let rejected = m["requests_rejected"].as_u64().unwrap();
    assert!(rejected > 0, "{r}");
    assert_eq!(
        r["rejected_still_in_sumo"].as_u64(),
        Some(0),
        "rejected persons are removed from SUMO"
    );
    for (id, wait, planned_wait, ..) in trips(out) {
        assert!(
            planned_wait.unwrap() <= 20.0 + 1e-6,
            "{id}: planned wait {planned_wait:?}"
        );
        assert!(
            wait <= 20.0 + SIMULATION_TOLERANCE_S,
            "{id} waited {wait} s"
        );
    }

    // The same run again into Postgres and Redis.
    let out2 = dir.path().join("pg");
    star(
        &out2,
        &[
            "--fleet",
            "2",
            "--requests-per-hour",
            "60",
            "--background-per-hour",
            "0",
            "--policy",
            "random",
            "--database-url",
            &database,
            "--redis-url",
            &redis,
        ],
    );
    let run = d::RunId(report(&out2)["run"].as_str().unwrap().to_owned());
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let store = Store::connect(&database).await.unwrap();
        assert_eq!(store.transitions(&run).await.unwrap().len(), 19);
        let bus = star_events::RedisBus::connect(&redis, 10).await.unwrap();
        use star_events::EventBus as _;
        let events = bus
            .read(
                &run,
                &star_events::StreamPosition::start(),
                10_000,
                std::time::Duration::ZERO,
            )
            .await
            .unwrap();
        assert!(
            events
                .iter()
                .any(|(_, e)| matches!(e.event_payload(), "request_created")),
            "events on the Redis stream"
        );
        assert!(
            events
                .iter()
                .any(|(_, e)| matches!(e.event_payload(), "region_volumes"))
        );
        let sequences: Vec<u64> = events.iter().map(|(_, e)| e.sequence).collect();
        assert!(
            sequences.windows(2).all(|w| w[0] < w[1]),
            "events are ordered"
        );
    });
}

trait PayloadName {
    fn event_payload(&self) -> &'static str;
}

impl PayloadName for d::Event {
    fn event_payload(&self) -> &'static str {
        match &self.payload {
            d::EventPayload::RequestCreated(_) => "request_created",
            d::EventPayload::RegionVolumes(_) => "region_volumes",
            _ => "other",
        }
    }
}

#[test]
fn bad_inputs_are_clear_errors_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let requests = dir.path().join("bad.person.xml");
    std::fs::write(&requests, "<routes>\n<person id=\"p\" depart=\"soon\"><ride from=\"a\" to=\"b\" lines=\"taxi\"/></person>\n</routes>\n").unwrap();
    let net = std::env::var("SUMO_HOME")
        .map(|h| format!("{h}/tools/game/DRT/osm.net.xml"))
        .unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["sim", "--net", &net, "--requests"])
        .arg(&requests)
        .arg("--out")
        .arg(dir.path())
        .bounded_output()
        .unwrap();
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("bad.person.xml") && stderr.contains("line 2") && stderr.contains("depart"),
        "{stderr}"
    );

    let output = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["sim", "--fleet", "0"])
        .bounded_output()
        .unwrap();
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("--fleet"));
    for reach in ["0", "-5", "NaN"] {
        let output = Command::new(env!("CARGO_BIN_EXE_star"))
            .args(["sim", &format!("--reach-mask={reach}"), "--out"])
            .arg(dir.path())
            .bounded_output()
            .unwrap();
        assert!(!output.status.success());
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains("--reach-mask: need a positive"), "{stderr}");
    }
}

/// `--fleet-start`: the taxis start on edges drawn from the pickups (default) or the
/// drop-offs of the demand known before the window, and metrics.json says which.
#[test]
fn the_fleet_starts_at_known_pickups_or_dropoffs() {
    let Some((data, _)) = real_data() else {
        return;
    };
    let net = data.join("lower-manhattan/osm.net.xml.gz");
    let requests = data.join("lower-manhattan/requests-days00-20.person.xml");
    let begin = 806_400.0; // 08:00 of the file's day 9
    let before = star_sumo_bridge::load_person_requests(&requests, Some((0.0, begin))).unwrap();
    let pickups: std::collections::HashSet<String> =
        before.iter().map(|r| r.from_edge.clone()).collect();
    let dropoffs: std::collections::HashSet<String> =
        before.iter().map(|r| r.to_edge.clone()).collect();
    let dir = tempfile::tempdir().unwrap();
    let start_edges = |start: Option<&str>| {
        let out = dir.path().join(start.unwrap_or("default"));
        let mut args = vec![
            "sim".to_owned(),
            "--net".into(),
            net.display().to_string(),
            "--requests".into(),
            requests.display().to_string(),
            "--begin".into(),
            format!("{begin}"),
            "--end".into(),
            format!("{}", begin + 90.0),
            "--fleet".into(),
            "30".into(),
            "--policy".into(),
            "none".into(),
            // Where the taxis start does not depend on the planner: skip calibrating it.
            "--signal-delay-scale".into(),
            "1".into(),
            "--out".into(),
            out.display().to_string(),
        ];
        if let Some(start) = start {
            args.extend(["--fleet-start".to_owned(), start.to_owned()]);
        }
        common::run(&args.iter().map(String::as_str).collect::<Vec<_>>());
        let fleet = std::fs::read_to_string(out.join("scenario/fleet.rou.xml")).unwrap();
        let edges: Vec<String> = fleet
            .split("<route edges=\"")
            .skip(1)
            .map(|rest| rest.split('"').next().unwrap().to_owned())
            .collect();
        assert_eq!(edges.len(), 30, "{fleet}");
        (
            edges,
            report(&out)["fleet_start"].as_str().unwrap().to_owned(),
        )
    };
    let (at_pickups, named) = start_edges(None);
    assert_eq!(named, "pickups");
    assert!(
        at_pickups.iter().all(|e| pickups.contains(e)),
        "{at_pickups:?}"
    );
    let (at_dropoffs, named) = start_edges(Some("dropoffs"));
    assert_eq!(named, "dropoffs");
    assert!(
        at_dropoffs.iter().all(|e| dropoffs.contains(e)),
        "{at_dropoffs:?}"
    );
    assert_ne!(
        at_pickups, at_dropoffs,
        "the same seed draws from other edges"
    );
    let (uniform, named) = start_edges(Some("uniform"));
    assert_eq!(named, "uniform");
    assert!(
        uniform
            .iter()
            .any(|e| !pickups.contains(e) && !dropoffs.contains(e)),
        "uniform over the network, not the demand: {uniform:?}"
    );

    let stderr = common::fails(&["sim", "--fleet-start", "depot"]);
    assert!(
        stderr.contains("--fleet-start") && stderr.contains("one of pickups, dropoffs, uniform"),
        "{stderr}"
    );
}

/// The idle worlds on one seed. `curb-idling` moves exactly as `park-anywhere` (only the
/// engine differs) and books the stated idle rate for every second a vehicle stands with no
/// request; `cruise` vehicles keep driving and book their kilometres as idle.
#[test]
fn each_idle_mode_books_what_an_idle_vehicle_costs() {
    let dir = tempfile::tempdir().unwrap();
    let run = |idle: &str| {
        let out = dir.path().join(idle);
        star(
            &out,
            &[
                "--policy",
                "none",
                "--idle",
                idle,
                "--seed",
                "3",
                "--fleet",
                "4",
                "--requests-per-hour",
                "24",
                "--background-per-hour",
                "100",
            ],
        );
        let r = report(&out);
        assert_eq!(r["idle_mode"], idle, "metrics.json records the world");
        r["metrics"].clone()
    };
    let (park, curb, cruise) = (run("park-anywhere"), run("curb-idling"), run("cruise"));
    let f = |m: &serde_json::Value, k: &str| m[k].as_f64().unwrap_or_else(|| panic!("{k}: {m}"));
    assert!(f(&park, "requests_served") > 0.0, "{park}");
    for k in [
        "requests_served",
        "average_travel_distance_km",
        "idle_standing_h_per_vehicle",
    ] {
        assert_eq!(
            park[k], curb[k],
            "{k}: curb-idling must move as park-anywhere does"
        );
    }
    let standing_h = f(&curb, "idle_standing_h_per_vehicle");
    assert!(
        standing_h > 0.2,
        "4 taxis for 12 requests stand most of the 30 minutes: {standing_h}"
    );
    let booked_kg = d::IdleMode::CURB_IDLE_CO2_G_PER_S * standing_h * 3600.0 * 4.0 / 1000.0;
    let extra_kg = f(&curb, "fleet_co2_kg") - f(&park, "fleet_co2_kg");
    assert!(
        (extra_kg - booked_kg).abs() < 1e-6,
        "curb-idling adds {extra_kg} kg, the stated rate gives {booked_kg} kg"
    );
    assert!(
        f(&park, "idle_co2_share") < 0.01,
        "a parked engine is off: {park}"
    );
    assert!(f(&curb, "idle_co2_share") > 0.2, "{curb}");
    // Cruising: kilometres instead of standing.
    assert!(f(&park, "idle_km_per_vehicle") < 0.5, "{park}");
    assert!(f(&cruise, "idle_km_per_vehicle") > 2.0, "{cruise}");
    assert!(
        f(&cruise, "idle_standing_h_per_vehicle") < 0.1 * standing_h,
        "{cruise}"
    );
    assert!(f(&cruise, "idle_co2_share") > 0.2, "{cruise}");
    // Rebalanced, a cruising vehicle cruises on from its target rather than standing there.
    let out = dir.path().join("cruise-random");
    star(
        &out,
        &[
            "--policy",
            "random",
            "--idle",
            "cruise",
            "--seed",
            "3",
            "--fleet",
            "4",
            "--requests-per-hour",
            "24",
            "--background-per-hour",
            "100",
        ],
    );
    let moved = report(&out)["metrics"].clone();
    assert!(f(&moved, "rebalancing_moves_per_vehicle") >= 1.0, "{moved}");
    assert!(
        f(&moved, "average_travel_distance_km") > 0.8 * f(&cruise, "average_travel_distance_km"),
        "moved vehicles must keep driving: {moved} vs {cruise}"
    );
    for m in [&park, &curb, &cruise] {
        assert!(
            f(m, "system_co2_per_request_kg") >= f(m, "fleet_co2_kg") / f(m, "requests_received")
        );
        assert!(f(m, "co2_per_passenger_km_kg") > 0.0);
    }
}

/// `--idle parking` on the grid with two one-space places for four taxis: no place ever holds
/// more than its space, the vehicles that find none free cruise (idle kilometres) instead of
/// standing anywhere, and a rebalancing target becomes a place. Without places the run is
/// refused with how to give them; a places file outside `--idle parking` is refused too.
#[test]
fn parking_never_overfills_a_place_and_sends_the_rest_on() {
    let dir = tempfile::tempdir().unwrap();
    let places = dir.path().join("places.csv");
    std::fs::write(&places, "edge,spaces\nB1B2,1\nD5D6,1\n").unwrap();
    let places_arg = places.to_str().unwrap();
    let run = |policy: &str| {
        let out = dir.path().join(policy);
        star(
            &out,
            &[
                "--policy", policy, "--idle", "parking", "--parking-places", places_arg,
                "--seed", "3", "--fleet", "4", "--requests-per-hour", "24",
                "--background-per-hour", "100",
            ],
        );
        let r = report(&out);
        assert_eq!(r["idle_mode"], "parking");
        r["metrics"].clone()
    };
    let none = run("none");
    let parking = &none["parking"];
    assert_eq!(parking["places"], 2, "{none}");
    assert_eq!(parking["spaces"], 2, "{none}");
    assert_eq!(parking["peak_spaces_held"], 2, "both spaces taken: {none}");
    assert_eq!(parking["peak_place_fill"], 1.0, "never above one vehicle a space: {none}");
    assert!(
        parking["searches_without_space"].as_u64().unwrap() > 0,
        "four taxis, two spaces: some found none free: {none}"
    );
    let f = |m: &serde_json::Value, k: &str| m[k].as_f64().unwrap_or_else(|| panic!("{k}: {m}"));
    assert!(f(&none, "requests_served") > 0.0, "{none}");
    assert!(
        f(&none, "idle_km_per_vehicle") > 0.5,
        "vehicles drive to places or cruise on: {none}"
    );
    assert!(f(&none, "idle_co2_share") > 0.05, "those drives are idle CO2: {none}");

    let moved = run("random");
    assert!(f(&moved, "rebalancing_moves_per_vehicle") >= 1.0, "{moved}");
    assert!(moved["parking"]["peak_place_fill"].as_f64().unwrap() <= 1.0, "{moved}");

    let stderr = common::fails(&["sim", "--idle", "parking", "--fleet", "2", "--end", "28900"]);
    assert!(
        stderr.contains("--idle parking needs legal places") && stderr.contains("--parking-places"),
        "{stderr}"
    );
    let stderr = common::fails(&["sim", "--parking-places", places_arg, "--end", "28900"]);
    assert!(stderr.contains("--parking-places") && stderr.contains("--idle parking"), "{stderr}");
    std::fs::write(&places, "edge,spaces\nB5B6,1\nnowhere,2\n").unwrap();
    let stderr = common::fails(&[
        "sim", "--idle", "parking", "--parking-places", places_arg, "--end", "28900",
    ]);
    assert!(stderr.contains("'nowhere'") && stderr.contains("places.csv"), "{stderr}");
}

/// `star scenario parking` on the shared Lower Manhattan extract and network: the README's
/// totals, a file `--parking-places` reads, and every place an edge of the network.
#[test]
fn the_lower_manhattan_curb_places_come_from_the_map() {
    let Some((data, _)) = real_data() else { return };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("parking.csv");
    let lm = data.join("lower-manhattan");
    let stdout = common::run(&[
        "scenario", "parking",
        "--osm", lm.join("osm_bbox.osm.xml.gz").to_str().unwrap(),
        "--net", lm.join("osm.net.xml.gz").to_str().unwrap(),
        "-o", out.to_str().unwrap(),
    ]);
    assert!(stdout.contains("228 places, 736 spaces for the fleet"), "{stdout}");
    assert!(stdout.contains("4844 legal curb spaces"), "{stdout}");
    let places = star_sumo_bridge::parking::ParkingPlaces::load(&out).unwrap();
    assert_eq!(places.total_spaces(), 736);
    let net = star_roadnet::RoadNetwork::load(lm.join("osm.net.xml.gz")).unwrap();
    places.check_on(&net).unwrap();
}
