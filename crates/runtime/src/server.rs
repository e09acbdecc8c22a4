//! The gRPC server every service runs: health, reflection, the tower stack, graceful drain.
use crate::layers::{AdmissionLayer, DeadlineLayer, GrpcErrorLayer, RpcTraceLayer};
use anyhow::Context as _;
use std::future::Future;
use std::net::SocketAddr;
use std::time::Duration;
use tokio::net::TcpListener;
use tokio::sync::oneshot;
use tonic::service::Routes;
use tonic::transport::Server;
use tonic_health::ServingStatus;
use tonic_health::server::HealthReporter;
use tower::ServiceBuilder;

pub const DEFAULT_REQUEST_TIMEOUT_MS: u64 = 5_000;
/// The default limit of calls in flight: twice the cores. The services' calls are CPU-bound
/// (a solve, a forward pass), so more at once only makes each later; twice keeps every
/// core busy while replies are written.
pub fn default_max_concurrent_requests() -> usize {
    2 * std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
}
pub const DEFAULT_SHUTDOWN_GRACE_MS: u64 = 10_000;

/// Limits of the server stack, shared by every service.
#[derive(Debug, Clone, clap::Args)]
pub struct ServerSettings {
    /// Deadline for a call without its own `grpc-timeout` (and upper bound for those with one).
    #[arg(long, env = "STAR_REQUEST_TIMEOUT_MS", default_value_t = DEFAULT_REQUEST_TIMEOUT_MS)]
    pub request_timeout_ms: u64,
    /// Calls handled at once across all connections (default: twice the cores); more are
    /// shed with RESOURCE_EXHAUSTED. Health and reflection calls are never counted or shed.
    #[arg(long, env = "STAR_MAX_CONCURRENT_REQUESTS", default_value_t = default_max_concurrent_requests())]
    pub max_concurrent_requests: usize,
    /// Time in-flight calls get to finish after SIGTERM/SIGINT.
    #[arg(long, env = "STAR_SHUTDOWN_GRACE_MS", default_value_t = DEFAULT_SHUTDOWN_GRACE_MS)]
    pub shutdown_grace_ms: u64,
    /// What one call may ask for (the services check it before any work).
    #[command(flatten)]
    pub limits: crate::CallLimits,
    /// Who may call (a bearer token; required beyond loopback).
    #[command(flatten)]
    pub auth: crate::AuthSettings,
    /// TLS, and mutual TLS with a client CA.
    #[command(flatten)]
    pub tls: crate::TlsSettings,
    /// Prometheus metrics on a second listener.
    #[command(flatten)]
    pub metrics: crate::MetricsSettings,
}

impl Default for ServerSettings {
    fn default() -> Self {
        Self {
            request_timeout_ms: DEFAULT_REQUEST_TIMEOUT_MS,
            max_concurrent_requests: default_max_concurrent_requests(),
            shutdown_grace_ms: DEFAULT_SHUTDOWN_GRACE_MS,
            limits: crate::CallLimits::default(),
            auth: crate::AuthSettings::default(),
            tls: crate::TlsSettings::default(),
            metrics: crate::MetricsSettings::default(),
        }
    }
}

impl ServerSettings {
    pub fn validate(&self) -> anyhow::Result<()> {
        anyhow::ensure!(
            self.request_timeout_ms > 0,
            "--request-timeout-ms must be > 0"
        );
        anyhow::ensure!(
            self.max_concurrent_requests > 0,
            "--max-concurrent-requests must be > 0"
        );
        self.limits.validate()
    }
}

/// A bound, not yet serving, gRPC server. Binding first lets callers learn the port
/// (`127.0.0.1:0`) before serving, with no race.
#[derive(Debug)]
pub struct GrpcServer {
    listener: TcpListener,
    settings: ServerSettings,
    token: Option<crate::Secret>,
    /// `--metrics-listen`'s endpoint, bound with the gRPC port so that a server that says it
    /// listens can serve (a metrics port already taken fails here, not after the announcement).
    metrics: Option<crate::prometheus::MetricsEndpoint>,
}

impl GrpcServer {
    /// Binds `addr`; refuses a non-loopback address without a token unless
    /// `--allow-unauthenticated`.
    pub async fn bind(addr: SocketAddr, settings: ServerSettings) -> anyhow::Result<Self> {
        settings.validate()?;
        let token = settings.auth.token()?;
        settings.tls.server_config()?; // bad TLS files fail here, before the port is taken
        settings
            .auth
            .check_bind(addr, token.as_ref(), settings.tls.mutual())?;
        let listener = TcpListener::bind(addr)
            .await
            .with_context(|| format!("failed to bind {addr}"))?;
        let metrics = settings.metrics.serve().await?;
        Ok(Self {
            listener,
            settings,
            token,
            metrics,
        })
    }

    pub fn local_addr(&self) -> SocketAddr {
        self.listener
            .local_addr()
            .expect("a bound listener has an address")
    }

