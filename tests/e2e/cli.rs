//! The `star` binary as a user runs it.
use crate::common::Bounded as _;
use std::process::Command;

fn star() -> Command {
    Command::new(env!("CARGO_BIN_EXE_star"))
}

#[test]
fn a_malformed_network_names_the_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("broken.net.xml");
    std::fs::write(&file, "<net>\n  <edge id=\"a\" from=\"x\" to=\"y\">\n    <lane id=\"a_0\" index=\"0\" speed=\"fast\" length=\"10\" shape=\"0,0 1,1\"/>\n  </edge>\n</net>\n").unwrap();
    let out = star().arg("network").arg(&file).bounded_output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(&format!("{}:3: <lane id=\"a_0\">", file.display())),
        "{stderr}"
    );
    assert!(
        stderr.contains("'speed' is not a number: 'fast'"),
        "{stderr}"
    );
}

#[test]
fn bad_flags_exit_with_the_config_error_code() {
    let out = star()
        .args(["network", "x.net.xml", "--regions", "many"])
        .bounded_output()
        .unwrap();
    assert_eq!(out.status.code(), Some(64));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--regions"));
    let out = star()
        .args(["network", "x.net.xml", "--vclass", "hovercraft"])
        .bounded_output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("--vclass: unknown SUMO vehicle class 'hovercraft'")
    );
}

/// A `star eval --out` folder `ROOT/times/night` at fleet 10: (policy, seed, service rate, CO2
/// per passenger) per run, 5 of 10 requests served, 2 moves per vehicle, CO2 80 % occupied.
fn eval_folder(root: &std::path::Path, runs: &[(&str, u64, f64, f64)]) -> std::path::PathBuf {
    let eval = root.join("times").join("night");
    for &(policy, seed, service, co2) in runs {
        let run = eval
            .join("fleet-10")
            .join(policy)
            .join(format!("seed-{seed}"));
        std::fs::create_dir_all(&run).unwrap();
        // The figures metrics.json carries beside the five metrics, at their defaults.
        let mut metrics = serde_json::json!({
            "co2_per_passenger_kg": co2, "service_rate": service,
            "average_travel_distance_km": 1.0, "average_travel_delay_s": null,
            "average_waiting_time_s": null, "requests_received": 10,
            "requests_served": (service * 10.0).round() as u64,
            "requests_rejected": 5, "passengers_delivered": 5, "fleet_co2_kg": co2 * service * 10.0,
            "fleet_size": 10,
        });
        for part in [
            serde_json::to_value(star_sumo_bridge::metrics::OperatorMetrics::default()),
            serde_json::to_value(star_sumo_bridge::metrics::MechanicsHealth::default()),
        ] {
            let fields = part.unwrap().as_object().unwrap().clone();
            metrics.as_object_mut().unwrap().extend(fields);
        }
        metrics["rebalancing_moves_per_vehicle"] = 2.0.into();
        metrics["occupied_co2_share"] = 0.8.into();
        metrics["idle_co2_share"] = 0.2.into();
        let report = serde_json::json!({
            "seed": seed, "scenario": "test-city", "idle_mode": "cruise", "begin_s": 0.0,
            "end_s": 1800.0, "timing": { "total_s": 90.0, "sumo_step_s": 45.0 }, "metrics": metrics,
        });
        std::fs::write(run.join("metrics.json"), report.to_string()).unwrap();
        // One decision step closing the half hour, with the run's totals.
        std::fs::write(
            run.join("steps.csv"),
            format!(
                "{}\n0,1800,10,{},0,0,3,0,{:.4},0,1.0,1,1,20\n",
                star_sumo_bridge::metrics::StepRecord::CSV_HEADER,
                metrics["requests_served"],
                metrics["fleet_co2_kg"].as_f64().unwrap()
            ),
        )
        .unwrap();
    }
    eval
}

