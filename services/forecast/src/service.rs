//! The `Forecast` gRPC service: a rolling window of the last N_h observed steps per run, and
//! ĥ from the STGCN once a checkpoint is loaded and the window is full; until then the mean
//! of the known steps (source `HISTORICAL_AVERAGE`, with the reason).
//!
//! A checkpoint is a pair `NAME.safetensors` (weights and normalisation) + `NAME.json`
//! ([`CheckpointMeta`]); [`Forecaster::load_checkpoint`] queues the swap behind the requests
//! already waiting for the model thread, so they finish on the old model and none is dropped.
use crate::graph::Matrix;
use crate::model::{Stgcn, StgcnConfig};
use star_domain as d;
use star_proto::{IntoStatus, pb};
use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::sync::{Arc, Mutex, RwLock};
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

/// Why a `Predict` or `ObserveVolumes` call was refused or failed; mapped to a gRPC status in
/// one place.
#[derive(Debug, thiserror::Error)]
pub enum ForecastError {
    /// The call breaks the wire contract or does not fit the region graph (INVALID_ARGUMENT).
    #[error(transparent)]
    Invalid(#[from] d::ValidationError),
    /// Nothing to predict from yet (FAILED_PRECONDITION).
    #[error("no volumes known for run '{0}': send history or ObserveVolumes first")]
    NoHistory(d::RunId),
    /// The model thread stopped or the model failed (INTERNAL).
    #[error("{0}")]
    Model(String),
}

impl From<ForecastError> for Status {
    fn from(e: ForecastError) -> Self {
        match e {
            ForecastError::Invalid(e) => e.into_status(),
            ForecastError::NoHistory(_) => Status::failed_precondition(e.to_string()),
            ForecastError::Model(m) => Status::internal(m),
        }
    }
}

const MODEL_THREAD_STOPPED: &str = "the model thread has stopped";

impl From<star_runtime::WriteError> for CheckpointError {
    fn from(e: star_runtime::WriteError) -> Self {
        Self::File {
            file: e.file.display().to_string(),
            message: e.message,
        }
    }
}

/// Writes `NAME.safetensors` and `NAME.json` for `model` (whose weights live in `vs`). Each
/// file is written beside its place and renamed into it, the JSON last: a service watching
/// the JSON never loads a half-written checkpoint.
pub fn save_checkpoint(
    vs: &tch::nn::VarStore,
    model: &Stgcn,
    stem: &Path,
    version: &str,
) -> Result<(), CheckpointError> {
    let file_error = |file: &Path, e: &dyn std::fmt::Display| CheckpointError::File {
        file: file.display().to_string(),
        message: e.to_string(),
    };
    star_runtime::write_by_rename(&star_runtime::stem_file(stem, "safetensors"), |p| {
        vs.save(p).map_err(|e| file_error(p, &e))
    })?;
    let meta_json = CheckpointMeta {
        version: version.to_owned(),
        config: model.config.clone(),
    };
    let json = serde_json::to_string_pretty(&meta_json).expect("plain data");
    star_runtime::write_by_rename(&star_runtime::stem_file(stem, "json"), |p| {
        std::fs::write(p, json).map_err(|e| file_error(p, &e))
    })
}

/// Reads a checkpoint into a fresh var store, over the first Ks matrices of `basis` (the
/// Chebyshev basis of the region graph, whose size fixes K).
/// A checkpoint's JSON side file alone (its version and configuration), without the weights.
pub fn read_meta(stem: &Path) -> Result<CheckpointMeta, CheckpointError> {
    let meta_file = star_runtime::stem_file(stem, "json");
    let file_error = |e: &dyn std::fmt::Display| CheckpointError::File {
        file: meta_file.display().to_string(),
        message: e.to_string(),
    };
    let text = std::fs::read_to_string(&meta_file).map_err(|e| file_error(&e))?;
    serde_json::from_str(&text).map_err(|e| file_error(&e))
}

pub fn load_model(
    stem: &Path,
    basis: &[Matrix],
) -> Result<(tch::nn::VarStore, Stgcn, CheckpointMeta), CheckpointError> {
    let file_error = |file: &Path, e: &dyn std::fmt::Display| CheckpointError::File {
        file: file.display().to_string(),
        message: e.to_string(),
    };
    let meta = read_meta(stem)?;
    let mismatch = |message: String| CheckpointError::Mismatch {
        version: meta.version.clone(),
        message,
    };
    let config = &meta.config;
    let regions = basis.first().map_or(0, |m| m.n);
    if config.regions as usize != regions {
        return Err(mismatch(format!(
            "it has {} regions, the region graph {regions}",
            config.regions
        )));
    }
    let ks = usize::try_from(config.ks).unwrap_or(0);
    if ks > basis.len() {
        return Err(mismatch(format!(
            "Ks = {} exceeds the service's basis of {}",
            config.ks,
            basis.len()
        )));
    }
    let mut vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let model = Stgcn::new(&vs.root(), config.clone(), &basis[..ks])
        .map_err(|e| mismatch(e.to_string()))?;
    let weights = star_runtime::stem_file(stem, "safetensors");
    vs.load(&weights).map_err(|e| file_error(&weights, &e))?;
    Ok((vs, model, meta))
}

struct LoadedModel {
    // Keeps the weights alive: the model's tensors live in this store.
    _vs: tch::nn::VarStore,
    model: Stgcn,
    version: String,
}

/// What requests need to know of the current model without waiting for it.
#[derive(Debug, Clone)]
struct ModelInfo {
    version: String,
    horizon: usize,
}

/// A forecast from the model worker: `horizon × K` values, row-major, and the model's version.
type WorkerReply = Result<(Vec<f32>, String), String>;

enum Job {
    Predict {
        input: Vec<f32>,
        reply: tokio::sync::oneshot::Sender<WorkerReply>,
    },
    Swap(Box<LoadedModel>),
}

/// Most requests one forward pass serves.
pub const MAX_BATCH: usize = 64;

/// The model lives on one thread (tch tensors are not Sync). Requests queue to it; it takes
/// every request waiting at once and runs them as one batch, so concurrent callers share one
/// forward pass instead of queueing for a lock: a batch of 16 costs little more than one.
/// A checkpoint swap is a job in the same queue, so requests before it finish on the old
/// model, those after it run on the new one, and none is dropped.
fn model_worker(regions: usize, history: usize, jobs: std::sync::mpsc::Receiver<Job>) {
    // libtorch's intra-op thread count is per thread (OpenMP). On this model a second thread
    // costs more in hand-off than it saves (Predict p99 at 16 clients: 5.6 → 3.3 ms).
    tch::set_num_threads(1);
    let mut model: Option<Box<LoadedModel>> = None;
    let mut batch: Vec<(Vec<f32>, tokio::sync::oneshot::Sender<WorkerReply>)> =
        Vec::with_capacity(MAX_BATCH);
    while let Ok(first) = jobs.recv() {
        let mut next = Some(first);
        while let Some(job) = next {
            match job {
                Job::Swap(loaded) => {
                    run_batch(model.as_deref(), regions, history, &mut batch);
                    model = Some(loaded);
                }
                Job::Predict { input, reply } => {
                    batch.push((input, reply));
                    if batch.len() == MAX_BATCH {
                        run_batch(model.as_deref(), regions, history, &mut batch);
                    }
                }
            }
            next = jobs.try_recv().ok();
        }
        run_batch(model.as_deref(), regions, history, &mut batch);
    }
}

fn run_batch(
    model: Option<&LoadedModel>,
    regions: usize,
    history: usize,
    batch: &mut Vec<(Vec<f32>, tokio::sync::oneshot::Sender<WorkerReply>)>,
) {
    if batch.is_empty() {
        return;
    }
    let Some(loaded) = model else {
        for (_, reply) in batch.drain(..) {
            let _ = reply.send(Err("no checkpoint loaded".into()));
        }
        return;
    };
    metrics::histogram!("star_forecast_batch_size").record(batch.len() as f64);
    let flat: Vec<f32> = batch
        .iter()
        .flat_map(|(input, _)| input.iter().copied())
        .collect();
    let input = tch::Tensor::from_slice(&flat).reshape([
        batch.len() as i64,
        history as i64,
        regions as i64,
    ]);
    let output = tch::no_grad(|| loaded.model.forward(&input)); // [batch, horizon, K]
    let per_request = (loaded.model.config.horizon as usize) * regions;
    match Vec::<f32>::try_from(output.reshape([-1])) {
        Ok(values) => {
            for ((_, reply), chunk) in batch.drain(..).zip(values.chunks(per_request)) {
                // A caller that gave up (deadline) has dropped its receiver; nothing to do.
                let _ = reply.send(Ok((chunk.to_vec(), loaded.version.clone())));
            }
        }
        Err(e) => {
            for (_, reply) in batch.drain(..) {
                let _ = reply.send(Err(format!("forecast tensor: {e}")));
            }
        }
    }
}

/// The forecasting engine: windows per run, and the model when one is loaded.
pub struct Forecaster {
    regions: usize,
    history_steps: usize,
    basis: Vec<Matrix>,
    windows: Mutex<HashMap<d::RunId, BTreeMap<u64, d::RegionVolumes>>>,
    model_info: RwLock<Option<ModelInfo>>,
    jobs: Mutex<std::sync::mpsc::Sender<Job>>,
}

impl std::fmt::Debug for Forecaster {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Forecaster")
            .field("regions", &self.regions)
            .field("history_steps", &self.history_steps)
            .finish_non_exhaustive()
    }
}

