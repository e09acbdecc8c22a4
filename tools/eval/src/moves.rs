//! What each rebalancing move buys, paired against `none` on the same seeds: the arithmetic
//! behind "does rebalancing pay here at all". A policy's CO2 per passenger falls below
//! `none`'s exactly when its extra CO2 per extra passenger is below `none`'s CO2 per
//! passenger, so the table shows both, and how many extra passengers 100 moves bought.
use crate::eval_dir::CellRuns;
use crate::error::{ReportError, Result};
use crate::stats::Paired;
use star_closed_loop::metrics::Metrics;
use std::fmt::Write as _;

/// One policy of a cell against `none`.
#[derive(Debug, Clone, PartialEq)]
pub struct MoveRow {
    pub policy: String,
    /// Seeds that also have a `none` run.
    pub seeds: usize,
    pub moves_per_run: f64,
    /// Passengers served − `none`'s, per run.
    pub extra_passengers: Option<Paired>,
    /// Fleet CO2 − `none`'s, per run (kg).
    pub extra_co2_kg: Option<Paired>,
    /// Extra passengers over all paired runs per 100 moves (None without a move).
    pub extra_passengers_per_100_moves: Option<f64>,
    /// Extra CO2 over all paired runs / extra passengers (None unless it served more).
    pub extra_co2_per_extra_passenger_kg: Option<f64>,
}

/// The move arithmetic of one cell.
#[derive(Debug, Clone, PartialEq)]
pub struct MoveTable {
    pub fleet: u64,
    /// `none`'s mean CO2 per passenger over its runs that served someone.
    pub none_co2_per_passenger_kg: f64,
    pub rows: Vec<MoveRow>,
}

fn moves(m: &Metrics) -> f64 {
    m.mechanics.rebalancing_moves_per_vehicle * m.fleet_size as f64
}

/// The table of one cell; an error naming the cell when it has no `none` runs to pair with.
pub fn table(cell: &CellRuns) -> Result<MoveTable> {
    let base = cell.by_policy.get("none").ok_or_else(|| ReportError::NoNone {
        cell: cell.name.clone(),
    })?;
    let served: Vec<f64> = base
        .values()
        .filter(|m| m.requests_served > 0)
        .map(|m| m.fleet_co2_kg / m.requests_served as f64)
        .collect();
    let none_co2_per_passenger_kg = served.iter().sum::<f64>() / served.len().max(1) as f64;
    let mut rows = Vec::new();
    for (policy, runs) in cell.by_policy.iter().filter(|(p, _)| *p != "none") {
        let paired: Vec<(&Metrics, &Metrics)> = runs
            .iter()
            .filter_map(|(seed, m)| Some((m, base.get(seed)?)))
            .collect();
        let d_served: Vec<f64> = paired
            .iter()
            .map(|(m, b)| m.requests_served as f64 - b.requests_served as f64)
            .collect();
        let d_co2: Vec<f64> = paired
            .iter()
            .map(|(m, b)| m.fleet_co2_kg - b.fleet_co2_kg)
            .collect();
        let total_moves: f64 = paired.iter().map(|(m, _)| moves(m)).sum();
        let total_served: f64 = d_served.iter().sum();
        rows.push(MoveRow {
            policy: policy.clone(),
            seeds: paired.len(),
            moves_per_run: total_moves / paired.len().max(1) as f64,
            extra_passengers: Paired::of_values(&d_served),
            extra_co2_kg: Paired::of_values(&d_co2),
            extra_passengers_per_100_moves: (total_moves > 0.0)
                .then(|| 100.0 * total_served / total_moves),
            extra_co2_per_extra_passenger_kg: (total_served > 0.0)
                .then(|| d_co2.iter().sum::<f64>() / total_served),
        });
    }
    Ok(MoveTable {
        fleet: cell.fleet,
        none_co2_per_passenger_kg,
        rows,
    })
}

