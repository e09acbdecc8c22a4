use anyhow::Context as _;
use star_roadnet::{Regions, RoadNetwork, VehicleClass};
use star_sumo_bridge::{ScenarioSource, SimulationSpec};
use std::path::PathBuf;
use std::time::Instant;

#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct NetworkCommand {
    #[command(subcommand)]
    pub action: Option<NetworkAction>,
    #[command(flatten)]
    pub show: NetworkArgs,
}

#[derive(Debug, clap::Subcommand)]
pub enum NetworkAction {
    /// Fit the planner's signal-wait scale to what SUMO does: short `none` runs of the
    /// scenario until the median planned/actual time to pickup is within 3 % of 1. The result
    /// is cached for the named scenario or, for `--net`, for that network (by fingerprint),
    /// and every later run and dispatcher on it plans with it.
    Calibrate(Box<CalibrateArgs>),
}

#[derive(Debug, clap::Args)]
pub struct CalibrateArgs {
    /// The scenario to calibrate on (any `star sim` option); --policy is forced to `none`.
    #[command(flatten)]
    pub sim: crate::sim::SimArgs,
    /// Simulations at most.
    #[arg(long, default_value_t = 5)]
    pub max_runs: usize,
}

#[derive(Debug, clap::Args)]
pub struct NetworkArgs {
    /// A SUMO `.net.xml` or `.net.xml.gz`.
    #[arg(required = true)]
    pub file: Option<PathBuf>,
    /// Vehicle class to route for.
    #[arg(long, default_value = "taxi")]
    pub vclass: String,
    /// Regions (K) for the k-means partition.
    #[arg(long, default_value_t = Regions::DEFAULT_COUNT)]
    pub regions: usize,
    /// Seed of the k-means partition.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print only what a learned checkpoint records of this network and partition (its
    /// `serves_on`: the network's fingerprint and the region centroids), as JSON.
    #[arg(long)]
    pub serves_on: bool,
}

pub fn run(command: NetworkCommand) -> anyhow::Result<()> {
    match command.action {
        Some(NetworkAction::Calibrate(args)) => calibrate(*args),
        None => show(command.show),
    }
}

/// One calibration run: the signal-wait scale and the planner's bias it gave.
#[derive(Debug, Clone, serde::Serialize)]
struct CalibrationRun {
    signal_delay_scale: f64,
    planned_over_actual_pickup_median: f64,
    planned_over_actual_pickup_p90: Option<f64>,
    service_rate: Option<f64>,
}

/// The planner's bias is monotone in the scale (more expected waiting, longer plans), so a
/// secant search from 1 and 0.5 converges in a few runs.
fn calibrate(args: CalibrateArgs) -> anyhow::Result<()> {
    anyhow::ensure!(!args.sim.bare, "calibration needs the bridge, not --bare");
    let spec = args.sim.spec();
    let calibration = fit_signal_delay_scale(&spec, args.max_runs)?
        .context("no pickup to calibrate on (more fleet, demand or a longer window)")?;
    let out = &spec.out;
    let text = calibration.json()?;
    write_calibration(&out.join("calibration.json"), &text)?;
    let paths = star_sumo_bridge::catalog::CatalogPaths::from_env();
    let cached = match &spec.scenario {
        ScenarioSource::Named { name, .. } => {
            Some(star_sumo_bridge::catalog::calibration_file(&paths, name))
        }
        ScenarioSource::Files { net, .. } => {
            Some(star_sumo_bridge::catalog::network_calibration_file(
                &paths,
                &RoadNetwork::load(net)?.fingerprint(),
            ))
        }
        ScenarioSource::Grid { .. } => None,
    };
    if let Some(file) = cached {
        write_calibration(&file, &text)?;
        println!(
            "runs on this network now plan with this scale ({})",
            file.display()
        );
    }
    println!(
        "signal delay scale {:.3}: planned/actual pickup median {:.3} (written to {})",
        calibration.best.signal_delay_scale,
        calibration.best.planned_over_actual_pickup_median,
        out.join("calibration.json").display()
    );
    Ok(())
}

