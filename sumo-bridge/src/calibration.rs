//! The planner's signal-wait scale fitted to what SUMO does: short `none` runs of a scenario
//! until the median planned/actual time to pickup is within 3 % of 1 (`star network
//! calibrate`), and the same fit on a user's network the first time a run plans on it. The
//! result is cached for the named scenario or, for a network given by path, by its
//! fingerprint ([`catalog::calibration_file`], [`catalog::network_calibration_file`]), and
//! every later run and dispatcher on it plans with it.
use crate::catalog::{self, CatalogPaths};
use crate::closed_loop::RunReport;
use crate::{ScenarioSource, SimulationSpec};
use anyhow::Context as _;
use star_roadnet::RoadNetwork;
use std::path::{Path, PathBuf};

/// How a calibration simulates one of its runs (the caller's own: `star` adds its printed
/// summary and plots to the library call).
pub type Simulate<'a> = dyn Fn(SimulationSpec) -> anyhow::Result<RunReport> + 'a;

/// One calibration run: the signal-wait scale and the planner's bias it gave.
#[derive(Debug, Clone, serde::Serialize)]
pub struct CalibrationRun {
    pub signal_delay_scale: f64,
    pub planned_over_actual_pickup_median: f64,
    pub planned_over_actual_pickup_p90: Option<f64>,
    pub service_rate: Option<f64>,
}

/// Fits `spec`'s scale (at most `max_runs` simulations into OUT/scale-S), writes
/// OUT/calibration.json and the scenario's or network's cached calibration (none for the
/// built-in grid); returns the fit and the cache file written.
pub fn calibrate(
    spec: &SimulationSpec,
    max_runs: usize,
    simulate: &Simulate<'_>,
) -> anyhow::Result<(Calibration, Option<PathBuf>)> {
    anyhow::ensure!(
        spec.bare_dispatch.is_none(),
        "calibration needs the bridge, not --bare"
    );
    let calibration = fit_signal_delay_scale(spec, max_runs, simulate)?
        .context("no pickup to calibrate on (more fleet, demand or a longer window)")?;
    let text = calibration.json()?;
    write_calibration(&spec.out.join("calibration.json"), &text)?;
    let paths = CatalogPaths::from_env();
    let cached = match &spec.scenario {
        ScenarioSource::Named { name, .. } => Some(catalog::calibration_file(&paths, name)),
        ScenarioSource::Files { net, .. } => Some(catalog::network_calibration_file(
            &paths,
            &RoadNetwork::load(net)?.timing_fingerprint(),
        )),
        ScenarioSource::Grid { .. } => None,
    };
    if let Some(file) = &cached {
        write_calibration(file, &text)?;
    }
    Ok((calibration, cached))
}

/// A user's network (`--net`) planned for the first time: fits its signal-wait scale on the
/// first hour or hours of `spec`'s window ([`calibration_end_s`]) and caches it by the network's fingerprint, so that this
/// run, the next ones and a `star dispatcher --net` on it plan as the named scenarios do.
/// A window with nothing to calibrate on (no pickup) leaves the network uncalibrated, with
/// a warning, rather than failing the run.
pub fn calibrate_on_first_use(
    spec: &SimulationSpec,
    simulate: &Simulate<'_>,
) -> anyhow::Result<()> {
    let ScenarioSource::Files { net, requests } = &spec.scenario else {
        return Ok(());
    };
    if spec.signal_delay_scale.is_some() || spec.bare_dispatch.is_some() {
        return Ok(());
    }
    spec.validate()?;
    let paths = CatalogPaths::from_env();
    let fingerprint = RoadNetwork::load(net)?.timing_fingerprint();
    if catalog::network_signal_delay_scale(&paths, &fingerprint)?.is_some() {
        return Ok(());
    }
    let file = catalog::network_calibration_file(&paths, &fingerprint);
    let dir = file
        .parent()
        .context("the calibration file has no folder")?;
    let end_s = calibration_end_s(spec, requests)?;
    println!(
        "{}: the planner is not calibrated for this network yet; fitting its signal waits to SUMO on the first {:.0} min of the window (once: cached in {}; redo with `star network calibrate`)",
        net.display(),
        (end_s - spec.begin_s) / 60.0,
        file.display()
    );
    let window = SimulationSpec {
        end_s,
        services: Default::default(),
        database_url: None,
        redis_url: None,
        explain: false,
        out: dir.join("runs"),
        ..spec.clone()
    };
    match fit_signal_delay_scale(&window, CALIBRATION_RUNS_ON_FIRST_USE, simulate)? {
        Some(calibration) => {
            write_calibration(&file, &calibration.json()?)?;
            println!(
                "{}: planning with signal delay scale {:.3} (planned/actual pickup median {:.3})\n",
                net.display(),
                calibration.best.signal_delay_scale,
                calibration.best.planned_over_actual_pickup_median
            );
        }
        None => println!(
            "warning: cannot calibrate {}: no pickup in the calibration window; planning with the static signal waits (scale 1)",
            net.display()
        ),
    }
    Ok(())
}

