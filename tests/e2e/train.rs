//! `star train` learning a STAR policy over simulation episodes, `star sim` running the
//! checkpoint it wrote and the shipped one, `star eval` tabulating policies, and
//! `star forecast collect` logging days (built with `--features torch`).
#![cfg(feature = "torch")]
use crate::common::{fails, run};
use std::process::Command;

const TINY: [&str; 10] = [
    "--grid",
    "5x8",
    "--begin",
    "28800",
    "--end",
    "30600",
    "--fleet",
    "4",
    "--background-per-hour",
    "300",
];

#[test]
fn training_writes_a_checkpoint_per_episode_that_sim_and_eval_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("train");
    let stem = dir.path().join("ckpt/star");
    let mut args = vec![
        "train",
        "--policy",
        "star",
        "--episodes",
        "2",
        "--gradient-steps",
        "20",
        "--idle-threshold",
        "90",
    ];
    args.extend(TINY);
    args.extend([
        "--fleets",
        "2,4",
        "--validate-every",
        "1",
        "--validation-seeds",
        "1",
        "--reach-mask",
        "60",
        "--n-step",
        "2",
        "--reward-scale",
        "0.01",
    ]);
    args.extend([
        "--out",
        out.to_str().unwrap(),
        "--checkpoint",
        stem.to_str().unwrap(),
    ]);
    run(&args);
    // Under the reach mask every logged state says which regions each agent could be sent
    // to, and every action taken is one of them (the learner bootstraps among these).
    let transitions = logged_transitions(&out.join("star.sqlite"), "grid-5x8");
    let (mut rows, mut narrowed) = (0, 0);
    for t in &transitions {
        let state = &t.state;
        assert_eq!(
            state.allowed_regions.len(),
            state.observations.len(),
            "step {}",
            t.step
        );
        for a in &t.actions {
            let at = state
                .observations
                .iter()
                .position(|o| o.vehicle == a.vehicle)
                .unwrap();
            assert!(
                state.allowed_regions[at].contains(&a.region),
                "step {}: {} sent to region {} outside {:?}",
                t.step,
                a.vehicle,
                a.region,
                state.allowed_regions[at]
            );
        }
        rows += state.allowed_regions.len();
        narrowed += state
            .allowed_regions
            .iter()
            .filter(|r| r.len() < meta_regions(&stem))
            .count();
    }
    assert!(
        rows > 0 && narrowed > 0,
        "{narrowed} of {rows} agents' regions narrowed by a 60 s reach"
    );
    for (flag, value, message) in [
        ("--n-step", "0", "0 is not in 1..=1000"),
        ("--reward-scale", "0", "need a positive number, got 0"),
        ("--reward-scale", "x", "invalid float literal"),
    ] {
        let refused = fails(&["train", flag, value]);
        assert!(
            refused.contains(flag) && refused.contains(message),
            "{flag} {value}: {refused}"
        );
    }
    // Validated after each episode on held-out seeds (their own stores, never training
    // data); the best checkpoint is kept beside the last.
    let validation = std::fs::read_to_string(out.join("validation.csv")).unwrap();
    let rows: Vec<&str> = validation.lines().skip(1).collect();
    assert_eq!(rows.len(), 2, "{validation}");
    assert!(
        rows[0].ends_with(",true"),
        "the first validation is the best so far: {validation}"
    );
    assert!(dir.path().join("ckpt/star-best.json").is_file());
    assert!(dir.path().join("ckpt/star-best.safetensors").is_file());
    assert!(out.join("validation-after-00-s0/star.sqlite").is_file());
    let curve = std::fs::read_to_string(out.join("learning.csv")).unwrap();
    assert_eq!(
        curve.lines().count(),
        3,
        "a header and one row per episode: {curve}"
    );
    let fleets: Vec<&str> = curve
        .lines()
        .skip(1)
        .map(|l| l.rsplit(',').next().unwrap())
        .collect();
    assert_eq!(fleets, ["2", "4"], "the episodes cycle through --fleets");
    assert!(out.join("learning.svg").is_file());
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(stem.with_extension("json")).unwrap())
            .unwrap();
    assert_eq!(
        (meta["kind"].as_str(), meta["episodes"].as_u64()),
        (Some("star"), Some(2))
    );
    let samples: u64 = curve
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(5).unwrap().parse::<u64>().unwrap())
        .sum();
    assert!(samples > 0, "the episodes logged decision steps: {curve}");
    assert_eq!(
        meta["gradient_steps"].as_u64(),
        Some(40),
        "20 steps after each episode"
    );

    // The separate trainer learns another kind from the same logged runs…
    let db = format!("sqlite://{}", out.join("star.sqlite").display());
    let offline = dir.path().join("ckpt/offline-dqn");
    let printed = run(&[
        "trainer",
        "policy",
        "--database-url",
        &db,
        "--scenario",
        "grid-5x8",
        "--policy",
        "dqn",
        "--gradient-steps",
        "20",
        "--checkpoint",
        offline.to_str().unwrap(),
    ]);
    assert!(
        printed.contains("dqn-grid-5x8-r2-g20: 2 new runs"),
        "{printed}"
    );
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(offline.with_extension("json")).unwrap())
            .unwrap();
    assert_eq!(
        (meta["kind"].as_str(), meta["metrics"]["runs"].as_u64()),
        (Some("dqn"), Some(2))
    );
    assert!(meta["metrics"]["samples"].as_u64().unwrap() > 0);
    let err = fails(&[
        "trainer",
        "policy",
        "--database-url",
        &db,
        "--scenario",
        "nowhere",
        "--checkpoint",
        offline.to_str().unwrap(),
    ]);
    assert!(err.contains("--scenario nowhere: no usable runs"), "{err}");
    // …and with --follow publishes a checkpoint once the runs it finds stop growing.
    let followed = dir.path().join("ckpt/followed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_star"))
        .args([
            "trainer",
            "policy",
            "--follow",
            "--poll-ms",
            "200",
            "--database-url",
            &db,
            "--scenario",
            "grid-5x8",
        ])
        .args([
            "--gradient-steps",
            "5",
            "--checkpoint",
            followed.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(30);
    while !followed.with_extension("json").exists() {
        assert!(
            std::time::Instant::now() < deadline,
            "--follow published nothing"
        );
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    let _ = child.kill();
    let _ = child.wait();

    // The checkpoint drives a simulation; its decisions are logged as transitions.
    let sim_out = dir.path().join("sim");
    let mut args = vec![
        "sim",
        "--policy",
        "star",
        "--policy-checkpoint",
        stem.to_str().unwrap(),
        "--idle-threshold",
        "90",
        "--explain",
    ];
    args.extend(TINY);
    args.extend(["--out", sim_out.to_str().unwrap()]);
    let printed = run(&args);
    assert!(
        printed.contains("policy star: checkpoint star-grid-5x8-e2-g40"),
        "{printed}"
    );
    // The checkpoint records the conditions it was trained and validated in (fleets 2 and
    // 4, 08:00–08:30), and a run like them is inside.
    let trained: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(stem.with_extension("json")).unwrap())
            .unwrap();
    assert_eq!(trained["envelope"]["fleet"], serde_json::json!([2.0, 4.0]));
    assert_eq!(
        trained["envelope"]["windows_s"],
        serde_json::json!([[28800.0, 30600.0]])
    );
    assert_eq!(
        trained["envelope"]["scenarios"],
        serde_json::json!(["grid-5x8"])
    );
    assert_eq!(
        trained["envelope"]["idle_modes"],
        serde_json::json!(["park-anywhere"]),
        "the checkpoint records the idle world it was trained in"
    );
    assert!(
        printed.contains("policy star: inside its training envelope"),
        "{printed}"
    );
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(sim_out.join("metrics.json")).unwrap())
            .unwrap();
    assert_eq!(metrics["policy"], "star");
    // Trained under a reach mask, it is served under the same mask without being told.
    assert!(
        printed.contains("policy star: served under the reach mask it was trained with (60 s)"),
        "{printed}"
    );
    assert_eq!(metrics["reach_mask_s"].as_f64(), Some(60.0));
    // --explain: per decision α_v × agents; the weights of one step sum to one.
    let attention = std::fs::read_to_string(sim_out.join("attention.csv")).unwrap();
    let mut by_step: std::collections::BTreeMap<u64, (f64, usize)> = Default::default();
    for line in attention.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let entry = by_step.entry(f[0].parse().unwrap()).or_default();
        entry.0 += f[2].parse::<f64>().unwrap() / f[3].parse::<f64>().unwrap();
        entry.1 = f[3].parse().unwrap();
    }
    assert!(
        !by_step.is_empty(),
        "some decisions were explained: {attention}"
    );
    for (step, (alpha_sum, _)) in &by_step {
        assert!(
            (alpha_sum - 1.0).abs() < 1e-3,
            "step {step}: attention weights sum to {alpha_sum}"
        );
    }
    assert!(sim_out.join("attention.svg").is_file());

    // Served in the evening with a fleet five times its largest, it still runs, and says
    // why it is outside what it was trained on, on screen and in metrics.json.
    let evening = dir.path().join("evening");
    let printed = run(&[
        "sim",
        "--policy",
        "star",
        "--policy-checkpoint",
        stem.to_str().unwrap(),
        "--grid",
        "5x8",
        "--begin",
        "61200",
        "--end",
        "63000",
        "--fleet",
        "20",
        "--background-per-hour",
        "300",
        "--out",
        evening.to_str().unwrap(),
    ]);
    assert!(
        printed.contains(
            "warning: policy star is served outside its training envelope: window 17:00–17:30"
        ),
        "{printed}"
    );
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(evening.join("metrics.json")).unwrap())
            .unwrap();
    let check = &metrics["training_envelope"];
    assert_eq!(check["inside"], false, "{check}");
    let reasons: Vec<&str> = check["outside"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_str().unwrap())
        .collect();
    assert!(
        reasons
            .iter()
            .any(|r| r.starts_with("fleet 20 (trained 2–4)")),
        "{reasons:?}"
    );

    // A checkpoint of the wrong kind, or none for qmix, is a clear error.
    let refused = dir.path().join("refused");
    let mut args = vec![
        "sim",
        "--policy",
        "qmix",
        "--policy-checkpoint",
        stem.to_str().unwrap(),
        "--out",
        refused.to_str().unwrap(),
    ];
    args.extend(TINY);
    assert!(fails(&args).contains("a 'star' checkpoint, not 'qmix'"));
    let mut args = vec!["sim", "--policy", "dqn", "--out", refused.to_str().unwrap()];
    args.extend(TINY);
    assert!(fails(&args).contains("--policy-checkpoint"));

    // Evaluation: every policy × fleet × seed, tabulated.
    let eval_out = dir.path().join("eval");
    let ckpts = dir.path().join("ckpt");
    let mut args = vec![
        "eval",
        "--policies",
        "none,star",
        "--fleets",
        "2,4",
        "--seeds",
        "2",
        "--jobs",
        "2",
        "--checkpoints",
        ckpts.to_str().unwrap(),
    ];
    args.extend(TINY);
    args.extend(["--out", eval_out.to_str().unwrap()]);
    run(&args);
    let table = std::fs::read_to_string(eval_out.join("table3.md")).unwrap();
    for row in [
        "| 2 | none |",
        "| 2 | star |",
        "| 4 | none |",
        "| 4 | star |",
    ] {
        assert!(table.contains(row), "no row {row}: {table}");
    }
    let csv = std::fs::read_to_string(eval_out.join("table3.csv")).unwrap();
    let service: Vec<&str> = csv
        .lines()
        .filter(|l| l.starts_with("4,none,service_rate,"))
        .collect();
    assert_eq!(service.len(), 1);
    let runs: f64 = [1000, 1001]
        .iter()
        .map(|s| {
            let m: serde_json::Value = serde_json::from_str(
                &std::fs::read_to_string(
                    eval_out.join(format!("fleet-4/none/seed-{s}/metrics.json")),
                )
                .unwrap(),
            )
            .unwrap();
            m["metrics"]["service_rate"].as_f64().unwrap()
        })
        .sum::<f64>()
        / 2.0;
    let tabled: f64 = service[0].split(',').nth(3).unwrap().parse().unwrap();
    assert!(
        (tabled - runs).abs() < 1e-6,
        "the table's mean {tabled} is the runs' mean {runs}"
    );
    assert!(
        std::fs::read_to_string(eval_out.join("table6.md"))
            .unwrap()
            .contains("| 4 | STAR |")
    );
    assert!(eval_out.join("tradeoff.svg").exists());
    // --resume reuses every finished run: the same tables, and nothing simulated again.
    let before = std::fs::read_to_string(eval_out.join("table3.csv")).unwrap();
    args.push("--resume");
    let resumed = run(&args);
    assert_eq!(resumed.matches("reused").count(), 8, "{resumed}");
    assert_eq!(
        std::fs::read_to_string(eval_out.join("table3.csv")).unwrap(),
        before
    );
    // ... but not runs of another setting: they are refused, not mixed into the tables.
    let mut other_start = args.clone();
    other_start.extend(["--fleet-start", "dropoffs"]);
    let refused = fails(&other_start);
    assert!(
        refused.contains("--resume") && refused.contains("--fleet-start pickups"),
        "{refused}"
    );

    // The same kind of sweep split into cells (as an Indexed Job runs it), each recording
    // its runs in one database; the tables are built from the database once every cell is in.
    let sweep = dir.path().join("sweep");
    let db = format!("sqlite://{}", dir.path().join("sweep.sqlite").display());
    let sweep_args = |extra: &[&str]| {
        let mut args = vec![
            "eval",
            "--policies",
            "none,star",
            "--fleets",
            "2",
            "--seeds",
            "2",
            "--checkpoints",
            ckpts.to_str().unwrap(),
            "--database-url",
            &db,
            "--evaluation",
            "cells",
        ];
        args.extend(TINY);
        args.extend(["--out", sweep.to_str().unwrap()]);
        args.extend(extra);
        args.into_iter().map(str::to_owned).collect::<Vec<_>>()
    };
    fn refs(a: &[String]) -> Vec<&str> {
        a.iter().map(String::as_str).collect()
    }
    for cell in ["0", "1"] {
        let args = sweep_args(&["--cell", cell, "--of", "3"]);
        let out = run(&refs(&args));
        assert!(out.contains(&format!("cell {cell} of 3")), "{out}");
    }
    let early = fails(&refs(&sweep_args(&["--aggregate"])));
    assert!(
        early.contains("1 of 4 runs have no result yet (fleet 2, policy star, seed 1000)"),
        "{early}"
    );
    assert!(
        !sweep.join("table3.md").exists(),
        "no table from a partial sweep"
    );
    run(&refs(&sweep_args(&["--cell", "2", "--of", "3"])));
    run(&refs(&sweep_args(&["--aggregate"])));
    let from_db = std::fs::read_to_string(sweep.join("table3.csv")).unwrap();
    assert!(from_db.contains("2,star,service_rate,"), "{from_db}");
    // The database holds what each run wrote: the files give the same tables.
    let mut files_args = sweep_args(&["--aggregate"]);
    let at = files_args
        .iter()
        .position(|a| a == "--database-url")
        .unwrap();
    files_args.drain(at..at + 2);
    run(&refs(&files_args));
    assert_eq!(
        std::fs::read_to_string(sweep.join("table3.csv")).unwrap(),
        from_db
    );
    assert!(fails(&refs(&sweep_args(&["--cell", "3", "--of", "3"]))).contains("0 <= CELL < OF"));
}

