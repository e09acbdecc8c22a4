//! The same policies run in several worlds (idle mode × scenario), one table across them: an
//! experiment's folder of `star eval` folders, `ROOT/EVAL/fleet-F/POLICY/seed-S/metrics.json`,
//! each run placed in its world by what its own metrics.json records (`idle_mode`, `scenario`),
//! not by the folder it sits in. Levels with 95 % intervals over seeds, every policy − `none`
//! paired by seed in the same world and fleet, CO2 per served passenger by duty, the wall time
//! per simulated hour and, under `parking`, how the fleet used its legal places.
//!
//! `none` stood at the curb engine running moves exactly as it does parked anywhere (only the
//! engine differs), so with [`Options::derive_curb_idling`] a world without `none` runs at the
//! curb gets them derived from the same scenario's park-anywhere runs, every hour stood booked
//! at [`IdleMode::CURB_IDLE_CO2_G_PER_S`]. Runs under the top folder [`Options::check`] are held
//! apart and compared with those derived runs seed by seed: the check that the derivation is
//! what the bridge books.
use crate::duties;
use crate::error::{ReportError, Result};
use crate::eval_dir::{name, subdirs};
use crate::stats::Paired;
use star_closed_loop::metrics::Metrics;
use star_domain::IdleMode;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// Where a run was made: its scenario and what its idle vehicles did.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct World {
    pub scenario: String,
    /// Index into [`IdleMode::ALL`], so worlds sort in the idle modes' own order.
    idle_index: usize,
    pub fleet: usize,
}

impl World {
    pub fn new(scenario: &str, idle: IdleMode, fleet: usize) -> Self {
        Self {
            scenario: scenario.to_owned(),
            idle_index: IdleMode::ALL.iter().position(|m| *m == idle).unwrap_or(0),
            fleet,
        }
    }

    pub fn idle(&self) -> IdleMode {
        IdleMode::ALL[self.idle_index]
    }

    /// `IDLE, SCENARIO, fleet F`.
    pub fn label(&self) -> String {
        format!("{}, {}, fleet {}", self.idle(), self.scenario, self.fleet)
    }
}

/// One run as the tables use it.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldRun {
    pub metrics: Metrics,
    pub wall_s_per_hour: f64,
    pub sumo_share: f64,
    /// Derived from a park-anywhere run rather than run (it cost nothing of its own).
    pub derived: bool,
}

/// Runs by world, policy and seed.
pub type ByWorld = BTreeMap<World, BTreeMap<String, BTreeMap<u64, WorldRun>>>;

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Worlds {
    pub runs: ByWorld,
    /// The check folder's runs by world and seed (policy `none` only).
    pub check: BTreeMap<World, BTreeMap<u64, Metrics>>,
}

#[derive(Debug, Clone, Default)]
pub struct Options {
    pub derive_curb_idling: bool,
    /// A top folder of the root whose runs are the check of the derivation, not table rows.
    pub check: Option<String>,
}

/// The part of a run's metrics.json this report reads.
#[derive(serde::Deserialize)]
struct Record {
    seed: u64,
    scenario: String,
    #[serde(default)]
    idle_mode: IdleMode,
    begin_s: f64,
    end_s: f64,
    timing: Timing,
    metrics: Metrics,
}

#[derive(serde::Deserialize)]
struct Timing {
    total_s: f64,
    sumo_step_s: f64,
}

fn read_record(path: &Path) -> Result<Record> {
    let text = std::fs::read_to_string(path).map_err(ReportError::read(path))?;
    serde_json::from_str(&text).map_err(|source| ReportError::NotMetrics {
        path: path.to_owned(),
        source,
    })
}

