use crate::{Observation, RunId, VehicleId};
use serde::{Deserialize, Serialize};

/// The global state s_t = (ĥ_t, (o_v)_v) of the rebalancing agents.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct GlobalState {
    /// Forecast regional volumes ĥ_t, one per region.
    pub forecast: Vec<f64>,
    /// Local observations of the vehicles that acted.
    pub observations: Vec<Observation>,
    /// The operator's own vehicles (moving or parked) per km of road in each region, kept
    /// apart from the background volumes h_t that `forecast` and the forecaster see. Empty in
    /// transitions logged before it existed; no learner reads it yet.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub fleet_per_km: Vec<f64>,
    /// Under a reach mask, the regions each observation's vehicle could be sent to (in the
    /// order of `observations`), so a learner bootstraps only from actions the policy could
    /// take. Empty: every region was allowed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub allowed_regions: Vec<Vec<u32>>,
}

/// One agent's decision: drive to `region`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AgentAction {
    pub vehicle: VehicleId,
    pub region: u32,
}

/// r_t = w1·r_idle + w2·r_sr, with its parts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Reward {
    pub total: f64,
    pub idle: f64,
    pub service_rate: f64,
}

/// The service rate: requests picked up / requests received; `None` before any request. The
/// metric, the reward's r_sr and the progress displays all use this one formula.
pub fn service_rate(served: u64, received: u64) -> Option<f64> {
    (received > 0).then(|| served as f64 / received as f64)
}

/// One vehicle's own part of r_t, for learners that reward each vehicle alone (DeepPool):
/// r_v = w1·r_idle,v + w2·pickups_v, where r_idle,v = −tanh(γ(τ_v − δ)) while it idles and
/// pickups_v counts the passengers it picked up during the step (minus w3 · (its CO2 of the
/// step − κ · pickups_v) when the reward prices CO2). Vehicles whose parts are all zero are left out of a
/// transition's list; the idle parts of the others sum to the step's r_idle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleReward {
    pub vehicle: VehicleId,
    pub total: f64,
    pub idle: f64,
    pub pickups: u32,
}

/// (s_{t-1}, a_{t-1}, r_t, s_t) of one decision step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Transition {
    pub run: RunId,
    pub step: u64,
    pub state: GlobalState,
    pub actions: Vec<AgentAction>,
    pub reward: Reward,
    /// Each vehicle's own reward for the same step (empty in rows logged before it existed).
    #[serde(default)]
    pub vehicle_rewards: Vec<VehicleReward>,
    pub next_state: GlobalState,
}
