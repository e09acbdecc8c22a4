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
    /// N, seconds: how the service normalises idle time in the observations it builds for
    /// calls that do not send their own `observation_params`.
    #[arg(long, default_value_t = star_domain::StarParameters::DEFAULT_REBALANCE_IDLE_THRESHOLD_S)]
    pub idle_threshold: f64,
    /// W, seconds: likewise, for request ages.
    #[arg(long, default_value_t = star_domain::ServiceLimits::DEFAULT_MAX_WAIT_S)]
    pub max_wait: f64,
    /// k: request slots per observation, for calls without `observation_params`; learned
    /// checkpoints must have been trained with it.
    #[arg(long, default_value_t = star_domain::StarParameters::DEFAULT_NEAREST_REQUESTS as usize)]
    pub nearest_requests: usize,
    #[command(flatten)]
    pub reach: crate::sim::ReachMaskArgs,
    /// Learned policies' vehicles stay unless the move brings them nearer an open request's
    /// pickup (as `star sim --move-guard`); without the flag, the rule the first checkpoint
    /// ships with; `off` drives every move.
    #[arg(long, value_name = "RULE", num_args = 0..=1, require_equals = true,
          default_missing_value = "nearer", value_parser = star_domain::MoveGuardChoice::parse)]
    pub move_guard: Option<star_domain::MoveGuardChoice>,
    #[command(flatten)]
    pub network: crate::dispatcher::NetworkRegionArgs,
    #[command(flatten)]
    pub server: ServerSettings,
}

pub async fn run(args: PolicyArgs) -> anyhow::Result<()> {
    let observation_params = star_domain::ObservationParams {
        idle_threshold_s: args.idle_threshold,
        max_wait_s: args.max_wait,
        nearest_requests: args.nearest_requests,
    };
    anyhow::ensure!(
        observation_params.idle_threshold_s.is_finite()
            && observation_params.idle_threshold_s > 0.0,
        "--idle-threshold: need a positive number of seconds"
    );
    anyhow::ensure!(
        observation_params.max_wait_s.is_finite() && observation_params.max_wait_s > 0.0,
        "--max-wait: need a positive number of seconds"
    );
    anyhow::ensure!(
        (1..=star_domain::ObservationParams::MAX_NEAREST_REQUESTS).contains(&args.nearest_requests),
        "--nearest-requests: need 1 to {}",
        star_domain::ObservationParams::MAX_NEAREST_REQUESTS
    );
    let reach_mask = match args.reach.mask() {
        Some(mask) => Some(mask),
        None => star_serving::trained_reach_mask(&args.checkpoint)?,
    };
    if let Some(mask) = &reach_mask {
        mask.validate()?;
    }
    let move_guard = star_domain::MoveGuardChoice::resolve(
        args.move_guard,
        star_serving::shipped_move_guard(&args.checkpoint)?,
    );
    let (net, regions) = args.network.load()?;
    let (net, regions) = (Arc::new(net), Arc::new(regions));
    let rebalancer = Rebalancer::new(Arc::clone(&net), Arc::clone(&regions))
        .with_observation_params(observation_params)
        .with_reach_mask(reach_mask)
        .with_move_guard(move_guard);
    let rebalancer = star_serving::serve_checkpoints(
        rebalancer,
        &args.checkpoint,
        &net,
        &regions,
        args.nearest_requests,
        std::time::Duration::from_millis(args.reload_poll_ms.max(10)),
    )?;
    let mut service =
        PolicyService::new(Arc::new(rebalancer)).with_limits(args.server.limits.clone());
    if let Some(url) = &args.forecast_addr {
        // dns:///HOST:PORT balances over every forecast replica HOST resolves to.
        let channel = if star_runtime::is_dns_target(url) {
            star_runtime::dns_balanced_channel(url).await?
        } else {
            star_runtime::client_endpoint(url)?.connect_lazy()
        };
        service = service.with_forecaster(star_proto::pb::forecast_client::ForecastClient::new(
            star_runtime::traced(channel),
        ));
    }
    // Before saying it listens: a stop signal from then on drains the server.
    let shutdown = shutdown_signal();
    let server = GrpcServer::bind(args.listen, args.server).await?;
    println!("policy listening on {}", server.local_addr());
    let routes = tonic::service::Routes::new(service.into_server());
    server.serve(routes, &[SERVICE_NAME], shutdown).await
}
