//! The `Forecast` gRPC service: a rolling window of the last N_h observed steps per run, and
//! ĥ from the STGCN once a checkpoint is loaded and the window is full; until then the mean
//! of the known steps (source `HISTORICAL_AVERAGE`, with the reason).
//!
//! A checkpoint is a pair `NAME.safetensors` (weights and normalisation) + `NAME.json`
//! ([`CheckpointMeta`]); [`Forecaster::load_checkpoint`] swaps it in under a lock, so requests
//! in flight finish on the old model and none is dropped.
use crate::graph::Matrix;
use crate::model::{Stgcn, StgcnConfig};
use star_domain as d;
use star_proto::{IntoStatus, pb};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::sync::{Arc, Mutex};
use tonic::{Request, Response, Status};

pub const SERVICE_NAME: &str = "star.v1.Forecast";

/// What a checkpoint's JSON side file says.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CheckpointMeta {
    pub version: String,
    pub config: StgcnConfig,
}

#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    #[error("{file}: {message}")]
    File { file: String, message: String },
    #[error("checkpoint {version} does not fit this service: {message}")]
    Mismatch { version: String, message: String },
}

/// Writes `NAME.safetensors` and `NAME.json` for `model` (whose weights live in `vs`).
pub fn save_checkpoint(vs: &tch::nn::VarStore, model: &Stgcn, stem: &Path, version: &str) -> Result<(), CheckpointError> {
    let file_error = |file: &Path, e: &dyn std::fmt::Display| CheckpointError::File { file: file.display().to_string(), message: e.to_string() };
    let weights = stem.with_extension("safetensors");
    vs.save(&weights).map_err(|e| file_error(&weights, &e))?;
    let meta = stem.with_extension("json");
    let meta_json = CheckpointMeta { version: version.to_owned(), config: model.config.clone() };
    let json = serde_json::to_string_pretty(&meta_json).expect("plain data");
    std::fs::write(&meta, json).map_err(|e| file_error(&meta, &e))
}

struct LoadedModel {
    // Keeps the weights alive: the model's tensors live in this store.
    _vs: tch::nn::VarStore,
    model: Stgcn,
    version: String,
}

/// The forecasting engine: windows per run, and the model when one is loaded.
pub struct Forecaster {
    regions: usize,
    history_steps: usize,
    basis: Vec<Matrix>,
    windows: Mutex<HashMap<d::RunId, BTreeMap<u64, d::RegionVolumes>>>,
    // tch tensors are Send but not Sync: the model is used under a lock (a forward pass is
    // tens of microseconds on this size).
    model: Mutex<Option<LoadedModel>>,
}

impl std::fmt::Debug for Forecaster {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Forecaster").field("regions", &self.regions).field("history_steps", &self.history_steps).finish_non_exhaustive()
    }
}

impl Forecaster {
    /// `basis`: the Chebyshev basis of the region graph (its size fixes K).
    pub fn new(basis: Vec<Matrix>, history_steps: usize) -> Self {
        let regions = basis.first().map_or(0, |m| m.n);
        Self { regions, history_steps, basis, windows: Mutex::new(HashMap::new()), model: Mutex::new(None) }
    }

    pub fn regions(&self) -> usize {
        self.regions
    }

    /// Loads `NAME.safetensors` + `NAME.json` and makes it the model; returns its version.
    pub fn load_checkpoint(&self, stem: &Path) -> Result<String, CheckpointError> {
        let meta_file = stem.with_extension("json");
        let text = std::fs::read_to_string(&meta_file)
            .map_err(|e| CheckpointError::File { file: meta_file.display().to_string(), message: e.to_string() })?;
        let meta: CheckpointMeta = serde_json::from_str(&text)
            .map_err(|e| CheckpointError::File { file: meta_file.display().to_string(), message: e.to_string() })?;
        let mismatch = |message: String| CheckpointError::Mismatch { version: meta.version.clone(), message };
        let config = &meta.config;
        if config.regions as usize != self.regions || config.history as usize != self.history_steps {
            return Err(mismatch(format!(
                "it has {} regions and N_h = {}, the service {} and {}",
                config.regions, config.history, self.regions, self.history_steps
            )));
        }
        let basis: Vec<Matrix> = self.basis.iter().take(config.ks as usize).cloned().collect();
        if basis.len() != config.ks as usize {
            return Err(mismatch(format!("Ks = {} exceeds the service's basis of {}", config.ks, self.basis.len())));
        }
        let mut vs = tch::nn::VarStore::new(tch::Device::Cpu);
        let model = Stgcn::new(&vs.root(), config.clone(), &basis).map_err(mismatch)?;
        let weights = stem.with_extension("safetensors");
        vs.load(&weights).map_err(|e| CheckpointError::File { file: weights.display().to_string(), message: e.to_string() })?;
        let version = meta.version.clone();
        *self.model.lock().unwrap_or_else(std::sync::PoisonError::into_inner) = Some(LoadedModel { _vs: vs, model, version: version.clone() });
        Ok(version)
    }

