//! Are two `star eval --out` folders the same runs? For every fleet/policy/seed both hold,
//! metrics.json is compared field by field (the wall-clock fields `run` and `timing` aside)
//! and trips.csv byte for byte: what a reproducibility check reads.
use crate::error::{ReportError, Result};
use crate::eval_dir::{name, subdirs};
use serde_json::Value;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// metrics.json fields that differ between identical runs: the run's id and its wall times.
pub const CLOCK_FIELDS: [&str; 2] = ["run", "timing"];

/// One run both folders hold.
#[derive(Debug, Clone, PartialEq)]
pub struct RunComparison {
    /// `fleet-F/POLICY/seed-S`.
    pub run: String,
    /// Dotted names of the fields that differ (`metrics.service_rate`), then `trips.csv`.
    pub differing: Vec<String>,
    pub co2_per_passenger_kg: [Option<f64>; 2],
    pub requests_served: [Option<u64>; 2],
    /// Dispatch calls the clock stopped (`dispatch_timed_out`), where recorded.
    pub dispatch_timed_out: [Option<u64>; 2],
}

/// `fleet-F/POLICY/seed-S` → run folder, for every finished run of an eval folder.
fn runs(root: &Path) -> Result<BTreeMap<String, PathBuf>> {
    let mut found = BTreeMap::new();
    for fleet in subdirs(root)?.into_iter().filter(|p| name(p).starts_with("fleet-")) {
        for policy in subdirs(&fleet)? {
            for seed in subdirs(&policy)?.into_iter().filter(|p| name(p).starts_with("seed-")) {
                if seed.join("metrics.json").exists() {
                    let key = format!("{}/{}/{}", name(&fleet), name(&policy), name(&seed));
                    found.insert(key, seed);
                }
            }
        }
    }
    Ok(found)
}

/// `{"a.b": leaf}` of a JSON value, so that differences can be named.
fn flatten(value: &Value, prefix: &str, out: &mut BTreeMap<String, Value>) {
    match value {
        Value::Object(fields) => {
            for (k, v) in fields {
                flatten(v, &format!("{prefix}{k}."), out);
            }
        }
        leaf => {
            out.insert(prefix.trim_end_matches('.').to_owned(), leaf.clone());
        }
    }
}

fn load(run: &Path) -> Result<(Value, Option<Vec<u8>>)> {
    let file = run.join("metrics.json");
    let text = std::fs::read_to_string(&file).map_err(ReportError::read(&file))?;
    let mut report: Value = serde_json::from_str(&text).map_err(|source| {
        ReportError::NotMetrics {
            path: file.clone(),
            source,
        }
    })?;
    if let Value::Object(fields) = &mut report {
        for field in CLOCK_FIELDS {
            fields.remove(field);
        }
    }
    let trips = std::fs::read(run.join("trips.csv")).ok();
    Ok((report, trips))
}

/// Every run both folders hold; an error when they share none.
pub fn compare(a: &Path, b: &Path) -> Result<Vec<RunComparison>> {
    let (a_runs, b_runs) = (runs(a)?, runs(b)?);
    let mut rows = Vec::new();
    for (key, a_dir) in &a_runs {
        let Some(b_dir) = b_runs.get(key) else {
            continue;
        };
        let ((a_report, a_trips), (b_report, b_trips)) = (load(a_dir)?, load(b_dir)?);
        let (mut fa, mut fb) = (BTreeMap::new(), BTreeMap::new());
        flatten(&a_report, "", &mut fa);
        flatten(&b_report, "", &mut fb);
        let mut differing: Vec<String> = fa
            .keys()
            .chain(fb.keys())
            .filter(|k| fa.get(*k) != fb.get(*k))
            .cloned()
            .collect::<std::collections::BTreeSet<_>>()
            .into_iter()
            .collect();
        if a_trips != b_trips {
            differing.push("trips.csv".to_owned());
        }
        let both = |r: [&Value; 2], pick: fn(&Value) -> Option<f64>| [pick(r[0]), pick(r[1])];
        let reports = [&a_report, &b_report];
        rows.push(RunComparison {
            run: key.clone(),
            differing,
            co2_per_passenger_kg: both(reports, |r| r["metrics"]["co2_per_passenger_kg"].as_f64()),
            requests_served: both(reports, |r| r["metrics"]["requests_served"].as_f64())
                .map(|v| v.map(|v| v as u64)),
            dispatch_timed_out: both(reports, |r| r["dispatch_timed_out"].as_f64())
                .map(|v| v.map(|v| v as u64)),
        });
    }
    if rows.is_empty() {
        return Err(ReportError::Nothing(format!(
            "{} and {} share no fleet-*/POLICY/seed-*/metrics.json",
            a.display(),
            b.display()
        )));
    }
    Ok(rows)
}

