use anyhow::Context as _;
use star_dispatcher::{Dispatcher, DispatcherService, SERVICE_NAME, SolverConfig};
use star_runtime::{GrpcServer, ServerSettings, shutdown_signal};
use star_scenarios::{GridSpec, Scenario};
use star_sumo_bridge::{ScenarioManifest, SumoInstall};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

pub const DEFAULT_LISTEN: &str = "127.0.0.1:50051";

#[derive(Debug, clap::Args)]
pub struct DispatcherArgs {
    /// Address to serve gRPC on.
    #[arg(long, env = "STAR_DISPATCHER_LISTEN", default_value = DEFAULT_LISTEN)]
    pub listen: SocketAddr,
    /// SUMO network the fleet drives on; default: the built-in grid scenario.
    #[arg(long, env = "STAR_NET_FILE", conflicts_with = "scenario_from")]
    pub net: Option<PathBuf>,
    /// A scenario written by `star scenario materialize`: its network and the signal-wait
    /// scale its runs plan with.
    #[arg(
        long,
        env = "STAR_SCENARIO_FROM",
        conflicts_with = "signal_delay_scale"
    )]
    pub scenario_from: Option<PathBuf>,
    /// Where the built-in scenario is written when --net is not given.
    #[arg(long, default_value = "out/scenario")]
    pub scenario_dir: PathBuf,
    /// Solver budget for calls that do not set time_budget_ms.
    #[arg(long, env = "STAR_DISPATCH_BUDGET_MS", default_value_t = star_domain::StarParameters::DEFAULT_DISPATCH_BUDGET_MS)]
    pub default_budget_ms: u64,
    /// Multiplies every expected signal wait the planner adds (the bridge's
    /// --signal-delay-scale: both must plan with the same times). Default: the built-in
    /// grid's calibrated scale without --net, else the network's cached calibration (what
    /// `star sim` on it fitted), else 1.
    #[arg(long)]
    pub signal_delay_scale: Option<f64>,
    #[command(flatten)]
    pub work_limits: DispatchWorkLimits,
    #[command(flatten)]
    pub server: ServerSettings,
}

/// The exact dispatch's work limits, the same flags on `star dispatcher` and `star sim`.
/// Work limits, unlike the time budget, give the same answer to the same problem on any
/// machine; the time budget only backs them up.
#[derive(Debug, Clone, clap::Args)]
pub struct DispatchWorkLimits {
    /// Shared trips whose stop order is searched per vehicle.
    #[arg(long, default_value_t = star_domain::StarParameters::DEFAULT_DISPATCH_SHARED_TRIPS_PER_VEHICLE)]
    pub shared_trips_per_vehicle: u32,
    /// Branch-and-bound nodes of the ILP.
    #[arg(long, default_value_t = star_domain::StarParameters::DEFAULT_DISPATCH_ILP_MAX_NODES)]
    pub ilp_max_nodes: u32,
}

/// The network and regions a region-aware service (policy, forecast) runs on.
#[derive(Debug, Clone, clap::Args)]
pub struct NetworkRegionArgs {
    /// SUMO network the fleet drives on; default: the built-in grid scenario.
    #[arg(long, env = "STAR_NET_FILE", conflicts_with = "scenario_from")]
    pub net: Option<PathBuf>,
    /// A scenario written by `star scenario materialize` (the same scenario flags as the
    /// runs'): its network and regions, exactly as its runs have them. Overrides --regions,
    /// --region-seed and --region-pickups.
    #[arg(long, env = "STAR_SCENARIO_FROM", conflicts_with = "region_pickups")]
    pub scenario_from: Option<PathBuf>,
    /// Where the built-in scenario is written when --net is not given.
    #[arg(long, default_value = "out/scenario")]
    pub scenario_dir: PathBuf,
    /// Regions (K); must match the bridge's.
    #[arg(long, default_value_t = star_roadnet::Regions::DEFAULT_COUNT)]
    pub regions: usize,
    /// Seed of the k-means partition; must match the bridge's.
    #[arg(long, default_value_t = 0)]
    pub region_seed: u64,
    /// Regions from the pickups of this SUMO person file (k-means over demand, as the
    /// bridge's `--regions-from demand`); default: k-means over the network's edges.
    #[arg(long)]
    pub region_pickups: Option<PathBuf>,
}

