use serde::{Deserialize, Serialize};

/// Hard service-quality limits of the dispatcher (paper Eq. 3-8).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ServiceLimits {
    /// Seats per vehicle (C).
    pub capacity: u32,
    /// Maximum pickup time − request time (W), seconds.
    pub max_wait_s: f64,
    /// Maximum ride time − direct ride time (T), seconds.
    pub max_detour_s: f64,
}

impl ServiceLimits {
    pub const DEFAULT_CAPACITY: u32 = 3;
    pub const DEFAULT_MAX_WAIT_S: f64 = 180.0;
    pub const DEFAULT_MAX_DETOUR_S: f64 = 300.0;

    /// The relaxed setting of the paper's sensitivity study: W = 5 min, T = 7 min.
    pub fn relaxed() -> Self {
        Self {
            capacity: Self::DEFAULT_CAPACITY,
            max_wait_s: 300.0,
            max_detour_s: 420.0,
        }
    }
}

impl Default for ServiceLimits {
    fn default() -> Self {
        Self {
            capacity: Self::DEFAULT_CAPACITY,
            max_wait_s: Self::DEFAULT_MAX_WAIT_S,
            max_detour_s: Self::DEFAULT_MAX_DETOUR_S,
        }
    }
}

/// Parameters of the STAR decision loop (paper Table 4). Configuration, not constants: each
/// has one named default here, and the whole struct is logged with every run (fields added
/// later read as their defaults from older runs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct StarParameters {
    pub limits: ServiceLimits,
    /// A vehicle idle longer than this is rebalanced (N), seconds.
    pub rebalance_idle_threshold_s: f64,
    /// Decision step Δt, seconds (rebalancing and logging; not SUMO's 1 s step).
    pub step_s: f64,
    /// Seconds between dispatches, a multiple of SUMO's step and at most Δt.
    pub dispatch_interval_s: f64,
    /// Solver budget per `Dispatch` call, milliseconds: the clock that backs up the two
    /// work limits below.
    pub dispatch_budget_ms: u64,
    /// The exact dispatch's work limit on enumeration: shared trips whose stop order is
    /// searched per vehicle. Work limits, unlike the clock, give the same answer to the same
    /// problem on any machine, so a run's seed fixes the run.
    pub dispatch_shared_trips_per_vehicle: u32,
    /// The exact dispatch's work limit on its ILP: branch-and-bound nodes.
    pub dispatch_ilp_max_nodes: u32,
    /// Steps of history the forecaster reads (N_h).
    pub history_steps: u32,
    /// Nearest unassigned requests in an observation (k).
    pub nearest_requests: u32,
    /// Reward weight of the idle term (w1).
    pub idle_reward_weight: f64,
    /// Reward weight of the service-rate term (w2).
    pub service_rate_reward_weight: f64,
    /// γ of r_idle = −Σ tanh(γ(τ_v − δ)), per second.
    pub idle_reward_gamma_per_s: f64,
    /// δ of r_idle, seconds: idling shorter than this is rewarded, longer penalised.
    pub idle_reward_delta_s: f64,
    /// Our addition, 0 in the paper: reward per kg of CO2 the fleet emitted during the step,
    /// subtracted (r_t = w1·r_idle + w2·r_sr − w3·ΔCO2), so that driving has a price.
    pub co2_reward_weight_per_kg: f64,
    /// Our addition, 0 by default: kg of CO2 each pickup is credited against the price w3
    /// (r_v = … − w3·(CO2_v − κ·pickups_v)). Without it the CO2 price charges a served
    /// passenger the whole trip's CO2, so the reward prefers fewer passengers; with κ a
    /// reference CO2 per passenger (e.g. `none`'s), a passenger pays exactly when it costs
    /// less than that, the condition under which CO2 per passenger falls.
    pub passenger_credit_kg: f64,
}

impl StarParameters {
    pub const DEFAULT_REBALANCE_IDLE_THRESHOLD_S: f64 = 180.0;
    pub const DEFAULT_STEP_S: f64 = 90.0;
    /// Dispatch every 30 s: a request waits 15 s on average before it is first planned, not
    /// Δt/2 = 45 s of its 180 s wait limit.
    pub const DEFAULT_DISPATCH_INTERVAL_S: f64 = 30.0;
    pub const DEFAULT_DISPATCH_BUDGET_MS: u64 = 1_000;
    pub const DEFAULT_DISPATCH_SHARED_TRIPS_PER_VEHICLE: u32 = 1_000;
    pub const DEFAULT_DISPATCH_ILP_MAX_NODES: u32 = 500;
    pub const DEFAULT_HISTORY_STEPS: u32 = 12;
    pub const DEFAULT_NEAREST_REQUESTS: u32 = 3;
    pub const DEFAULT_IDLE_REWARD_GAMMA_PER_S: f64 = 1.0 / 60.0;

    /// How runs and checkpoints name the reward these parameters log: `paper` (no CO2
    /// price, Eq. 14–16) or `eco` with its price w3.
    pub fn reward_name(&self) -> String {
        let (w3, kappa) = (self.co2_reward_weight_per_kg, self.passenger_credit_kg);
        if w3 == 0.0 {
            "paper".into()
        } else if kappa == 0.0 {
            format!("eco (w3 = {w3:.4} per kg CO2)")
        } else {
            format!("eco (w3 = {w3:.4} per kg CO2, {kappa:.3} kg credited per pickup)")
        }
    }

    /// The dispatch budget as a duration.
    pub fn dispatch_budget(&self) -> std::time::Duration {
        std::time::Duration::from_millis(self.dispatch_budget_ms)
    }
}

impl Default for StarParameters {
    fn default() -> Self {
        Self {
            limits: ServiceLimits::default(),
            rebalance_idle_threshold_s: Self::DEFAULT_REBALANCE_IDLE_THRESHOLD_S,
            step_s: Self::DEFAULT_STEP_S,
            dispatch_interval_s: Self::DEFAULT_DISPATCH_INTERVAL_S,
            dispatch_budget_ms: Self::DEFAULT_DISPATCH_BUDGET_MS,
            dispatch_shared_trips_per_vehicle: Self::DEFAULT_DISPATCH_SHARED_TRIPS_PER_VEHICLE,
            dispatch_ilp_max_nodes: Self::DEFAULT_DISPATCH_ILP_MAX_NODES,
            history_steps: Self::DEFAULT_HISTORY_STEPS,
            nearest_requests: Self::DEFAULT_NEAREST_REQUESTS,
            idle_reward_weight: 0.5,
            service_rate_reward_weight: 0.5,
            idle_reward_gamma_per_s: Self::DEFAULT_IDLE_REWARD_GAMMA_PER_S,
            // δ = N: a vehicle is paid to idle until it is due for rebalancing.
            idle_reward_delta_s: Self::DEFAULT_REBALANCE_IDLE_THRESHOLD_S,
            co2_reward_weight_per_kg: 0.0,
            passenger_credit_kg: 0.0,
        }
    }
}

impl StarParameters {
    /// The paper's relaxed sensitivity setting: (W, T, N) = (5, 7, 5) min.
    pub fn relaxed() -> Self {
        Self {
            limits: ServiceLimits::relaxed(),
            rebalance_idle_threshold_s: 300.0,
            idle_reward_delta_s: 300.0,
            ..Self::default()
        }
    }
}