impl Forecaster {
    /// `basis`: the Chebyshev basis of the region graph (its size fixes K). Starts the model
    /// worker thread, which ends when the forecaster is dropped.
    pub fn new(basis: Vec<Matrix>, history_steps: usize) -> Self {
        let regions = basis.first().map_or(0, |m| m.n);
        let (jobs, queue) = std::sync::mpsc::channel();
        std::thread::Builder::new()
            .name("forecast-model".into())
            .spawn(move || model_worker(regions, history_steps, queue))
            .expect("cannot start the model thread");
        Self {
            regions,
            history_steps,
            basis,
            windows: Mutex::new(HashMap::new()),
            model_info: RwLock::new(None),
            jobs: Mutex::new(jobs),
        }
    }

    pub fn regions(&self) -> usize {
        self.regions
    }

    pub fn history_steps(&self) -> usize {
        self.history_steps
    }

    /// The loaded model's version, if any.
    pub fn model_version(&self) -> Option<String> {
        self.model_info
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .as_ref()
            .map(|m| m.version.clone())
    }

    fn send(&self, job: Job) -> Result<(), ForecastError> {
        let jobs = self
            .jobs
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        jobs.send(job)
            .map_err(|_| ForecastError::Model(MODEL_THREAD_STOPPED.into()))
    }