impl NetworkRegionArgs {
    pub fn load(&self) -> anyhow::Result<(star_roadnet::RoadNetwork, star_roadnet::Regions)> {
        if let Some(dir) = &self.scenario_from {
            let manifest = ScenarioManifest::read(dir).context("--scenario-from")?;
            return manifest.load(dir).context("--scenario-from");
        }
        let scenario = load_scenario(self.net.as_deref(), &self.scenario_dir)?;
        let net = scenario.network;
        let regions = match &self.region_pickups {
            Some(file) => {
                let pickups: Vec<star_roadnet::EdgeIdx> =
                    star_scenarios::load_person_requests(file, None)?
                        .iter()
                        .filter_map(|r| net.edge_idx(&r.from_edge).ok())
                        .collect();
                star_roadnet::Regions::from_demand(&net, &pickups, self.regions, self.region_seed)
                    .with_context(|| format!("--region-pickups {}", file.display()))?
            }
            None => star_roadnet::Regions::kmeans(&net, self.regions, self.region_seed)?,
        };
        Ok((net, regions))
    }
}

/// The signal-wait scale runs on a user's network plan with: its calibration cached by
/// fingerprint (`star sim` calibrates a network on first use, `star network calibrate`
/// redoes it), else the static programs' waits, with a warning.
fn cached_signal_delay_scale(
    file: &std::path::Path,
    net: &star_roadnet::RoadNetwork,
) -> anyhow::Result<f64> {
    let paths = star_scenarios::catalog::CatalogPaths::from_env();
    let cached = star_scenarios::catalog::network_signal_delay_scale(&paths, &net.timing_fingerprint())?;
    Ok(cached.unwrap_or_else(|| {
        tracing::warn!(network = %file.display(), "the planner is not calibrated for this network: planning with the static signal waits (run `star network calibrate --net … --requests …`, or one `star sim` on it, first)");
        1.0
    }))
}

/// The network a service runs on: `--net`, or the built-in grid built into `scenario_dir`.
pub fn load_scenario(
    net: Option<&std::path::Path>,
    scenario_dir: &std::path::Path,
) -> anyhow::Result<Scenario> {
    Ok(match net {
        Some(net) => Scenario::from_network_file(net)?,
        None => Scenario::default_grid(
            &SumoInstall::from_env()?,
            &GridSpec::default(),
            scenario_dir,
        )
        .context("failed to build the default scenario")?,
    })
}

pub async fn run(args: DispatcherArgs) -> anyhow::Result<()> {
    let network = match &args.scenario_from {
        Some(dir) => {
            let manifest = ScenarioManifest::read(dir).context("--scenario-from")?;
            let (network, _) = manifest.load(dir).context("--scenario-from")?;
            tracing::info!(scenario = %manifest.name, summary = %network.summary(), "network loaded");
            network
        }
        None => {
            let scenario = load_scenario(args.net.as_deref(), &args.scenario_dir)?;
            let scale = match (args.signal_delay_scale, &args.net) {
                (Some(scale), _) => scale,
                (None, None) => GridSpec::SIGNAL_DELAY_SCALE,
                (None, Some(net)) => cached_signal_delay_scale(net, &scenario.network)?,
            };
            tracing::info!(network = %scenario.net_file.display(), summary = %scenario.network.summary(), signal_delay_scale = scale, "network loaded");
            scenario.network.with_signal_delay_scale(scale)
        }
    };
    let dispatcher = Dispatcher::new(
        Arc::new(network),
        SolverConfig {
            shared_trips_per_vehicle: args.work_limits.shared_trips_per_vehicle,
            ilp_max_nodes: args.work_limits.ilp_max_nodes,
            ..SolverConfig::default()
        },
        Duration::from_millis(args.default_budget_ms),
    );
    let limits = args.server.limits.clone();
    // Before saying it listens: a stop signal from then on drains the server.
    let shutdown = shutdown_signal();
    let server = GrpcServer::bind(args.listen, args.server).await?;
    println!("dispatcher listening on {}", server.local_addr());
    let routes = tonic::service::Routes::new(
        DispatcherService::new(Arc::new(dispatcher))
            .with_limits(limits)
            .into_server(),
    );
    server.serve(routes, &[SERVICE_NAME], shutdown).await
}
