//! Synthetic demand on the generated grid: deterministic, shaped by the hourly profile,
//! clustered around hot spots, and accepted by SUMO itself.
use star_roadnet::Point;
use star_scenarios::demand::{self, DemandSpec, HOURLY_PROFILE};
use star_scenarios::{GridSpec, Scenario, load_person_requests};
use star_traci::TraciClient;
use star_traci::sumo::SumoInstall;

fn scenario(dir: &std::path::Path) -> Scenario {
    let sumo = SumoInstall::from_env().expect("SUMO_HOME (scripts/bootstrap.sh sumo)");
    Scenario::default_grid(&sumo, &GridSpec::default(), dir).unwrap()
}

#[test]
fn requests_follow_the_profile_and_hot_spots_deterministically() {
    let dir = tempfile::tempdir().unwrap();
    let s = scenario(dir.path());
    let net = &s.network;
    let spec = DemandSpec {
        requests_per_hour: 400.0,
        ..DemandSpec::default()
    };
    let day = demand::generate_requests(net, &spec, 0.0, 86_400.0);
    assert_eq!(
        day,
        demand::generate_requests(net, &spec, 0.0, 86_400.0),
        "same seed, same demand"
    );
    assert_ne!(
        day,
        demand::generate_requests(
            net,
            &DemandSpec {
                seed: 1,
                ..spec.clone()
            },
            0.0,
            86_400.0
        )
    );

    // Per-hour counts within 25% of the profile (≥ 100 expected per hour, so noise is small).
    for (hour, weight) in HOURLY_PROFILE.iter().enumerate() {
        let n = day
            .iter()
            .filter(|r| (r.depart_s / 3600.0) as usize == hour)
            .count() as f64;
        let expected = 400.0 * weight;
        assert!(
            (n - expected).abs() <= 0.25 * expected,
            "hour {hour}: {n} vs {expected}"
        );
    }
    assert!(
        day.windows(2).all(|w| w[0].depart_s <= w[1].depart_s),
        "sorted by request time"
    );

    let centres = demand::hot_spot_centres(net, &spec);
    let near = day
        .iter()
        .filter(|r| {
            let m = net.edge(net.edge_idx(&r.from_edge).unwrap()).midpoint();
            centres
                .iter()
                .any(|c: &Point| (c.x - m.x).hypot(c.y - m.y) <= spec.hot_spot_radius_m + 150.0)
        })
        .count() as f64
        / day.len() as f64;
    assert!(
        near >= spec.hot_spot_share - 0.05,
        "{near} of pickups near hot spots"
    );
    for r in &day {
        let (a, b) = (
            net.edge_idx(&r.from_edge).unwrap(),
            net.edge_idx(&r.to_edge).unwrap(),
        );
        assert!(net.edge(a).in_main_component && net.edge(b).in_main_component && a != b);
        assert!(r.depart_pos_m <= net.edge(a).length_m);
    }
}

#[test]
fn a_window_only_holds_its_departures() {
    let dir = tempfile::tempdir().unwrap();
    let s = scenario(dir.path());
    let spec = DemandSpec::default();
    let window = demand::generate_requests(&s.network, &spec, 8.5 * 3600.0, 9.25 * 3600.0);
    assert!(!window.is_empty());
    assert!(
        window
            .iter()
            .all(|r| (8.5 * 3600.0..9.25 * 3600.0).contains(&r.depart_s))
    );
    let background = demand::generate_background(&s.network, &spec, 0.0, 3600.0);
    let expected = spec.background_per_hour * HOURLY_PROFILE[0];
    assert!(
        (background.len() as f64 - expected).abs() <= 0.2 * expected,
        "{} vs {expected}",
        background.len()
    );
}

#[test]
fn sumo_accepts_the_written_files() {
    let dir = tempfile::tempdir().unwrap();
    let s = scenario(dir.path());
    let spec = DemandSpec {
        requests_per_hour: 200.0,
        background_per_hour: 1200.0,
        ..DemandSpec::default()
    };
    let requests = demand::generate_requests(&s.network, &spec, 0.0, 600.0);
    let background = demand::generate_background(&s.network, &spec, 0.0, 600.0);
    let persons = dir.path().join("requests.person.xml");
    let trips = dir.path().join("background.rou.xml");
    demand::write_person_file(&persons, &requests).unwrap();
    demand::write_background_file(&trips, &background).unwrap();
    // Round trip through our reader (times and offsets are written with 2 decimals).
    let read = load_person_requests(&persons, None).unwrap();
    assert_eq!(read.len(), requests.len());
    assert!(read.iter().zip(&requests).all(|(a, b)| a.id == b.id
        && (a.depart_s - b.depart_s).abs() < 0.01
        && a.to_edge == b.to_edge));

    let sumo = SumoInstall::from_env().unwrap();
    let args = vec![
        "--net-file".to_owned(),
        s.net_file.display().to_string(),
        "--route-files".to_owned(),
        format!("{},{}", trips.display(), persons.display()),
        "--ignore-route-errors".to_owned(),
        "false".to_owned(),
    ];
    let mut traci = TraciClient::launch(&sumo, &args).unwrap();
    let mut departed = 0;
    for t in 1..=300 {
        traci.step(f64::from(t)).unwrap();
        departed += traci.departed().unwrap().len();
    }
    // Every trip due in the first 300 s is inserted (a few may wait for space at their edge).
    let due = background.iter().filter(|t| t.depart_s < 299.0).count();
    assert!(
        due > 20 && departed as f64 >= 0.9 * due as f64,
        "{departed} of {due} background trips departed"
    );
    traci.close().unwrap();
}
