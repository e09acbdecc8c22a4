use star_policy::{PolicyService, Rebalancer, SERVICE_NAME};
use star_roadnet::Regions;
use star_runtime::{GrpcServer, ServerSettings, shutdown_signal};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;

pub const DEFAULT_LISTEN: &str = "127.0.0.1:50053";

#[derive(Debug, clap::Args)]
pub struct PolicyArgs {
    /// Address to serve gRPC on.
    #[arg(long, env = "STAR_POLICY_LISTEN", default_value = DEFAULT_LISTEN)]
    pub listen: SocketAddr,
    /// SUMO network the fleet drives on; default: the built-in grid scenario.
    #[arg(long, env = "STAR_NET_FILE")]
    pub net: Option<PathBuf>,
    /// Where the built-in scenario is written when --net is not given.
    #[arg(long, default_value = "out/scenario")]
    pub scenario_dir: PathBuf,
    /// Regions (K); must match the bridge's.
    #[arg(long, default_value_t = Regions::DEFAULT_COUNT)]
    pub regions: usize,
    /// Seed of the k-means partition; must match the bridge's.
    #[arg(long, default_value_t = 0)]
    pub region_seed: u64,
    #[command(flatten)]
    pub server: ServerSettings,
}

pub async fn run(args: PolicyArgs) -> anyhow::Result<()> {
    let scenario = crate::dispatcher::load_scenario(args.net.as_deref(), &args.scenario_dir)?;
    let net = Arc::new(scenario.network);
    let regions = Arc::new(Regions::kmeans(&net, args.regions, args.region_seed)?);
    let server = GrpcServer::bind(args.listen, args.server).await?;
    println!("policy listening on {}", server.local_addr());
    let routes = tonic::service::Routes::new(PolicyService::new(Arc::new(Rebalancer::new(net, regions))).into_server());
    server.serve(routes, &[SERVICE_NAME], shutdown_signal()).await
}