/// The table as the result pages show it (Markdown).
pub fn markdown(t: &MoveTable) -> String {
    let mut md = format!(
        "## Fleet {}: what the moves bought, paired against `none`\n\n`none` emits {:.3} kg CO2 \
         per passenger; a policy's CO2 per passenger is lower exactly when its extra CO2 per \
         extra passenger is below that.\n\n| policy | seeds | moves per run | extra passengers \
         per run | extra CO2 per run (kg) | extra passengers per 100 moves | extra CO2 per extra \
         passenger (kg) |\n|---|---|---|---|---|---|---|\n",
        t.fleet, t.none_co2_per_passenger_kg
    );
    let text = |p: &Option<Paired>, digits| p.map_or("–".to_owned(), |p| p.signed_text(digits, false));
    for r in &t.rows {
        let _ = writeln!(
            md,
            "| {} | {} | {:.1} | {} | {} | {} | {} |",
            r.policy,
            r.seeds,
            r.moves_per_run,
            text(&r.extra_passengers, 1),
            text(&r.extra_co2_kg, 2),
            r.extra_passengers_per_100_moves
                .map_or("–".to_owned(), |v| format!("{v:+.1}")),
            r.extra_co2_per_extra_passenger_kg
                .map_or("– (no extra passenger)".to_owned(), |v| format!("{v:.2}")),
        );
    }
    md.push('\n');
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::tests::run_at;
    use std::collections::BTreeMap;

    fn run(served: u64, co2_kg: f64, moves_per_vehicle: f64) -> Metrics {
        let mut m = run_at(co2_kg / served.max(1) as f64);
        m.requests_served = served;
        m.fleet_co2_kg = co2_kg;
        m.fleet_size = 10;
        m.mechanics.rebalancing_moves_per_vehicle = moves_per_vehicle;
        m
    }

    fn cell(policies: Vec<(&str, Vec<(u64, Metrics)>)>) -> CellRuns {
        CellRuns {
            name: "moves fleet-10".into(),
            fleet: 10,
            by_policy: policies
                .into_iter()
                .map(|(p, runs)| (p.to_owned(), runs.into_iter().collect::<BTreeMap<_, _>>()))
                .collect(),
        }
    }

    #[test]
    fn the_moves_are_priced_per_extra_passenger_paired_by_seed() {
        let c = cell(vec![
            ("none", vec![(1, run(100, 50.0, 0.0)), (2, run(80, 40.0, 0.0))]),
            // +10 and +20 passengers for +4 and +8 kg, 20 and 30 moves; seed 3 has no `none`.
            (
                "ha",
                vec![
                    (1, run(110, 54.0, 2.0)),
                    (2, run(100, 48.0, 3.0)),
                    (3, run(999, 1.0, 9.0)),
                ],
            ),
            // Moves that serve nobody more.
            ("gr", vec![(1, run(100, 52.0, 1.0)), (2, run(80, 42.0, 1.0))]),
        ]);
        let t = table(&c).unwrap();
        assert_eq!(t.none_co2_per_passenger_kg, 0.5);
        let ha = t.rows.iter().find(|r| r.policy == "ha").unwrap();
        assert_eq!((ha.seeds, ha.moves_per_run), (2, 25.0));
        assert_eq!(ha.extra_passengers.unwrap().mean, 15.0);
        assert!((ha.extra_co2_kg.unwrap().mean - 6.0).abs() < 1e-9);
        // 30 extra passengers over 50 moves; 12 kg over 30 passengers.
        assert!((ha.extra_passengers_per_100_moves.unwrap() - 60.0).abs() < 1e-9);
        assert!((ha.extra_co2_per_extra_passenger_kg.unwrap() - 0.4).abs() < 1e-9);
        let gr = t.rows.iter().find(|r| r.policy == "gr").unwrap();
        assert_eq!(gr.extra_passengers_per_100_moves, Some(0.0));
        assert_eq!(gr.extra_co2_per_extra_passenger_kg, None);
        let md = markdown(&t);
        assert!(md.contains("`none` emits 0.500 kg CO2 per passenger"), "{md}");
        assert!(md.contains("| ha | 2 | 25.0 | +15.0 [-48.5, +78.5] | +6.00 ["), "{md}");
        assert!(md.contains("| +60.0 | 0.40 |"), "{md}");
        assert!(md.contains("| gr | 2 | 10.0 | +0.0 [+0.0, +0.0] | +2.00 [+2.00, +2.00] | +0.0 | – (no extra passenger) |"), "{md}");
    }

    #[test]
    fn a_cell_without_none_is_refused_by_name() {
        let c = cell(vec![("ha", vec![(1, run(1, 1.0, 1.0))])]);
        let e = table(&c).unwrap_err().to_string();
        assert!(e.contains("moves fleet-10: no `none` runs to pair with"), "{e}");
    }
}