/// A first-use calibration simulates the window's first hour, and more hours (up to
/// [`CALIBRATION_MAX_WINDOW_S`] and the window's end) until it holds
/// [`CALIBRATION_MIN_REQUESTS`]: the median planned/actual pickup of a few dozen pickups
/// varies by ±0.1 from run to run, more than the 3 % the search aims at.
const CALIBRATION_WINDOW_S: f64 = 3_600.0;
const CALIBRATION_MAX_WINDOW_S: f64 = 3.0 * 3_600.0;
const CALIBRATION_MIN_REQUESTS: usize = 150;

/// Where a first-use calibration of `spec`'s window ends (see [`CALIBRATION_WINDOW_S`]).
fn calibration_end_s(spec: &SimulationSpec, requests: &Path) -> anyhow::Result<f64> {
    let longest = spec.end_s.min(spec.begin_s + CALIBRATION_MAX_WINDOW_S);
    let mut end = spec.end_s.min(spec.begin_s + CALIBRATION_WINDOW_S);
    while end < longest {
        let held = crate::load_person_requests(requests, Some((spec.begin_s, end)))?;
        if held.len() >= CALIBRATION_MIN_REQUESTS {
            break;
        }
        end = longest.min(end + CALIBRATION_WINDOW_S);
    }
    Ok(end)
}
/// Simulations a first-use calibration runs at most.
const CALIBRATION_RUNS_ON_FIRST_USE: usize = 5;

/// The runs of a calibration and the one closest to an unbiased planner.
#[derive(Debug)]
pub struct Calibration {
    pub runs: Vec<CalibrationRun>,
    pub best: CalibrationRun,
}

impl Calibration {
    /// calibration.json: the best run's scale and bias, and every run.
    pub fn json(&self) -> anyhow::Result<String> {
        let json = serde_json::json!({
            "signal_delay_scale": self.best.signal_delay_scale,
            "planned_over_actual_pickup_median": self.best.planned_over_actual_pickup_median,
            "planned_over_actual_pickup_p90": self.best.planned_over_actual_pickup_p90,
            "runs": self.runs,
        });
        Ok(serde_json::to_string_pretty(&json)? + "\n")
    }
}

fn write_calibration(file: &Path, text: &str) -> anyhow::Result<()> {
    star_runtime::write_by_rename(file, |partial| {
        std::fs::write(partial, text).with_context(|| format!("cannot write {}", partial.display()))
    })
}

/// Short `none` runs of `spec` (into OUT/scale-S) until the median planned/actual time to
/// pickup is within 3 % of 1, at most `max_runs` (at least 2). None: the runs picked nobody
/// up, so there is nothing to calibrate on.
pub fn fit_signal_delay_scale(
    spec: &SimulationSpec,
    max_runs: usize,
    simulate: &Simulate<'_>,
) -> anyhow::Result<Option<Calibration>> {
    secant_search(max_runs, |i, scale| {
        let run = SimulationSpec {
            policy: star_domain::PolicyChoice::NONE,
            signal_delay_scale: Some(scale),
            out: spec.out.join(format!("scale-{scale:.3}")),
            ..spec.clone()
        };
        let report = simulate(run)?;
        let m = &report.metrics.mechanics;
        let Some(median) = m.planned_over_actual_pickup_median else {
            return Ok(None);
        };
        println!(
            "calibration run {}: scale {scale:.3} → planned/actual median {median:.3}",
            i + 1
        );
        Ok(Some(CalibrationRun {
            signal_delay_scale: scale,
            planned_over_actual_pickup_median: median,
            planned_over_actual_pickup_p90: m.planned_over_actual_pickup_p90,
            service_rate: report.metrics.service_rate,
        }))
    })
}