#[test]
fn td3_and_deeppool_train_and_drive_simulations() {
    let dir = tempfile::tempdir().unwrap();
    for kind in ["td3", "deeppool"] {
        let out = dir.path().join(format!("train-{kind}"));
        let stem = dir.path().join("ckpt").join(kind);
        let mut args = vec![
            "train",
            "--policy",
            kind,
            "--episodes",
            "1",
            "--gradient-steps",
            "10",
            "--idle-threshold",
            "90",
        ];
        args.extend(TINY);
        args.extend([
            "--out",
            out.to_str().unwrap(),
            "--checkpoint",
            stem.to_str().unwrap(),
        ]);
        run(&args);
        let meta: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(stem.with_extension("json")).unwrap())
                .unwrap();
        assert_eq!(meta["kind"].as_str(), Some(kind));
        if kind == "td3" {
            assert_eq!(
                meta["config"]["region_points"].as_array().map(Vec::len),
                Some(13),
                "one centroid per region"
            );
            assert!(
                stem.with_extension("critic.safetensors").is_file(),
                "the critics are kept for --resume"
            );
        }
        // DeepPool learns from each vehicle's own reward: the episode logged it.
        let rt = tokio::runtime::Runtime::new().unwrap();
        let pickups: u32 = rt.block_on(async {
            let store = star_storage::Store::connect(&format!(
                "sqlite://{}",
                out.join("star.sqlite").display()
            ))
            .await
            .unwrap();
            let runs = store.runs_of_scenario("grid-5x8").await.unwrap();
            let transitions = store.transitions(&runs[0]).await.unwrap();
            transitions
                .iter()
                .flat_map(|t| &t.vehicle_rewards)
                .map(|r| r.pickups)
                .sum()
        });
        let episode: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join("episode-00/metrics.json")).unwrap(),
        )
        .unwrap();
        let served = episode["metrics"]["requests_served"].as_u64().unwrap();
        assert!(
            served > 0 && u64::from(pickups) <= served && u64::from(pickups) >= served / 2,
            "{pickups} logged pickups of {served} served"
        );

        let sim_out = dir.path().join(format!("sim-{kind}"));
        let mut args = vec![
            "sim",
            "--policy",
            kind,
            "--policy-checkpoint",
            stem.to_str().unwrap(),
            "--idle-threshold",
            "90",
        ];
        args.extend(TINY);
        args.extend(["--out", sim_out.to_str().unwrap()]);
        let printed = run(&args);
        assert!(
            printed.contains(&format!("policy {kind}: checkpoint {kind}-grid-5x8-e1-g10")),
            "{printed}"
        );
    }
    // Resuming TD3 reads its critics back; a checkpoint of another kind is refused.
    let stem = dir.path().join("ckpt/td3");
    let mut args = vec![
        "train",
        "--policy",
        "deeppool",
        "--episodes",
        "1",
        "--resume",
        stem.to_str().unwrap(),
    ];
    args.extend(TINY);
    let (out, refused_stem) = (dir.path().join("refused"), dir.path().join("refused/p"));
    args.extend([
        "--out",
        out.to_str().unwrap(),
        "--checkpoint",
        refused_stem.to_str().unwrap(),
    ]);
    assert!(fails(&args).contains("a 'td3' checkpoint, not 'deeppool'"));
}

