use crate::{EdgeId, Position, RegionVolumes, Request, RunId, VehicleId};
use serde::{Deserialize, Serialize};

/// An idle vehicle's part of the rebalancing state: ξ_v = (location, τ_v, b_v).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IdleVehicle {
    pub vehicle: VehicleId,
    pub position: Position,
    pub idle_time_s: f64,
    pub onboard_count: u32,
}

/// A local observation o_v built by the caller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    pub vehicle: VehicleId,
    pub features: Vec<f32>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RebalanceQuery {
    pub run: RunId,
    pub now_s: f64,
    /// `None`: the server's default policy.
    pub policy: Option<String>,
    pub vehicles: Vec<IdleVehicle>,
    pub open_requests: Vec<Request>,
    pub observations: Vec<Observation>,
    pub forecast: Option<RegionVolumes>,
    pub explain: bool,
    pub seed: u64,
    /// Observed volumes of the last N_h steps, oldest first.
    pub recent_volumes: Vec<RegionVolumes>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RebalanceDecision {
    pub vehicle: VehicleId,
    pub target_region: u32,
    pub target_edge: EdgeId,
    pub q_values: Vec<f32>,
    pub attention_weight: Option<f32>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RebalancePlan {
    pub decisions: Vec<RebalanceDecision>,
    pub policy: String,
    pub model_version: String,
}
