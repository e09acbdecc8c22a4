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
#[cfg(feature = "torch")]
pub mod learned;
pub mod move_guard;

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

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Heuristic {
    None,
    Random,
    HistoricalAverage,
}

impl Heuristic {
    /// One of [`d::HEURISTIC_POLICIES`].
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

/// Action masking for learned policies: a vehicle may stay in its region or go to a region
/// whose nearest target edge it reaches within `reach_s` at free flow (the planner's
/// junction waits included). A region farther than that cannot pay: the requests it holds
/// now have been served or given up by the time the vehicle would arrive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachMask {
    pub reach_s: f64,
    /// A vehicle whose chosen region is masked stays, instead of taking its best allowed
    /// region (a veto on the policy's own choice rather than a constraint on it).
    pub masked_stays: bool,
}

impl ReachMask {
    /// The mask's time must be a positive number of seconds (named as its flag).
    pub fn validate(&self) -> Result<(), String> {
        if self.reach_s.is_finite() && self.reach_s > 0.0 {
            Ok(())
        } else {
            Err(format!(
                "--reach-mask: need a positive number of seconds, got {}",
                self.reach_s
            ))
        }
    }
}

/// A [`ReachMask`] over one network and its regions: which regions each vehicle may be sent
/// to. The policy that applies it and the simulator that logs it for the learner share it,
/// so training bootstraps from exactly the actions the policy could take.
#[derive(Debug, Clone)]
pub struct ReachMasker {
    net: Arc<RoadNetwork>,
    regions: Arc<Regions>,
    mask: ReachMask,
    weights: star_roadnet::EdgeWeights,
}

impl ReachMasker {
    pub fn new(net: Arc<RoadNetwork>, regions: Arc<Regions>, mask: ReachMask) -> Self {
        let weights = net.free_flow();
        Self {
            net,
            regions,
            mask,
            weights,
        }
    }

    pub fn mask(&self) -> ReachMask {
        self.mask
    }

    /// Per vehicle at `here`, 1 for each region it may be sent to (`[vehicles × K]`,
    /// row-major): its own region, and those whose nearest target edge it reaches in time.
    pub fn allowed(&self, here: &[(EdgeIdx, RegionId)]) -> Vec<f32> {
        let k = self.regions.count();
        let mut allowed = vec![0.0f32; here.len() * k];
        let mut by_edge: HashMap<EdgeIdx, Vec<f32>> = HashMap::new();
        for (i, (edge, own)) in here.iter().enumerate() {
            let row = by_edge.entry(*edge).or_insert_with(|| {
                let (time, _) = star_roadnet::dijkstra_from(&self.net, &self.weights, *edge);
                self.regions
                    .iter()
                    .map(|r| {
                        let nearest = self
                            .regions
                            .targets(r)
                            .iter()
                            .map(|t| if t == edge { 0.0 } else { time[t.index()] })
                            .fold(f32::INFINITY, f32::min);
                        f32::from(u8::from(f64::from(nearest) <= self.mask.reach_s))
                    })
                    .collect()
            });
            allowed[i * k..(i + 1) * k].copy_from_slice(row);
            allowed[i * k + own.0 as usize] = 1.0;
        }
        allowed
    }