pub fn markdown(a: &Path, b: &Path, rows: &[RunComparison]) -> String {
    let mut md = format!(
        "A = {}, B = {}\n\n| run | identical | CO2/pax A (kg) | CO2/pax B (kg) | served A | served B | clock-stopped dispatches A / B | first differing fields |\n|---|---|---|---|---|---|---|---|\n",
        a.display(),
        b.display()
    );
    let num = |v: Option<f64>| v.map_or("–".to_owned(), |v| format!("{v:.4}"));
    let count = |v: Option<u64>| v.map_or("?".to_owned(), |v| v.to_string());
    for r in rows {
        let first: Vec<&str> = r.differing.iter().take(4).map(String::as_str).collect();
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} / {} | {} |",
            r.run,
            if r.differing.is_empty() { "yes" } else { "no" },
            num(r.co2_per_passenger_kg[0]),
            num(r.co2_per_passenger_kg[1]),
            count(r.requests_served[0]),
            count(r.requests_served[1]),
            count(r.dispatch_timed_out[0]),
            count(r.dispatch_timed_out[1]),
            if first.is_empty() { "—".to_owned() } else { first.join(", ") },
        );
    }
    let same = rows.iter().filter(|r| r.differing.is_empty()).count();
    let _ = writeln!(md, "\n{same} of {} runs identical.", rows.len());
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(root: &Path, run: &str, report: Value, trips: &str) {
        let dir = root.join(run);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("metrics.json"), report.to_string()).unwrap();
        std::fs::write(dir.join("trips.csv"), trips).unwrap();
    }

    #[test]
    fn runs_are_identical_but_for_the_clock_and_differences_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("quiet"), dir.path().join("loaded"));
        let report = |served: u64, wall: f64| {
            serde_json::json!({
                "run": format!("run-{wall}"), "timing": {"total_s": wall}, "dispatch_timed_out": 0,
                "metrics": {"co2_per_passenger_kg": 0.9, "requests_served": served},
            })
        };
        write(&a, "fleet-10/none/seed-1", report(5, 10.0), "id\n1\n");
        write(&b, "fleet-10/none/seed-1", report(5, 99.0), "id\n1\n");
        write(&a, "fleet-10/ha/seed-1", report(5, 10.0), "id\n1\n");
        write(&b, "fleet-10/ha/seed-1", report(6, 10.0), "id\n2\n");
        // Only in A: not compared.
        write(&a, "fleet-10/gr/seed-1", report(5, 10.0), "");
        let rows = compare(&a, &b).unwrap();
        assert_eq!(rows.len(), 2);
        let ha = &rows[0];
        assert_eq!(ha.run, "fleet-10/ha/seed-1");
        assert_eq!(ha.differing, ["metrics.requests_served", "trips.csv"]);
        assert_eq!(ha.requests_served, [Some(5), Some(6)]);
        assert!(rows[1].differing.is_empty(), "{:?}", rows[1]);
        let md = markdown(&a, &b, &rows);
        assert!(md.contains("| fleet-10/ha/seed-1 | no | 0.9000 | 0.9000 | 5 | 6 | 0 / 0 | metrics.requests_served, trips.csv |"), "{md}");
        assert!(md.contains("1 of 2 runs identical."), "{md}");
        let e = compare(&a, &dir.path().join("nowhere")).unwrap_err().to_string();
        assert!(e.contains("cannot read"), "{e}");
        std::fs::create_dir_all(dir.path().join("empty")).unwrap();
        let e = compare(&a, &dir.path().join("empty")).unwrap_err().to_string();
        assert!(e.contains("share no fleet-*/POLICY/seed-*/metrics.json"), "{e}");
    }
}
