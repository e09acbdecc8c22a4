//! The `RebalancingPolicy` service: one decision per idle vehicle, a target region and a
//! concrete edge in it (the region's representative edge). Heuristic policies behind one
//! interface; the learned STAR decoder and its ablations plug in the same way.
//!
//! - `none`: stay (target = the vehicle's own region and edge);
//! - `random`: a uniformly random region, reproducible from the request's seed;
//! - `ha`: vehicles go toward the least congested regions by average volume over the
//!   request's `recent_volumes` (the last N_h steps) among the regions where requests
//!   appear; a vehicle already in such a region no more congested than their median stays,
//!   and each region takes only as many vehicles as its target edges hold;
//! - learned (feature `torch`): `star`, `qmix`, `dqn` from checkpoints ([`learned`]). They
//!   read o_v per vehicle — the caller's `observations`, or built here from the raw fleet
//!   state ([`star_features::observation`]) — and ĥ_t: the request's forecast, else `Forecast/Predict` on
//!   the recent volumes when a forecaster is configured, else the last observed volumes.
//!
//! Every policy may keep a vehicle where it is: choosing its own region is staying (its own
//! edge is the target). A vehicle sent elsewhere goes to the nearest of the region's target
//! edges ([`Regions::targets`]) that holds fewer than [`Regions::VEHICLES_PER_TARGET_EDGE`]
//! vehicles of this call, so a region never draws the whole fleet onto one edge.
pub mod demand_guard;
mod heuristics;
#[cfg(feature = "torch")]
pub mod learned;
pub mod move_guard;
mod service;
mod targets;

// The action mask is what an agent may do, defined with what it sees (`star-features`).
pub use service::PolicyService;
pub use star_features::reach::{ReachMask, ReachMaskError, ReachMasker};

use rand::{Rng, SeedableRng};
use star_domain as d;
use star_proto::{IntoStatus, pb};
use star_roadnet::{EdgeIdx, RegionId, Regions, RoadNetwork};
use std::collections::HashMap;
use std::sync::Arc;
use tonic::{Request, Response, Status};

pub const SERVICE_NAME: &str = "star.v1.RebalancingPolicy";
pub const DEFAULT_POLICY: &str = "ha";
/// Version label of the heuristic policies (they have no checkpoint).
pub const HEURISTIC_VERSION: &str = "heuristic-1";

/// Why a `Rebalance` call was refused or failed; mapped to a gRPC status in one place.
#[derive(Debug, thiserror::Error)]
pub enum RebalanceError {
    /// The query breaks the wire contract or does not fit the network (INVALID_ARGUMENT).
    #[error(transparent)]
    Invalid(#[from] d::ValidationError),
    /// The policy needs congestion data the call did not bring (FAILED_PRECONDITION).
    #[error("{0}")]
    NeedsVolumes(String),
    /// The policy exists but this service cannot serve it (UNIMPLEMENTED).
    #[error("{0}")]
    NotServed(String),
    /// The policy's model went away while the call ran (UNAVAILABLE: try again).
    #[error("policy '{0}' was unloaded")]
    Unloaded(String),
    /// The model failed on valid input (INTERNAL).
    #[error("policy '{name}': {message}")]
    Model { name: String, message: String },
}

impl From<RebalanceError> for Status {
    fn from(e: RebalanceError) -> Self {
        match e {
            RebalanceError::Invalid(e) => e.into_status(),
            RebalanceError::NeedsVolumes(m) => Status::failed_precondition(m),
            RebalanceError::NotServed(m) => Status::unimplemented(m),
            RebalanceError::Unloaded(_) => Status::unavailable(e.to_string()),
            RebalanceError::Model { .. } => Status::internal(e.to_string()),
        }
    }
}

/// The policy engine over one network and its regions.
#[derive(Debug)]
pub struct Rebalancer {
    net: Arc<RoadNetwork>,
    regions: Arc<Regions>,
    frame: star_features::observation::ObservationFrame,
    observation_params: star_features::ObservationParams,
    reach_mask: Option<ReachMasker>,
    /// Learned moves that bring the vehicle nearer no open request the rule counts stay
    /// ([`move_guard`]).
    move_guard: Option<move_guard::MoveGuard>,
    /// The `demand` rule: learned moves into a region whose recent unmet demand does not
    /// call for one more vehicle stay ([`demand_guard`]).
    demand_guard: Option<demand_guard::DemandGuard>,
    #[cfg(feature = "torch")]
    learned: Option<Arc<learned::LearnedPolicies>>,
}

impl Rebalancer {
    /// The network this policy's positions and targets are on.
    pub fn network(&self) -> &RoadNetwork {
        &self.net
    }

