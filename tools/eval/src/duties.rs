//! Where each policy's CO2 per passenger goes: with a passenger on board, empty on the way to
//! a pickup, on rebalancing trips and idle, each in kg per served passenger, and the paired
//! difference of each part against `none` on the same seeds. The occupied part is what the
//! served passengers' own rides cost: rebalancing can only ever remove the other parts, so
//! `none`'s to-pickup and idle parts bound what any positioning can save for the same rides.
//! The last column is the share of served passengers who were pooled.
use crate::eval_dir::CellRuns;
use crate::stats::Paired;
use star_closed_loop::metrics::Metrics;
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// The columns, in order: four duties, their total, and the pooled share.
pub const COLUMNS: [&str; 6] = [
    "occupied",
    "to pickup",
    "rebalancing",
    "idle",
    "total",
    "pooled share",
];

/// One run's parts (kg per served passenger) and pooled share, in [`COLUMNS`] order; None for
/// a run that served nobody or that predates the CO2-by-duty shares (all shares 0 while the
/// fleet emitted).
pub fn parts(m: &Metrics) -> Option<[f64; 6]> {
    let cpp = m.co2_per_passenger_kg?;
    let h = &m.mechanics;
    let shares = [
        h.occupied_co2_share,
        h.to_pickup_co2_share,
        h.rebalancing_co2_share,
        h.idle_co2_share,
    ];
    if m.fleet_co2_kg > 0.0 && shares.iter().sum::<f64>() == 0.0 {
        return None;
    }
    Some([
        cpp * shares[0],
        cpp * shares[1],
        cpp * shares[2],
        cpp * shares[3],
        cpp,
        h.pooled_share,
    ])
}

/// One policy: its level per column, and (but for `none`) the paired difference to `none`.
#[derive(Debug, Clone, PartialEq)]
pub struct DutyRow {
    pub policy: String,
    pub seeds: usize,
    pub levels: Vec<Option<Paired>>,
    /// Seeds paired with `none` and the difference per column; None for `none` or without it.
    pub vs_none: Option<(usize, Vec<Option<Paired>>)>,
}

/// The duty table of one cell.
#[derive(Debug, Clone, PartialEq)]
pub struct DutyTable {
    pub fleet: u64,
    pub rows: Vec<DutyRow>,
    /// Runs left out because they predate the CO2-by-duty shares.
    pub runs_without_shares: usize,
}

pub fn table(cell: &CellRuns) -> DutyTable {
    let mut without = 0;
    let by_policy: BTreeMap<&String, BTreeMap<u64, [f64; 6]>> = cell
        .by_policy
        .iter()
        .map(|(policy, runs)| {
            let parts: BTreeMap<u64, [f64; 6]> = runs
                .iter()
                .filter_map(|(seed, m)| match parts(m) {
                    Some(p) => Some((*seed, p)),
                    None => {
                        without += usize::from(m.co2_per_passenger_kg.is_some());
                        None
                    }
                })
                .collect();
            (policy, parts)
        })
        .filter(|(_, parts)| !parts.is_empty())
        .collect();
    let base = by_policy.iter().find(|(p, _)| p.as_str() == "none").map(|(_, b)| b);
    let column = |values: Vec<f64>| Paired::of_values(&values);
    let rows = by_policy
        .iter()
        .map(|(policy, runs)| {
            let levels = (0..COLUMNS.len())
                .map(|c| column(runs.values().map(|p| p[c]).collect()))
                .collect();
            let vs_none = base.filter(|_| policy.as_str() != "none").map(|base| {
                let paired: Vec<(&[f64; 6], &[f64; 6])> = runs
                    .iter()
                    .filter_map(|(s, p)| Some((p, base.get(s)?)))
                    .collect();
                let diffs = (0..COLUMNS.len())
                    .map(|c| column(paired.iter().map(|(p, b)| p[c] - b[c]).collect()))
                    .collect();
                (paired.len(), diffs)
            });
            DutyRow {
                policy: (*policy).clone(),
                seeds: runs.len(),
                levels,
                vs_none,
            }
        })
        .collect();
    DutyTable {
        fleet: cell.fleet,
        rows,
        runs_without_shares: without,
    }
}

