//! The robustness table: every policy of a `star eval` folder against `none` on the same seeds,
//! cell by cell (one folder and fleet size a cell), with the pass bar of a policy that is safe
//! outside its training conditions — its service not below `none`'s by more than the paired
//! interval (the interval's upper end not below 0) and its mean CO2 per passenger at most
//! [`CO2_MARGIN`] above `none`'s — and each policy's worst cell.
pub use crate::eval_dir::{CellRuns, read_cells};
use crate::error::{ReportError, Result};
use crate::stats::{Paired, mean_std};
use star_closed_loop::metrics::Metrics;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// How far above `none`'s mean CO2 per passenger a policy may be and pass.
pub const CO2_MARGIN: f64 = 0.10;

/// One policy in one cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub cell: String,
    pub policy: String,
    /// Seeds that also have a `none` run.
    pub seeds: usize,
    pub service: f64,
    /// Service rate − `none`'s, paired by seed (None for `none` itself).
    pub service_vs_none: Option<Paired>,
    pub co2_per_passenger_kg: Option<f64>,
    /// Mean CO2 per passenger over `none`'s, − 1.
    pub co2_vs_none: Option<f64>,
    pub moves_per_vehicle: f64,
    pub passes: bool,
}

/// The rows of one cell, `none` first among its policies' alphabetical order as run; an
/// error naming the cell when it has no `none` runs to pair with.
pub fn rows(cell: &CellRuns) -> Result<Vec<Row>> {
    let base = cell.by_policy.get("none").ok_or_else(|| ReportError::NoNone {
        cell: cell.name.clone(),
    })?;
    let mean = |v: Vec<Option<f64>>| mean_std(&v).map(|(m, _, _)| m);
    let base_co2 = mean(base.values().map(|m| m.co2_per_passenger_kg).collect());
    let mut rows = Vec::new();
    for (policy, runs) in &cell.by_policy {
        let paired: Vec<u64> = runs
            .keys()
            .copied()
            .filter(|s| base.contains_key(s))
            .collect();
        let of = |runs: &BTreeMap<u64, Metrics>, value: fn(&Metrics) -> Option<f64>| {
            paired.iter().map(|s| value(&runs[s])).collect::<Vec<_>>()
        };
        let service = of(runs, |m| m.service_rate);
        let service_vs_none = (policy != "none")
            .then(|| Paired::of(&service, &of(base, |m| m.service_rate)))
            .flatten();
        let co2 = mean(of(runs, |m| m.co2_per_passenger_kg));
        let co2_vs_none = match (policy != "none", co2, base_co2) {
            (true, Some(c), Some(b)) if b > 0.0 => Some(c / b - 1.0),
            _ => None,
        };
        let passes = policy != "none"
            && service_vs_none.is_some_and(|p| p.n < 2 || p.high >= 0.0)
            && co2_vs_none.is_some_and(|r| r <= CO2_MARGIN);
        rows.push(Row {
            cell: cell.name.clone(),
            policy: policy.clone(),
            seeds: paired.len(),
            service: mean(service).unwrap_or(f64::NAN),
            service_vs_none,
            co2_per_passenger_kg: co2,
            co2_vs_none,
            moves_per_vehicle: mean(of(runs, |m| {
                Some(m.mechanics.rebalancing_moves_per_vehicle)
            }))
            .unwrap_or(0.0),
            passes,
        });
    }
    // `none` leads its cell.
    rows.sort_by_key(|r| r.policy != "none");
    Ok(rows)
}

/// `+m [+lo, +hi]`, `*` where the interval excludes 0; the mean alone for one seed.
fn paired_text(p: &Paired) -> String {
    if p.n < 2 {
        return format!("{:+.3}", p.mean);
    }
    let star = if p.significant() { "*" } else { "" };
    format!("{:+.3} [{:+.3}, {:+.3}]{star}", p.mean, p.low, p.high)
}

fn percent(r: Option<f64>) -> String {
    r.map_or("–".to_owned(), |r| format!("{:+.0} %", 100.0 * r))
}