    /// Loads `NAME.safetensors` + `NAME.json` and makes it the model; returns its version.
    pub fn load_checkpoint(&self, stem: &Path) -> Result<String, CheckpointError> {
        let (vs, model, meta) = load_model(stem, &self.basis)?;
        if meta.config.history as usize != self.history_steps {
            return Err(CheckpointError::Mismatch {
                version: meta.version,
                message: format!(
                    "it has N_h = {}, the service {}",
                    meta.config.history, self.history_steps
                ),
            });
        }
        let version = meta.version.clone();
        let info = ModelInfo {
            version: version.clone(),
            horizon: meta.config.horizon as usize,
        };
        // Info first: a request that sees it and queues after the swap runs on the new model;
        // one queued before the swap runs on the old one and reports the old version.
        let loaded = Box::new(LoadedModel {
            _vs: vs,
            model,
            version: version.clone(),
        });
        *self
            .model_info
            .write()
            .unwrap_or_else(std::sync::PoisonError::into_inner) = Some(info);
        self.send(Job::Swap(loaded))
            .map_err(|e| CheckpointError::Mismatch {
                version: version.clone(),
                message: e.to_string(),
            })?;
        Ok(version)
    }

    fn check_regions(&self, v: &d::RegionVolumes, field: &str) -> Result<(), ForecastError> {
        if v.volumes.len() != self.regions {
            return Err(d::ValidationError::new(
                format!("{field}.volumes"),
                format!(
                    "has {} values for {} regions",
                    v.volumes.len(),
                    self.regions
                ),
            )
            .into());
        }
        Ok(())
    }

    /// Adds (or, for a step already held, replaces) an observation; returns the window length.
    pub fn observe(&self, o: &d::VolumeObservation) -> Result<usize, ForecastError> {
        self.check_regions(&o.observed, "observed")?;
        let mut windows = self
            .windows
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let window = windows.entry(o.run.clone()).or_default();
        window.insert(o.observed.step, o.observed.clone());
        while window.len() > self.history_steps {
            window.pop_first();
        }
        Ok(window.len())
    }

    /// Steps held for `run`.
    pub fn window_len(&self, run: &d::RunId) -> usize {
        self.windows
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .get(run)
            .map_or(0, BTreeMap::len)
    }

