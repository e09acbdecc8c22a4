use crate::{EdgeId, Position, RegionVolumes, Request, RunId, VehicleId};
use serde::{Deserialize, Serialize};

/// The policies, named once: the heuristics the policy service always serves, the learned
/// kinds (`star-marl`; served with the `torch` feature) and greedy rebalancing `gr` (the
/// dispatcher's greedy assignment plus idle vehicles sent to unserved requests, run by the
/// bridge).
pub const HEURISTIC_POLICIES: [&str; 3] = ["none", "random", "ha"];
pub const LEARNED_POLICIES: [&str; 5] = ["star", "qmix", "dqn", "td3", "deeppool"];
pub const GREEDY_REBALANCING: &str = "gr";
/// The bridge's yardstick that knows every request before it is made (evaluation only:
/// how much rebalancing can buy at all; `star_sumo_bridge::closed_loop::oracle`).
pub const ORACLE_REBALANCING: &str = "oracle";
/// The yardstick that also prices each move: it moves only for a passenger no vehicle (idle
/// or freeing up) would serve anyway, and who costs less CO2 than the run's average so far.
pub const ORACLE_ECO_REBALANCING: &str = "oracle-eco";
/// Every policy `star sim --policy` takes.
pub const ALL_POLICIES: [&str; 11] = [
    "none",
    "random",
    "ha",
    "gr",
    "oracle",
    "oracle-eco",
    "star",
    "qmix",
    "dqn",
    "td3",
    "deeppool",
];

/// The safety net for a learned policy served outside the conditions it was trained in
/// (`star_policy::move_guard`): which of its moves are driven. Either way a move is driven
/// only if its target edge is nearer, at free flow, than the vehicle's own edge to the pickup
/// of some open request the rule counts:
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MoveGuardRule {
    /// every open request;
    Nearer,
    /// only an open request no idle vehicle reaches, where it stands, within the wait it has
    /// left (what the `oracle-eco` yardstick asks of the future, asked of the present).
    Unserved,
    /// not a waiting request but the demand left waiting: a move into another region is
    /// driven only if the requests seen waiting there over the run's last hour, at their
    /// rate, bring at least one passenger in the next 10 minutes for each vehicle standing
    /// idle there, this one and any sent there earlier in the call included.
    Demand,
}

impl MoveGuardRule {
    pub const ALL: [MoveGuardRule; 3] = [
        MoveGuardRule::Nearer,
        MoveGuardRule::Unserved,
        MoveGuardRule::Demand,
    ];

    pub fn name(self) -> &'static str {
        match self {
            MoveGuardRule::Nearer => "nearer",
            MoveGuardRule::Unserved => "unserved",
            MoveGuardRule::Demand => "demand",
        }
    }

    /// The rule named `name`; the error lists the names.
    pub fn parse(name: &str) -> Result<Self, crate::ParseError> {
        Self::ALL
            .into_iter()
            .find(|r| r.name() == name)
            .ok_or_else(|| crate::ParseError::one_of(&Self::ALL.map(Self::name), name))
    }
}

impl std::fmt::Display for MoveGuardRule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A caller's `--move-guard=RULE|off`: a rule, or `off` (every learned move driven, even for a
/// checkpoint shipped with a rule). A caller who says nothing gets the checkpoint's rule
/// (`PolicyMeta::move_guard`), so the choice is kept apart from the rule it resolves to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MoveGuardChoice {
    Off,
    Rule(MoveGuardRule),
}

impl MoveGuardChoice {
    /// `off` or a rule's name; the error lists them all.
    pub fn parse(name: &str) -> Result<Self, crate::ParseError> {
        if name == "off" {
            return Ok(Self::Off);
        }
        MoveGuardRule::parse(name).map(Self::Rule).map_err(|_| {
            let mut names = MoveGuardRule::ALL.map(MoveGuardRule::name).to_vec();
            names.push("off");
            crate::ParseError::one_of(&names, name)
        })
    }

    /// The rule applied (`None` for `off`).
    pub fn rule(self) -> Option<MoveGuardRule> {
        match self {
            Self::Off => None,
            Self::Rule(rule) => Some(rule),
        }
    }

    /// What `caller` chose, or else the rule the checkpoint ships with (`None`: unguarded).
    pub fn resolve(
        caller: Option<Self>,
        checkpoint: Option<MoveGuardRule>,
    ) -> Option<MoveGuardRule> {
        caller.map_or(checkpoint, Self::rule)
    }
}

/// An idle vehicle's part of the rebalancing state: ξ_v = (location, τ_v, b_v).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IdleVehicle {
    pub vehicle: VehicleId,
    pub position: Position,
    pub idle_time_s: f64,
    pub onboard_count: u32,
}

/// What shapes an observation o_v (its normalisation and length): N, W and k. They travel
/// with each Rebalance call, so a service that builds observations normalises them as the
/// run that logs them does.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ObservationParams {
    /// N: the idle time after which a vehicle is rebalanced, seconds.
    pub idle_threshold_s: f64,
    /// W: the maximum wait, seconds.
    pub max_wait_s: f64,
    /// k: request slots.
    pub nearest_requests: usize,
}

impl ObservationParams {
    /// The most request slots an observation may have (bounds the work per call).
    pub const MAX_NEAREST_REQUESTS: usize = 64;
}

impl From<&crate::StarParameters> for ObservationParams {
    fn from(params: &crate::StarParameters) -> Self {
        Self {
            idle_threshold_s: params.rebalance_idle_threshold_s,
            max_wait_s: params.limits.max_wait_s,
            nearest_requests: params.nearest_requests as usize,
        }
    }
}

impl Default for ObservationParams {
    fn default() -> Self {
        Self::from(&crate::StarParameters::default())
    }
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
    /// N, W and k of the caller's run; `None`: the service's own.
    pub observation_params: Option<ObservationParams>,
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