/// A user's network (`--net`) planned for the first time: fits its signal-wait scale on the
/// first hour or hours of `spec`'s window ([`calibration_end_s`]) and caches it by the network's fingerprint, so that this
/// run, the next ones and a `star dispatcher --net` on it plan as the named scenarios do.
/// A window with nothing to calibrate on (no pickup) leaves the network uncalibrated, with
/// a warning, rather than failing the run.
pub fn calibrate_on_first_use(spec: &SimulationSpec) -> anyhow::Result<()> {
    let ScenarioSource::Files { net, requests } = &spec.scenario else {
        return Ok(());
    };
    if spec.signal_delay_scale.is_some() || spec.bare_dispatch.is_some() {
        return Ok(());
    }
    spec.validate()?;
    let paths = star_sumo_bridge::catalog::CatalogPaths::from_env();
    let fingerprint = RoadNetwork::load(net)?.fingerprint();
    if star_sumo_bridge::catalog::network_signal_delay_scale(&paths, &fingerprint)?.is_some() {
        return Ok(());
    }
    let file = star_sumo_bridge::catalog::network_calibration_file(&paths, &fingerprint);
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
    match fit_signal_delay_scale(&window, CALIBRATION_RUNS_ON_FIRST_USE)? {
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
fn calibration_end_s(spec: &SimulationSpec, requests: &std::path::Path) -> anyhow::Result<f64> {
    let longest = spec.end_s.min(spec.begin_s + CALIBRATION_MAX_WINDOW_S);
    let mut end = spec.end_s.min(spec.begin_s + CALIBRATION_WINDOW_S);
    while end < longest {
        let held = star_sumo_bridge::load_person_requests(requests, Some((spec.begin_s, end)))?;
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
struct Calibration {
    runs: Vec<CalibrationRun>,
    best: CalibrationRun,
}

impl Calibration {
    fn json(&self) -> anyhow::Result<String> {
        let json = serde_json::json!({
            "signal_delay_scale": self.best.signal_delay_scale,
            "planned_over_actual_pickup_median": self.best.planned_over_actual_pickup_median,
            "planned_over_actual_pickup_p90": self.best.planned_over_actual_pickup_p90,
            "runs": self.runs,
        });
        Ok(serde_json::to_string_pretty(&json)? + "\n")
    }
}

fn write_calibration(file: &std::path::Path, text: &str) -> anyhow::Result<()> {
    star_runtime::write_by_rename(file, |partial| {
        std::fs::write(partial, text).with_context(|| format!("cannot write {}", partial.display()))
    })
}

/// Short `none` runs of `spec` (into OUT/scale-S) until the median planned/actual time to
/// pickup is within 3 % of 1, at most `max_runs` (at least 2). None: the runs picked nobody
/// up, so there is nothing to calibrate on.
fn fit_signal_delay_scale(
    spec: &SimulationSpec,
    max_runs: usize,
) -> anyhow::Result<Option<Calibration>> {
    const TOLERANCE: f64 = 0.03;
    let mut runs: Vec<CalibrationRun> = Vec::new();
    let mut scale = 1.0;
    for i in 0..max_runs.max(2) {
        let run = SimulationSpec {
            policy: "none".into(),
            signal_delay_scale: Some(scale),
            out: spec.out.join(format!("scale-{scale:.3}")),
            ..spec.clone()
        };
        let report = crate::sim::simulate(run, None, None)?;
        let m = &report.metrics.mechanics;
        let Some(median) = m.planned_over_actual_pickup_median else {
            return Ok(None);
        };
        println!(
            "calibration run {}: scale {scale:.3} → planned/actual median {median:.3}",
            i + 1
        );
        runs.push(CalibrationRun {
            signal_delay_scale: scale,
            planned_over_actual_pickup_median: median,
            planned_over_actual_pickup_p90: m.planned_over_actual_pickup_p90,
            service_rate: report.metrics.service_rate,
        });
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

fn show(args: NetworkArgs) -> anyhow::Result<()> {
    let file = args.file.context("give a network file")?;
    let class = VehicleClass::parse(&args.vclass)
        .with_context(|| format!("--vclass: unknown SUMO vehicle class '{}'", args.vclass))?;
    let started = Instant::now();
    let net = RoadNetwork::load_for(&file, class)?;
    let regions = Regions::kmeans(&net, args.regions, args.seed)?;
    if args.serves_on {
        let centroids: Vec<[f64; 2]> = regions
            .iter()
            .map(|r| {
                let c = regions.centroid(r);
                [c.x, c.y]
            })
            .collect();
        let json = serde_json::json!({
            "network": net.fingerprint(),
            "region_centroids": centroids,
        });
        println!("{}", serde_json::to_string_pretty(&json)?);
        return Ok(());
    }
    println!(
        "{}: loaded in {:.2} s",
        file.display(),
        started.elapsed().as_secs_f64()
    );
    print_network(&net, &regions)
}

/// The summary `star network` and `star sim` print.
pub fn print_network(net: &RoadNetwork, partition: &Regions) -> anyhow::Result<()> {
    println!("network: {}", net.summary());
    println!(
        "fingerprints: network {}, regions {}",
        net.fingerprint(),
        partition.fingerprint(net)
    );
    if let Some(projection) = net.projection() {
        println!("projection: {}", projection.definition());
    }
    println!(
        "{:>6} {:>7} {:>9} {:>11}  rebalancing target",
        "region", "edges", "km", "centroid"
    );
    for r in partition.iter() {
        let members = partition.members(r);
        let km: f64 = members.iter().map(|e| net.edge(*e).length_m).sum::<f64>() / 1000.0;
        let c = partition.centroid(r);
        let location = match net.to_lon_lat(c) {
            Ok(ll) => format!("{:.5},{:.5}", ll.lon, ll.lat),
            Err(_) => format!("{:.0},{:.0}", c.x, c.y),
        };
        println!(
            "{:>6} {:>7} {:>9.2} {:>11}  {}",
            r.0,
            members.len(),
            km,
            location,
            net.edge(partition.representative_edge(r)).id
        );
    }
    Ok(())
}