#[test]
fn the_robustness_report_pairs_eval_folders_with_none_and_names_a_folder_it_cannot_read() {
    let dir = tempfile::tempdir().unwrap();
    let eval = eval_folder(
        dir.path(),
        &[
            ("none", 1000, 0.5, 1.0),
            ("none", 1001, 0.6, 1.0),
            ("star", 1000, 0.3, 2.0),
            ("star", 1001, 0.4, 2.0),
        ],
    );
    let out = star()
        .args(["report", "robustness"])
        .arg(&eval)
        .bounded_output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("| times/night fleet-10 | star | 2 | 0.350 | -0.200 [-0.200, -0.200]* | 2.000 | +100 % | 2.0 | **no** |"),
        "{stdout}"
    );
    let missing = dir.path().join("nowhere");
    let out = star()
        .args(["report", "robustness"])
        .arg(&missing)
        .bounded_output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(&format!("cannot read {}", missing.display())),
        "{stderr}"
    );
}

#[test]
fn the_moves_duties_and_frontier_reports_read_an_eval_folder_as_the_pages_show_them() {
    let dir = tempfile::tempdir().unwrap();
    // `ha` serves one more passenger per seed (6 of 10 against 5) for 1.2 kg more CO2.
    let eval = eval_folder(
        dir.path(),
        &[
            ("none", 1000, 0.5, 1.0),
            ("none", 1001, 0.5, 1.0),
            ("ha", 1000, 0.6, 1.0333333333333334),
            ("ha", 1001, 0.6, 1.0333333333333334),
        ],
    );
    let report = |args: &[&str]| {
        let out = star().arg("report").args(args).bounded_output().unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stdout).into_owned(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let folder = eval.to_str().unwrap();
    let (code, moves, err) = report(&["moves", folder]);
    assert_eq!(code, Some(0), "{err}");
    assert!(moves.contains("## Fleet 10: what the moves bought"), "{moves}");
    // 20 moves per run; +1 passenger, +1.2 kg; 5 passengers per 100 moves; 1.2 kg each.
    assert!(
        moves.contains("| ha | 2 | 20.0 | +1.0 [+1.0, +1.0] | +1.20 [+1.20, +1.20] | +5.0 | 1.20 |"),
        "{moves}"
    );
    let (code, duties, err) = report(&["duties", folder, "--fleet", "10"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        duties.contains("| ha | 2 | 0.827 [0.827, 0.827] | 0.000 [0.000, 0.000] | 0.000 [0.000, 0.000] | 0.207 [0.207, 0.207] | 1.033 [1.033, 1.033] |"),
        "{duties}"
    );
    assert!(duties.contains("| ha | 2 | +0.027 [+0.027, +0.027]* |"), "{duties}");
    let (code, by_interval, err) = report(&["by-interval", folder, "--fleet", "10"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        by_interval.contains("| 00:00 | ha | 2 | 10 | 3 | 1.033 | 0.600 | +0.033 [+0.033, +0.033]* | +0.100 [+0.100, +0.100]* |"),
        "{by_interval}"
    );
    let (code, same, err) = report(&["compare", folder, folder]);
    assert_eq!(code, Some(0), "{err}");
    assert!(same.contains("4 of 4 runs identical."), "{same}");
    let (code, _, err) = report(&["moves", folder, "--fleet", "100"]);
    assert_eq!(code, Some(1));
    assert!(err.contains("no finished runs at fleet 100"), "{err}");
    let table = dir.path().join("table3.csv");
    std::fs::write(
        &table,
        "fleet,policy,metric,mean,std,runs,ci95_low,ci95_high\n\
         10,none,service_rate,0.5,0,2,0.5,0.5\n10,none,co2_per_passenger_kg,1,0,2,1,1\n",
    )
    .unwrap();
    let svg = dir.path().join("frontier.svg");
    let entry = format!("doing nothing={}:none", table.display());
    let (code, out, err) = report(&["frontier", "--out", svg.to_str().unwrap(), "--fleet", "10", &entry]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("(1 points)"), "{out}");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("doing nothing"));
    let (code, _, err) = report(&["frontier", "--out", svg.to_str().unwrap(), "--fleet", "10", "none"]);
    assert_eq!(code, Some(64), "{err}");
    assert!(err.contains("expected LABEL=TABLE3_CSV:POLICY"), "{err}");
    // The folder above the eval folder is an experiment's: its runs by the world they record.
    let experiment = eval.parent().unwrap().to_str().unwrap();
    let (code, worlds, err) = report(&["worlds", experiment]);
    assert_eq!(code, Some(0), "{err}");
    assert!(worlds.contains("| cruise, test-city, fleet 10 | ha | 2 | +0.033 [+0.033, +0.033]* |"), "{worlds}");
    // 90 s of wall time for half an hour simulated.
    assert!(worlds.contains("| cruise, test-city, fleet 10 | none | 2 | 180 (180–180) | 50 % |"), "{worlds}");
}

#[test]
fn the_speeds_report_reads_bare_sumo_outputs_and_picks_the_run_in_the_band() {
    let dir = tempfile::tempdir().unwrap();
    let net = dir.path().join("net.net.xml");
    std::fs::write(
        &net,
        r#"<net><edge id="a"><lane id="a_0" shape="0.00,0.00 10.00,0.00"/></edge></net>"#,
    )
    .unwrap();
    // x1: 1 km in 280 s (8.0 mph); x2: in 500 s (4.5 mph, out of 8 ± 15 %).
    for (name, duration) in [("x1", 280.0), ("x2", 500.0)] {
        std::fs::write(
            dir.path().join(format!("trips-{name}.xml")),
            format!(r#"<tripinfos><tripinfo id="t" depart="28860" departLane="a_0" arrivalLane="a_0" duration="{duration}" routeLength="1000" timeLoss="10"/></tripinfos>"#),
        )
        .unwrap();
        std::fs::write(
            dir.path().join(format!("stats-{name}.xml")),
            r#"<statistics><performance end="30600"/><vehicles loaded="1" inserted="1" running="0" waiting="0"/><teleports total="0" jam="0"/><vehicleTripStatistics count="1"/></statistics>"#,
        )
        .unwrap();
    }
    let speeds = |extra: &[&str]| {
        let out = star()
            .args(["report", "speeds"])
            .arg(dir.path())
            .arg("--net")
            .arg(&net)
            .args(["--target-mph", "8", "--end", "30600"])
            .args(extra)
            .bounded_output()
            .unwrap();
        let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
        (out.status.code(), text(&out.stdout), text(&out.stderr))
    };
    let (code, table, err) = speeds(&[]);
    assert_eq!(code, Some(0), "{err}");
    assert!(table.contains("| × 1 | 1 | 8.0 | – |"), "a trip of L1 0 m has no grid speed: {table}");
    assert!(table.contains("| × 2 | 1 | 4.5 | – | 1.02 | 0 (0) | 0 | 0 | no |"), "{table}");
    let (code, picked, err) = speeds(&["--pick"]);
    assert_eq!((code, picked.trim()), (Some(0), "x1"), "{err}");
    std::fs::remove_file(dir.path().join("stats-x1.xml")).unwrap();
    let (code, _, err) = speeds(&["--pick"]);
    assert_eq!(code, Some(1));
    assert!(err.contains("no run is in 6.8–9.2 mph in every half hour"), "{err}");
    let (code, _, err) = speeds(&["--band", "1.5"]);
    assert_eq!(code, Some(1));
    assert!(err.contains("--band 1.5"), "{err}");
}

#[test]
fn sim_builds_and_summarises_the_default_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let out = star()
        .args(["sim", "--policy", "ha", "--regions", "5", "--out"])
        .arg(dir.path())
        .bounded_output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}\n{}",
        stdout,
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("scenario: grid-8x24"), "{stdout}");
    assert!(
        stdout.contains("412 edges (412 routable, 412 in the main component"),
        "{stdout}"
    );
    assert_eq!(
        stdout
            .lines()
            .filter(|l| l
                .trim_start()
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_digit()))
            .count(),
        5
    );
    assert!(dir.path().join("scenario/grid.net.xml").is_file());
    assert!(stdout.contains("demand 28800-32400 s: "), "{stdout}");
    assert!(dir.path().join("scenario/requests.person.xml").is_file());
    assert!(dir.path().join("scenario/background.rou.xml").is_file());
    let out = star()
        .args(["sim", "--begin", "100", "--end", "50", "--out"])
        .arg(dir.path())
        .bounded_output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--begin/--end"));
}

