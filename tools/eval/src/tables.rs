//! The sweep's tables: the analogues of the paper's Table 3 (every metric, mean ± std over seeds)
//! and Table 6 (the learned decoders), and the paired differences against chosen baselines, as
//! Markdown and CSV.
use crate::entries::policy_kind;
use crate::stats::{Paired, ci95_half_width, mean_std};
use star_closed_loop::metrics::Metrics;
use std::fmt::Write as _;
use std::path::Path;

/// One fleet size and `--policies` entry: its runs' metrics in seed order.
pub type Cell = (usize, String, Vec<Metrics>);

/// The metrics of the tables, by their name in metrics.json, with their column title.
pub const METRICS: [(&str, &str); 10] = [
    ("co2_per_passenger_kg", "CO2 / passenger (kg)"),
    // Counts every request: an unserved one at the CO2 of its trip without this fleet.
    ("system_co2_per_request_kg", "system CO2 / request (kg)"),
    ("co2_per_passenger_km_kg", "CO2 / passenger-km (kg)"),
    ("service_rate", "service rate"),
    // The promise kept: SUMO's own dispatchers also pick up passengers who waited beyond W.
    ("service_rate_within_wait", "service rate within W"),
    ("average_travel_distance_km", "distance / vehicle (km)"),
    ("average_travel_delay_s", "travel delay (s)"),
    ("average_waiting_time_s", "waiting time (s)"),
    ("rebalancing_moves_per_vehicle", "moves / vehicle"),
    ("idle_km_per_vehicle", "idle km / vehicle"),
];

/// A run's value of one of [`METRICS`] (None where undefined, e.g. no passenger served).
pub fn metric(m: &Metrics, name: &str) -> Option<f64> {
    match name {
        "co2_per_passenger_kg" => m.co2_per_passenger_kg,
        "service_rate" => m.service_rate,
        "service_rate_within_wait" => m.service_rate_within_wait,
        "average_travel_distance_km" => Some(m.average_travel_distance_km),
        "average_travel_delay_s" => m.average_travel_delay_s,
        "average_waiting_time_s" => m.average_waiting_time_s,
        "system_co2_per_request_kg" => m.operator.system_co2_per_request_kg,
        "co2_per_passenger_km_kg" => m.operator.co2_per_passenger_km_kg,
        "rebalancing_moves_per_vehicle" => Some(m.mechanics.rebalancing_moves_per_vehicle),
        "idle_km_per_vehicle" => Some(m.operator.idle_km_per_vehicle),
        _ => None,
    }
}

/// The decoders of the paper's Table 6.
const TABLE6_DECODERS: [&str; 4] = ["dqn", "td3", "qmix", "star"];

/// Groups the runs' outcomes (in run order: fleet, then entry, then seed) into cells; the
/// first failed run's error otherwise.
pub fn cells<'a>(
    runs: impl IntoIterator<Item = (usize, &'a str)>,
    outcomes: Vec<anyhow::Result<Metrics>>,
) -> anyhow::Result<Vec<Cell>> {
    let mut cells: Vec<Cell> = Vec::new();
    for ((fleet, entry), outcome) in runs.into_iter().zip(outcomes) {
        let metrics = outcome?;
        match cells.last_mut() {
            Some((f, p, list)) if *f == fleet && p == entry => list.push(metrics),
            _ => cells.push((fleet, entry.to_owned(), vec![metrics])),
        }
    }
    Ok(cells)
}

/// table3.md/.csv, table6.md/.csv and paired.md/.csv (against `baselines`), eval.svg and
/// tradeoff.svg in `out`.
pub fn write_all(
    out: &Path,
    cells: &[Cell],
    seeds: u64,
    baselines: &[String],
) -> anyhow::Result<()> {
    write_tables(out, cells, seeds)?;
    write_paired(out, cells, baselines)?;
    crate::charts::write_bars(&out.join("eval.svg"), cells)?;
    crate::charts::write_tradeoff(&out.join("tradeoff.svg"), cells)?;
    Ok(())
}

fn write_tables(out: &Path, results: &[Cell], seeds: u64) -> anyhow::Result<()> {
    let cell = |runs: &[Metrics], name: &str| {
        mean_std(&runs.iter().map(|m| metric(m, name)).collect::<Vec<_>>())
            .map_or("—".to_owned(), |(m, s, _)| format!("{m:.3} ± {s:.3}"))
    };
    let mut md = format!("Mean ± standard deviation over {seeds} seeds.\n\n| fleet | policy |");
    let mut csv = String::from("fleet,policy,metric,mean,std,runs,ci95_low,ci95_high\n");
    let mut csv6 = csv.clone();
    for (_, title) in METRICS {
        write!(md, " {title} |")?;
    }
    md.push_str("\n|---|---|");
    md.push_str(&"---|".repeat(METRICS.len()));
    md.push('\n');
    for (fleet, policy, runs) in results {
        write!(md, "| {fleet} | {policy} |")?;
        for (name, _) in METRICS {
            write!(md, " {} |", cell(runs, name))?;
            if let Some((m, s, n)) =
                mean_std(&runs.iter().map(|r| metric(r, name)).collect::<Vec<_>>())
            {
                let half = ci95_half_width(s, n);
                let row = format!(
                    "{fleet},{policy},{name},{m:.6},{s:.6},{n},{:.6},{:.6}\n",
                    m - half,
                    m + half
                );
                if TABLE6_DECODERS.contains(&policy_kind(policy))
                    && ["co2_per_passenger_kg", "service_rate"].contains(&name)
                {
                    csv6.push_str(&row);
                }
                csv.push_str(&row);
            }
        }
        md.push('\n');
    }
    std::fs::write(out.join("table3.md"), md)?;
    std::fs::write(out.join("table3.csv"), &csv)?;
    let mut md6 = String::from(
        "Decoder ablations.\n\n| fleet | decoder | CO2 / passenger (kg) | service rate |\n|---|---|---|---|\n",
    );
    for (fleet, policy, runs) in results
        .iter()
        .filter(|(_, p, _)| TABLE6_DECODERS.contains(&policy_kind(p)))
    {
        writeln!(
            md6,
            "| {fleet} | {} | {} | {} |",
            policy.to_uppercase(),
            cell(runs, "co2_per_passenger_kg"),
            cell(runs, "service_rate")
        )?;
    }
    std::fs::write(out.join("table6.md"), md6)?;
    std::fs::write(out.join("table6.csv"), csv6)?;
    Ok(())
}

