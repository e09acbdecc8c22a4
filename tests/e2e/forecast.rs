//! `star trainer forecast` on runs logged by `star sim`, and `star forecast` serving the
//! checkpoint (built with `--features torch`).
#![cfg(feature = "torch")]
use crate::common::Bounded as _;
use crate::common::{self, fails, run, wait_until_connected};
use std::process::Command;

#[test]
fn the_trainer_learns_from_logged_runs_and_the_service_loads_its_checkpoint() {
    let dir = tempfile::tempdir().unwrap();
    let db = format!("sqlite://{}", dir.path().join("star.sqlite").display());
    for seed in ["1", "2", "3"] {
        let out = dir.path().join(format!("sim{seed}"));
        run(&[
            "sim",
            "--grid",
            "5x8",
            "--begin",
            "28800",
            "--end",
            "32400",
            "--fleet",
            "3",
            "--policy",
            "none",
            "--background-per-hour",
            "800",
            "--seed",
            seed,
            "--database-url",
            &db,
            "--out",
            out.to_str().unwrap(),
        ]);
    }
    let net = dir.path().join("sim1/scenario/grid.net.xml");
    let stem = dir.path().join("ckpt/stgcn");
    let net_file = net.to_str().unwrap();
    let report = run(&trainer_forecast(
        &db,
        net_file,
        &["--epochs", "3", "--out", stem.to_str().unwrap()],
    ));
    assert!(report.contains("3 days"), "{report}");
    let table = std::fs::read_to_string(stem.with_extension("errors.md")).unwrap();
    for row in ["STGCN", "last value", "historical average", "linear AR(3)"] {
        assert!(
            report.contains(&format!("| {row} |")) && table.contains(&format!("| {row} |")),
            "no {row} row: {report}"
        );
    }
    let errors: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(stem.with_extension("errors.json")).unwrap())
            .unwrap();
    assert_eq!(errors["errors"].as_array().unwrap().len(), 4);
    assert!(errors["errors"][0]["mae"].as_f64().unwrap() > 0.0);
    assert!(
        stem.with_extension("curve.svg").is_file(),
        "the learning curve is drawn"
    );
    assert!(stem.with_extension("safetensors").is_file() && stem.with_extension("json").is_file());

    // Joint encoder–decoder training tunes that STGCN with the RL loss plus its MAE, and the
    // episodes act on the tuned encoder.
    let train_out = dir.path().join("joint");
    let policy = dir.path().join("ckpt/star-joint");
    run(&[
        "train",
        "--policy",
        "star",
        "--encoder",
        "joint",
        "--forecast-checkpoint",
        stem.to_str().unwrap(),
        "--episodes",
        "2",
        "--gradient-steps",
        "5",
        "--validate-every",
        "1",
        "--validation-seeds",
        "1",
        "--idle-threshold",
        "90",
        "--grid",
        "5x8",
        "--begin",
        "28800",
        "--end",
        "32400",
        "--fleet",
        "3",
        "--background-per-hour",
        "800",
        "--out",
        train_out.to_str().unwrap(),
        "--checkpoint",
        policy.to_str().unwrap(),
    ]);
    let tuned_stem = dir.path().join("ckpt/star-joint-encoder");
    let tuned: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tuned_stem.with_extension("json")).unwrap())
            .unwrap();
    let base: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(stem.with_extension("json")).unwrap())
            .unwrap();
    let steps: u64 = tuned["version"]
        .as_str()
        .unwrap()
        .strip_prefix(&format!("{}+ft", base["version"].as_str().unwrap()))
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        (1..=10).contains(&steps),
        "at most 5 joint steps per episode reach the encoder: {}",
        tuned["version"]
    );
    assert_ne!(
        std::fs::read(tuned_stem.with_extension("safetensors")).unwrap(),
        std::fs::read(stem.with_extension("safetensors")).unwrap(),
        "the encoder moved"
    );
    // An episode whose samples all lack a full N_h window of volumes leaves the column empty
    // (a busy fleet may decide rarely); some episode must have tuned the encoder.
    let curve = std::fs::read_to_string(train_out.join("learning.csv")).unwrap();
    let mae: f64 = curve
        .lines()
        .skip(1)
        .filter_map(|line| line.split(',').nth(7)?.parse().ok())
        .next()
        .unwrap_or_else(|| panic!("no episode reports the forecast MAE: {curve}"));
    assert!(
        mae > 0.0,
        "the forecast MAE is part of the objective: {curve}"
    );
    // The tuned encoder against the one it started from, on the same held-out day: the
    // starting checkpoint scores exactly what its training measured.
    let compared = dir.path().join("compare/encoders");
    let before = format!("before={}", stem.display());
    let report = run(&trainer_forecast(
        &db,
        net_file,
        &[
            "--score-only",
            "--compare",
            &before,
            "--compare",
            tuned_stem.to_str().unwrap(),
            "--out",
            compared.to_str().unwrap(),
        ],
    ));
    let scored: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(compared.with_extension("errors.json")).unwrap(),
    )
    .unwrap();
    let names: Vec<&str> = scored["errors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|row| row["forecaster"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "before",
            "star-joint-encoder",
            "last value",
            "historical average",
            "linear AR(3)"
        ],
        "{report}"
    );
    let (before, trained_mae) = (
        scored["errors"][0]["mae"].as_f64().unwrap(),
        errors["errors"][0]["mae"].as_f64().unwrap(),
    );
    assert!(
        (before - trained_mae).abs() < 1e-6,
        "the saved checkpoint scores {before}, its training measured {trained_mae}"
    );
    assert_ne!(
        scored["errors"][1]["mae"], scored["errors"][0]["mae"],
        "the tuned encoder forecasts differently"
    );
    assert!(
        !compared.with_extension("safetensors").exists(),
        "--score-only trains nothing"
    );
    let missing = format!("gone={}", dir.path().join("missing").display());
    let err = fails(&trainer_forecast(
        &db,
        net_file,
        &["--score-only", "--compare", &missing],
    ));
    assert!(err.contains(&format!("--compare {missing}")), "{err}");
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(policy.with_extension("json")).unwrap())
            .unwrap();
    assert_eq!(
        meta["metrics"]["encoder_version"], tuned["version"],
        "the policy names the encoder it was trained with"
    );
    assert!(
        meta["metrics"]["encoded_states"].as_u64().unwrap() > 0,
        "{}",
        meta["metrics"]
    );
    // The best validated policy keeps the encoder it was validated with.
    let best_policy: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("ckpt/star-joint-best.json")).unwrap(),
    )
    .unwrap();
    let best_encoder: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("ckpt/star-joint-encoder-best.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(
        best_policy["metrics"]["encoder_version"], best_encoder["version"],
        "{}",
        best_policy["metrics"]
    );
    let mut frozen = vec![
        "train",
        "--policy",
        "td3",
        "--encoder",
        "joint",
        "--forecast-checkpoint",
        stem.to_str().unwrap(),
    ];
    frozen.extend(["--grid", "5x8", "--out", train_out.to_str().unwrap()]);
    assert!(fails(&frozen).contains("not td3"));

    // The service starts with that checkpoint and says where it listens.
    let metrics = format!("127.0.0.1:{}", common::free_port());
    let (mut child, url) =
        start_forecast("127.0.0.1:0", &net, &stem, &["--metrics-listen", &metrics]);

    // The bridge feeds it h_t and puts its ĥ_t into the logged state.
    let db2 = format!(
        "sqlite://{}",
        dir.path().join("with-forecast.sqlite").display()
    );
    let out = dir.path().join("with-forecast");
    run(&[
        "sim",
        "--grid",
        "5x8",
        "--begin",
        "28800",
        "--end",
        "30600",
        "--fleet",
        "3",
        "--policy",
        "ha",
        "--background-per-hour",
        "800",
        "--forecast-addr",
        &url,
        "--database-url",
        &db2,
        "--out",
        out.to_str().unwrap(),
    ]);
    // Every Predict ran in a forward-pass batch, counted on the service's /metrics.
    let scraped = common::scrape(&metrics);
    let predicts = common::sample(
        &scraped,
        "star_rpc_requests_total{method=\"/star.v1.Forecast/Predict\",status=\"0\"}",
    );
    assert!(predicts.is_some_and(|n| n >= 20.0), "{scraped}");
    let batches = common::sample(&scraped, "star_forecast_batch_size_count").unwrap_or(0.0);
    assert!(batches >= 1.0 && Some(batches) <= predicts, "{scraped}");
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert!(metrics["timing"]["forecast_s"].as_f64().unwrap() > 0.0);
    let run_id = star_domain::RunId(metrics["run"].as_str().unwrap().to_owned());
    let rt = tokio::runtime::Runtime::new().unwrap();
    let (transitions, observed) = rt.block_on(async {
        let store = star_storage::Store::connect(&db2).await.unwrap();
        (
            store.transitions(&run_id).await.unwrap(),
            store.region_volumes(&run_id).await.unwrap(),
        )
    });
    assert_eq!(transitions.len(), 19);
    let differs = transitions.iter().filter(|t| {
        let h = &observed.iter().find(|v| v.step == t.step).unwrap().volumes;
        assert_eq!(t.next_state.forecast.len(), 13);
        assert!(t.next_state.forecast.iter().all(|v| *v >= 0.0));
        t.next_state.forecast != *h
    });
    assert!(
        differs.count() > 10,
        "the state carries the forecaster's ĥ_t, not the observed h_t"
    );

    // kill -9 of the forecaster mid-run, restarted on its address two seconds later: the
    // steps in between fall back to the last forecast (counted), the bridge reconnects and
    // the run logs every step. Eight simulated hours of 90 s steps, so that on a fast machine
    // the run still outlasts the restart by most of its steps (two hours took 3 s, and the
    // restart came after most of them).
    const STEPS: u64 = 320;
    let end = (28_800 + STEPS * 90).to_string();
    let port: u16 = url.rsplit(':').next().unwrap().parse().unwrap();
    let db3 = format!("sqlite://{}", dir.path().join("killed.sqlite").display());
    let redis_url =
        std::env::var("REDIS_URL").unwrap_or_else(|_| "redis://127.0.0.1:6379".to_owned());
    let out = dir.path().join("forecaster-killed");
    let sim = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["sim", "--grid", "5x8", "--begin", "28800", "--end", &end])
        .args([
            "--fleet",
            "3",
            "--policy",
            "ha",
            "--background-per-hour",
            "800",
        ])
        .args([
            "--forecast-addr",
            &url,
            "--database-url",
            &db3,
            "--redis-url",
            &redis_url,
            "--out",
        ])
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    wait_until_connected(port);
    std::thread::sleep(std::time::Duration::from_secs(1));
    child.kill().unwrap();
    let _ = child.wait();
    std::thread::sleep(std::time::Duration::from_secs(2));
    let (mut restarted, _) = start_forecast(&format!("127.0.0.1:{port}"), &net, &stem, &[]);
    let output = sim.wait_with_output().unwrap();
    let _ = restarted.kill();
    let _ = restarted.wait();
    assert!(
        output.status.success(),
        "the run outlives its forecaster: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert!(
        metrics["forecast_fallbacks"].as_u64().unwrap() > 0,
        "the steps without a forecaster fell back: {metrics}"
    );
    let steps = std::fs::read_to_string(out.join("steps.csv"))
        .unwrap()
        .lines()
        .count()
        - 1;
    assert_eq!(steps as u64, STEPS);
    assert!(
        metrics["forecast_fallbacks"].as_u64().unwrap() < STEPS / 2,
        "the restarted forecaster was found again: {metrics}"
    );
    let run_id = star_domain::RunId(metrics["run"].as_str().unwrap().to_owned());
    let (transitions, observed) = rt.block_on(async {
        let store = star_storage::Store::connect(&db3).await.unwrap();
        (
            store.transitions(&run_id).await.unwrap(),
            store.region_volumes(&run_id).await.unwrap(),
        )
    });
    assert_eq!(
        observed.iter().map(|v| v.step).collect::<Vec<_>>(),
        (1..=STEPS).collect::<Vec<u64>>()
    );
    assert_eq!(
        transitions.iter().map(|t| t.step).collect::<Vec<_>>(),
        (2..=STEPS).collect::<Vec<u64>>()
    );
    // Every event on the bus, once and in order.
    common::assert_events_complete(&redis_url, &rt, &run_id);
    let forecast_after_restart = transitions.iter().rev().take(10).any(|t| {
        let h = &observed.iter().find(|v| v.step == t.step).unwrap().volumes;
        t.next_state.forecast != *h
    });
    assert!(
        forecast_after_restart,
        "the last steps carry forecasts again"
    );

    // --checkpoint-optional: a forecaster started before its trainer has written the
    // checkpoint serves the fallback, then loads the checkpoint when it appears. Without the
    // flag a missing checkpoint is an error naming it.
    let later = dir.path().join("later/stgcn");
    let refused = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["forecast", "--listen", "127.0.0.1:0", "--net"])
        .arg(&net)
        .arg("--checkpoint")
        .arg(&later)
        .bounded_output()
        .unwrap();
    assert!(!refused.status.success());
    assert!(
        String::from_utf8_lossy(&refused.stderr).contains("later"),
        "{}",
        String::from_utf8_lossy(&refused.stderr)
    );
    let (mut waiting, waiting_url) = start_forecast(
        "127.0.0.1:0",
        &net,
        &later,
        &["--checkpoint-optional", "--reload-poll-ms", "50"],
    );
    let history = observed[..12].to_vec();
    let version = |url: String| {
        let history = history.clone();
        rt.block_on(async move {
            let mut client = star_proto::pb::forecast_client::ForecastClient::connect(url)
                .await
                .unwrap();
            let query = star_domain::PredictQuery {
                run: star_domain::RunId("optional".into()),
                history,
                horizon_steps: Some(1),
            };
            client
                .predict(star_proto::pb::PredictRequest::from(query))
                .await
                .unwrap()
                .into_inner()
                .model_version
        })
    };
    assert_eq!(version(waiting_url.clone()), "historical-average");
    std::fs::create_dir_all(later.parent().unwrap()).unwrap();
    std::fs::copy(
        stem.with_extension("safetensors"),
        later.with_extension("safetensors"),
    )
    .unwrap();
    std::fs::copy(stem.with_extension("json"), later.with_extension("json")).unwrap();
    let trained = base["version"].as_str().unwrap().to_owned();
    let waited = std::time::Instant::now();
    while version(waiting_url.clone()) != trained {
        assert!(
            waited.elapsed() < std::time::Duration::from_secs(30),
            "the checkpoint written later was never loaded"
        );
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    let _ = waiting.kill();
    let _ = waiting.wait();

    let err = Command::new(env!("CARGO_BIN_EXE_star"))
        .args([
            "trainer",
            "forecast",
            "--database-url",
            &db,
            "--scenario",
            "nowhere",
            "--net",
            net.to_str().unwrap(),
        ])
        .bounded_output()
        .unwrap();
    assert!(!err.status.success());
    assert!(String::from_utf8_lossy(&err.stderr).contains("0 runs of 'nowhere'"));
    // Runs logged with 13 regions do not train a 5-region STGCN.
    let wrong = dir.path().join("wrong/stgcn");
    let err = fails(&trainer_forecast(
        &db,
        net_file,
        &["--regions", "5", "--out", wrong.to_str().unwrap()],
    ));
    assert!(
        err.contains("logged 13 region volumes per step, the region graph has 5 regions"),
        "{err}"
    );
}