    /// Serves `routes` plus health and reflection until `shutdown` resolves, then reports
    /// NOT_SERVING, stops accepting, and gives in-flight calls the grace period.
    /// `service_names` are the fully qualified names health reports on.
    pub async fn serve(
        self,
        routes: Routes,
        service_names: &[&str],
        shutdown: impl Future<Output = ()> + Send + 'static,
    ) -> anyhow::Result<()> {
        let (reporter, health_service) = tonic_health::server::health_reporter();
        set_status(&reporter, service_names, ServingStatus::Serving).await;
        // Reflection in both versions clients speak (v1alpha: Python's grpcio-reflection,
        // older grpcurl), listing what this server serves, not every service of the protos.
        let reflection = || {
            let mut builder = tonic_reflection::server::Builder::configure()
                .register_encoded_file_descriptor_set(star_proto::FILE_DESCRIPTOR_SET)
                .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
                .with_service_name("grpc.health.v1.Health");
            for name in service_names {
                builder = builder.with_service_name(*name);
            }
            builder
        };
        let reflection_v1 = reflection()
            .build_v1()
            .context("failed to build the reflection service")?;
        let reflection_v1alpha = reflection()
            .build_v1alpha()
            .context("failed to build the reflection service (v1alpha)")?;
        let routes = routes
            .add_service(health_service)
            .add_service(reflection_v1)
            .add_service(reflection_v1alpha);
        let auth = self.token.as_ref().map(crate::BearerAuthLayer::new);
        let stack = ServiceBuilder::new()
            .layer(RpcTraceLayer::default())
            .layer(GrpcErrorLayer::default())
            .option_layer(auth)
            .layer(AdmissionLayer::new(self.settings.max_concurrent_requests))
            .layer(DeadlineLayer::new(Duration::from_millis(
                self.settings.request_timeout_ms,
            )));

        let addr = self.local_addr();
        // Lives as long as the server: scraped while it drains too.
        let _metrics = self.metrics;
        let (draining_tx, draining_rx) = oneshot::channel::<()>();
        let names: Vec<String> = service_names.iter().map(|s| (*s).to_owned()).collect();
        let health = reporter.clone();
        let signal = async move {
            shutdown.await;
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            set_status(&health, &names, ServingStatus::NotServing).await;
            tracing::info!("draining in-flight calls");
            let _ = draining_tx.send(());
        };
        tracing::info!(%addr, services = ?service_names, authenticated = self.token.is_some() || self.settings.tls.mutual(), tls = self.settings.tls.tls_cert.is_some(), "serving gRPC");
        let mut builder = Server::builder();
        if let Some(tls) = self.settings.tls.server_config()? {
            builder = builder
                .tls_config(tls)
                .context("cannot configure TLS for the server")?;
        }
        let server = builder
            .layer(stack)
            .add_routes(routes)
            .serve_with_incoming_shutdown(
                // Without TCP_NODELAY a reply larger than one segment waits for the client's
                // delayed ACK (40 ms on Linux): measured on a 100-vehicle Rebalance.
                tonic::transport::server::TcpIncoming::from(self.listener).with_nodelay(Some(true)),
                signal,
            );
        let grace = Duration::from_millis(self.settings.shutdown_grace_ms);
        let drain_deadline = async move {
            if draining_rx.await.is_ok() {
                tokio::time::sleep(grace).await;
            } else {
                std::future::pending::<()>().await;
            }
        };
        tokio::select! {
            result = server => result.context("gRPC server failed")?,
            () = drain_deadline => tracing::warn!(?grace, "drain deadline passed; dropping remaining calls"),
        }
        tracing::info!("server stopped");
        Ok(())
    }
}

async fn set_status(reporter: &HealthReporter, names: &[&str], status: ServingStatus) {
    // "" is the whole server, what `grpc_health_probe` asks by default.
    reporter.set_service_status("", status).await;
    for name in names {
        reporter.set_service_status(*name, status).await;
    }
}

/// A service running on `127.0.0.1:<ephemeral>` (tests, and `star sim`'s in-process
/// services); stops when dropped.
#[derive(Debug)]
pub struct LoopbackServer {
    pub addr: SocketAddr,
    shutdown: Option<oneshot::Sender<()>>,
    handle: Option<tokio::task::JoinHandle<anyhow::Result<()>>>,
}

impl LoopbackServer {
    pub fn url(&self) -> String {
        format!("http://{}", self.addr)
    }

    pub async fn channel(&self) -> anyhow::Result<tonic::transport::Channel> {
        Ok(tonic::transport::Endpoint::from_shared(self.url())?
            .connect()
            .await?)
    }

    /// Graceful stop, as on SIGTERM; returns the server's result.
    pub async fn stop(mut self) -> anyhow::Result<()> {
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
        match self.handle.take() {
            Some(handle) => handle.await.context("server task panicked")?,
            None => Ok(()),
        }
    }
}

impl Drop for LoopbackServer {
    fn drop(&mut self) {
        if let Some(tx) = self.shutdown.take() {
            let _ = tx.send(());
        }
    }
}

/// The name tests use for a [`LoopbackServer`].
pub type TestServer = LoopbackServer;

/// Binds `127.0.0.1:0` and serves `routes` in a background task.
pub async fn spawn_test_server(
    routes: Routes,
    service_names: &[&str],
    settings: ServerSettings,
) -> anyhow::Result<TestServer> {
    spawn_loopback_server(routes, service_names, settings).await
}

/// Binds `127.0.0.1:0` and serves `routes` in a background task.
pub async fn spawn_loopback_server(
    routes: Routes,
    service_names: &[&str],
    settings: ServerSettings,
) -> anyhow::Result<LoopbackServer> {
    let server = GrpcServer::bind(([127, 0, 0, 1], 0).into(), settings).await?;
    let addr = server.local_addr();
    let (tx, rx) = oneshot::channel::<()>();
    let names: Vec<String> = service_names.iter().map(|s| (*s).to_owned()).collect();
    let handle = tokio::spawn(async move {
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        server
            .serve(routes, &names, async {
                let _ = rx.await;
            })
            .await
    });
    Ok(LoopbackServer {
        addr,
        shutdown: Some(tx),
        handle: Some(handle),
    })
}