/// Every finished run under `root` (`ROOT/EVAL/fleet-F/POLICY/seed-S/metrics.json`).
pub fn read(root: &Path, options: &Options) -> Result<Worlds> {
    let mut worlds = Worlds::default();
    for top in subdirs(root)? {
        let is_check = options.check.as_deref() == Some(name(&top).as_str());
        for fleet_dir in subdirs(&top)?.into_iter().filter(|d| name(d).starts_with("fleet-")) {
            for policy_dir in subdirs(&fleet_dir)? {
                let policy = name(&policy_dir);
                for seed_dir in subdirs(&policy_dir)?.into_iter().filter(|d| name(d).starts_with("seed-")) {
                    let file = seed_dir.join("metrics.json");
                    if !file.exists() {
                        continue; // still running
                    }
                    let r = read_record(&file)?;
                    let world = World::new(&r.scenario, r.idle_mode, r.metrics.fleet_size);
                    if is_check {
                        if policy == "none" {
                            worlds.check.entry(world).or_default().insert(r.seed, r.metrics);
                        }
                        continue;
                    }
                    let hours = (r.end_s - r.begin_s) / 3600.0;
                    let run = WorldRun {
                        wall_s_per_hour: r.timing.total_s / hours,
                        sumo_share: r.timing.sumo_step_s / r.timing.total_s,
                        metrics: r.metrics,
                        derived: false,
                    };
                    worlds
                        .runs
                        .entry(world)
                        .or_default()
                        .entry(policy.clone())
                        .or_default()
                        .insert(r.seed, run);
                }
            }
        }
    }
    if worlds.runs.is_empty() {
        return Err(ReportError::Nothing(format!(
            "{}: no EVAL/fleet-F/POLICY/seed-S/metrics.json under it (an experiment's folder of `star eval` outputs?)",
            root.display()
        )));
    }
    if options.derive_curb_idling {
        derive_curb_idling(&mut worlds.runs);
    }
    Ok(worlds)
}

/// Adds `none` at the curb, derived from park-anywhere, to every world that lacks it.
fn derive_curb_idling(runs: &mut ByWorld) {
    let derived: Vec<(World, BTreeMap<u64, WorldRun>)> = runs
        .iter()
        .filter(|(w, _)| w.idle() == IdleMode::ParkAnywhere)
        .filter_map(|(w, policies)| {
            let curb = World::new(&w.scenario, IdleMode::CurbIdling, w.fleet);
            if runs.get(&curb).is_some_and(|p| p.contains_key("none")) {
                return None;
            }
            let none = policies.get("none")?;
            let seeds = none
                .iter()
                .map(|(s, r)| {
                    let run = WorldRun {
                        metrics: at_the_curb(&r.metrics),
                        derived: true,
                        ..r.clone()
                    };
                    (*s, run)
                })
                .collect();
            Some((curb, seeds))
        })
        .collect();
    for (world, seeds) in derived {
        runs.entry(world).or_default().insert("none".to_owned(), seeds);
    }
}

/// `m` (a park-anywhere run) with every hour its fleet stood booked at the curb-idling rate.
pub fn at_the_curb(m: &Metrics) -> Metrics {
    let standing_s = m.operator.idle_standing_h_per_vehicle * m.fleet_size as f64 * 3600.0;
    let extra_kg = IdleMode::CURB_IDLE_CO2_G_PER_S * standing_s / 1000.0;
    let old = m.fleet_co2_kg;
    let new = old + extra_kg;
    let mut c = m.clone();
    c.fleet_co2_kg = new;
    c.co2_per_passenger_kg = (m.requests_served > 0).then(|| new / m.requests_served as f64);
    c.operator.system_co2_per_request_kg = m
        .operator
        .system_co2_per_request_kg
        .map(|s| s + extra_kg / m.requests_received.max(1) as f64);
    if old > 0.0 {
        c.operator.co2_per_passenger_km_kg = m.operator.co2_per_passenger_km_kg.map(|k| k * new / old);
        let h = &mut c.mechanics;
        h.occupied_co2_share *= old / new;
        h.to_pickup_co2_share *= old / new;
        h.rebalancing_co2_share *= old / new;
        h.idle_co2_share = (m.mechanics.idle_co2_share * old + extra_kg) / new;
    }
    c
}