/// `star trainer forecast` on the grid-5x8 runs of `db` over `net`, then `extra`.
fn trainer_forecast<'a>(db: &'a str, net: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "trainer",
        "forecast",
        "--database-url",
        db,
        "--scenario",
        "grid-5x8",
        "--net",
        net,
    ];
    args.extend_from_slice(extra);
    args
}

/// Spawns `command` (a `star` service) and reads the first line it prints ("NAME listening
/// on ADDR"); returns the child and that line.
fn spawn_listening(command: &mut Command) -> (std::process::Child, String) {
    use std::io::BufRead as _;
    // Its log goes to a file (a pipe nobody reads would fill and stop it), shown if it never
    // says where it listens.
    let log = tempfile::NamedTempFile::new().unwrap();
    let mut child = command
        .stdout(std::process::Stdio::piped())
        .stderr(log.reopen().unwrap())
        .spawn()
        .unwrap();
    let line = std::io::BufReader::new(child.stdout.take().unwrap())
        .lines()
        .next()
        .and_then(Result::ok)
        .unwrap_or_else(|| {
            let status = child.wait().ok();
            panic!(
                "the service did not print its address ({status:?}): {}",
                std::fs::read_to_string(log.path()).unwrap_or_default()
            )
        });
    (child, line)
}