/// The README's run command builds `star` without the `torch` feature on a machine without
/// libtorch: nothing in that build may depend on tch (from the workspace root the trainer's
/// own tch dependency once pulled it in, and the build failed looking for libtorch).
#[test]
fn the_default_build_does_not_link_libtorch() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let tree = |features: &[&str]| {
        Command::new(&cargo)
            .args([
                "tree",
                "--locked",
                "--offline",
                "-p",
                "star-cli",
                "-e",
                "normal",
            ])
            .args(features)
            .args(["-i", "tch"])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .bounded_output()
            .unwrap()
    };
    let default = tree(&[]);
    let printed = String::from_utf8_lossy(&default.stdout);
    assert!(
        !printed.contains("tch v"),
        "the default build links tch through: {printed}"
    );
    // …and the run command builds that package alone, not the workspace (whose members'
    // features would unify).
    let script = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scripts/sim.sh"),
    )
    .unwrap();
    let build = script
        .lines()
        .find(|l| l.starts_with("cargo run"))
        .expect("sim.sh runs cargo");
    assert!(build.contains("-p star-cli"), "{build}");
    let torch = tree(&["--features", "torch"]);
    assert!(
        String::from_utf8_lossy(&torch.stdout).contains("tch v"),
        "with the feature it does (the check itself works): {}",
        String::from_utf8_lossy(&torch.stderr)
    );
}

