//! The planner's signal-wait calibration: fitted to simulated pickups, and a user's network
//! calibrated on first use.
use crate::common::Bounded as _;
use crate::common::{self, report};
use std::path::Path;
use std::process::Command;

/// `star network calibrate` searches the signal-wait scale on the run's own scenario and
/// keeps the run whose planned/actual pickup ratio is nearest 1.
#[test]
fn calibration_fits_the_signal_wait_scale_to_simulated_pickups() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("calib");
    let stdout = common::run(&[
        "network",
        "calibrate",
        "--grid",
        "5x8",
        "--fleet",
        "4",
        "--requests-per-hour",
        "90",
        "--begin",
        "28800",
        "--end",
        "30600",
        "--max-runs",
        "3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(stdout.contains("signal delay scale"), "{stdout}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("calibration.json")).unwrap())
            .unwrap();
    let runs = json["runs"].as_array().unwrap();
    assert!((1..=3).contains(&runs.len()));
    let distance = |r: &serde_json::Value| {
        (r["planned_over_actual_pickup_median"].as_f64().unwrap() - 1.0).abs()
    };
    let best = runs.iter().map(distance).fold(f64::INFINITY, f64::min);
    let chosen = json["signal_delay_scale"].as_f64().unwrap();
    let chosen_run = runs
        .iter()
        .find(|r| r["signal_delay_scale"].as_f64() == Some(chosen))
        .unwrap();
    assert_eq!(distance(chosen_run), best, "the run nearest 1 is kept");
    assert_eq!(
        runs[0]["signal_delay_scale"].as_f64(),
        Some(1.0),
        "the search starts from the static programs"
    );
    if runs.len() > 1 {
        assert!(
            distance(chosen_run) <= distance(&runs[0]),
            "the search never ends worse than it began"
        );
    }
    // Each run is a real simulation with its own outputs.
    assert!(out.join("scale-1.000/metrics.json").is_file());
}

/// A user's own network (`--net`, no named scenario) is planned as well as a named one: the
/// first run on it fits the planner's signal waits to SUMO and caches the scale by the
/// network's timing fingerprint; later runs and a dispatcher started on it plan with that scale.
#[test]
fn a_users_network_is_calibrated_on_first_use_and_every_service_plans_with_it() {
    let dir = tempfile::tempdir().unwrap();
    let cache = dir.path().join("cache");
    // The user's network and requests: a grid of another size than the built-in one, built
    // here, with its generated demand.
    let made = dir.path().join("made");
    common::run(&[
        "sim",
        "--grid",
        "6x10",
        "--begin",
        "28800",
        "--end",
        "32400",
        "--fleet",
        "1",
        "--policy",
        "none",
        "--out",
        made.to_str().unwrap(),
    ]);
    let scenario = made.join("scenario");
    let (net, requests, background) = (
        scenario.join("grid.net.xml"),
        scenario.join("requests.person.xml"),
        scenario.join("background.rou.xml"),
    );
    let run = |out: &Path| {
        let output = Command::new(env!("CARGO_BIN_EXE_star"))
            .arg("sim")
            .arg("--net")
            .arg(&net)
            .arg("--requests")
            .arg(&requests)
            .arg("--background-file")
            .arg(&background)
            .args([
                "--begin", "28800", "--end", "32400", "--fleet", "8", "--policy", "none",
            ])
            .arg("--out")
            .arg(out)
            .env("STAR_CACHE_DIR", &cache)
            .bounded_output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
        assert!(
            output.status.success(),
            "{stdout}\n{}",
            String::from_utf8_lossy(&output.stderr)
        );
        stdout
    };
    let first = run(&dir.path().join("first"));
    assert!(
        first.contains("not calibrated for this network yet"),
        "{first}"
    );
    let fingerprint = star_roadnet::RoadNetwork::load(&net).unwrap().timing_fingerprint();
    let file = cache
        .join("networks")
        .join(fingerprint.replace(':', "-"))
        .join("calibration.json");
    let calibration: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let scale = calibration["signal_delay_scale"].as_f64().unwrap();
    let first_median =
        report(&dir.path().join("first"))["metrics"]["planned_over_actual_pickup_median"]
            .as_f64()
            .unwrap();
    assert!(
        (first_median - 1.0).abs() <= 0.05,
        "planned/actual pickup median {first_median} at scale {scale}: {calibration}"
    );
    let second = run(&dir.path().join("second"));
    assert!(
        !second.contains("not calibrated"),
        "the second run reuses it: {second}"
    );
    assert_eq!(
        report(&dir.path().join("second"))["metrics"]["planned_over_actual_pickup_median"].as_f64(),
        Some(first_median)
    );
    // A dispatcher started on the same network picks the scale up.
    let mut dispatcher = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["dispatcher", "--listen", "127.0.0.1:0", "--net"])
        .arg(&net)
        .env("STAR_CACHE_DIR", &cache)
        .env("RUST_LOG", "info")
        .env("STAR_LOG_FORMAT", "json")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let loaded = {
        use std::io::BufRead as _;
        let lines = std::io::BufReader::new(dispatcher.stderr.take().unwrap()).lines();
        lines
            .map_while(Result::ok)
            .find(|l| l.contains("network loaded"))
            .unwrap_or_default()
    };
    let _ = dispatcher.kill();
    let _ = dispatcher.wait();
    let loaded: serde_json::Value = serde_json::from_str(&loaded).expect("a JSON log line");
    assert_eq!(
        loaded["fields"]["signal_delay_scale"].as_f64(),
        Some(scale),
        "{loaded}"
    );
}