    pub async fn predict(&self, q: &d::PredictQuery) -> Result<d::Forecast, ForecastError> {
        let history: Vec<d::RegionVolumes> = if q.history.is_empty() {
            let windows = self
                .windows
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            windows
                .get(&q.run)
                .map(|w| w.values().cloned().collect())
                .unwrap_or_default()
        } else {
            for (i, h) in q.history.iter().enumerate() {
                self.check_regions(h, &format!("history[{i}]"))?;
            }
            q.history.clone()
        };
        let Some(last) = history.last() else {
            return Err(ForecastError::NoHistory(q.run.clone()));
        };
        let info = self
            .model_info
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .clone();
        let horizon = q
            .horizon_steps
            .map_or_else(|| info.as_ref().map_or(1, |m| m.horizon), |h| h as usize);
        let steps_after = |i: usize, volumes: Vec<f64>| d::RegionVolumes {
            step: last.step + i as u64 + 1,
            time_s: last.time_s,
            volumes,
        };
        let fallback = |reason: String| {
            let n = history.len() as f64;
            let mean: Vec<f64> = (0..self.regions)
                .map(|r| history.iter().map(|h| h.volumes[r]).sum::<f64>() / n)
                .collect();
            d::Forecast {
                steps: (0..horizon).map(|i| steps_after(i, mean.clone())).collect(),
                model_version: "historical-average".into(),
                source: d::ForecastSource::HistoricalAverage,
                fallback_reason: Some(reason),
            }
        };
        let Some(info) = info else {
            return Ok(fallback("no checkpoint loaded".into()));
        };
        if history.len() < self.history_steps {
            return Ok(fallback(format!(
                "{} of N_h = {} steps known",
                history.len(),
                self.history_steps
            )));
        }
        if horizon > info.horizon {
            return Err(d::ValidationError::new(
                "horizon_steps",
                format!("the model predicts at most {} steps", info.horizon),
            )
            .into());
        }
        let recent = &history[history.len() - self.history_steps..];
        let input: Vec<f32> = recent
            .iter()
            .flat_map(|h| h.volumes.iter().map(|v| *v as f32))
            .collect();
        let (reply, answer) = tokio::sync::oneshot::channel();
        self.send(Job::Predict { input, reply })?;
        let (values, version) = answer
            .await
            .map_err(|_| ForecastError::Model(MODEL_THREAD_STOPPED.into()))?
            .map_err(ForecastError::Model)?;
        let steps = values
            .chunks(self.regions)
            .take(horizon)
            .enumerate()
            .map(|(i, chunk)| {
                steps_after(i, chunk.iter().map(|v| f64::from(*v).max(0.0)).collect())
            })
            .collect();
        Ok(d::Forecast {
            steps,
            model_version: version,
            source: d::ForecastSource::Model,
            fallback_reason: None,
        })
    }
}

/// The tonic adapter.
#[derive(Debug, Clone)]
pub struct ForecastService {
    inner: Arc<Forecaster>,
    limits: star_runtime::CallLimits,
}

impl ForecastService {
    pub fn new(inner: Arc<Forecaster>) -> Self {
        Self {
            inner,
            limits: star_runtime::CallLimits::default(),
        }
    }

    /// What one call may ask for (default [`star_runtime::CallLimits::default`]).
    pub fn with_limits(mut self, limits: star_runtime::CallLimits) -> Self {
        self.limits = limits;
        self
    }

    pub fn into_server(self) -> pb::forecast_server::ForecastServer<Self> {
        let max = self.limits.max_message_bytes;
        pb::forecast_server::ForecastServer::new(self).max_decoding_message_size(max)
    }
}

#[tonic::async_trait]
impl pb::forecast_server::Forecast for ForecastService {
    async fn predict(
        &self,
        request: Request<pb::PredictRequest>,
    ) -> Result<Response<pb::PredictResponse>, Status> {
        self.limits.check_predict(request.get_ref())?;
        let query =
            d::PredictQuery::try_from(request.into_inner()).map_err(ForecastError::Invalid)?;
        Ok(Response::new(self.inner.predict(&query).await?.into()))
    }

    async fn observe_volumes(
        &self,
        request: Request<pb::ObserveVolumesRequest>,
    ) -> Result<Response<pb::ObserveVolumesResponse>, Status> {
        self.limits.check_observe(request.get_ref())?;
        let observation =
            d::VolumeObservation::try_from(request.into_inner()).map_err(ForecastError::Invalid)?;
        let window_len = self.inner.observe(&observation)?;
        Ok(Response::new(pb::ObserveVolumesResponse {
            window_len: window_len as u32,
        }))
    }
}