/// The search of [`fit_signal_delay_scale`] over `measure(run index, scale)` (None: no pickup,
/// nothing to calibrate on): scale 1, then 0.5 or 1.5 by the first bias's side, then secant
/// steps (clamped to [0, 3]) until the median is within 3 % of 1 or `max_runs` (at least 2)
/// ran; the run closest to 1 is the best.
fn secant_search(
    max_runs: usize,
    mut measure: impl FnMut(usize, f64) -> anyhow::Result<Option<CalibrationRun>>,
) -> anyhow::Result<Option<Calibration>> {
    const TOLERANCE: f64 = 0.03;
    let mut runs: Vec<CalibrationRun> = Vec::new();
    let mut scale = 1.0;
    for i in 0..max_runs.max(2) {
        let Some(run) = measure(i, scale)? else {
            return Ok(None);
        };
        let median = run.planned_over_actual_pickup_median;
        runs.push(run);
        if (median - 1.0).abs() <= TOLERANCE {
            break;
        }
        scale = match runs.as_slice() {
            [.., a, b]
                if (b.planned_over_actual_pickup_median - a.planned_over_actual_pickup_median)
                    .abs()
                    > 1e-6 =>
            {
                let slope = (b.planned_over_actual_pickup_median
                    - a.planned_over_actual_pickup_median)
                    / (b.signal_delay_scale - a.signal_delay_scale);
                (b.signal_delay_scale + (1.0 - b.planned_over_actual_pickup_median) / slope)
                    .clamp(0.0, 3.0)
            }
            [only] => {
                if only.planned_over_actual_pickup_median > 1.0 {
                    0.5
                } else {
                    1.5
                }
            }
            _ => break,
        };
    }
    let best = runs
        .iter()
        .min_by(|a, b| {
            (a.planned_over_actual_pickup_median - 1.0)
                .abs()
                .total_cmp(&(b.planned_over_actual_pickup_median - 1.0).abs())
        })
        .cloned();
    Ok(best.map(|best| Calibration { runs, best }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A planner whose median planned/actual pickup is `bias(scale)`.
    fn planner(
        bias: impl Fn(f64) -> f64,
    ) -> impl FnMut(usize, f64) -> anyhow::Result<Option<CalibrationRun>> {
        move |_, scale| {
            Ok(Some(CalibrationRun {
                signal_delay_scale: scale,
                planned_over_actual_pickup_median: bias(scale),
                planned_over_actual_pickup_p90: None,
                service_rate: None,
            }))
        }
    }

    #[test]
    fn the_search_stops_within_three_percent_of_an_unbiased_planner() {
        // Bias 0.6 + 0.5·scale: unbiased at 0.8. From 1 (1.1, too long) to 0.5 (0.85), then
        // the secant lands on 0.8 exactly.
        let fit = secant_search(5, planner(|s| 0.6 + 0.5 * s))
            .unwrap()
            .unwrap();
        let scales: Vec<f64> = fit.runs.iter().map(|r| r.signal_delay_scale).collect();
        assert_eq!(scales.len(), 3);
        assert_eq!(&scales[..2], &[1.0, 0.5]);
        assert!((fit.best.signal_delay_scale - 0.8).abs() < 1e-9);
        assert!((fit.best.planned_over_actual_pickup_median - 1.0).abs() <= 0.03);
    }

    #[test]
    fn a_planner_too_short_goes_up_and_the_scale_stays_within_bounds() {
        // Bias 0.2 + 0.1·scale never reaches 1 below the cap: 1, 1.5, then clamped to 3.
        let fit = secant_search(3, planner(|s| 0.2 + 0.1 * s))
            .unwrap()
            .unwrap();
        let scales: Vec<f64> = fit.runs.iter().map(|r| r.signal_delay_scale).collect();
        assert_eq!(scales, [1.0, 1.5, 3.0]);
        assert_eq!(fit.best.signal_delay_scale, 3.0);
    }

    #[test]
    fn no_pickup_is_nothing_to_calibrate_on_and_a_flat_bias_stops_the_search() {
        assert!(secant_search(5, |_, _| Ok(None)).unwrap().is_none());
        // The same bias at two scales gives no slope: the search stops with the better run.
        let fit = secant_search(5, planner(|_| 1.2)).unwrap().unwrap();
        assert_eq!(fit.runs.len(), 2);
        assert_eq!(fit.best.signal_delay_scale, 1.0);
    }
}
