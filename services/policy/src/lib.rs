//! The `RebalancingPolicy` service: one decision per idle vehicle, a target region and a
//! concrete edge in it (the region's representative edge). Heuristic policies behind one
//! interface; the learned STAR decoder and its ablations plug in the same way.
//!
//! - `none`: stay (target = the vehicle's own region and edge);
//! - `random`: a uniformly random region, reproducible from the request's seed;
//! - `ha`: every idle vehicle goes to the least congested region by average volume over the
//!   request's `recent_volumes` (the last N_h steps); ties go to the nearer region centroid.
use rand::{Rng, SeedableRng};
use star_domain as d;
use star_proto::{IntoStatus, pb};
use star_roadnet::{EdgeIdx, RegionId, Regions, RoadNetwork};
use std::sync::Arc;
use tonic::{Request, Response, Status};

pub const SERVICE_NAME: &str = "star.v1.RebalancingPolicy";
pub const DEFAULT_POLICY: &str = "ha";
/// Version label of the heuristic policies (they have no checkpoint).
pub const HEURISTIC_VERSION: &str = "heuristic-1";

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Heuristic {
    None,
    Random,
    HistoricalAverage,
}

impl Heuristic {
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "none" => Some(Self::None),
            "random" => Some(Self::Random),
            "ha" => Some(Self::HistoricalAverage),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Random => "random",
            Self::HistoricalAverage => "ha",
        }
    }
}

/// The policy engine over one network and its regions.
#[derive(Debug)]
pub struct Rebalancer {
    net: Arc<RoadNetwork>,
    regions: Arc<Regions>,
}

impl Rebalancer {
    pub fn new(net: Arc<RoadNetwork>, regions: Arc<Regions>) -> Self {
        Self { net, regions }
    }

    fn invalid(field: String, subject: &str, reason: String) -> Status {
        d::ValidationError::new(field, reason).with_subject(subject).into_status()
    }

    /// Validates against the network and decides.
    pub fn rebalance(&self, query: &d::RebalanceQuery) -> Result<d::RebalancePlan, Status> {
        let name = query.policy.as_deref().unwrap_or(DEFAULT_POLICY);
        let policy = Heuristic::parse(name).ok_or_else(|| {
            d::ValidationError::new("policy", format!("unknown policy '{name}' (available: none, random, ha)")).into_status()
        })?;
        let k = self.regions.count();
        let mut here: Vec<(EdgeIdx, RegionId)> = Vec::with_capacity(query.vehicles.len());
        for (i, v) in query.vehicles.iter().enumerate() {
            let field = format!("vehicles[{i}].position.edge_id");
            let edge = self
                .net
                .locate(v.position.edge.as_str(), v.position.offset_m)
                .map_err(|e| Self::invalid(field.clone(), v.vehicle.as_str(), e.to_string()))?;
            let region = self.regions.of_edge(edge).ok_or_else(|| {
                Self::invalid(field, v.vehicle.as_str(), format!("edge '{}' is outside the network's strongly connected part", v.position.edge))
            })?;
            here.push((edge, region));
        }
        for (i, h) in query.recent_volumes.iter().enumerate() {
            if h.volumes.len() != k {
                return Err(d::ValidationError::new(
                    format!("recent_volumes[{i}].volumes"),
                    format!("has {} values for {k} regions", h.volumes.len()),
                )
                .into_status());
            }
        }
        if let Some(f) = &query.forecast
            && f.volumes.len() != k
        {
            return Err(d::ValidationError::new("forecast.volumes", format!("has {} values for {k} regions", f.volumes.len())).into_status());
        }
        let targets: Vec<RegionId> = match policy {
            Heuristic::None => here.iter().map(|(_, r)| *r).collect(),
            Heuristic::Random => {
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(query.seed);
                here.iter().map(|_| RegionId(rng.random_range(0..k as u32))).collect()
            }
            Heuristic::HistoricalAverage => {
                let average = self.average_volumes(query).ok_or_else(|| {
                    Status::failed_precondition("policy 'ha' needs recent_volumes (or a forecast) to rank regions")
                })?;
                here.iter().map(|(edge, _)| self.least_congested(&average, *edge)).collect()
            }
        };
        let decisions = query
            .vehicles
            .iter()
            .zip(&here)
            .zip(targets)
            .map(|((v, (edge, own)), target)| {
                let target_edge = if target == *own && policy == Heuristic::None { *edge } else { self.regions.representative_edge(target) };
                d::RebalanceDecision {
                    vehicle: v.vehicle.clone(),
                    target_region: target.0,
                    target_edge: d::EdgeId(self.net.edge(target_edge).id.clone()),
                    q_values: Vec::new(),
                    attention_weight: None,
                }
            })
            .collect();
        Ok(d::RebalancePlan { decisions, policy: policy.name().to_owned(), model_version: HEURISTIC_VERSION.to_owned() })
    }

    /// Mean volume per region over the recent steps, or the forecast when no history is given.
    fn average_volumes(&self, query: &d::RebalanceQuery) -> Option<Vec<f64>> {
        if query.recent_volumes.is_empty() {
            return query.forecast.as_ref().map(|f| f.volumes.clone());
        }
        let n = query.recent_volumes.len() as f64;
        let mut sum = vec![0.0; self.regions.count()];
        for h in &query.recent_volumes {
            for (s, v) in sum.iter_mut().zip(&h.volumes) {
                *s += v;
            }
        }
        Some(sum.into_iter().map(|s| s / n).collect())
    }

    fn least_congested(&self, average: &[f64], from: EdgeIdx) -> RegionId {
        let origin = self.net.edge(from).midpoint();
        let distance = |r: RegionId| {
            let c = self.regions.centroid(r);
            (c.x - origin.x).hypot(c.y - origin.y)
        };
        self.regions
            .iter()
            .min_by(|a, b| average[a.0 as usize].total_cmp(&average[b.0 as usize]).then(distance(*a).total_cmp(&distance(*b))))
            .expect("at least one region")
    }
}

/// The tonic adapter.
#[derive(Debug, Clone)]
pub struct PolicyService {
    inner: Arc<Rebalancer>,
}

impl PolicyService {
    pub fn new(inner: Arc<Rebalancer>) -> Self {
        Self { inner }
    }

    pub fn into_server(self) -> pb::rebalancing_policy_server::RebalancingPolicyServer<Self> {
        pb::rebalancing_policy_server::RebalancingPolicyServer::new(self)
    }
}

#[tonic::async_trait]
impl pb::rebalancing_policy_server::RebalancingPolicy for PolicyService {
    #[tracing::instrument(skip_all, fields(vehicles = request.get_ref().vehicles.len(), policy = %request.get_ref().policy))]
    async fn rebalance(&self, request: Request<pb::RebalanceRequest>) -> Result<Response<pb::RebalanceResponse>, Status> {
        let query = d::RebalanceQuery::try_from(request.into_inner()).map_err(IntoStatus::into_status)?;
        let plan = self.inner.rebalance(&query)?;
        Ok(Response::new(plan.into()))
    }
}