/// What a service prints once it serves, or how it failed: the first line of its standard
/// output that says it listens, else (it exited, or 120 s passed) everything it wrote.
fn until_listening(mut child: std::process::Child) -> Result<String, String> {
    use std::io::BufRead as _;
    let stdout = child.stdout.take().unwrap();
    let (lines, received) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout)
            .lines()
            .map_while(Result::ok)
        {
            if lines.send(line).is_err() {
                break;
            }
        }
    });
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    let mut seen = Vec::new();
    let result = loop {
        let left = deadline.saturating_duration_since(std::time::Instant::now());
        match received.recv_timeout(left) {
            Ok(line) if line.contains("listening on") => break Ok(line),
            Ok(line) => seen.push(line),
            Err(_) => break Err(seen.join("\n")),
        }
    };
    let _ = child.kill();
    let output = child.wait_with_output().unwrap();
    result.map_err(|stdout| format!("{stdout}\n{}", String::from_utf8_lossy(&output.stderr)))
}

/// Services started side by side in one folder each build the default scenario into
/// `out/scenario` there: none may read another's half-written network (each once wrote
/// `grid.net.xml` in place, and all but one died on malformed XML).
#[test]
fn services_started_side_by_side_each_get_a_whole_default_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let spawn = |service: &str| {
        star()
            .args([service, "--listen", "127.0.0.1:0"])
            .current_dir(dir.path())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap()
    };
    let services = [
        "dispatcher",
        "dispatcher",
        "dispatcher",
        "dispatcher",
        "policy",
    ];
    let children: Vec<_> = services.iter().map(|s| spawn(s)).collect();
    for (service, child) in services.iter().zip(children) {
        let listening = until_listening(child);
        assert!(
            listening
                .as_ref()
                .is_ok_and(|line| line.starts_with(&format!("{service} listening on"))),
            "star {service}: {listening:?}"
        );
    }
    let mut left: Vec<String> = std::fs::read_dir(dir.path().join("out/scenario"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(
        left,
        ["grid.net.xml"],
        "no build folder or partial file is left behind"
    );
}