/// The table of every row, then each policy's worst cell (lowest paired service difference;
/// highest CO2 per passenger against `none`), as Markdown.
pub fn markdown(rows: &[Row]) -> String {
    let mut md = String::from(
        "| cell | policy | seeds | service | − none (paired) | CO2 / passenger (kg) | vs none | moves / vehicle | passes |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let none = r.policy == "none";
        let _ = writeln!(
            md,
            "| {} | {} | {} | {:.3} | {} | {} | {} | {:.1} | {} |",
            r.cell,
            r.policy,
            r.seeds,
            r.service,
            r.service_vs_none
                .as_ref()
                .map_or(String::new(), paired_text),
            r.co2_per_passenger_kg
                .map_or("–".to_owned(), |c| format!("{c:.3}")),
            if none {
                String::new()
            } else {
                percent(r.co2_vs_none)
            },
            r.moves_per_vehicle,
            match (none, r.passes) {
                (true, _) => "",
                (false, true) => "yes",
                (false, false) => "**no**",
            }
        );
    }
    md.push_str(
        "\nWorst cell per policy (lowest paired service difference; highest CO2 per passenger against `none`):\n\n| policy | cells passed | worst service − none | in | worst CO2 vs none | in |\n|---|---|---|---|---|---|\n",
    );
    let mut policies: Vec<&str> = Vec::new();
    for r in rows.iter().filter(|r| r.policy != "none") {
        if !policies.contains(&r.policy.as_str()) {
            policies.push(&r.policy);
        }
    }
    for policy in policies {
        let mine: Vec<&Row> = rows.iter().filter(|r| r.policy == policy).collect();
        let service = |r: &Row| r.service_vs_none.map_or(f64::INFINITY, |p| p.mean);
        let low = mine
            .iter()
            .min_by(|a, b| service(a).total_cmp(&service(b)))
            .expect("a policy listed has rows");
        // The first of equally high cells (max_by alone keeps the last).
        let high = mine
            .iter()
            .rev()
            .max_by(|a, b| {
                let rel = |r: &Row| r.co2_vs_none.unwrap_or(f64::NEG_INFINITY);
                rel(a).total_cmp(&rel(b))
            })
            .expect("a policy listed has rows");
        let _ = writeln!(
            md,
            "| {policy} | {} of {} | {} | {} | {} | {} |",
            mine.iter().filter(|r| r.passes).count(),
            mine.len(),
            low.service_vs_none
                .as_ref()
                .map_or("–".to_owned(), paired_text),
            low.cell,
            percent(high.co2_vs_none),
            high.cell
        );
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::tests::run_at;

    fn run(service: f64, co2: f64, moves: f64) -> Metrics {
        let mut m = run_at(co2);
        m.service_rate = Some(service);
        m.mechanics.rebalancing_moves_per_vehicle = moves;
        m
    }

    fn cell(policies: &[(&str, &[(u64, f64, f64)])]) -> CellRuns {
        CellRuns {
            name: "envelope/evening fleet-10".into(),
            fleet: 10,
            by_policy: policies
                .iter()
                .map(|(p, runs)| {
                    let runs = runs
                        .iter()
                        .map(|&(s, sr, co2)| (s, run(sr, co2, 1.0)))
                        .collect();
                    ((*p).to_owned(), runs)
                })
                .collect(),
        }
    }

    #[test]
    fn a_policy_passes_only_within_the_service_interval_and_the_co2_margin() {
        let c = cell(&[
            ("none", &[(1, 0.60, 1.00), (2, 0.62, 1.00), (3, 0.58, 1.00)]),
            // Serves less on every seed: the paired interval lies below 0.
            ("star", &[(1, 0.50, 1.00), (2, 0.51, 1.00), (3, 0.49, 1.00)]),
            // Same service, 20 % more CO2 per passenger.
            ("ha", &[(1, 0.60, 1.20), (2, 0.62, 1.20), (3, 0.58, 1.20)]),
            // Better on two seeds, worse on one: the interval spans 0; 5 % more CO2. Seed 4
            // has no `none` run and is not counted.
            (
                "star+guard=demand",
                &[
                    (1, 0.63, 1.05),
                    (2, 0.60, 1.05),
                    (3, 0.61, 1.05),
                    (4, 0.0, 9.0),
                ],
            ),
        ]);
        let rows = rows(&c).unwrap();
        let by = |p: &str| rows.iter().find(|r| r.policy == p).unwrap();
        assert_eq!(rows[0].policy, "none");
        assert!(!by("star").passes && by("star").service_vs_none.unwrap().high < 0.0);
        assert!(!by("ha").passes);
        assert!((by("ha").co2_vs_none.unwrap() - 0.2).abs() < 1e-9);
        let guarded = by("star+guard=demand");
        assert!(guarded.passes, "{guarded:?}");
        assert_eq!(guarded.seeds, 3);
        assert!((guarded.co2_vs_none.unwrap() - 0.05).abs() < 1e-9);
        let md = markdown(&rows);
        assert!(
            md.contains("| envelope/evening fleet-10 | star | 3 | 0.500 | -0.100 ["),
            "{md}"
        );
        assert!(
            md.contains(
                "| ha | 0 of 1 | +0.000 [+0.000, +0.000] | envelope/evening fleet-10 | +20 % |"
            ),
            "{md}"
        );
        assert!(md.contains("| star+guard=demand | 1 of 1 |"), "{md}");
    }

    #[test]
    fn a_cell_without_none_runs_is_refused_by_name() {
        let c = cell(&[("star", &[(1, 0.5, 1.0)])]);
        let e = rows(&c).unwrap_err().to_string();
        assert!(
            e.contains("envelope/evening fleet-10: no `none` runs"),
            "{e}"
        );
    }
}