/// The transitions of the first run of `scenario` logged in the SQLite store at `db`.
fn logged_transitions(db: &std::path::Path, scenario: &str) -> Vec<star_domain::Transition> {
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let store = star_storage::Store::connect(&format!("sqlite://{}", db.display()))
            .await
            .unwrap();
        let runs = store.runs_of_scenario(scenario).await.unwrap();
        store.transitions(&runs[0]).await.unwrap()
    })
}

/// K of the policy checkpoint at `stem`.
fn meta_regions(stem: &std::path::Path) -> usize {
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(stem.with_extension("json")).unwrap())
            .unwrap();
    meta["config"]["regions"].as_u64().unwrap() as usize
}

#[test]
fn the_shipped_star_checkpoint_runs_the_default_scenario_out_of_the_box() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sim");
    let printed = run(&[
        "sim",
        "--policy",
        "star",
        "--end",
        "30600",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        printed.contains("policy star: checkpoint star-grid-8x24"),
        "{printed}"
    );
    // Its actions are the default grid's regions: on another network it is refused, naming
    // both networks, before anything is simulated.
    let refused = fails(&[
        "sim",
        "--policy",
        "star",
        "--grid",
        "5x8",
        "--end",
        "28890",
        "--out",
        dir.path().join("other").to_str().unwrap(),
    ]);
    assert!(
        refused.contains("trained on network sha256:")
            && refused.contains("this scenario's network is sha256:"),
        "{refused}"
    );
}