    pub fn new(net: Arc<RoadNetwork>, regions: Arc<Regions>) -> Self {
        let frame = star_features::observation::ObservationFrame::new(Arc::clone(&net));
        Self {
            net,
            regions,
            frame,
            observation_params: star_features::ObservationParams::default(),
            reach_mask: None,
            move_guard: None,
            demand_guard: None,
            #[cfg(feature = "torch")]
            learned: None,
        }
    }

    /// Keeps a learned policy's vehicle in place unless its move brings it nearer an open
    /// request the rule counts ([`move_guard`]), or, under `demand`, unless its target region's
    /// recent unmet demand calls for one more vehicle ([`demand_guard`]); `None` drives every
    /// move the policy chooses.
    pub fn with_move_guard(mut self, rule: Option<d::MoveGuardRule>) -> Self {
        (self.move_guard, self.demand_guard) = match rule {
            None => (None, None),
            Some(d::MoveGuardRule::Demand) => (None, Some(demand_guard::DemandGuard::new())),
            Some(rule) => (
                Some(move_guard::MoveGuard::new(Arc::clone(&self.net), rule)),
                None,
            ),
        };
        self
    }

    /// Masks the learned policies' actions (see [`ReachMask`]); `None` leaves every region
    /// allowed.
    pub fn with_reach_mask(mut self, mask: Option<ReachMask>) -> Self {
        self.reach_mask = mask
            .map(|mask| ReachMasker::new(Arc::clone(&self.net), Arc::clone(&self.regions), mask));
        self
    }

    /// Per vehicle at `here`, 1 for each region it may be sent to under the reach mask
    /// (`[vehicles × K]`, row-major); `None` without a mask.
    pub fn allowed_regions(&self, here: &[(EdgeIdx, RegionId)]) -> Option<Vec<f32>> {
        Some(self.reach_mask.as_ref()?.allowed(here))
    }

    /// Serves learned policies besides the heuristics.
    #[cfg(feature = "torch")]
    pub fn with_learned(mut self, learned: Arc<learned::LearnedPolicies>) -> Self {
        self.learned = Some(learned);
        self
    }

    /// The normalisation of observations built here (N, W, k) for calls that do not send
    /// their own `observation_params`.
    pub fn with_observation_params(mut self, params: star_features::ObservationParams) -> Self {
        self.observation_params = params;
        self
    }

    fn available(&self) -> String {
        #[allow(unused_mut)]
        let mut names: Vec<String> = d::HeuristicPolicy::ALL
            .iter()
            .map(|h| h.name().to_owned())
            .collect();
        #[cfg(feature = "torch")]
        if let Some(learned) = &self.learned {
            names.extend(learned.names());
        }
        names.join(", ")
    }

    /// Whether `name` is a learned policy loaded here (its requests may need a forecast).
    pub fn is_learned(&self, name: &str) -> bool {
        #[cfg(feature = "torch")]
        if let Some(learned) = &self.learned {
            return learned.contains(name);
        }
        let _ = name;
        false
    }

    fn invalid(field: String, subject: &str, reason: String) -> RebalanceError {
        d::ValidationError::new(field, reason)
            .with_subject(subject)
            .into()
    }

