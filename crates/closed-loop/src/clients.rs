//! The services a run talks to: the loop's domain-typed port ([`FleetServices`]) and its gRPC
//! implementation ([`ServiceClients`]: traced channels, deadlines, status codes mapped to
//! [`ServiceError`]).
use anyhow::Context as _;
use star_domain as d;
use star_proto::pb;
use star_runtime::{TracedChannel, traced};
use std::time::{Duration, Instant};
use tonic::transport::Channel;

/// The services a run talks to.
#[derive(Debug, Clone)]
pub struct ServiceClients {
    pub dispatcher: pb::dispatcher_client::DispatcherClient<TracedChannel>,
    pub policy: pb::rebalancing_policy_client::RebalancingPolicyClient<TracedChannel>,
    /// The congestion forecaster; without it the state's ĥ_t is the observed h_t.
    pub forecast: Option<pb::forecast_client::ForecastClient<TracedChannel>>,
}

impl ServiceClients {
    /// How long [`connect`](Self::connect) waits for services that are still starting.
    pub const CONNECT_PATIENCE: Duration = Duration::from_secs(60);

    /// Connects to both services, retrying while they start (as under `docker compose up`).
    pub async fn connect(dispatcher: &str, policy: &str) -> anyhow::Result<Self> {
        let dispatcher_channel = Self::channel(dispatcher, "dispatcher").await?;
        let policy_channel = Self::channel(policy, "policy service").await?;
        Ok(Self {
            dispatcher: pb::dispatcher_client::DispatcherClient::new(traced(dispatcher_channel))
                .max_decoding_message_size(64 << 20)
                .max_encoding_message_size(64 << 20),
            policy: pb::rebalancing_policy_client::RebalancingPolicyClient::new(traced(
                policy_channel,
            )),
            forecast: None,
        })
    }

    /// Adds the forecaster at `url` (the bridge then sends it every h_t and asks for ĥ_t).
    pub async fn with_forecast(mut self, url: &str) -> anyhow::Result<Self> {
        self.forecast = Some(pb::forecast_client::ForecastClient::new(traced(
            Self::channel(url, "forecast service").await?,
        )));
        Ok(self)
    }

    async fn channel(url: &str, what: &str) -> anyhow::Result<Channel> {
        if star_runtime::is_dns_target(url) {
            // Every replica HOST resolves to (a headless Service), balanced and followed;
            // connects lazily, so replicas still starting are simply not ready yet.
            return star_runtime::dns_balanced_channel(url)
                .await
                .with_context(|| format!("the {what}"));
        }
        // https:// addresses get TLS from STAR_TLS_CA (and a client certificate for mutual TLS).
        let endpoint = star_runtime::client_endpoint(url)
            .with_context(|| format!("the {what}"))?
            .connect_timeout(Duration::from_secs(5));
        let deadline = Instant::now() + Self::CONNECT_PATIENCE;
        loop {
            match endpoint.connect().await {
                Ok(channel) => return Ok(channel),
                Err(e) if Instant::now() < deadline => {
                    tracing::info!(url = %star_domain::redact_url(url), error = %e, "waiting for the {what}");
                    tokio::time::sleep(Duration::from_millis(500)).await;
                }
                Err(e) => {
                    return Err(anyhow::anyhow!(
                        "cannot reach the {what} at {} after {:?}: {e}",
                        star_domain::redact_url(url),
                        Self::CONNECT_PATIENCE
                    ));
                }
            }
        }
    }
}

/// How long a Rebalance, Predict or ObserveVolumes call may take before the loop gives up on
/// it and falls back (Dispatch gets its solver budget plus [`DISPATCH_SLACK`]): these answer
/// in milliseconds, so a stopped service costs a step at most this.
pub const RPC_DEADLINE: Duration = Duration::from_secs(5);
/// What a Dispatch call may take beyond the solver's budget (network, encoding, queueing).
pub const DISPATCH_SLACK: Duration = Duration::from_secs(5);

