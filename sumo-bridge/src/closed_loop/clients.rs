//! The services a run talks to over gRPC: the one place the loop's calls get their channel
//! (with trace propagation).
use anyhow::Context as _;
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
        let endpoint = tonic::transport::Endpoint::from_shared(url.to_owned())
            .with_context(|| format!("bad {what} address '{url}'"))?
            .connect_timeout(Duration::from_secs(5));
        let deadline = Instant::now() + Self::CONNECT_PATIENCE;
        loop {
            match endpoint.connect().await {
                Ok(channel) => return Ok(channel),
                Err(e) if Instant::now() < deadline => {
                    tracing::info!(url, error = %e, "waiting for the {what}");
                    tokio::time::sleep(Duration::from_millis(500)).await;
                }
                Err(e) => {
                    return Err(anyhow::anyhow!(
                        "cannot reach the {what} at {url} after {:?}: {e}",
                        Self::CONNECT_PATIENCE
                    ));
                }
            }
        }
    }
}
