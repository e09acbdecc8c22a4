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
    /// Learned policy checkpoints to serve (stems; repeatable), each under its kind (star,
    /// qmix, dqn); reloaded when the trainer writes a new version or on SIGHUP. Needs a build
    /// with --features torch.
    #[arg(long)]
    pub checkpoint: Vec<std::path::PathBuf>,
    /// How often the checkpoints are checked for a new version, milliseconds.
    #[arg(long, default_value_t = 1_000)]
    pub reload_poll_ms: u64,
    /// A forecast service to ask for ĥ_t when a learned policy's request carries none.
    #[arg(long)]
    pub forecast_addr: Option<String>,
    #[command(flatten)]
    pub network: crate::dispatcher::NetworkRegionArgs,
    #[command(flatten)]
    pub server: ServerSettings,
}

pub async fn run(args: PolicyArgs) -> anyhow::Result<()> {
    let (net, regions) = args.network.load()?;
    let (net, regions) = (Arc::new(net), Arc::new(regions));
    let rebalancer = Rebalancer::new(Arc::clone(&net), Arc::clone(&regions));
    #[cfg(feature = "torch")]
    let rebalancer = if args.checkpoint.is_empty() {
        rebalancer
    } else {
        let nearest = star_domain::StarParameters::default().nearest_requests as usize;
        let learned = Arc::new(star_policy::learned::LearnedPolicies::new(
            regions.count(),
            nearest,
        ));
        let reload = star_runtime::reload_on_hangup()?;
        for stem in &args.checkpoint {
            let (kind, version) = learned.load(stem).map_err(anyhow::Error::msg)?;
            tracing::info!(%kind, %version, "checkpoint loaded");
            let (watched, stem) = (Arc::clone(&learned), stem.clone());
            let interval = std::time::Duration::from_millis(args.reload_poll_ms.max(10));
            tokio::spawn(star_runtime::watch_and_reload(
                stem.with_extension("json"),
                interval,
                Arc::clone(&reload),
                move || watched.load(&stem).map(|(_, version)| version),
            ));
        }
        rebalancer.with_learned(learned)
    };
    #[cfg(not(feature = "torch"))]
    anyhow::ensure!(
        args.checkpoint.is_empty(),
        "--checkpoint: learned policies need a build with --features torch"
    );
    let mut service = PolicyService::new(Arc::new(rebalancer));
    if let Some(url) = &args.forecast_addr {
        let channel = tonic::transport::Endpoint::from_shared(url.clone())?.connect_lazy();
        service = service.with_forecaster(star_proto::pb::forecast_client::ForecastClient::new(
            star_runtime::traced(channel),
        ));
    }
    let server = GrpcServer::bind(args.listen, args.server).await?;
    println!("policy listening on {}", server.local_addr());
    let routes = tonic::service::Routes::new(service.into_server());
    server
        .serve(routes, &[SERVICE_NAME], shutdown_signal())
        .await
}