/// The columns of the level and paired tables: title, decimals, value.
type Column = (&'static str, usize, fn(&Metrics) -> Option<f64>);
const COLUMNS: [Column; 7] = [
    ("CO2 / passenger (kg)", 3, |m| m.co2_per_passenger_kg),
    ("system CO2 / request (kg)", 3, |m| m.operator.system_co2_per_request_kg),
    ("CO2 / passenger-km (kg)", 4, |m| m.operator.co2_per_passenger_km_kg),
    ("service rate", 3, |m| m.service_rate),
    ("moves / vehicle", 2, |m| Some(m.mechanics.rebalancing_moves_per_vehicle)),
    ("idle km / vehicle", 1, |m| Some(m.operator.idle_km_per_vehicle)),
    ("standing h / vehicle", 2, |m| Some(m.operator.idle_standing_h_per_vehicle)),
];

/// `m ± h` (the 95 % half-width), the mean alone for one value, `–` for none.
fn level(values: &[f64], digits: usize) -> String {
    match Paired::of_values(values) {
        None => "–".to_owned(),
        Some(p) if p.n < 2 => format!("{:.digits$}", p.mean),
        Some(p) => format!("{:.digits$} ± {:.digits$}", p.mean, (p.high - p.low) / 2.0),
    }
}

fn header(out: &mut String, first: &str, titles: &[&str]) {
    let _ = writeln!(out, "| {first} | {} |", titles.join(" | "));
    let _ = writeln!(out, "|{}", "---|".repeat(first.matches('|').count() + 1 + titles.len()));
}

/// The tables as Markdown.
pub fn markdown(w: &Worlds) -> String {
    let titles: Vec<&str> = COLUMNS.iter().map(|c| c.0).collect();
    let mut out = String::from("Means ± 95 % CI half-width over seeds (n = seeds); world = idle mode, scenario, fleet.\n\n");
    header(&mut out, "world | policy | n", &titles);
    for (world, policies) in &w.runs {
        for (policy, seeds) in policies {
            let cells: Vec<String> = COLUMNS
                .iter()
                .map(|(_, d, f)| level(&seeds.values().filter_map(|r| f(&r.metrics)).collect::<Vec<_>>(), *d))
                .collect();
            let derived = if seeds.values().any(|r| r.derived) { " (derived)" } else { "" };
            let _ = writeln!(out, "| {} | {policy}{derived} | {} | {} |", world.label(), seeds.len(), cells.join(" | "));
        }
    }
    out.push_str("\n## − none, paired by seed\n\n");
    header(&mut out, "world | policy | n", &titles);
    for (world, policies) in &w.runs {
        let Some(base) = policies.get("none") else { continue };
        for (policy, seeds) in policies.iter().filter(|(p, _)| p.as_str() != "none") {
            let common: Vec<(&WorldRun, &WorldRun)> =
                seeds.iter().filter_map(|(s, r)| Some((r, base.get(s)?))).collect();
            let cells: Vec<String> = COLUMNS
                .iter()
                .map(|(_, d, f)| {
                    let diffs: Vec<f64> = common
                        .iter()
                        .filter_map(|(r, b)| Some(f(&r.metrics)? - f(&b.metrics)?))
                        .collect();
                    Paired::of_values(&diffs).map_or("–".to_owned(), |p| p.signed_text(*d, true))
                })
                .collect();
            let _ = writeln!(out, "| {} | {policy} | {} | {} |", world.label(), common.len(), cells.join(" | "));
        }
    }
    out.push_str("\n## CO2 per served passenger by duty (kg)\n\n");
    header(&mut out, "world | policy", &duties::COLUMNS[..4]);
    for (world, policies) in &w.runs {
        for (policy, seeds) in policies {
            let parts: Vec<[f64; 6]> = seeds.values().filter_map(|r| duties::parts(&r.metrics)).collect();
            let cells: Vec<String> = (0..4)
                .map(|c| level(&parts.iter().map(|p| p[c]).collect::<Vec<_>>(), 3))
                .collect();
            let _ = writeln!(out, "| {} | {policy} | {} |", world.label(), cells.join(" | "));
        }
    }
    out.push_str("\n## Cost: wall time per simulated hour\n\n");
    header(&mut out, "world | policy | runs", &["s per simulated hour (range)", "SUMO stepping share"]);
    for (world, policies) in &w.runs {
        for (policy, seeds) in policies {
            if seeds.values().any(|r| r.derived) {
                continue; // derived runs cost nothing of their own
            }
            let walls: Vec<f64> = seeds.values().map(|r| r.wall_s_per_hour).collect();
            let n = walls.len() as f64;
            let (lo, hi) = walls.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(*v), h.max(*v)));
            let share = seeds.values().map(|r| r.sumo_share).sum::<f64>() / n;
            let _ = writeln!(
                out,
                "| {} | {policy} | {} | {:.0} ({lo:.0}–{hi:.0}) | {:.0} % |",
                world.label(),
                walls.len(),
                walls.iter().sum::<f64>() / n,
                100.0 * share
            );
        }
    }
    for (world, policies) in w.runs.iter().filter(|(w, _)| w.idle() == IdleMode::Parking) {
        let _ = write!(out, "\n## {}: how the fleet used its legal places (`metrics.parking`)\n\n", world.label());
        header(
            &mut out,
            "policy | runs",
            &["spaces", "most spaces held at once", "fullest place (share)", "searches with no free place in reach (mean)"],
        );
        for (policy, seeds) in policies {
            let uses: Vec<_> = seeds.values().filter_map(|r| r.metrics.mechanics.parking.as_ref()).collect();
            let Some(first) = uses.first() else { continue };
            let _ = writeln!(
                out,
                "| {policy} | {} | {} | {} | {:.2} | {:.1} |",
                uses.len(),
                first.spaces,
                uses.iter().map(|u| u.peak_spaces_held).max().unwrap_or(0),
                uses.iter().map(|u| u.peak_place_fill).fold(0.0, f64::max),
                uses.iter().map(|u| u.searches_without_space as f64).sum::<f64>() / uses.len() as f64
            );
        }
    }
    for (world, seeds) in &w.check {
        let derived = w.runs.get(world).and_then(|p| p.get("none")).filter(|s| s.values().any(|r| r.derived));
        let _ = write!(
            out,
            "\n## Check ({}): `none` run by the bridge against its park-anywhere run with the standing hours booked\n\n",
            world.label()
        );
        header(&mut out, "seed", &["fleet CO2 booked by the bridge (kg)", "park-anywhere + standing (kg)", "service (bridge / derived)"]);
        for (seed, m) in seeds {
            match derived.and_then(|d| d.get(seed)) {
                Some(d) => {
                    let _ = writeln!(
                        out,
                        "| {seed} | {:.3} | {:.3} | {:.4} / {:.4} |",
                        m.fleet_co2_kg,
                        d.metrics.fleet_co2_kg,
                        m.service_rate.unwrap_or(f64::NAN),
                        d.metrics.service_rate.unwrap_or(f64::NAN)
                    );
                }
                None => {
                    let _ = writeln!(out, "| {seed} | {:.3} | – | – |", m.fleet_co2_kg);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::tests::run_at;

    fn write_run(root: &Path, eval: &str, policy: &str, seed: u64, scenario: &str, idle: IdleMode, m: &Metrics) {
        let dir = root.join(eval).join(format!("fleet-{}", m.fleet_size)).join(policy).join(format!("seed-{seed}"));
        std::fs::create_dir_all(&dir).unwrap();
        let record = serde_json::json!({
            "seed": seed, "scenario": scenario, "idle_mode": idle, "begin_s": 0.0, "end_s": 7200.0,
            "timing": { "total_s": 100.0, "sumo_step_s": 80.0 }, "metrics": m,
        });
        std::fs::write(dir.join("metrics.json"), record.to_string()).unwrap();
    }

    fn standing(co2: f64, hours: f64) -> Metrics {
        let mut m = run_at(co2);
        m.operator.idle_standing_h_per_vehicle = hours;
        m.operator.system_co2_per_request_kg = Some(co2);
        m.mechanics.occupied_co2_share = 0.8;
        m.mechanics.idle_co2_share = 0.2;
        m
    }

    #[test]
    fn runs_are_placed_by_the_world_they_record_and_paired_only_within_it() {
        let root = tempfile::tempdir().unwrap();
        for seed in [1, 2] {
            write_run(root.path(), "a", "none", seed, "city", IdleMode::Cruise, &run_at(1.0 + seed as f64));
            write_run(root.path(), "a", "star", seed, "city", IdleMode::Cruise, &run_at(0.9 + seed as f64));
            // The folder's name does not decide the world: what the runs record does.
            write_run(root.path(), "cruise", "none", seed, "city", IdleMode::Parking, &run_at(5.0));
        }
        write_run(root.path(), "cruise", "star", 1, "city", IdleMode::Parking, &run_at(6.0));
        let w = read(root.path(), &Options::default()).unwrap();
        assert_eq!(w.runs.len(), 2);
        let cruise = &w.runs[&World::new("city", IdleMode::Cruise, 2)];
        assert_eq!(cruise["none"].len(), 2);
        let text = markdown(&w);
        // star − none in cruise: −0.1 on both seeds, an interval of zero width that excludes 0.
        assert!(text.contains("| cruise, city, fleet 2 | star | 2 | -0.100 [-0.100, -0.100]*"), "{text}");
        // In parking, star has one seed paired with none: the mean alone, no interval.
        assert!(text.contains("| parking, city, fleet 2 | star | 1 | +1.000 |"), "{text}");
        // The wall time per simulated hour: 100 s over 2 h.
        assert!(text.contains("| cruise, city, fleet 2 | none | 2 | 50 (50–50) | 80 % |"), "{text}");
    }

    #[test]
    fn curb_idling_is_derived_by_booking_the_standing_hours_and_checked_against_the_bridge() {
        let m = standing(1.0, 0.5);
        let c = at_the_curb(&m);
        // 2 vehicles × 0.5 h × 3600 s at 0.679 g/s = 1.222 kg on top of 5 kg.
        let extra = IdleMode::CURB_IDLE_CO2_G_PER_S * 3600.0 / 1000.0;
        assert!((c.fleet_co2_kg - (5.0 + extra)).abs() < 1e-9);
        assert!((c.co2_per_passenger_kg.unwrap() - (5.0 + extra) / 5.0).abs() < 1e-9);
        assert!((c.operator.system_co2_per_request_kg.unwrap() - (1.0 + extra / 10.0)).abs() < 1e-9);
        let shares = c.mechanics.occupied_co2_share + c.mechanics.idle_co2_share;
        assert!((shares - 1.0).abs() < 1e-9, "shares still add up: {shares}");
        assert_eq!(c.service_rate, m.service_rate);

        let root = tempfile::tempdir().unwrap();
        write_run(root.path(), "light", "none", 1, "city", IdleMode::ParkAnywhere, &m);
        write_run(root.path(), "curb", "star", 1, "city", IdleMode::CurbIdling, &run_at(1.5));
        write_run(root.path(), "check", "none", 1, "city", IdleMode::CurbIdling, &c);
        let options = Options { derive_curb_idling: true, check: Some("check".into()) };
        let w = read(root.path(), &options).unwrap();
        let curb = &w.runs[&World::new("city", IdleMode::CurbIdling, 2)];
        assert!(curb["none"][&1].derived, "the check run is not a table row");
        let text = markdown(&w);
        assert!(text.contains("| curb-idling, city, fleet 2 | none (derived) | 1 |"), "{text}");
        let check_row = format!("| 1 | {:.3} | {:.3} | 0.5000 / 0.5000 |", c.fleet_co2_kg, c.fleet_co2_kg);
        assert!(text.contains(&check_row), "{text}");
        // Derived runs have no wall time of their own.
        assert!(!text.contains("| curb-idling, city, fleet 2 | none | 1 | 50"), "{text}");
        // Without the option nothing is derived.
        let plain = read(root.path(), &Options { derive_curb_idling: false, ..options }).unwrap();
        assert!(!plain.runs[&World::new("city", IdleMode::CurbIdling, 2)].contains_key("none"));
    }

    #[test]
    fn a_folder_without_runs_and_a_broken_metrics_file_are_errors_that_name_the_path() {
        let root = tempfile::tempdir().unwrap();
        let err = read(root.path(), &Options::default()).unwrap_err().to_string();
        assert!(err.contains("no EVAL/fleet-F/POLICY/seed-S/metrics.json"), "{err}");
        let dir = root.path().join("x/fleet-2/none/seed-1");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("metrics.json"), "{").unwrap();
        let err = read(root.path(), &Options::default()).unwrap_err().to_string();
        assert!(err.contains("seed-1/metrics.json: not a run's metrics.json"), "{err}");
    }
}
