use anyhow::Context as _;
use star_roadnet::Regions;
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
}

pub fn run(args: SimArgs) -> anyhow::Result<()> {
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
    println!(
        "the closed simulation loop (dispatching, rebalancing, metrics) is not built yet; this run built and checked the scenario only"
    );
    Ok(())
}