    fn check_regions(&self, v: &d::RegionVolumes, field: &str) -> Result<(), Status> {
        if v.volumes.len() != self.regions {
            return Err(d::ValidationError::new(format!("{field}.volumes"), format!("has {} values for {} regions", v.volumes.len(), self.regions))
                .into_status());
        }
        Ok(())
    }

    /// Adds (or, for a step already held, replaces) an observation; returns the window length.
    pub fn observe(&self, o: &d::VolumeObservation) -> Result<usize, Status> {
        self.check_regions(&o.observed, "observed")?;
        let mut windows = self.windows.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        let window = windows.entry(o.run.clone()).or_default();
        window.insert(o.observed.step, o.observed.clone());
        while window.len() > self.history_steps {
            window.pop_first();
        }
        Ok(window.len())
    }

    pub fn predict(&self, q: &d::PredictQuery) -> Result<d::Forecast, Status> {
        let history: Vec<d::RegionVolumes> = if q.history.is_empty() {
            let windows = self.windows.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
            windows.get(&q.run).map(|w| w.values().cloned().collect()).unwrap_or_default()
        } else {
            for (i, h) in q.history.iter().enumerate() {
                self.check_regions(h, &format!("history[{i}]"))?;
            }
            q.history.clone()
        };
        let Some(last) = history.last() else {
            return Err(Status::failed_precondition(format!("no volumes known for run '{}': send history or ObserveVolumes first", q.run)));
        };
        let guard = self.model.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        let horizon = q.horizon_steps.map_or_else(|| guard.as_ref().map_or(1, |m| m.model.config.horizon as usize), |h| h as usize);
        let steps_after = |i: usize, volumes: Vec<f64>| d::RegionVolumes { step: last.step + i as u64 + 1, time_s: last.time_s, volumes };
        let fallback = |reason: String| {
            let n = history.len() as f64;
            let mean: Vec<f64> = (0..self.regions).map(|r| history.iter().map(|h| h.volumes[r]).sum::<f64>() / n).collect();
            d::Forecast {
                steps: (0..horizon).map(|i| steps_after(i, mean.clone())).collect(),
                model_version: "historical-average".into(),
                source: d::ForecastSource::HistoricalAverage,
                fallback_reason: Some(reason),
            }
        };
        let Some(loaded) = guard.as_ref() else { return Ok(fallback("no checkpoint loaded".into())) };
        if history.len() < self.history_steps {
            return Ok(fallback(format!("{} of N_h = {} steps known", history.len(), self.history_steps)));
        }
        if horizon as i64 > loaded.model.config.horizon {
            return Err(d::ValidationError::new("horizon_steps", format!("the model predicts at most {} steps", loaded.model.config.horizon))
                .into_status());
        }
        let recent = &history[history.len() - self.history_steps..];
        let flat: Vec<f32> = recent.iter().flat_map(|h| h.volumes.iter().map(|v| *v as f32)).collect();
        let input = tch::Tensor::from_slice(&flat).reshape([1, self.history_steps as i64, self.regions as i64]);
        let output = tch::no_grad(|| loaded.model.forward(&input)).squeeze_dim(0); // [horizon, K]
        let values = Vec::<f32>::try_from(output.reshape([-1])).map_err(|e| Status::internal(format!("forecast tensor: {e}")))?;
        let steps = values
            .chunks(self.regions)
            .take(horizon)
            .enumerate()
            .map(|(i, chunk)| steps_after(i, chunk.iter().map(|v| f64::from(*v).max(0.0)).collect()))
            .collect();
        Ok(d::Forecast { steps, model_version: loaded.version.clone(), source: d::ForecastSource::Model, fallback_reason: None })
    }
}

/// The tonic adapter.
#[derive(Debug, Clone)]
pub struct ForecastService {
    inner: Arc<Forecaster>,
}

impl ForecastService {
    pub fn new(inner: Arc<Forecaster>) -> Self {
        Self { inner }
    }

    pub fn into_server(self) -> pb::forecast_server::ForecastServer<Self> {
        pb::forecast_server::ForecastServer::new(self)
    }
}

#[tonic::async_trait]
impl pb::forecast_server::Forecast for ForecastService {
    async fn predict(&self, request: Request<pb::PredictRequest>) -> Result<Response<pb::PredictResponse>, Status> {
        let query = d::PredictQuery::try_from(request.into_inner()).map_err(IntoStatus::into_status)?;
        Ok(Response::new(self.inner.predict(&query)?.into()))
    }

    async fn observe_volumes(&self, request: Request<pb::ObserveVolumesRequest>) -> Result<Response<pb::ObserveVolumesResponse>, Status> {
        let observation = d::VolumeObservation::try_from(request.into_inner()).map_err(IntoStatus::into_status)?;
        let window_len = self.inner.observe(&observation)?;
        Ok(Response::new(pb::ObserveVolumesResponse { window_len: window_len as u32 }))
    }
}
