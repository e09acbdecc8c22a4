use crate::{EdgeId, Position, RegionVolumes, Request, RunId, VehicleId};
use serde::{Deserialize, Serialize};

/// A rule-based policy the policy service always serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HeuristicPolicy {
    /// No rebalancing: idle vehicles do what the run's idle mode makes them do.
    None,
    /// Each idle vehicle to a uniformly drawn region.
    Random,
    /// `ha`: idle vehicles to the regions of highest historical-average volume.
    HistoricalAverage,
}

impl HeuristicPolicy {
    pub const ALL: [Self; 3] = [Self::None, Self::Random, Self::HistoricalAverage];

    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Random => "random",
            Self::HistoricalAverage => "ha",
        }
    }

    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// A learned rebalancing kind (`star-marl`; served with the `torch` feature, or from plain
/// weights by the light build).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LearnedPolicy {
    Star,
    Qmix,
    Dqn,
    Td3,
    DeepPool,
}

impl LearnedPolicy {
    pub const ALL: [Self; 5] = [Self::Star, Self::Qmix, Self::Dqn, Self::Td3, Self::DeepPool];

    pub fn name(self) -> &'static str {
        match self {
            Self::Star => "star",
            Self::Qmix => "qmix",
            Self::Dqn => "dqn",
            Self::Td3 => "td3",
            Self::DeepPool => "deeppool",
        }
    }

    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// How a run's fleet is rebalanced: the one list of policies, parsed where a name enters
/// (a flag, an eval entry) and matched on everywhere after.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PolicyChoice {
    /// The exact dispatcher, then `Rebalance` with a rule-based policy.
    Heuristic(HeuristicPolicy),
    /// The exact dispatcher, then `Rebalance` with a learned policy.
    Learned(LearnedPolicy),
    /// `gr`, the paper's greedy baseline: the dispatcher's greedy mode, whose second phase
    /// sends idle vehicles to unserved requests; no separate rebalancing (run by the bridge).
    Greedy,
    /// The bridge's yardstick that knows every request before it is made (evaluation only:
    /// how much rebalancing can buy at all; `star_sumo_bridge::closed_loop::oracle`). With
    /// `priced` (`oracle-eco`) it also prices each move: it moves only for a passenger no
    /// vehicle (idle or freeing up) would serve anyway, and who costs less CO2 than the run's
    /// average so far.
    Oracle { priced: bool },
}

impl PolicyChoice {
    pub const NONE: Self = Self::Heuristic(HeuristicPolicy::None);

    /// Every policy `star sim --policy` takes, in the order its help lists them.
    pub const ALL: [Self; 11] = [
        Self::Heuristic(HeuristicPolicy::None),
        Self::Heuristic(HeuristicPolicy::Random),
        Self::Heuristic(HeuristicPolicy::HistoricalAverage),
        Self::Greedy,
        Self::Oracle { priced: false },
        Self::Oracle { priced: true },
        Self::Learned(LearnedPolicy::Star),
        Self::Learned(LearnedPolicy::Qmix),
        Self::Learned(LearnedPolicy::Dqn),
        Self::Learned(LearnedPolicy::Td3),
        Self::Learned(LearnedPolicy::DeepPool),
    ];

    /// The names of [`Self::ALL`] (for a flag's possible values).
    pub fn names() -> [&'static str; 11] {
        Self::ALL.map(Self::name)
    }

    pub fn name(self) -> &'static str {
        match self {
            Self::Heuristic(h) => h.name(),
            Self::Learned(l) => l.name(),
            Self::Greedy => "gr",
            Self::Oracle { priced: false } => "oracle",
            Self::Oracle { priced: true } => "oracle-eco",
        }
    }

    /// The policy named `name`; the error lists the names.
    pub fn parse(name: &str) -> Result<Self, crate::ParseError> {
        Self::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| crate::ParseError::one_of(&Self::names(), name))
    }

    /// The name a `Rebalance` call carries, for the policies the policy service serves.
    pub fn rebalance_name(self) -> Option<&'static str> {
        match self {
            Self::Heuristic(_) | Self::Learned(_) => Some(self.name()),
            Self::Greedy | Self::Oracle { .. } => None,
        }
    }

    pub fn learned(self) -> Option<LearnedPolicy> {
        match self {
            Self::Learned(l) => Some(l),
            _ => None,
        }
    }
}

impl std::fmt::Display for HeuristicPolicy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::fmt::Display for LearnedPolicy {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::fmt::Display for PolicyChoice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for PolicyChoice {
    type Err = crate::ParseError;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Self::parse(name)
    }
}

impl PartialEq<&str> for PolicyChoice {
    fn eq(&self, name: &&str) -> bool {
        self.name() == *name
    }
}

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
