use anyhow::Context as _;
use star_roadnet::{Regions, RoadNetwork, VehicleClass};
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
    /// scenario until the median planned/actual time to pickup is within 3 % of 1.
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
    const TOLERANCE: f64 = 0.03;
    let out = args.sim.out.clone();
    let mut runs: Vec<CalibrationRun> = Vec::new();
    let mut scale = 1.0;
    for i in 0..args.max_runs.max(2) {
        anyhow::ensure!(!args.sim.bare, "calibration needs the bridge, not --bare");
        let spec = star_sumo_bridge::SimulationSpec {
            policy: "none".into(),
            signal_delay_scale: Some(scale),
            out: out.join(format!("scale-{scale:.3}")),
            ..args.sim.spec()
        };
        let report = crate::sim::simulate(spec, None, None)?;
        let m = &report.metrics.mechanics;
        let median = m
            .planned_over_actual_pickup_median
            .context("no pickup to calibrate on (more fleet, demand or a longer window)")?;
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
        .context("no calibration run")?;
    let json = serde_json::json!({
        "signal_delay_scale": best.signal_delay_scale,
        "planned_over_actual_pickup_median": best.planned_over_actual_pickup_median,
        "planned_over_actual_pickup_p90": best.planned_over_actual_pickup_p90,
        "runs": runs,
    });
    let text = serde_json::to_string_pretty(&json)? + "\n";
    std::fs::write(out.join("calibration.json"), &text)
        .with_context(|| format!("cannot write {}", out.join("calibration.json").display()))?;
    if let Some(name) = &args.sim.scenario {
        let file = star_sumo_bridge::catalog::calibration_file(
            &star_sumo_bridge::catalog::CatalogPaths::from_env(),
            name,
        );
        if let Some(dir) = file.parent() {
            std::fs::create_dir_all(dir)?;
        }
        std::fs::write(&file, &text).with_context(|| format!("cannot write {}", file.display()))?;
        println!("{name}: runs now plan with this scale ({})", file.display());
    }
    println!(
        "signal delay scale {:.3}: planned/actual pickup median {:.3} (written to {})",
        best.signal_delay_scale,
        best.planned_over_actual_pickup_median,
        out.join("calibration.json").display()
    );
    Ok(())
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