    /// Validates against the network and decides.
    pub fn rebalance(&self, query: &d::RebalanceQuery) -> Result<d::RebalancePlan, RebalanceError> {
        let name = query.policy.as_deref().unwrap_or(DEFAULT_POLICY);
        let heuristic = d::HeuristicPolicy::parse(name);
        if heuristic.is_none() && !self.is_learned(name) {
            return Err(d::ValidationError::new(
                "policy",
                format!(
                    "unknown policy '{}' (available: {})",
                    d::echo_cap(name),
                    self.available()
                ),
            )
            .into());
        }
        let k = self.regions.count();
        let mut here: Vec<(EdgeIdx, RegionId)> = Vec::with_capacity(query.vehicles.len());
        for (i, v) in query.vehicles.iter().enumerate() {
            let field = format!("vehicles[{i}].position.edge_id");
            let edge = self
                .net
                .locate(v.position.edge.as_str(), v.position.offset_m)
                .map_err(|e| Self::invalid(field.clone(), v.vehicle.as_str(), e.to_string()))?;
            let region = self.regions.of_edge(edge).ok_or_else(|| {
                Self::invalid(
                    field,
                    v.vehicle.as_str(),
                    format!(
                        "edge '{}' is outside the network's strongly connected part",
                        v.position.edge
                    ),
                )
            })?;
            here.push((edge, region));
        }
        for (i, h) in query.recent_volumes.iter().enumerate() {
            if h.volumes.len() != k {
                return Err(d::ValidationError::new(
                    format!("recent_volumes[{i}].volumes"),
                    format!("has {} values for {k} regions", h.volumes.len()),
                )
                .into());
            }
        }
        if let Some(f) = &query.forecast
            && f.volumes.len() != k
        {
            return Err(d::ValidationError::new(
                "forecast.volumes",
                format!("has {} values for {k} regions", f.volumes.len()),
            )
            .into());
        }
        let Some(policy) = heuristic else {
            return self.learned_plan(name, query, &here);
        };
        let targets: Vec<RegionId> = match policy {
            d::HeuristicPolicy::None => here.iter().map(|(_, r)| *r).collect(),
            d::HeuristicPolicy::Random => {
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(query.seed);
                here.iter()
                    .map(|_| RegionId(rng.random_range(0..k as u32)))
                    .collect()
            }
            d::HeuristicPolicy::HistoricalAverage => {
                let average = self.average_volumes(query).ok_or_else(|| {
                    RebalanceError::NeedsVolumes(
                        "policy 'ha' needs recent_volumes (or a forecast) to rank regions".into(),
                    )
                })?;
                self.historical_average_targets(&average, &here)
            }
        };
        let mut spreader = self.spreader(&here);
        let decisions = query
            .vehicles
            .iter()
            .zip(&here)
            .zip(targets)
            .map(|((v, (edge, own)), target)| {
                let target_edge = spreader.edge(target, *own, *edge);
                d::RebalanceDecision {
                    vehicle: v.vehicle.clone(),
                    target_region: target.0,
                    target_edge: d::EdgeId(self.net.edge(target_edge).id.clone()),
                    q_values: Vec::new(),
                    attention_weight: None,
                }
            })
            .collect();
        Ok(d::RebalancePlan {
            decisions,
            policy: policy.name().to_owned(),
            model_version: HEURISTIC_VERSION.to_owned(),
        })
    }

    /// o_v per vehicle: the caller's (checked against the vehicles), or built here, shaped
    /// by the call's N, W and k when it sends them (else this service's).
    pub fn observations(
        &self,
        query: &d::RebalanceQuery,
    ) -> Result<Vec<d::Observation>, RebalanceError> {
        let params = query.observation_params.unwrap_or(self.observation_params);
        let dim = star_features::observation::observation_dim(params.nearest_requests);
        if query.observations.is_empty() {
            let open = self
                .frame
                .prepare(&query.open_requests.iter().collect::<Vec<_>>());
            return Ok(query
                .vehicles
                .iter()
                .map(|v| {
                    self.frame.observe(
                        &params,
                        query.now_s,
                        &v.vehicle,
                        &v.position,
                        v.idle_time_s,
                        v.onboard_count,
                        &open,
                    )
                })
                .collect());
        }
        if query.observations.len() != query.vehicles.len() {
            return Err(d::ValidationError::new(
                "observations",
                format!(
                    "has {} entries for {} vehicles (send one per vehicle, or none)",
                    query.observations.len(),
                    query.vehicles.len()
                ),
            )
            .into());
        }
        for (i, (o, v)) in query.observations.iter().zip(&query.vehicles).enumerate() {
            if o.vehicle != v.vehicle {
                return Err(Self::invalid(
                    format!("observations[{i}].vehicle_id"),
                    o.vehicle.as_str(),
                    format!("is not vehicles[{i}] ('{}')", v.vehicle),
                ));
            }
            if o.features.len() != dim || o.features.iter().any(|f| !f.is_finite()) {
                return Err(Self::invalid(
                    format!("observations[{i}].features"),
                    o.vehicle.as_str(),
                    format!("need {dim} finite values, got {}", o.features.len()),
                ));
            }
        }
        Ok(query.observations.clone())
    }

    #[cfg(not(feature = "torch"))]
    fn learned_plan(
        &self,
        name: &str,
        _query: &d::RebalanceQuery,
        _here: &[(EdgeIdx, RegionId)],
    ) -> Result<d::RebalancePlan, RebalanceError> {
        Err(RebalanceError::NotServed(format!(
            "policy '{name}' needs a build with the torch feature"
        )))
    }