#[test]
fn collect_logs_one_run_per_day_with_its_region_volumes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("collect");
    let mut args = vec!["forecast", "collect", "--days", "2", "--policy", "none"];
    args.extend(TINY);
    args.extend(["--out", out.to_str().unwrap()]);
    run(&args);
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let store = star_storage::Store::connect(&format!(
            "sqlite://{}",
            out.join("star.sqlite").display()
        ))
        .await
        .unwrap();
        let runs = store.runs_of_scenario("grid-5x8").await.unwrap();
        assert_eq!(runs.len(), 2, "{runs:?}");
        for run in &runs {
            let volumes = store.region_volumes(run).await.unwrap();
            assert_eq!(volumes.len(), 20, "30 minutes of 90 s steps");
        }
        let first = store.region_volumes(&runs[0]).await.unwrap();
        let second = store.region_volumes(&runs[1]).await.unwrap();
        assert!(
            (second[0].time_s - first[0].time_s - 86_400.0).abs() < 1.0,
            "day 1 is a day after day 0"
        );
    });
    assert!(fails(&["forecast", "collect", "--days", "0"]).contains("--days"));
}

#[test]
fn the_eco_reward_charges_each_step_for_what_the_fleet_emitted_and_the_vehicles_parts_sum_to_it() {
    let dir = tempfile::tempdir().unwrap();
    // κ = 0: the plain CO2 price; κ = 0.5: each pickup credited 0.5 kg against it.
    for credit in ["0", "0.5"] {
        eco_reward_run_charges_what_the_fleet_emitted(dir.path(), credit);
    }
    let bad = fails(&[
        "sim",
        "--reward",
        "eco",
        "--eco-weight=-1",
        "--out",
        dir.path().join("bad").to_str().unwrap(),
    ]);
    assert!(
        bad.contains("--eco-weight): need a non-negative number"),
        "{bad}"
    );
    let bad_out = dir.path().join("bad");
    for (flags, says) in [
        (
            &["--passenger-credit=-0.1", "--reward", "eco"][..],
            "need a non-negative number of kg",
        ),
        (&["--passenger-credit", "0.5"][..], "needs --reward eco"),
    ] {
        let mut args = vec!["sim", "--out", bad_out.to_str().unwrap()];
        args.extend(flags);
        let bad = fails(&args);
        assert!(bad.contains(says), "{flags:?}: {bad}");
    }
}

