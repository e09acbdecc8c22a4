//! Clients of the services: `star loadtest` and its cross-check against k6 and grpcio, and
//! a Python client rebalancing a fleet given by GPS.
use crate::common::Bounded as _;
use crate::common::{self, Service, free_port, real_data};
use std::path::Path;
use std::process::Command;

#[test]
fn loadtest_reports_latency_percentiles_and_statuses_and_health_probes_answer() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("policy");
    let metrics = format!("127.0.0.1:{}", free_port());
    let policy = Service::start_with(
        "policy",
        "127.0.0.1:0",
        &scenario,
        &["--metrics-listen", &metrics],
    );
    let out = dir.path().join("load");
    let run = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_star"))
            .args([
                "loadtest",
                "--target",
                &policy.1,
                "--rpc",
                "rebalance",
                "--fleet",
                "10",
            ])
            .args([
                "--duration",
                "2s",
                "--calibration-duration",
                "1s",
                "--scenario-dir",
            ])
            .arg(&scenario)
            .arg("--out")
            .arg(&out)
            .args(extra)
            .bounded_output()
            .unwrap()
    };
    let payload = dir.path().join("payload.pb");
    let open = run(&["--rate", "50", "--payload-out", payload.to_str().unwrap()]);
    assert!(
        open.status.success(),
        "{}",
        String::from_utf8_lossy(&open.stderr)
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    let load = &report["loads"][0];
    // 50/s for 2 s on schedule: 100 calls, all answered OK.
    assert_eq!(load["answered"].as_u64(), Some(100), "{report}");
    assert_eq!(load["statuses"]["OK"].as_u64(), Some(100), "{report}");
    let (p50, p99, max) = (
        load["p50_ms"].as_f64().unwrap(),
        load["p99_ms"].as_f64().unwrap(),
        load["max_ms"].as_f64().unwrap(),
    );
    assert!(0.0 < p50 && p50 <= p99 && p99 <= max, "{load}");
    assert!(out.join("seconds.csv").exists() && out.join("latency.svg").exists());
    // Beside it, what the generator adds: how late its clock released calls, and the same
    // schedule against the health check for --calibration-duration (50/s for 1 s).
    let late = &load["send_lateness"];
    assert!(late["p99_ms"].as_f64().unwrap() <= max, "{load}");
    assert_eq!(load["floor"]["answered"].as_u64(), Some(50), "{load}");
    assert_eq!(
        load["floor"]["rpc"].as_str(),
        Some("grpc.health.v1.Health/Check")
    );
    let csv = std::fs::read_to_string(out.join("loads.csv")).unwrap();
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .ends_with(",sent_late_p99_ms,floor_p50_ms,floor_p99_ms"),
        "{csv}"
    );
    // The message it sent, for another generator: a Rebalance of 10 vehicles asking for ha.
    let sent = <star_proto::pb::RebalanceRequest as prost::Message>::decode(
        std::fs::read(&payload).unwrap().as_slice(),
    )
    .unwrap();
    assert_eq!(sent.vehicles.len(), 10);
    assert_eq!(sent.policy.as_deref(), Some("ha"));
    // The built-in grid has no geo-reference: positions cannot be sent by GPS, and it says so.
    let gps = run(&["--rate", "50", "--by-gps"]);
    assert!(!gps.status.success());
    let err = String::from_utf8_lossy(&gps.stderr);
    assert!(
        err.contains("--by-gps") && err.contains("geo-reference"),
        "{err}"
    );
    // The service's own count agrees with the client's, and its latency is a histogram.
    let scraped = common::scrape(&metrics);
    let rebalance = "method=\"/star.v1.RebalancingPolicy/Rebalance\"";
    let ok = common::sample(
        &scraped,
        &format!("star_rpc_requests_total{{{rebalance},status=\"0\"}}"),
    );
    assert!(ok.is_some_and(|n| n >= 100.0), "{scraped}");
    let timed = common::sample(
        &scraped,
        &format!("star_rpc_duration_seconds_bucket{{{rebalance},le=\"+Inf\"}}"),
    );
    assert_eq!(timed, ok, "every answered call is timed: {scraped}");
    assert!(scraped.contains("star_rpc_in_flight"), "{scraped}");
    let closed = run(&["--concurrency", "2"]);
    assert!(
        closed.status.success(),
        "{}",
        String::from_utf8_lossy(&closed.stderr)
    );
    let bad = run(&["--rate", "0"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--rate"));

    // Payloads recorded from a run: its network, a stretch of its demand as the open
    // requests, the vehicles at its drop-offs.
    let recorded_run = dir.path().join("recorded");
    let sim = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["sim", "--begin", "28800", "--end", "29400", "--fleet", "2"])
        .args(["--policy", "none", "--background-per-hour", "0", "--out"])
        .arg(&recorded_run)
        .bounded_output()
        .unwrap();
    assert!(
        sim.status.success(),
        "{}",
        String::from_utf8_lossy(&sim.stderr)
    );
    let recorded = run(&[
        "--rate",
        "20",
        "--payload-from",
        recorded_run.to_str().unwrap(),
    ]);
    assert!(
        recorded.status.success(),
        "{}",
        String::from_utf8_lossy(&recorded.stderr)
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    let load = &report["loads"][0];
    assert_eq!(load["statuses"]["OK"], load["answered"], "{report}");
    assert!(load["answered"].as_u64() > Some(0), "{report}");
    let nowhere = dir.path().join("nowhere");
    let missing = run(&["--rate", "20", "--payload-from", nowhere.to_str().unwrap()]);
    assert!(!missing.status.success());
    let err = String::from_utf8_lossy(&missing.stderr);
    assert!(
        err.contains("--payload-from") && err.contains("nowhere"),
        "{err}"
    );
    let empty = dir.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let no_net = run(&["--rate", "20", "--payload-from", empty.to_str().unwrap()]);
    assert!(!no_net.status.success());
    let err = String::from_utf8_lossy(&no_net.stderr);
    assert!(err.contains("no *.net.xml"), "{err}");

    let health = |target: &str| {
        Command::new(env!("CARGO_BIN_EXE_star"))
            .args([
                "health",
                "--target",
                target,
                "--service",
                "star.v1.RebalancingPolicy",
            ])
            .bounded_output()
            .unwrap()
    };
    let up = health(&policy.1);
    assert!(
        up.status.success(),
        "{}",
        String::from_utf8_lossy(&up.stderr)
    );
    assert!(String::from_utf8_lossy(&up.stdout).contains("Serving"));
    let down = health(&format!("http://127.0.0.1:{}", free_port()));
    assert!(!down.status.success(), "nobody listens there");
}

/// `scripts/loadtest-crosscheck.sh`: the same Rebalance sent by `star loadtest`, k6 and a
/// plain grpcio client to one `star policy`; every generator's figures land in its table
/// (on Lower Manhattan by GPS too, with `none` and the shipped STAR, when the data is here).
#[test]
fn the_loadtest_crosscheck_sends_one_call_from_three_generators() {
    let lower_manhattan = real_data().is_some();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("crosscheck");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scripts/loadtest-crosscheck.sh");
    let run = Command::new(script)
        .arg(env!("CARGO_BIN_EXE_star"))
        .env("OUT", &out)
        .env("RATE", "20")
        .env("LOAD_S", "2")
        .bounded_output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}{}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let summary = std::fs::read_to_string(out.join("summary.md")).unwrap();
    let mut cases = vec!["none-1"];
    if lower_manhattan {
        cases.extend(["none-100-gps", "star-100-gps"]);
    }
    for case in &cases {
        let row = summary
            .lines()
            .find(|l| l.starts_with(&format!("| {case} |")))
            .unwrap_or_else(|| panic!("no {case} row in {summary}"));
        // Seven columns of figures, each a number (p50 / p99 pairs).
        let cells: Vec<&str> = row.trim_matches('|').split('|').map(str::trim).collect();
        assert_eq!(cells.len(), 7, "{row}");
        for cell in &cells[1..] {
            for figure in cell.split(" / ") {
                let ms: f64 = figure
                    .parse()
                    .unwrap_or_else(|_| panic!("{figure} in {row}"));
                assert!(ms.is_finite() && ms >= 0.0, "{row}");
            }
        }
        // Each generator really sent its calls: k6 counts 2 s at 20/s, grpcio 40 calls.
        let k6: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join(case).join("k6.json")).unwrap())
                .unwrap();
        let sent = k6["metrics"]["iterations"]["count"].as_u64().unwrap_or(0);
        assert!(sent >= 30, "{k6}");
        assert_eq!(
            k6["metrics"]["checks"]["passes"].as_u64(),
            Some(sent),
            "every k6 call OK: {k6}"
        );
        assert_eq!(k6["metrics"]["checks"]["fails"].as_u64(), Some(0), "{k6}");
        let grpcio: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join(case).join("grpcio.json")).unwrap(),
        )
        .unwrap();
        assert_eq!(grpcio["rebalance"]["calls"].as_u64(), Some(40));
    }
    // No server outlives the script (each one's pid is in OUT/NAME.pid).
    let pids: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "pid"))
        .map(|p| std::fs::read_to_string(p).unwrap().trim().to_owned())
        .collect();
    assert_eq!(pids.len(), if lower_manhattan { 2 } else { 1 }, "{pids:?}");
    let gone = |pid: &String| {
        (0..100).any(|_| {
            let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap_or_default();
            // Gone, or a zombie waiting for init to reap it.
            let done = stat.is_empty()
                || stat
                    .rsplit(')')
                    .next()
                    .is_some_and(|r| r.trim_start().starts_with('Z'));
            if !done {
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
            done
        })
    };
    for pid in &pids {
        assert!(gone(pid), "star policy {pid} still runs after the script");
    }
}