    /// [`Self::allowed`] as each vehicle's allowed region ids (how transitions log it).
    pub fn allowed_ids(&self, here: &[(EdgeIdx, RegionId)]) -> Vec<Vec<u32>> {
        let k = self.regions.count();
        self.allowed(here)
            .chunks(k.max(1))
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|(_, a)| **a > 0.5)
                    .map(|(r, _)| r as u32)
                    .collect()
            })
            .collect()
    }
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
        let mut names: Vec<String> = d::HEURISTIC_POLICIES
            .iter()
            .map(|n| (*n).to_owned())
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
        let heuristic = Heuristic::parse(name);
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
            Heuristic::None => here.iter().map(|(_, r)| *r).collect(),
            Heuristic::Random => {
                let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(query.seed);
                here.iter()
                    .map(|_| RegionId(rng.random_range(0..k as u32)))
                    .collect()
            }
            Heuristic::HistoricalAverage => {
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

    /// HA's region per vehicle. Candidates are the regions where requests appear (all, when
    /// the regions know no demand). A vehicle in a candidate region no more congested than
    /// the candidates' median stays; the others go to the least congested candidates, each
    /// region taking as many vehicles as its target edges hold
    /// ([`Regions::VEHICLES_PER_TARGET_EDGE`] each) before the next one is used, nearer
    /// regions first among equals.
    fn historical_average_targets(
        &self,
        average: &[f64],
        here: &[(EdgeIdx, RegionId)],
    ) -> Vec<RegionId> {
        let mut candidates: Vec<RegionId> = self
            .regions
            .iter()
            .filter(|r| self.regions.has_demand(*r))
            .collect();
        if candidates.is_empty() {
            candidates = self.regions.iter().collect();
        }
        let mut by_volume: Vec<f64> = candidates.iter().map(|r| average[r.0 as usize]).collect();
        by_volume.sort_by(f64::total_cmp);
        let median = by_volume[by_volume.len() / 2];
        let mut room: Vec<usize> = self
            .regions
            .iter()
            .map(|r| self.regions.targets(r).len() * Regions::VEHICLES_PER_TARGET_EDGE)
            .collect();
        here.iter()
            .map(|(edge, own)| {
                if candidates.contains(own) && average[own.0 as usize] <= median {
                    return *own;
                }
                let origin = self.net.edge(*edge).midpoint();
                let distance = |r: RegionId| {
                    let c = self.regions.centroid(r);
                    (c.x - origin.x).hypot(c.y - origin.y)
                };
                let best = candidates
                    .iter()
                    .copied()
                    .filter(|r| room[r.0 as usize] > 0)
                    .min_by(|a, b| {
                        average[a.0 as usize]
                            .total_cmp(&average[b.0 as usize])
                            .then(distance(*a).total_cmp(&distance(*b)))
                    })
                    .unwrap_or(*own);
                if best != *own {
                    room[best.0 as usize] = room[best.0 as usize].saturating_sub(1);
                }
                best
            })
            .collect()
    }

    /// Hands out target edges for one call: vehicles already standing on a target count
    /// towards its cap.
    fn spreader(&self, here: &[(EdgeIdx, RegionId)]) -> TargetSpreader<'_> {
        let mut load = HashMap::new();
        for (edge, _) in here {
            *load.entry(*edge).or_default() += 1;
        }
        TargetSpreader {
            net: &self.net,
            regions: &self.regions,
            load,
        }
    }
}

/// Target edges of one `Rebalance` call, nearest-free-first with
/// [`Regions::VEHICLES_PER_TARGET_EDGE`] vehicles per edge.
struct TargetSpreader<'a> {
    net: &'a RoadNetwork,
    regions: &'a Regions,
    load: HashMap<EdgeIdx, usize>,
}

impl TargetSpreader<'_> {
    /// The edge a vehicle on `edge` (in region `own`) is sent to for region `target`: its own
    /// edge when it stays in its region, else the nearest target edge with room (when every
    /// one is full, the least loaded).
    fn edge(&mut self, target: RegionId, own: RegionId, edge: EdgeIdx) -> EdgeIdx {
        if target == own {
            return edge;
        }
        let from = self.net.edge(edge).midpoint();
        let chosen = self
            .regions
            .pick_target(
                self.net,
                target,
                from,
                &self.load,
                Regions::VEHICLES_PER_TARGET_EDGE,
            )
            .unwrap_or_else(|| {
                *self
                    .regions
                    .targets(target)
                    .iter()
                    .min_by_key(|e| self.load.get(e).copied().unwrap_or(0))
                    .expect("every region has a target")
            });
        *self.load.entry(chosen).or_default() += 1;
        if let Some(n) = self.load.get_mut(&edge) {
            *n = n.saturating_sub(1);
        }
        chosen
    }
}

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
            net.match_to_edge(lat, lon, heading, max_distance)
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