    #[cfg(feature = "torch")]
    fn learned_plan(
        &self,
        name: &str,
        query: &d::RebalanceQuery,
        here: &[(EdgeIdx, RegionId)],
    ) -> Result<d::RebalancePlan, RebalanceError> {
        let learned = self
            .learned
            .as_ref()
            .ok_or_else(|| RebalanceError::NotServed(format!("policy '{name}' is not loaded")))?;
        learned.check_envelope(name, query.now_s, query.vehicles.len());
        let forecast = match (&query.forecast, query.recent_volumes.last()) {
            (Some(f), _) => f.volumes.clone(),
            (None, Some(h)) => h.volumes.clone(),
            (None, None) => {
                return Err(RebalanceError::NeedsVolumes(format!(
                    "policy '{name}' needs a forecast or recent_volumes (or a forecaster behind this service)"
                )));
            }
        };
        let observations = self.observations(query)?;
        if observations.is_empty() {
            let version = learned.version(name).unwrap_or_default();
            return Ok(d::RebalancePlan {
                decisions: Vec::new(),
                policy: name.to_owned(),
                model_version: version,
            });
        }
        let features: Vec<&[f32]> = observations.iter().map(|o| o.features.as_slice()).collect();
        let allowed = self.allowed_regions(here);
        let vetoed = self
            .reach_mask
            .as_ref()
            .is_some_and(|m| m.mask().masked_stays);
        let decision = learned
            .decide(
                name,
                &features,
                &forecast,
                allowed.as_deref().filter(|_| !vetoed),
                query.explain,
                query.seed,
            )
            .ok_or_else(|| RebalanceError::Unloaded(name.to_owned()))?
            .map_err(|e| RebalanceError::Model {
                name: name.to_owned(),
                message: e.to_string(),
            })?;
        let mut spreader = self.spreader(here);
        // The open requests' pickup edges, located once for whichever guard runs.
        let pickups: Vec<(&d::Request, EdgeIdx)> =
            if self.move_guard.is_some() || self.demand_guard.is_some() {
                query
                    .open_requests
                    .iter()
                    .filter_map(|r| {
                        let edge = self
                            .net
                            .locate(r.pickup.edge.as_str(), r.pickup.offset_m)
                            .ok()?;
                        Some((r, edge))
                    })
                    .collect()
            } else {
                Vec::new()
            };
        let mut judge = self.move_guard.as_ref().map(|guard| {
            let max_wait_s = query
                .observation_params
                .unwrap_or(self.observation_params)
                .max_wait_s;
            let open: Vec<move_guard::OpenPickup> = pickups
                .iter()
                .map(|(r, edge)| move_guard::OpenPickup {
                    edge: *edge,
                    wait_left_s: max_wait_s - (query.now_s - r.request_time_s).max(0.0),
                })
                .collect();
            let idle: Vec<EdgeIdx> = here.iter().map(|(edge, _)| *edge).collect();
            guard.judge(&open, &idle)
        });
        let mut demand = self.demand_guard.as_ref().map(|guard| {
            let waiting: Vec<(&str, RegionId)> = pickups
                .iter()
                .filter_map(|(r, edge)| Some((r.id.0.as_str(), self.regions.of_edge(*edge)?)))
                .collect();
            let idle: Vec<RegionId> = here.iter().map(|(_, region)| *region).collect();
            guard.call(
                &query.run.0,
                query.now_s,
                &waiting,
                &idle,
                self.regions.count(),
            )
        });
        let decisions = query
            .vehicles
            .iter()
            .zip(here)
            .enumerate()
            .map(|(i, (v, (edge, own)))| {
                let k = self.regions.count();
                let mut target = RegionId(decision.actions[i].min(k as u32 - 1));
                // TD3 picks a point, not among allowed regions, and a veto lets every
                // policy choose freely: a masked choice stays.
                if allowed
                    .as_ref()
                    .is_some_and(|a| a[i * k + target.0 as usize] < 0.5)
                {
                    target = *own;
                }
                let mut target_edge = spreader.edge(target, *own, *edge);
                let kept_by = if let Some(judge) = judge.as_mut() {
                    (!judge.pays(*edge, target_edge)).then(|| judge.rule())
                } else if let Some(judge) = demand.as_mut() {
                    (target_edge != *edge && !judge.pays(*own, target))
                        .then_some(d::MoveGuardRule::Demand)
                } else {
                    None
                };
                if let Some(rule) = kept_by {
                    metrics::counter!(
                        "star_policy_moves_kept_in_place_total",
                        "policy" => name.to_owned(),
                        "rule" => rule.name()
                    )
                    .increment(1);
                    target = *own;
                    target_edge = *edge;
                }
                d::RebalanceDecision {
                    vehicle: v.vehicle.clone(),
                    target_region: target.0,
                    target_edge: d::EdgeId(self.net.edge(target_edge).id.clone()),
                    q_values: decision.q_values.get(i).cloned().unwrap_or_default(),
                    attention_weight: decision.attention.as_ref().and_then(|a| a.get(i).copied()),
                }
            })
            .collect();
        Ok(d::RebalancePlan {
            decisions,
            policy: name.to_owned(),
            model_version: decision.version,
        })
    }
}