/// An unmodified outside client — Python, grpcio, stubs generated from `proto/` — calls
/// Rebalance on a running `star policy` with its vehicles and requests by GPS: the service
/// map-matches them onto Lower Manhattan and answers each target as an edge and a WGS84
/// point; a point in the harbour is INVALID_ARGUMENT naming the field and the distance.
#[test]
fn a_python_client_rebalances_a_fleet_given_by_gps() {
    let Some((data, _)) = real_data() else { return };
    let python = std::env::var("STAR_PYTHON")
        .expect("STAR_PYTHON: the .venv python with grpcio (scripts/bootstrap.sh python-client)");
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let stubs = dir.path().join("stubs");
    std::fs::create_dir_all(&stubs).unwrap();
    let protos: Vec<_> = std::fs::read_dir(root.join("proto/proto/star/v1"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    let generated = Command::new(&python)
        .args(["-m", "grpc_tools.protoc", "-I"])
        .arg(root.join("proto/proto"))
        .arg(format!("--python_out={}", stubs.display()))
        .arg(format!("--grpc_python_out={}", stubs.display()))
        .args(&protos)
        .bounded_output()
        .unwrap();
    assert!(
        generated.status.success(),
        "{}",
        String::from_utf8_lossy(&generated.stderr)
    );
    let net_file = data.join("lower-manhattan/osm.net.xml.gz");
    let policy = Service::start_with(
        "policy",
        "127.0.0.1:0",
        &dir.path().join("policy"),
        &["--net", net_file.to_str().unwrap()],
    );
    // Points where the operator's vehicles are: the midpoints of three drivable edges.
    let net = star_roadnet::RoadNetwork::load(&net_file).unwrap();
    let drivable: Vec<&star_roadnet::Edge> = net
        .edges()
        .iter()
        .filter(|e| e.in_main_component && e.length_m > 50.0)
        .collect();
    let gps = |i: usize| {
        net.lat_lon_on_edge(&drivable[i * 97 % drivable.len()].id, None)
            .unwrap()
    };
    let at = |(lat, lon): (f64, f64)| format!("{lat:.7},{lon:.7}");
    let client = |args: &[String]| {
        Command::new(&python)
            .arg(root.join("examples/python/rebalance_gps.py"))
            .args(["--target", policy.1.trim_start_matches("http://")])
            .args(args)
            .env("PYTHONPATH", &stubs)
            .bounded_output()
            .unwrap()
    };
    let answered = client(&[
        "--vehicle".into(),
        format!("taxi1,{}", at(gps(1))),
        "--vehicle".into(),
        format!("taxi2,{},90", at(gps(2))),
        "--request".into(),
        format!("r1,{},{}", at(gps(3)), at(gps(4))),
        "--policy".into(),
        "random".into(),
    ]);
    assert!(
        answered.status.success(),
        "{}",
        String::from_utf8_lossy(&answered.stderr)
    );
    let decisions: Vec<serde_json::Value> = String::from_utf8_lossy(&answered.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(decisions.len(), 2, "{decisions:?}");
    for d in &decisions {
        let edge = d["target_edge"].as_str().unwrap();
        let (lat, lon) = net
            .lat_lon_on_edge(edge, None)
            .expect("a target edge of this network");
        assert!(
            (d["target_lat"].as_f64().unwrap() - lat).abs() < 1e-6
                && (d["target_lon"].as_f64().unwrap() - lon).abs() < 1e-6,
            "the target's point is its edge's midpoint: {d}"
        );
    }
    // In the Upper Bay, a kilometre and more from any street.
    let refused = client(&["--vehicle".into(), "lost,40.6900,-74.0450".into()]);
    assert_eq!(refused.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        stderr.contains("INVALID_ARGUMENT")
            && stderr.contains("vehicles[0].position.point")
            && stderr.contains("m from the nearest drivable edge"),
        "{stderr}"
    );
}