/// Starts `star forecast` on `listen` with the checkpoint `stem`; returns it and its URL.
fn start_forecast(
    listen: &str,
    net: &std::path::Path,
    stem: &std::path::Path,
    extra: &[&str],
) -> (std::process::Child, String) {
    let (child, line) = spawn_listening(
        Command::new(env!("CARGO_BIN_EXE_star"))
            .args(["forecast", "--listen", listen, "--net"])
            .arg(net)
            .arg("--checkpoint")
            .arg(stem)
            .args(extra),
    );
    assert!(
        line.starts_with("forecast listening on 127.0.0.1:"),
        "{line}"
    );
    (
        child,
        format!("http://{}", line.rsplit(' ').next().unwrap()),
    )
}

/// Kills the processes it holds when the test ends, passed or not.
struct Processes(Vec<std::process::Child>);

impl Processes {
    /// Starts `star NAME --listen 127.0.0.1:0 --scenario-dir DIR EXTRA…` exporting spans to
    /// `otlp`, keeps it, and returns the URL it prints on its first line ("… listening on ADDR").
    fn start_service(
        &mut self,
        name: &str,
        scenario_dir: &std::path::Path,
        extra: &[&str],
        otlp: &str,
    ) -> String {
        let (child, line) = spawn_listening(
            Command::new(env!("CARGO_BIN_EXE_star"))
                .args([name, "--listen", "127.0.0.1:0", "--scenario-dir"])
                .arg(scenario_dir)
                .args(extra)
                .env("OTEL_EXPORTER_OTLP_ENDPOINT", otlp),
        );
        self.0.push(child);
        format!("http://{}", line.rsplit(' ').next().unwrap())
    }
}

