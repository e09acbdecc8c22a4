//! A load test's files: report.json (every load's summary), loads.csv (one row per load) and
//! seconds.csv (the last load's latency per second).
use crate::load::{Recorder, Summary};
use std::path::Path;

/// The last load's latency per second since its start: (second, [p50, p99, max] in ms),
/// seconds with no answer left out.
pub fn latency_by_second(recorder: &Recorder) -> Vec<(usize, [f64; 3])> {
    recorder
        .seconds
        .iter()
        .enumerate()
        .filter(|(_, (n, _))| *n > 0)
        .map(|(i, (_, h))| {
            let q = |q: f64| h.value_at_quantile(q) as f64 / 1e3;
            (i, [q(0.5), q(0.99), h.max() as f64 / 1e3])
        })
        .collect()
}

/// Writes report.json, loads.csv and (with a recorder) seconds.csv into `dir`.
pub fn write(
    dir: &Path,
    header: serde_json::Value,
    summaries: &[Summary],
    last: Option<&Recorder>,
) -> anyhow::Result<()> {
    let mut report = header;
    report["loads"] = serde_json::to_value(summaries)?;
    std::fs::write(
        dir.join("report.json"),
        serde_json::to_string_pretty(&report)? + "\n",
    )?;
    let mut csv = String::from(
        "rate_per_s,concurrency,answered,throughput_per_s,p50_ms,p90_ms,p99_ms,p999_ms,max_ms,not_ok,sent_late_p99_ms,floor_p50_ms,floor_p99_ms\n",
    );
    let optional = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.3}"));
    for s in summaries {
        let not_ok: u64 = s
            .statuses
            .iter()
            .filter(|(k, _)| *k != "OK")
            .map(|(_, n)| n)
            .sum();
        csv.push_str(&format!(
            "{},{},{},{:.1},{:.3},{:.3},{:.3},{:.3},{:.3},{},{},{},{}\n",
            s.rate_per_s.map_or(String::new(), |r| format!("{r:.1}")),
            s.concurrency.map_or(String::new(), |c| c.to_string()),
            s.answered,
            s.throughput_per_s,
            s.p50_ms,
            s.p90_ms,
            s.p99_ms,
            s.p999_ms,
            s.max_ms,
            not_ok + s.client_overloaded,
            optional(s.send_lateness.map(|l| l.p99_ms)),
            optional(s.floor.as_ref().map(|f| f.p50_ms)),
            optional(s.floor.as_ref().map(|f| f.p99_ms)),
        ));
    }
    std::fs::write(dir.join("loads.csv"), csv)?;
    if let Some(recorder) = last {
        let mut seconds = String::from("second,answered,p50_ms,p99_ms,max_ms\n");
        for (i, [p50, p99, max]) in latency_by_second(recorder) {
            let n = recorder.seconds[i].0;
            seconds.push_str(&format!("{i},{n},{p50:.3},{p99:.3},{max:.3}\n"));
        }
        std::fs::write(dir.join("seconds.csv"), seconds)?;
    }
    Ok(())
}
