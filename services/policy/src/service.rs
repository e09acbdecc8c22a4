//! The tonic adapter of the `RebalancingPolicy` service.
use super::*;

/// The tonic adapter.
#[derive(Debug, Clone)]
pub struct PolicyService {
    inner: Arc<Rebalancer>,
    forecast: Option<pb::forecast_client::ForecastClient<star_runtime::TracedChannel>>,
    limits: star_runtime::CallLimits,
}

impl PolicyService {
    pub fn new(inner: Arc<Rebalancer>) -> Self {
        Self {
            inner,
            forecast: None,
            limits: star_runtime::CallLimits::default(),
        }
    }

    /// What one call may ask for (default [`star_runtime::CallLimits::default`]).
    pub fn with_limits(mut self, limits: star_runtime::CallLimits) -> Self {
        self.limits = limits;
        self
    }

    /// Asks this forecaster for ĥ_t when a learned policy's request carries no forecast.
    pub fn with_forecaster(
        mut self,
        client: pb::forecast_client::ForecastClient<star_runtime::TracedChannel>,
    ) -> Self {
        self.forecast = Some(client);
        self
    }

    pub fn into_server(self) -> pb::rebalancing_policy_server::RebalancingPolicyServer<Self> {
        let max = self.limits.max_message_bytes;
        pb::rebalancing_policy_server::RebalancingPolicyServer::new(self)
            .max_decoding_message_size(max)
    }
}

#[tonic::async_trait]
impl pb::rebalancing_policy_server::RebalancingPolicy for PolicyService {
    #[tracing::instrument(skip_all, fields(vehicles = request.get_ref().vehicles.len(), policy = request.get_ref().policy.as_deref().unwrap_or(DEFAULT_POLICY)))]
    async fn rebalance(
        &self,
        request: Request<pb::RebalanceRequest>,
    ) -> Result<Response<pb::RebalanceResponse>, Status> {
        self.limits.check_rebalance(request.get_ref())?;
        let mut request = request.into_inner();
        let net = self.inner.network();
        let max_distance = f64::from(self.limits.max_match_distance_m);
        star_proto::geo::match_rebalance_points(&mut request, &mut |lat, lon, heading| {
            Ok(net.match_to_edge(lat, lon, heading, max_distance)?)
        })
        .map_err(RebalanceError::Invalid)?;
        let mut query = d::RebalanceQuery::try_from(request).map_err(RebalanceError::Invalid)?;
        let name = query
            .policy
            .clone()
            .unwrap_or_else(|| DEFAULT_POLICY.to_owned());
        if let (None, Some(client), true) = (
            &query.forecast,
            &self.forecast,
            self.inner.is_learned(&name),
        ) && !query.recent_volumes.is_empty()
        {
            let predict = d::PredictQuery {
                run: query.run.clone(),
                history: query.recent_volumes.clone(),
                horizon_steps: Some(1),
            };
            match client
                .clone()
                .predict(pb::PredictRequest::from(predict))
                .await
            {
                Ok(reply) => match d::Forecast::try_from(reply.into_inner()) {
                    Ok(f) => query.forecast = f.steps.into_iter().next(),
                    Err(e) => {
                        tracing::warn!(error = %e, "the forecaster answered an invalid forecast; using the last observed volumes")
                    }
                },
                Err(status) => {
                    tracing::warn!(error = %status.message(), "Forecast/Predict failed; using the last observed volumes")
                }
            }
        }
        let plan = self.inner.rebalance(&query)?;
        let mut reply = pb::RebalanceResponse::from(plan);
        // Every target also as a WGS84 point, on a geo-referenced network.
        star_proto::geo::locate_rebalance_reply(&mut reply, &|edge, offset| {
            net.lat_lon_on_edge(edge, offset)
                .map(star_proto::geo::point)
        });
        Ok(Response::new(reply))
    }
}
