//! The run's types: how the fleet is driven, the loop's configuration, its inputs, sinks and
//! the report it returns.
use crate::metrics::{Metrics, ServedTrip, StepRecord};
use star_domain as d;
use star_events::EventBus;
use star_roadnet::{Regions, RoadNetwork};
use star_storage::Store;
use std::path::PathBuf;
use std::sync::Arc;

/// Where the fleet's taxis stand when the window begins (each on an edge drawn from the
/// known demand: the harness's `SimulationSpec::known_pickups`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FleetStart {
    /// In proportion to pickups: where a perfect rebalancer would have put them, so a short
    /// window measures rebalancing just after one.
    #[default]
    Pickups,
    /// In proportion to drop-offs: where a fleet that has served without rebalancing stands.
    Dropoffs,
    /// Uniformly over the network's usable edges.
    Uniform,
}

impl FleetStart {
    pub const ALL: [Self; 3] = [Self::Pickups, Self::Dropoffs, Self::Uniform];

    pub fn name(self) -> &'static str {
        match self {
            Self::Pickups => "pickups",
            Self::Dropoffs => "dropoffs",
            Self::Uniform => "uniform",
        }
    }
}

/// Why a run stopped. The loop stops on what would leave it running with wrong state; a
/// failed `Dispatch` (the service overloaded or away) is counted and the step goes on.
#[derive(Debug, thiserror::Error)]
pub enum LoopError {
    #[error("bad loop configuration: {0}")]
    Config(String),
    #[error("SUMO: {0}")]
    Sumo(#[from] star_traci::TraciError),
    #[error("store: {0}")]
    Store(#[from] star_storage::StoreError),
    #[error(transparent)]
    Events(#[from] star_events::BusError),
    /// Store or bus writes an outage held back past what the outbox holds or waits for.
    #[error("store/bus: {0}")]
    Undelivered(String),
    /// A call of a decision step failed.
    #[error("decision step {step}: {source}")]
    Service {
        step: u64,
        source: super::ServiceError,
    },
    /// `Dispatch` refused the bridge's request (the bridge's bug) or answered nonsense.
    #[error("dispatch at {now_s} s: {source}")]
    Dispatch {
        now_s: f64,
        source: super::ServiceError,
    },
    /// The dispatcher planned for a vehicle the bridge did not send.
    #[error("the dispatcher planned for unknown vehicle '{0}'")]
    UnknownVehicle(String),
}

#[derive(Debug, Clone)]
pub struct LoopConfig {
    /// C, W, T, N, Δt, the dispatch interval and budget, and the reward's weights.
    pub params: d::StarParameters,
    /// How the fleet is dispatched and rebalanced: `gr` dispatches greedily and sends idle
    /// vehicles to unserved requests itself; every other choice dispatches exactly, then
    /// asks the policy service (`Rebalance`) or the bridge's oracle where idle vehicles go.
    pub policy: d::PolicyChoice,
    pub begin_s: f64,
    pub end_s: f64,
    pub seed: u64,
    /// Send SUMO's live edge travel times with each `Dispatch` (else free-flow times).
    pub live_travel_times: bool,
    /// Ask the policy to explain its decisions and record the STAR attention weights
    /// ([`RunReport::attention`]).
    pub explain: bool,
    /// The run's requests by departure, for [`d::PolicyChoice::Oracle`] only (empty otherwise:
    /// no other policy may know the future).
    pub upcoming_requests: Vec<super::oracle::UpcomingRequest>,
    /// The learned policy's reach mask (the policy applies it; the loop logs each agent's
    /// allowed regions with its transitions for the learner).
    pub reach_mask: Option<star_features::ReachMask>,
    /// What idle fleet vehicles do: SUMO's idle algorithm, and the CO2 of standing.
    pub idle: d::IdleMode,
}

impl LoopConfig {
    pub fn new(policy: d::PolicyChoice, begin_s: f64, end_s: f64, seed: u64) -> Self {
        Self {
            params: d::StarParameters::default(),
            policy,
            begin_s,
            end_s,
            seed,
            live_travel_times: true,
            explain: false,
            upcoming_requests: Vec::new(),
            reach_mask: None,
            idle: d::IdleMode::ParkAnywhere,
        }
    }
}

/// The SUMO side of a run: the network and the files SUMO loads.
#[derive(Debug, Clone)]
pub struct SimulationInputs {
    pub net: Arc<RoadNetwork>,
    pub regions: Arc<Regions>,
    pub net_file: PathBuf,
    /// Fleet, background traffic and persons (requests), in that order.
    pub route_files: Vec<PathBuf>,
    pub fleet: Vec<String>,
    pub scenario_name: String,
    /// Where idle vehicles may park under `--idle parking` (checked on `net`).
    pub parking: Option<Arc<star_scenarios::parking::ParkingPlaces>>,
}

/// Where a run's records go.
#[derive(Debug, Clone)]
pub struct Sinks {
    pub store: Store,
    pub bus: Arc<dyn EventBus>,
}

/// Wall time spent in each part of the loop, seconds.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct LoopTiming {
    pub total_s: f64,
    pub sumo_step_s: f64,
    pub traci_reads_s: f64,
    pub dispatch_s: f64,
    pub forecast_s: f64,
    pub rebalance_s: f64,
    pub records_s: f64,
}

/// Peak resident memory (MiB) at the run's end: the process that ran the loop (with any
/// in-process services, and every other run of a `star eval` sharing it) and its SUMO.
/// `None` where /proc cannot tell (or, for the loop, a bare SUMO run).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct PeakRss {
    pub loop_mib: Option<f64>,
    pub sumo_mib: Option<f64>,
}

#[derive(Debug, Clone, serde::Serialize)]
pub struct RunReport {
    pub run: String,
    pub scenario: String,
    /// Fingerprints of the network and of the regions the run had (what a service started
    /// with `--scenario-from` checks its own against).
    pub network: String,
    pub regions: String,
    pub policy: String,
    pub seed: u64,
    pub begin_s: f64,
    pub end_s: f64,
    /// Where the taxis stood when the window began (`SimulationSpec::fleet_start`).
    pub fleet_start: FleetStart,
    /// What idle fleet vehicles did.
    pub idle_mode: d::IdleMode,
    pub metrics: Metrics,
    pub timing: LoopTiming,
    pub peak_rss_mib: PeakRss,
    pub dispatch_failures: u64,
    /// Dispatch calls whose time budget ran out before the solver's work limits did. Their
    /// answers depend on how fast and how loaded the machine was, so a run with any is not
    /// reproducible run for run; 0 means the same seed gives the same run anywhere (raise
    /// `--dispatch-budget-ms` to get there on a slow machine).
    pub dispatch_timed_out: u64,
    /// Steps whose Rebalance failed (policy down, deadline): no vehicle moved (policy `none`).
    pub rebalance_fallbacks: u64,
    /// Steps whose ObserveVolumes or Predict failed: the last forecast stood in for ĥ_t.
    pub forecast_fallbacks: u64,
    /// The in-process policy service's action mask (`SimulationSpec::reach_mask`), so a
    /// masked run says so in its metrics.json.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reach_mask_s: Option<f64>,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub reach_mask_stays: bool,
    /// The rule by which the in-process policy service kept learned moves that approach no
    /// open request it counts in place (`SimulationSpec::move_guard`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub move_guard: Option<d::MoveGuardRule>,
    /// Where the run stood against the training envelope of the learned policy it served
    /// (absent for a heuristic policy).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub training_envelope: Option<star_domain::EnvelopeCheck>,
    /// The most store and bus writes an outage held back at once (0: none was ever late).
    pub held_back_writes_max: u64,
    /// Write attempts that found the store or bus unavailable (retried later).
    pub failed_write_attempts: u64,
    /// Rejected requests whose person SUMO still listed a second later (0 unless removal failed).
    pub rejected_still_in_sumo: u64,
    #[serde(skip)]
    pub steps: Vec<StepRecord>,
    /// Every served passenger's measured wait and ride, for checks against W and T.
    #[serde(skip)]
    pub trips: Vec<(String, ServedTrip)>,
    /// With `LoopConfig::explain` and a policy that has attention: one record per decision.
    #[serde(skip)]
    pub attention: Vec<AttentionRecord>,
}

impl RunReport {
    /// What the run was, as a learned policy's training envelope records it.
    pub fn conditions(&self) -> star_domain::RunConditions {
        star_domain::RunConditions {
            scenario: self.scenario.clone(),
            begin_s: self.begin_s,
            end_s: self.end_s,
            fleet: self.metrics.fleet_size,
            requests: self.metrics.requests_received as usize,
            idle: self.idle_mode,
        }
    }
}

/// One vehicle's STAR attention weight at a decision step, with what the paper relates it to
/// (its Fig. 5): the congestion of the vehicle's region and its distance to the nearest open
/// request.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AttentionRecord {
    pub step: u64,
    pub vehicle: String,
    /// α_v × the number of agents deciding: 1 is a uniform share.
    pub relative_weight: f64,
    pub agents: usize,
    /// ĥ of the vehicle's region over the mean ĥ.
    pub relative_congestion: f64,
    /// Straight-line distance to the nearest open request's pickup, metres (None: no request).
    pub nearest_request_m: Option<f64>,
}
