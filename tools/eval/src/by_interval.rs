//! CO2 per passenger and service, interval by interval through a run, paired against `none`:
//! does the value of rebalancing change as the fleet drifts away from where it started?
//! Each run's `steps.csv` holds, per decision step, the cumulative requests received and
//! served and the fleet's cumulative CO2; an interval's figures are the differences of those
//! totals across it (CO2 by when it was emitted, passengers by when they were served), and
//! its idle vehicles the mean over its decision steps.
use crate::error::{ReportError, Result};
use crate::eval_dir::{entries, name, subdirs};
use crate::stats::Paired;
use crate::sweep::RecordedRun;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// The `steps.csv` columns this report reads.
#[derive(Debug, serde::Deserialize)]
struct StepRow {
    time_s: f64,
    requests_received: u64,
    requests_served: u64,
    fleet_co2_kg: f64,
    idle_vehicles: u64,
}

/// One interval of one run.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct IntervalTotals {
    pub received: u64,
    pub served: u64,
    pub co2_kg: f64,
    pub mean_idle_vehicles: f64,
}

impl IntervalTotals {
    fn co2_per_passenger(&self) -> Option<f64> {
        (self.served > 0).then(|| self.co2_kg / self.served as f64)
    }

    fn service(&self) -> f64 {
        self.served as f64 / self.received.max(1) as f64
    }
}

/// A run's intervals from its `steps.csv` rows: a row is the step that ends at its `time_s`,
/// so it belongs to the interval that time closes. An error names the file and line.
pub fn read_intervals(
    steps_csv: &Path,
    begin_s: f64,
    width_s: f64,
) -> Result<BTreeMap<usize, IntervalTotals>> {
    let bad = |e| ReportError::csv(steps_csv, "not a steps.csv row", e);
    let mut reader = csv::Reader::from_path(steps_csv).map_err(bad)?;
    let mut totals: BTreeMap<usize, (IntervalTotals, u64, usize)> = BTreeMap::new();
    let (mut received, mut served, mut co2) = (0u64, 0u64, 0.0f64);
    for row in reader.deserialize::<StepRow>() {
        let row = row.map_err(bad)?;
        let k = (((row.time_s - begin_s) / width_s).ceil() as i64 - 1).max(0) as usize;
        let (t, idle_sum, steps) = totals.entry(k).or_default();
        t.received += row.requests_received.saturating_sub(received);
        t.served += row.requests_served.saturating_sub(served);
        t.co2_kg += row.fleet_co2_kg - co2;
        *idle_sum += row.idle_vehicles;
        *steps += 1;
        (received, served, co2) = (row.requests_received, row.requests_served, row.fleet_co2_kg);
    }
    if totals.is_empty() {
        return Err(ReportError::Nothing(format!("{}: no steps", steps_csv.display())));
    }
    Ok(totals
        .into_iter()
        .map(|(k, (mut t, idle_sum, steps))| {
            t.mean_idle_vehicles = idle_sum as f64 / steps as f64;
            (k, t)
        })
        .collect())
}

/// One policy in one interval: means over its seeds that served someone then, and (but for
/// `none`) the paired differences to `none`.
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalRow {
    /// The interval's start, `HH:MM` of the simulated day.
    pub interval: String,
    pub index: usize,
    pub policy: String,
    pub seeds: usize,
    pub requests: f64,
    pub idle_vehicles: f64,
    pub co2_per_passenger_kg: f64,
    pub service: f64,
    pub co2_vs_none: Option<Paired>,
    pub service_vs_none: Option<Paired>,
}