/// Both tables (levels, then − none) as Markdown.
pub fn markdown(t: &DutyTable) -> String {
    let header = format!(
        "| policy | seeds | {} |\n|---|---|{}\n",
        COLUMNS.join(" | "),
        "---|".repeat(COLUMNS.len())
    );
    let mut md = format!(
        "## Fleet {}: CO2 per served passenger by duty (kg)\n\n{header}",
        t.fleet
    );
    let cells = |ps: &[Option<Paired>], f: &dyn Fn(&Paired) -> String| {
        ps.iter()
            .map(|p| p.as_ref().map_or("–".to_owned(), f))
            .collect::<Vec<_>>()
            .join(" | ")
    };
    for r in &t.rows {
        let _ = writeln!(
            md,
            "| {} | {} | {} |",
            r.policy,
            r.seeds,
            cells(&r.levels, &|p| p.level_text(3))
        );
    }
    if !t.rows.iter().any(|r| r.policy == "none") {
        md.push_str("\n(no `none` runs to pair with)\n\n");
        return md;
    }
    let _ = write!(
        md,
        "\n### Fleet {}: − none, paired by seed (kg per passenger; * the interval excludes 0)\n\n{header}",
        t.fleet
    );
    for r in &t.rows {
        if let Some((seeds, diffs)) = &r.vs_none {
            let _ = writeln!(
                md,
                "| {} | {seeds} | {} |",
                r.policy,
                cells(diffs, &|p| p.signed_text(3, true))
            );
        }
    }
    md.push('\n');
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::tests::run_at;

    fn run(cpp: f64, shares: [f64; 4], pooled: f64) -> Metrics {
        let mut m = run_at(cpp);
        m.fleet_co2_kg = 10.0;
        let h = &mut m.mechanics;
        h.occupied_co2_share = shares[0];
        h.to_pickup_co2_share = shares[1];
        h.rebalancing_co2_share = shares[2];
        h.idle_co2_share = shares[3];
        h.pooled_share = pooled;
        m
    }

    #[test]
    fn each_duty_is_its_share_of_co2_per_passenger_paired_against_none() {
        let cell = CellRuns {
            name: "duties fleet-100".into(),
            fleet: 100,
            by_policy: [
                (
                    "none".to_owned(),
                    [
                        (1, run(1.0, [0.6, 0.1, 0.0, 0.3], 0.2)),
                        (2, run(1.2, [0.5, 0.25, 0.0, 0.25], 0.2)),
                    ]
                    .into_iter()
                    .collect(),
                ),
                (
                    "star".to_owned(),
                    [
                        (1, run(1.0, [0.6, 0.1, 0.2, 0.1], 0.3)),
                        (2, run(1.0, [0.6, 0.1, 0.2, 0.1], 0.3)),
                        // Predates the shares: left out and counted.
                        (3, run(1.0, [0.0; 4], 0.0)),
                    ]
                    .into_iter()
                    .collect(),
                ),
            ]
            .into_iter()
            .collect(),
        };
        let t = table(&cell);
        assert_eq!(t.runs_without_shares, 1);
        let none = &t.rows[0];
        assert_eq!((none.policy.as_str(), none.seeds), ("none", 2));
        // Occupied 0.6 and 0.6 kg; idle 0.3 and 0.3.
        assert!((none.levels[0].unwrap().mean - 0.6).abs() < 1e-12);
        assert!((none.levels[3].unwrap().mean - 0.3).abs() < 1e-12);
        assert!(none.vs_none.is_none());
        let (seeds, diffs) = t.rows[1].vs_none.clone().unwrap();
        assert_eq!(seeds, 2);
        // Rebalancing +0.2 on both seeds; total −0.0 and −0.2.
        assert!((diffs[2].unwrap().mean - 0.2).abs() < 1e-12);
        assert!((diffs[4].unwrap().mean + 0.1).abs() < 1e-12);
        let md = markdown(&t);
        assert!(md.contains("| policy | seeds | occupied | to pickup | rebalancing | idle | total | pooled share |"), "{md}");
        assert!(md.contains("| star | 2 | 0.600 [0.600, 0.600] | 0.100 [0.100, 0.100] | 0.200 [0.200, 0.200]"), "{md}");
        assert!(md.contains("| star | 2 | +0.000 [+0.000, +0.000] | -0.100 [-1.371, +1.171] | +0.200 [+0.200, +0.200]* |"), "{md}");
    }

    #[test]
    fn without_none_only_the_levels_are_shown() {
        let cell = CellRuns {
            name: "x fleet-5".into(),
            fleet: 5,
            by_policy: [("ha".to_owned(), [(1, run(1.0, [1.0, 0.0, 0.0, 0.0], 0.0))].into_iter().collect())]
                .into_iter()
                .collect(),
        };
        let md = markdown(&table(&cell));
        assert!(md.contains("| ha | 1 | 1.000 | 0.000 | 0.000 | 0.000 | 1.000 | 0.000 |"), "{md}");
        assert!(md.contains("(no `none` runs to pair with)"), "{md}");
    }
}
