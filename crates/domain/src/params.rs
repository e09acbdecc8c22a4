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

/// Parameters of the STAR decision loop (paper Table 4). Configuration, not constants.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StarParameters {
    pub limits: ServiceLimits,
    /// A vehicle idle longer than this is rebalanced (N), seconds.
    pub rebalance_idle_threshold_s: f64,
    /// Decision step Δt, seconds.
    pub step_s: f64,
    /// Steps of history the forecaster reads (N_h).
    pub history_steps: u32,
    /// Steps the forecaster predicts (N_p).
    pub horizon_steps: u32,
    /// Regions (K).
    pub regions: u32,
    /// Nearest unassigned requests in an observation (k).
    pub nearest_requests: u32,
    /// Reward weight of the idle term (w1).
    pub idle_reward_weight: f64,
    /// Reward weight of the service-rate term (w2).
    pub service_rate_reward_weight: f64,
    /// Our addition, 0 in the paper: reward per kg of CO2 the fleet emitted during the step,
    /// subtracted (r_t = w1·r_idle + w2·r_sr − w3·ΔCO2), so that driving has a price.
    #[serde(default)]
    pub co2_reward_weight_per_kg: f64,
}

impl Default for StarParameters {
    fn default() -> Self {
        Self {
            limits: ServiceLimits::default(),
            rebalance_idle_threshold_s: 180.0,
            step_s: 90.0,
            history_steps: 12,
            horizon_steps: 1,
            regions: 13,
            nearest_requests: 3,
            idle_reward_weight: 0.5,
            service_rate_reward_weight: 0.5,
            co2_reward_weight_per_kg: 0.0,
        }
    }
}

impl StarParameters {
    /// The paper's relaxed sensitivity setting: (W, T, N) = (5, 7, 5) min.
    pub fn relaxed() -> Self {
        Self {
            limits: ServiceLimits::relaxed(),
            rebalance_idle_threshold_s: 300.0,
            ..Self::default()
        }
    }
}
