use crate::RunId;
use serde::{Deserialize, Serialize};

/// Vehicle counts per region for one decision step (the paper's h_t).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegionVolumes {
    pub step: u64,
    pub time_s: f64,
    /// One value per region, indexed by region id.
    pub volumes: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PredictQuery {
    pub run: RunId,
    /// Oldest first; empty means "the run's rolling window".
    pub history: Vec<RegionVolumes>,
    /// `None`: the model's horizon.
    pub horizon_steps: Option<u32>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ForecastSource {
    Model,
    HistoricalAverage,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Forecast {
    pub steps: Vec<RegionVolumes>,
    pub model_version: String,
    pub source: ForecastSource,
    pub fallback_reason: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VolumeObservation {
    pub run: RunId,
    pub observed: RegionVolumes,
}
