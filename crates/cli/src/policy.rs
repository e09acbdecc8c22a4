use star_policy::{PolicyService, Rebalancer, SERVICE_NAME};
use star_runtime::{GrpcServer, ServerSettings, shutdown_signal};
use std::net::SocketAddr;
use std::sync::Arc;

pub const DEFAULT_LISTEN: &str = "127.0.0.1:50053";

#[derive(Debug, clap::Args)]
pub struct PolicyArgs {
    /// Address to serve gRPC on.
    #[arg(long, env = "STAR_POLICY_LISTEN", default_value = DEFAULT_LISTEN)]
    pub listen: SocketAddr,
    #[command(flatten)]
    pub network: crate::dispatcher::NetworkRegionArgs,
    #[command(flatten)]
    pub server: ServerSettings,
}

pub async fn run(args: PolicyArgs) -> anyhow::Result<()> {
    let (net, regions) = args.network.load()?;
    let (net, regions) = (Arc::new(net), Arc::new(regions));
    let server = GrpcServer::bind(args.listen, args.server).await?;
    println!("policy listening on {}", server.local_addr());
    let routes = tonic::service::Routes::new(PolicyService::new(Arc::new(Rebalancer::new(net, regions))).into_server());
    server.serve(routes, &[SERVICE_NAME], shutdown_signal()).await
}