/// One `star sim --reward eco --passenger-credit CREDIT` run: each logged step's reward is
/// the paper's terms minus w3 · (the fleet's CO2 in the step − κ · its pickups), and the
/// vehicles' own CO2 charges add up to the team's.
fn eco_reward_run_charges_what_the_fleet_emitted(dir: &std::path::Path, credit: &str) {
    let out = dir.join(format!("sim-credit-{credit}"));
    let kappa: f64 = credit.parse().unwrap();
    let mut args = vec![
        "sim",
        "--policy",
        "ha",
        "--reward",
        "eco",
        "--eco-weight",
        "0.4",
        "--passenger-credit",
        credit,
        "--idle-threshold",
        "90",
    ];
    args.extend(TINY);
    args.extend(["--out", out.to_str().unwrap()]);
    run(&args);
    // steps.csv: the fleet's cumulative CO2 (kg, 4 decimals) and the reward of every step.
    let steps: Vec<(u64, f64)> = std::fs::read_to_string(out.join("steps.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[0].parse().unwrap(), f[8].parse().unwrap())
        })
        .collect();
    let rt = tokio::runtime::Runtime::new().unwrap();
    let (parameters, transitions) = rt.block_on(async {
        let store = star_storage::Store::connect(&format!(
            "sqlite://{}",
            out.join("star.sqlite").display()
        ))
        .await
        .unwrap();
        let runs = store.runs_of_scenario("grid-5x8").await.unwrap();
        let info = store.run_info(&runs[0]).await.unwrap();
        (info.parameters, store.transitions(&runs[0]).await.unwrap())
    });
    // w3 is the eco weight per reference vehicle-step: 90 s at 20 km/h, HBEFA3 PC_G_EU4.
    let reference_kg = star_roadnet::Hbefa3Co2::default().grams_for(500.0, 90.0) / 1000.0;
    let w3 = parameters["co2_reward_weight_per_kg"].as_f64().unwrap();
    assert!((w3 * reference_kg - 0.4).abs() < 1e-9, "w3 = {w3} per kg");
    assert_eq!(parameters["passenger_credit_kg"].as_f64(), Some(kappa));
    assert!(transitions.len() > 5);
    let (mut charged, mut credited) = (0.0, 0);
    for t in &transitions {
        let at = steps.iter().position(|(s, _)| *s == t.step).unwrap();
        let emitted = steps[at].1 - steps[at - 1].1;
        let pickups: u32 = t.vehicle_rewards.iter().map(|r| r.pickups).sum();
        let expected = 0.5 * t.reward.idle + 0.5 * t.reward.service_rate
            - w3 * (emitted - kappa * f64::from(pickups));
        assert!(
            (t.reward.total - expected).abs() < 2e-3,
            "step {}: reward {} vs {expected}",
            t.step,
            t.reward.total
        );
        let own: f64 = t
            .vehicle_rewards
            .iter()
            .map(|r| r.total - 0.5 * r.idle - 0.5 * f64::from(r.pickups))
            .sum();
        assert!(
            (own + w3 * (emitted - kappa * f64::from(pickups))).abs() < 2e-3,
            "step {}: the vehicles' own CO2 charges add up to the fleet's",
            t.step
        );
        charged += emitted;
        credited += pickups;
    }
    assert!(charged > 0.0, "the fleet drove");
    assert!(credited > 0, "the fleet picked passengers up");
}

