//! Behaviour pinned across refactors: a fixed-seed `star sim` gives exactly the stored
//! metrics.json (wall times and the run id aside), trips.csv, steps.csv and logged
//! transitions. On the built-in grid always; on Lower Manhattan when ../shared/data (or
//! `STAR_DATA_DIR`) is there. A change that means to alter behaviour rewrites the references
//! with `STAR_UPDATE_REFERENCE=1 cargo test --test e2e reference::` and says why in its commit.
use crate::common::Bounded as _;
use star_storage::Store;
use std::path::{Path, PathBuf};
use std::process::Command;

fn reference_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/reference")
}

/// What a run must reproduce: its outputs with everything that depends on the clock or the
/// process (wall times, run ids, memory) taken out.
fn observed(out: &Path) -> serde_json::Value {
    let mut metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    let run = metrics["run"].as_str().unwrap().to_owned();
    let report = metrics.as_object_mut().unwrap();
    for clock in ["run", "timing", "peak_rss_mib"] {
        report.remove(clock);
    }
    let steps: Vec<String> = std::fs::read_to_string(out.join("steps.csv"))
        .unwrap()
        .lines()
        .map(|line| {
            // Column 11, dispatch_ms, is a wall time.
            let mut fields: Vec<&str> = line.split(',').collect();
            fields.remove(10);
            fields.join(",")
        })
        .collect();
    let transitions = tokio::runtime::Runtime::new().unwrap().block_on(async {
        let store = Store::connect(&format!("sqlite://{}", out.join("star.sqlite").display()))
            .await
            .unwrap();
        store.transitions(&star_domain::RunId(run)).await.unwrap()
    });
    let mut transitions = serde_json::to_value(transitions).unwrap();
    for t in transitions.as_array_mut().unwrap() {
        t.as_object_mut().unwrap().remove("run");
    }
    serde_json::json!({
        "metrics": metrics,
        "trips": std::fs::read_to_string(out.join("trips.csv")).unwrap(),
        "steps": steps,
        "transitions": transitions,
    })
}

fn check(name: &str, args: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let output = Command::new(env!("CARGO_BIN_EXE_star"))
        .arg("sim")
        .args(args)
        .arg("--out")
        .arg(&out)
        .bounded_output()
        .expect("star runs");
    assert!(
        output.status.success(),
        "star sim failed: {}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    // Compared as the stored text reads back (serde_json's float parsing is not an exact
    // round trip, so a value is compared with what its own text parses to).
    let text = serde_json::to_string_pretty(&observed(&out)).unwrap() + "\n";
    let got: serde_json::Value = serde_json::from_str(&text).unwrap();
    let file = reference_dir().join(format!("{name}.json"));
    if std::env::var_os("STAR_UPDATE_REFERENCE").is_some() {
        std::fs::create_dir_all(reference_dir()).unwrap();
        std::fs::write(&file, &text).unwrap();
        return;
    }
    let want: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&file).unwrap_or_else(|e| {
            panic!(
                "{}: {e} (write it with STAR_UPDATE_REFERENCE=1)",
                file.display()
            )
        }))
        .unwrap();
    let actual = std::env::temp_dir().join(format!("star-reference-{name}.actual.json"));
    for part in ["metrics", "trips", "steps", "transitions"] {
        if got[part] != want[part] {
            std::fs::write(&actual, &text).unwrap();
        }
        assert!(
            got[part] == want[part],
            "{name}: {part} differs from {} (this run: {})\n got: {}\nwant: {}",
            file.display(),
            actual.display(),
            &serde_json::to_string(&got[part])
                .unwrap()
                .chars()
                .take(2000)
                .collect::<String>(),
            &serde_json::to_string(&want[part])
                .unwrap()
                .chars()
                .take(2000)
                .collect::<String>()
        );
    }
}

#[test]
fn a_fixed_seed_run_on_the_grid_reproduces_its_reference() {
    check(
        "grid-ha-f10-s7",
        &[
            "--grid", "5x8", "--begin", "28800", "--end", "30600", "--fleet", "10", "--policy",
            "ha", "--seed", "7",
        ],
    );
}

#[test]
fn a_fixed_seed_run_on_lower_manhattan_reproduces_its_reference() {
    let data = std::env::var_os("STAR_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data"));
    let net = data.join("lower-manhattan/osm.net.xml.gz");
    let requests = data.join("lower-manhattan/requests-days00-20.person.xml");
    if !net.exists() || !requests.exists() {
        eprintln!("skipped: no Lower Manhattan data under {}", data.display());
        return;
    }
    let (net, requests) = (net.display().to_string(), requests.display().to_string());
    check(
        "lower-manhattan-gr-f10-s3",
        &[
            "--net",
            &net,
            "--requests",
            &requests,
            "--begin",
            "806400",
            "--end",
            "810000",
            "--fleet",
            "10",
            "--policy",
            "gr",
            "--seed",
            "3",
            // The reference was recorded planning with the static signal waits, before a
            // user's network was calibrated on first use.
            "--signal-delay-scale",
            "1",
        ],
    );
}