/// paired.md / paired.csv: every policy against each of `baselines` (by default doing
/// nothing, the greedy and heuristic rebalancers and the learned single-agent baseline, the
/// issue's bar) that ran at the same fleet, seed by seed, with the 95 % interval of the mean
/// difference (the 95 % CI of each mean is in table3.csv).
pub fn write_paired(out: &Path, results: &[Cell], baselines: &[String]) -> anyhow::Result<()> {
    let mut md = String::from(
        "Paired differences (policy − baseline) on the same seeds: mean [95 % CI], n seeds; \
         * where the interval excludes 0.\n\n| fleet | policy | baseline |",
    );
    for (_, title) in METRICS {
        write!(md, " {title} |")?;
    }
    md.push_str("\n|---|---|---|");
    md.push_str(&"---|".repeat(METRICS.len()));
    md.push('\n');
    let mut csv =
        String::from("fleet,policy,baseline,metric,mean_difference,std,ci95_low,ci95_high,seeds\n");
    for baseline in baselines {
        for (fleet, policy, runs) in results.iter().filter(|(_, p, _)| p != baseline) {
            let Some((_, _, base)) = results.iter().find(|(f, p, _)| f == fleet && p == baseline)
            else {
                continue;
            };
            write!(md, "| {fleet} | {policy} | {baseline} |")?;
            for (name, _) in METRICS {
                let values =
                    |runs: &[Metrics]| runs.iter().map(|m| metric(m, name)).collect::<Vec<_>>();
                match Paired::of(&values(runs), &values(base)) {
                    // One seed has a difference but no interval.
                    Some(p) if p.n < 2 => write!(md, " {:+.3} [–] n=1 |", p.mean)?,
                    Some(p) => {
                        let star = if p.significant() { "*" } else { "" };
                        write!(
                            md,
                            " {:+.3} [{:+.3}, {:+.3}]{star} n={} |",
                            p.mean, p.low, p.high, p.n
                        )?;
                        writeln!(
                            csv,
                            "{fleet},{policy},{baseline},{name},{:.6},{:.6},{:.6},{:.6},{}",
                            p.mean, p.std, p.low, p.high, p.n
                        )?;
                    }
                    None => md.push_str(" — |"),
                }
            }
            md.push('\n');
        }
    }
    std::fs::write(out.join("paired.md"), md)?;
    std::fs::write(out.join("paired.csv"), csv)?;
    Ok(())
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A run of 2 vehicles that served 5 of 10 requests at `co2` kg each.
    pub(crate) fn run_at(co2: f64) -> Metrics {
        Metrics {
            co2_per_passenger_kg: Some(co2),
            service_rate: Some(0.5),
            average_travel_distance_km: 1.0,
            average_travel_delay_s: None,
            average_waiting_time_s: None,
            requests_received: 10,
            requests_served: 5,
            requests_rejected: 5,
            passengers_delivered: 5,
            fleet_co2_kg: co2 * 5.0,
            fleet_size: 2,
            service_rate_within_wait: Some(0.5),
            late_pickups: 0,
            operator: Default::default(),
            mechanics: Default::default(),
        }
    }

    #[test]
    fn paired_tables_compare_with_the_chosen_baselines_only() {
        let results = vec![
            (2, "none".to_owned(), vec![run_at(1.0), run_at(2.0)]),
            (2, "star".to_owned(), vec![run_at(1.5), run_at(2.5)]),
            (2, "star@masked".to_owned(), vec![run_at(1.25), run_at(2.0)]),
        ];
        let dir = tempfile::tempdir().unwrap();
        let baselines = ["star".to_owned(), "gr".to_owned()];
        write_paired(dir.path(), &results, &baselines).unwrap();
        let csv = std::fs::read_to_string(dir.path().join("paired.csv")).unwrap();
        let co2: Vec<&str> = csv
            .lines()
            .filter(|l| l.contains(",co2_per_passenger_kg,"))
            .collect();
        // Against star only (gr did not run; none is not a chosen baseline).
        assert_eq!(
            co2,
            [
                "2,none,star,co2_per_passenger_kg,-0.500000,0.000000,-0.500000,-0.500000,2",
                "2,star@masked,star,co2_per_passenger_kg,-0.375000,0.176777,-1.963250,1.213250,2",
            ]
        );
    }

    #[test]
    fn a_single_paired_seed_shows_its_difference_without_an_interval() {
        let results = vec![
            (2, "none".to_owned(), vec![run_at(1.0)]),
            (2, "star".to_owned(), vec![run_at(1.5)]),
        ];
        let dir = tempfile::tempdir().unwrap();
        write_paired(dir.path(), &results, &["none".to_owned()]).unwrap();
        let md = std::fs::read_to_string(dir.path().join("paired.md")).unwrap();
        let row = md
            .lines()
            .find(|l| l.starts_with("| 2 | star | none |"))
            .unwrap();
        assert!(row.contains("+0.500 [–] n=1"), "{row}");
        assert!(!row.contains("NaN"), "{row}");
    }
}