/// A curriculum over times of day: `--windows` gives each episode its window in turn, and
/// the checkpoint's envelope holds every window trained on.
#[test]
fn a_curriculum_trains_each_window_in_turn_and_its_envelope_holds_them_all() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("train");
    let stem = dir.path().join("ckpt/star");
    let mut args = vec![
        "train",
        "--policy",
        "star",
        "--episodes",
        "2",
        "--gradient-steps",
        "5",
    ];
    args.extend(TINY);
    args.extend(["--windows", "08:00-08:10,28800+1200", "--out"]);
    args.push(out.to_str().unwrap());
    args.extend(["--checkpoint", stem.to_str().unwrap()]);
    // A window that is not BEGIN-END is refused, naming the flag and the entry.
    let refused = fails(&args);
    assert!(
        refused.contains("--windows") && refused.contains("'28800+1200': need BEGIN-END"),
        "{refused}"
    );
    let at = args.iter().position(|a| *a == "--windows").unwrap() + 1;
    args[at] = "08:00-08:10,08:20-08:30";
    let log = run(&args);
    assert!(log.contains("fleet 4, 28800–29400 s"), "{log}");
    assert!(log.contains("fleet 4, 30000–30600 s"), "{log}");
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(stem.with_extension("json")).unwrap())
            .unwrap();
    assert_eq!(
        meta["envelope"]["windows_s"],
        serde_json::json!([[28800.0, 29400.0], [30000.0, 30600.0]]),
        "{meta}"
    );
}