impl Drop for Processes {
    fn drop(&mut self) {
        for child in &mut self.0 {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

#[test]
fn a_decision_step_is_one_trace_across_sim_dispatcher_policy_and_forecast() {
    let dir = tempfile::tempdir().unwrap();
    let (otlp_port, http_port) = (common::free_port(), common::free_port());
    let otlp = format!("http://127.0.0.1:{otlp_port}");
    let view = format!("127.0.0.1:{http_port}");
    let mut processes = Processes(vec![
        Command::new(env!("CARGO_BIN_EXE_star"))
            .args(["traces", "--otlp-listen", &format!("127.0.0.1:{otlp_port}")])
            .args(["--http-listen", &view, "--spans-out"])
            .arg(dir.path().join("spans.jsonl"))
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap(),
    ]);
    let waited = std::time::Instant::now();
    while std::net::TcpStream::connect(&view).is_err() {
        assert!(waited.elapsed().as_secs() < 30, "star traces did not start");
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    // Each service builds the default grid the sim builds; the policy serves the shipped STAR
    // checkpoint and asks the forecaster (the shipped STGCN) for ĥ_t (the sim sends none: it
    // has no forecaster).
    let dispatcher_addr = processes.start_service("dispatcher", &dir.path().join("d"), &[], &otlp);
    // The STGCN shipped for the default grid (what compose serves).
    let stgcn = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/stgcn-grid-8x24");
    let forecast_addr = processes.start_service(
        "forecast",
        &dir.path().join("f"),
        &["--checkpoint", stgcn],
        &otlp,
    );
    let checkpoint = concat!(env!("CARGO_MANIFEST_DIR"), "/../models/star-grid-8x24");
    let policy_addr = processes.start_service(
        "policy",
        &dir.path().join("p"),
        &[
            "--checkpoint",
            checkpoint,
            "--forecast-addr",
            &forecast_addr,
        ],
        &otlp,
    );
    let out = dir.path().join("sim");
    let sim = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["sim", "--begin", "28800", "--end", "29700", "--fleet", "4"])
        .args(["--policy", "star", "--background-per-hour", "0"])
        .args([
            "--dispatcher-addr",
            &dispatcher_addr,
            "--policy-addr",
            &policy_addr,
        ])
        .arg("--out")
        .arg(&out)
        .env("OTEL_EXPORTER_OTLP_ENDPOINT", &otlp)
        .bounded_output()
        .unwrap();
    assert!(
        sim.status.success(),
        "{}",
        String::from_utf8_lossy(&sim.stderr)
    );

    // The sim flushed its spans on exit; the services' batches go out within 5 s.
    let waited = std::time::Instant::now();
    let trace = loop {
        let (status, body) = common::http_get(&view, "/api/traces?service=star-sim&limit=1000");
        assert_eq!(status, 200, "{body}");
        let traces: serde_json::Value = serde_json::from_str(&body).unwrap();
        let found = traces["traces"]
            .as_array()
            .unwrap()
            .iter()
            .find(|t| crosses_every_service(t))
            .cloned();
        if let Some(trace) = found {
            break trace;
        }
        assert!(
            waited.elapsed().as_secs() < 30,
            "no trace spans sim → dispatcher and sim → policy → forecast: {body:.2000}"
        );
        std::thread::sleep(std::time::Duration::from_millis(500));
    };
    let spans = trace["spans"].as_array().unwrap();
    let step = spans
        .iter()
        .find(|s| s["name"] == "decision_step")
        .expect("the trace is a decision step's");
    assert_eq!(step["service"], "star-sim");
    let step_index = &step["attributes"]["step"];
    let step_index = step_index
        .as_i64()
        .or_else(|| step_index.as_str().and_then(|s| s.parse().ok()));
    assert!(step_index.is_some_and(|i| i >= 1), "{step}");
    assert!(step["attributes"]["run"].is_string(), "{step}");
    // The same trace by its id, and the spans file holds its spans too.
    let id = trace["trace_id"].as_str().unwrap();
    let (status, one) = common::http_get(&view, &format!("/api/traces/{id}"));
    assert_eq!(status, 200);
    let one: serde_json::Value = serde_json::from_str(&one).unwrap();
    assert_eq!(one["spans"].as_array().unwrap().len(), spans.len());
    let (status, _) = common::http_get(&view, &format!("/api/traces/{}", "0".repeat(32)));
    assert_eq!(status, 404);
    let file = std::fs::read_to_string(dir.path().join("spans.jsonl")).unwrap();
    assert!(file.lines().filter(|l| l.contains(id)).count() >= spans.len());
}

/// Whether `trace` (the trace store's JSON) has a dispatcher and a policy RPC called from the
/// sim, and a forecast RPC called from the policy.
fn crosses_every_service(trace: &serde_json::Value) -> bool {
    let spans = trace["spans"].as_array().unwrap();
    let service_of = |id: &serde_json::Value| {
        spans
            .iter()
            .find(|s| &s["span_id"] == id)
            .map(|s| s["service"].as_str().unwrap_or_default().to_owned())
    };
    let called = |service: &str, caller: &str| {
        spans.iter().any(|s| {
            s["name"] == "rpc"
                && s["service"] == service
                && service_of(&s["parent_span_id"]).as_deref() == Some(caller)
        })
    };
    called("star-dispatcher", "star-sim")
        && called("star-policy", "star-sim")
        && called("star-forecast", "star-policy")
}