/// Why a service call of the loop failed.
#[derive(Debug, thiserror::Error)]
pub enum ServiceError {
    /// The service found the loop's request invalid: the bridge's bug, so the run stops.
    #[error("{rpc}: the service rejected the request: {message}")]
    Rejected { rpc: &'static str, message: String },
    /// Anything else the service or the connection answered (unavailable, deadline, …).
    #[error("{rpc} failed ({code}): {message}")]
    Failed {
        rpc: &'static str,
        code: String,
        message: String,
    },
    /// The service answered something that is not a valid reply.
    #[error("{rpc}: invalid reply: {message}")]
    BadReply { rpc: &'static str, message: String },
}

impl ServiceError {
    fn from_status(rpc: &'static str, status: &tonic::Status) -> Self {
        let message = status.message().to_owned();
        match status.code() {
            tonic::Code::InvalidArgument => Self::Rejected { rpc, message },
            code => Self::Failed {
                rpc,
                code: format!("{code:?}"),
                message,
            },
        }
    }

    fn bad_reply(rpc: &'static str, e: impl std::fmt::Display) -> Self {
        Self::BadReply {
            rpc,
            message: e.to_string(),
        }
    }
}

/// The services as the loop sees them: domain types in and out. The gRPC implementation
/// ([`ServiceClients`]) is the one place that sets deadlines, carries trace context (its
/// channels are traced) and maps status codes.
#[allow(async_fn_in_trait)] // used through generics in this crate, never as `dyn`
pub trait FleetServices {
    async fn dispatch(
        &mut self,
        problem: d::DispatchProblem,
    ) -> Result<d::DispatchOutcome, ServiceError>;
    async fn rebalance(
        &mut self,
        query: d::RebalanceQuery,
    ) -> Result<d::RebalancePlan, ServiceError>;
    /// Whether a forecaster is connected (without one the state's ĥ_t is the observed h_t).
    fn forecasts(&self) -> bool;
    /// Sends h_t to the forecaster's window.
    async fn observe_volumes(
        &mut self,
        observation: d::VolumeObservation,
    ) -> Result<(), ServiceError>;
    /// ĥ for the next step (`None` without a forecaster or a forecast).
    async fn predict(
        &mut self,
        query: d::PredictQuery,
    ) -> Result<Option<d::RegionVolumes>, ServiceError>;
}

impl FleetServices for ServiceClients {
    async fn dispatch(
        &mut self,
        problem: d::DispatchProblem,
    ) -> Result<d::DispatchOutcome, ServiceError> {
        const RPC: &str = "Dispatch";
        let budget = problem.time_budget.unwrap_or_default();
        let mut request = tonic::Request::new(pb::DispatchRequest::from(problem));
        request.set_timeout(budget + DISPATCH_SLACK);
        let response = self
            .dispatcher
            .dispatch(request)
            .await
            .map_err(|s| ServiceError::from_status(RPC, &s))?;
        d::DispatchOutcome::try_from(response.into_inner())
            .map_err(|e| ServiceError::bad_reply(RPC, e))
    }

    async fn rebalance(
        &mut self,
        query: d::RebalanceQuery,
    ) -> Result<d::RebalancePlan, ServiceError> {
        const RPC: &str = "Rebalance";
        let mut request = tonic::Request::new(pb::RebalanceRequest::from(query));
        request.set_timeout(RPC_DEADLINE);
        let response = self
            .policy
            .rebalance(request)
            .await
            .map_err(|s| ServiceError::from_status(RPC, &s))?;
        d::RebalancePlan::try_from(response.into_inner())
            .map_err(|e| ServiceError::bad_reply(RPC, e))
    }

    fn forecasts(&self) -> bool {
        self.forecast.is_some()
    }

    async fn observe_volumes(
        &mut self,
        observation: d::VolumeObservation,
    ) -> Result<(), ServiceError> {
        const RPC: &str = "ObserveVolumes";
        let Some(client) = self.forecast.as_mut() else {
            return Ok(());
        };
        let mut request = tonic::Request::new(pb::ObserveVolumesRequest::from(observation));
        request.set_timeout(RPC_DEADLINE);
        client
            .observe_volumes(request)
            .await
            .map_err(|s| ServiceError::from_status(RPC, &s))?;
        Ok(())
    }

    async fn predict(
        &mut self,
        query: d::PredictQuery,
    ) -> Result<Option<d::RegionVolumes>, ServiceError> {
        const RPC: &str = "Predict";
        let Some(client) = self.forecast.as_mut() else {
            return Ok(None);
        };
        let mut request = tonic::Request::new(pb::PredictRequest::from(query));
        request.set_timeout(RPC_DEADLINE);
        let response = client
            .predict(request)
            .await
            .map_err(|s| ServiceError::from_status(RPC, &s))?;
        let forecast = d::Forecast::try_from(response.into_inner())
            .map_err(|e| ServiceError::bad_reply(RPC, e))?;
        Ok(forecast.steps.into_iter().next())
    }
}