/// Every policy's runs of `fleet_dir` (`POLICY/seed-S/steps.csv` beside its metrics.json),
/// interval by interval, `none` first in each interval; an error without `none` runs.
pub fn rows(fleet_dir: &Path, width_s: f64) -> Result<Vec<IntervalRow>> {
    if !(width_s > 0.0) {
        return Err(ReportError::Nothing(format!(
            "the interval must be a positive number of seconds, not {width_s}"
        )));
    }
    let mut runs: BTreeMap<String, BTreeMap<u64, BTreeMap<usize, IntervalTotals>>> =
        BTreeMap::new();
    let mut start = None;
    for policy_dir in subdirs(fleet_dir)? {
        let policy = name(&policy_dir);
        for run_dir in entries(&policy_dir)? {
            let (steps, metrics) = (run_dir.join("steps.csv"), run_dir.join("metrics.json"));
            if !steps.exists() || !metrics.exists() {
                continue; // not a finished run
            }
            let run = RecordedRun::read(&metrics)?;
            start = Some(run.begin_s);
            let intervals = read_intervals(&steps, run.begin_s, width_s)?;
            runs.entry(policy.clone()).or_default().insert(run.seed, intervals);
        }
    }
    let base = runs.get("none").ok_or_else(|| ReportError::NoNone {
        cell: fleet_dir.display().to_string(),
    })?;
    let start = start.unwrap_or(0.0);
    let clock = |k: usize| {
        let s = start + k as f64 * width_s;
        format!("{:02}:{:02}", (s / 3600.0) as u64 % 24, (s % 3600.0 / 60.0) as u64)
    };
    let intervals: std::collections::BTreeSet<usize> = runs
        .values()
        .flat_map(|by_seed| by_seed.values().flat_map(|t| t.keys().copied()))
        .collect();
    let mut policies: Vec<&String> = runs.keys().collect();
    policies.sort_by_key(|p| p.as_str() != "none");
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let mut rows = Vec::new();
    for k in intervals {
        for policy in &policies {
            let at: BTreeMap<u64, IntervalTotals> = runs[*policy]
                .iter()
                .filter_map(|(s, t)| Some((*s, *t.get(&k)?)))
                .filter(|(_, t)| t.served > 0)
                .collect();
            if at.is_empty() {
                continue;
            }
            let values = |f: fn(&IntervalTotals) -> f64| at.values().map(f).collect::<Vec<_>>();
            let paired: Vec<(&IntervalTotals, &IntervalTotals)> = at
                .iter()
                .filter_map(|(s, t)| Some((t, base.get(s)?.get(&k).filter(|b| b.served > 0)?)))
                .collect();
            let differences = |f: fn(&IntervalTotals) -> f64| {
                let d: Vec<f64> = paired.iter().map(|(t, b)| f(t) - f(b)).collect();
                Paired::of_values(&d)
            };
            let is_none = policy.as_str() == "none";
            let co2 = |t: &IntervalTotals| t.co2_per_passenger().unwrap_or(f64::NAN);
            rows.push(IntervalRow {
                interval: clock(k),
                index: k,
                policy: (*policy).clone(),
                seeds: at.len(),
                requests: mean(&values(|t| t.received as f64)),
                idle_vehicles: mean(&values(|t| t.mean_idle_vehicles)),
                co2_per_passenger_kg: mean(&values(co2)),
                service: mean(&values(IntervalTotals::service)),
                co2_vs_none: (!is_none).then(|| differences(co2)).flatten(),
                service_vs_none: (!is_none).then(|| differences(IntervalTotals::service)).flatten(),
            });
        }
    }
    Ok(rows)
}

pub fn markdown(rows: &[IntervalRow]) -> String {
    let mut md = String::from(
        "| interval | policy | seeds | requests | idle vehicles | CO2 / passenger (kg) | service | − none: CO2/pax | − none: service |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    let diff = |p: &Option<Paired>, none: bool| match (none, p) {
        (true, _) => String::new(),
        (false, None) => "–".to_owned(),
        (false, Some(p)) => p.signed_text(3, true),
    };
    for r in rows {
        let none = r.policy == "none";
        let _ = writeln!(
            md,
            "| {} | {} | {} | {:.0} | {:.0} | {:.3} | {:.3} | {} | {} |",
            r.interval,
            r.policy,
            r.seeds,
            r.requests,
            r.idle_vehicles,
            r.co2_per_passenger_kg,
            r.service,
            diff(&r.co2_vs_none, none),
            diff(&r.service_vs_none, none),
        );
    }
    md
}

