use anyhow::Context as _;
use star_roadnet::Regions;
use star_sumo_bridge::demand::{self, DemandSpec};
use star_sumo_bridge::{GridSpec, Scenario, SumoInstall};
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct SimArgs {
    /// A SUMO network to run on instead of the built-in grid.
    #[arg(long)]
    pub net: Option<PathBuf>,
    /// Output directory (scenario files, later metrics).
    #[arg(long, default_value = "out/sim")]
    pub out: PathBuf,
    /// Regions (K).
    #[arg(long, default_value_t = Regions::DEFAULT_COUNT)]
    pub regions: usize,
    /// Seed of everything random in the run.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Simulation start, seconds of the day (default 08:00).
    #[arg(long, default_value_t = 28_800.0)]
    pub begin: f64,
    /// Simulation end, seconds of the day (default 09:00: one simulated hour).
    #[arg(long, default_value_t = 32_400.0)]
    pub end: f64,
}

pub fn run(args: SimArgs) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.begin.is_finite() && args.end.is_finite() && 0.0 <= args.begin && args.begin < args.end,
        "--begin/--end: need 0 <= begin < end, got {} and {}",
        args.begin,
        args.end
    );
    let scenario = match &args.net {
        Some(net) => Scenario::from_network_file(net)?,
        None => {
            let sumo = SumoInstall::from_env()?;
            let dir = args.out.join("scenario");
            Scenario::default_grid(&sumo, &GridSpec::default(), &dir)
                .with_context(|| format!("failed to build the default scenario in {}", dir.display()))?
        }
    };
    println!("scenario: {} ({})", scenario.name, scenario.net_file.display());
    crate::network::print_network(&scenario.network, args.regions, args.seed)?;
    if args.net.is_none() {
        let spec = DemandSpec { seed: args.seed, ..DemandSpec::default() };
        let requests = demand::generate_requests(&scenario.network, &spec, args.begin, args.end);
        let background = demand::generate_background(&scenario.network, &spec, args.begin, args.end);
        let dir = args.out.join("scenario");
        demand::write_person_file(&dir.join("requests.person.xml"), &requests)?;
        demand::write_background_file(&dir.join("background.rou.xml"), &background)?;
        println!(
            "demand {:.0}-{:.0} s: {} ride requests ({} hot spots), {} background vehicles, written to {}",
            args.begin,
            args.end,
            requests.len(),
            spec.hot_spots,
            background.len(),
            dir.display()
        );
    }
    println!(
        "the closed simulation loop (dispatching, rebalancing, metrics) is not built yet; this run built and checked the scenario only"
    );
    Ok(())
}
