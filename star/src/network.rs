//! `star network`: a network's summary and partition, and `network calibrate`, the flags of
//! [`star_sumo_bridge::calibration`].
use anyhow::Context as _;
use star_roadnet::{Regions, RoadNetwork, VehicleClass};
use star_sumo_bridge::SimulationSpec;
use star_sumo_bridge::calibration;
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

/// The planner's bias is monotone in the scale (more expected waiting, longer plans), so a
/// secant search from 1 and 0.5 converges in a few runs.
fn calibrate(args: CalibrateArgs) -> anyhow::Result<()> {
    anyhow::ensure!(!args.sim.bare, "calibration needs the bridge, not --bare");
    let spec = args.sim.spec();
    let (calibration, cached) = calibration::calibrate(&spec, args.max_runs, &simulate)?;
    if let Some(file) = cached {
        println!(
            "runs on this network now plan with this scale ({})",
            file.display()
        );
    }
    println!(
        "signal delay scale {:.3}: planned/actual pickup median {:.3} (written to {})",
        calibration.best.signal_delay_scale,
        calibration.best.planned_over_actual_pickup_median,
        spec.out.join("calibration.json").display()
    );
    Ok(())
}

/// A calibration's runs as `star sim` runs them (its summary and plots).
fn simulate(spec: SimulationSpec) -> anyhow::Result<star_closed_loop::RunReport> {
    crate::sim::simulate(spec, None, None)
}

/// [`calibration::calibrate_on_first_use`] with `star sim`'s runs.
pub fn calibrate_on_first_use(spec: &SimulationSpec) -> anyhow::Result<()> {
    calibration::calibrate_on_first_use(spec, &simulate)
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