/// Service rate (top) and CO2 per passenger (bottom) by interval, a line per policy.
pub fn write_svg(path: &Path, fleet: u64, rows: &[IntervalRow]) -> Result<()> {
    let mut policies: Vec<&str> = Vec::new();
    for r in rows {
        if !policies.contains(&r.policy.as_str()) {
            policies.push(&r.policy);
        }
    }
    let series = |f: fn(&IntervalRow) -> f64| {
        policies
            .iter()
            .map(|p| {
                let points = rows
                    .iter()
                    .filter(|r| r.policy == *p)
                    .map(|r| (r.index, f(r)))
                    .collect();
                ((*p).to_owned(), points)
            })
            .collect::<Vec<_>>()
    };
    let labels: BTreeMap<usize, String> =
        rows.iter().map(|r| (r.index, r.interval.clone())).collect();
    crate::plot::write_series_panels_svg(
        path,
        &format!("Fleet {fleet}: service rate and CO2 per passenger by interval (mean over seeds)"),
        "interval starting at",
        &labels,
        &[
            ("service rate (higher is better)", series(|r| r.service)),
            (
                "CO2 per passenger, kg (lower is better)",
                series(|r| r.co2_per_passenger_kg),
            ),
        ],
    )
    .map_err(|e| ReportError::plot(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "step,time_s,requests_received,requests_served,requests_rejected,open_requests,idle_vehicles,rebalanced,fleet_co2_kg,reward,dispatch_ms,distinct_edges,max_vehicles_per_edge,rebalancing_moves";

    /// A run at `begin` 28800 with rows (time_s, received, served, co2, idle).
    fn write_run(root: &Path, policy: &str, seed: u64, rows: &[(f64, u64, u64, f64, u64)]) {
        let dir = root.join(policy).join(format!("seed-{seed}"));
        std::fs::create_dir_all(&dir).unwrap();
        let mut csv = format!("{HEADER}\n");
        for (i, (t, r, s, c, idle)) in rows.iter().enumerate() {
            csv.push_str(&format!("{i},{t},{r},{s},0,0,{idle},0,{c},0,1.0,1,1,0\n"));
        }
        std::fs::write(dir.join("steps.csv"), csv).unwrap();
        let metrics = serde_json::json!({
            "seed": seed, "begin_s": 28800.0, "end_s": 32400.0,
            "metrics": crate::tables::tests::run_at(1.0),
        });
        std::fs::write(dir.join("metrics.json"), metrics.to_string()).unwrap();
    }

    #[test]
    fn intervals_are_differences_of_the_running_totals_paired_against_none() {
        let dir = tempfile::tempdir().unwrap();
        let fleet = dir.path();
        // Two half hours: steps end at 08:15, 08:30 (first interval), 08:45, 09:00.
        let none = [
            (29700.0, 10, 8, 4.0, 6),
            (30600.0, 20, 16, 8.0, 4),
            (31500.0, 30, 20, 10.0, 2),
            (32400.0, 40, 24, 12.0, 2),
        ];
        write_run(fleet, "none", 1, &none);
        write_run(fleet, "none", 2, &none);
        // `ha` serves 2 more in the second half hour for 2 kg more.
        let ha = [
            (29700.0, 10, 8, 4.0, 5),
            (30600.0, 20, 16, 8.0, 3),
            (31500.0, 30, 21, 11.0, 1),
            (32400.0, 40, 26, 14.0, 1),
        ];
        write_run(fleet, "ha", 1, &ha);
        write_run(fleet, "ha", 2, &ha);
        let first = read_intervals(&fleet.join("none/seed-1/steps.csv"), 28800.0, 1800.0).unwrap();
        assert_eq!(
            first[&0],
            IntervalTotals { received: 20, served: 16, co2_kg: 8.0, mean_idle_vehicles: 5.0 }
        );
        assert_eq!(first[&1].served, 8);
        let rows = rows(fleet, 1800.0).unwrap();
        let names: Vec<(&str, &str)> =
            rows.iter().map(|r| (r.interval.as_str(), r.policy.as_str())).collect();
        assert_eq!(
            names,
            [("08:00", "none"), ("08:00", "ha"), ("08:30", "none"), ("08:30", "ha")]
        );
        // 08:30: none 20 requests, 8 served, 4 kg (0.5 kg each); ha 10 served, 6 kg (0.6).
        let ha_late = &rows[3];
        assert_eq!((ha_late.requests, ha_late.idle_vehicles), (20.0, 1.0));
        assert!((ha_late.co2_vs_none.unwrap().mean - 0.1).abs() < 1e-12);
        assert!((ha_late.service_vs_none.unwrap().mean - 0.1).abs() < 1e-12);
        let md = markdown(&rows);
        assert!(
            md.contains("| 08:30 | ha | 2 | 20 | 1 | 0.600 | 0.500 | +0.100 [+0.100, +0.100]* | +0.100 [+0.100, +0.100]* |"),
            "{md}"
        );
        assert!(md.contains("| 08:00 | none | 2 | 20 | 5 | 0.500 | 0.800 |  |  |"), "{md}");
        let svg = fleet.join("by-interval.svg");
        write_svg(&svg, 100, &rows).unwrap();
        assert!(std::fs::read_to_string(&svg).unwrap().contains("08:30"));
    }

    #[test]
    fn a_bad_row_names_the_file_and_line_and_none_is_required() {
        let dir = tempfile::tempdir().unwrap();
        write_run(dir.path(), "ha", 1, &[(29700.0, 1, 1, 1.0, 1)]);
        let e = rows(dir.path(), 1800.0).unwrap_err().to_string();
        assert!(e.contains("no `none` runs to pair with"), "{e}");
        let steps = dir.path().join("ha/seed-1/steps.csv");
        std::fs::write(&steps, format!("{HEADER}\n0,29700,ten,1,0,0,1,0,1.0,0,1.0,1,1,0\n")).unwrap();
        let e = read_intervals(&steps, 28800.0, 1800.0).unwrap_err();
        assert!(matches!(e, ReportError::Csv { line: 2, .. }), "{e:?}");
        assert!(e.to_string().contains("steps.csv:2: not a steps.csv row"), "{e}");
        assert!(rows(dir.path(), 0.0).unwrap_err().to_string().contains("positive"));
    }
}
