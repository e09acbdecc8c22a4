//! Joint encoder–decoder training (the paper's Fig. 3), `star train --encoder joint`: the
//! STGCN's forecast ĥ_t is recomputed for every sampled decision step from the logged region
//! volumes, with gradients, so one backward pass of
//! `L = L_RL(decoder, ĥ_θ) + λ · MAE(ĥ_θ, h_{t+1})`
//! moves both the decoder and the encoder θ. The episodes act on the same encoder: it is
//! served in-process by a forecast service that reloads the tuned checkpoint after each
//! episode's gradient steps. With `--encoder frozen` and a forecast checkpoint, the episodes
//! use the STGCN's forecasts and only the decoder learns.
use anyhow::Context as _;
use star_domain as d;
use star_forecast::dataset::Window;
use star_forecast::train::FineTuner;
use star_forecast::{
    ForecastService, Forecaster, chebyshev_basis, region_weights, scaled_laplacian,
};
use star_marl::learner::{ForecastOverride, Learner, Sample};
use star_runtime::{LoopbackServer, ServerSettings, spawn_loopback_server};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use tch::{Kind, Tensor};

/// Chebyshev basis size prepared (a checkpoint may use fewer), as `star forecast` does.
const MAX_KS: usize = 3;

/// The forecast service the episodes call, and (joint) the encoder being tuned.
pub struct Encoder {
    forecaster: Arc<Forecaster>,
    tuner: Option<FineTuner>,
    /// Where the tuned encoder is written (and the service reloads it from).
    tuned_stem: PathBuf,
    mae_weight: f64,
    grad_clip: f64,
    history: usize,
    volumes: HashMap<d::RunId, BTreeMap<u64, Vec<f64>>>,
    server: LoopbackServer,
    runtime: tokio::runtime::Runtime,
}

impl std::fmt::Debug for Encoder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Encoder")
            .field("tuned_stem", &self.tuned_stem)
            .field("joint", &self.tuner.is_some())
            .finish_non_exhaustive()
    }
}

/// One joint gradient step's losses.
#[derive(Debug, Clone, Copy)]
pub struct JointLoss {
    pub rl: f64,
    /// None when no sampled step had a complete window and a logged next step.
    pub mae: Option<f64>,
    /// Sampled states whose ĥ the encoder recomputed (the others kept the logged one).
    pub encoded: usize,
}

impl Encoder {
    /// Serves `checkpoint` for the episodes (the scenario's network and regions give the
    /// graph); with `joint`, also prepares to tune it into `tuned_stem`.
    pub fn start(
        net: &star_roadnet::RoadNetwork,
        regions: &star_roadnet::Regions,
        checkpoint: &Path,
        joint: Option<(PathBuf, f64, f64)>,
        grad_clip: f64,
    ) -> anyhow::Result<Self> {
        let basis = chebyshev_basis(&scaled_laplacian(&region_weights(net, regions)?)?, MAX_KS)?;
        // The service's window must be the checkpoint's N_h; the model is loaded (and
        // checked against the graph) by the service itself.
        let history = star_forecast::read_meta(checkpoint)
            .with_context(|| format!("--forecast-checkpoint {}", checkpoint.display()))?
            .config
            .history as usize;
        let forecaster = Arc::new(Forecaster::new(basis.clone(), history));
        forecaster
            .load_checkpoint(checkpoint)
            .with_context(|| format!("--forecast-checkpoint {}", checkpoint.display()))?;
        let (tuner, tuned_stem, mae_weight) = match joint {
            Some((stem, learning_rate, mae_weight)) => {
                let tuner = FineTuner::from_checkpoint(checkpoint, &basis, learning_rate)?;
                (Some(tuner), stem, mae_weight)
            }
            None => (None, checkpoint.to_path_buf(), 0.0),
        };
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(1)
            .enable_all()
            .build()?;
        let routes = tonic::service::Routes::new(
            ForecastService::new(Arc::clone(&forecaster)).into_server(),
        );
        let server = runtime.block_on(spawn_loopback_server(
            routes,
            &[star_forecast::SERVICE_NAME],
            ServerSettings::default(),
        ))?;
        Ok(Self {
            forecaster,
            tuner,
            tuned_stem,
            mae_weight,
            grad_clip,
            history,
            volumes: HashMap::new(),
            server,
            runtime,
        })
    }

    /// The in-process forecast service (what the episodes' `--forecast-addr` names).
    pub fn url(&self) -> String {
        self.server.url()
    }

    pub fn is_joint(&self) -> bool {
        self.tuner.is_some()
    }

    /// A finished episode's observed volumes, for the windows of its samples.
    pub fn add_run(&mut self, run: &d::RunId, volumes: Vec<d::RegionVolumes>) {
        self.volumes.insert(
            run.clone(),
            volumes.into_iter().map(|v| (v.step, v.volumes)).collect(),
        );
    }

    /// The N_h volumes up to `step` of `run` (None if any is missing).
    fn window(&self, run: &d::RunId, step: u64) -> Option<Vec<Vec<f64>>> {
        let volumes = self.volumes.get(run)?;
        let first = step.checked_sub(self.history as u64 - 1)?;
        (first..=step).map(|s| volumes.get(&s).cloned()).collect()
    }

    fn observed(&self, run: &d::RunId, step: u64) -> Option<Vec<f64>> {
        self.volumes.get(run)?.get(&step).cloned()
    }

    /// Relative forecasts `[batch, K]` of the samples' states (`next`: of their next states):
    /// the encoder's where the window is complete (with gradients unless `next`), else the
    /// logged one. Also the MAE windows of the states, and how many rows the encoder made.
    fn forecasts(
        &self,
        tuner: &FineTuner,
        batch: &[&Sample],
        regions: usize,
        next: bool,
    ) -> (Tensor, Vec<Window>, usize) {
        let mut logged_rows: Vec<Tensor> = Vec::with_capacity(batch.len());
        let mut encoded_at = Vec::new();
        let mut inputs: Vec<f32> = Vec::new();
        let mut windows = Vec::new();
        for (row, s) in batch.iter().enumerate() {
            let logged = if next { &s.next_state } else { &s.state };
            logged_rows.push(Tensor::from_slice(&logged[..regions]));
            let at = s.origin.as_ref().and_then(|o| {
                if next {
                    o.next_volumes_step.map(|step| (&o.run, step))
                } else {
                    Some((&o.run, o.volumes_step))
                }
            });
            let Some((run, step, input)) =
                at.and_then(|(run, step)| self.window(run, step).map(|w| (run, step, w)))
            else {
                continue;
            };
            encoded_at.push(row as i64);
            inputs.extend(input.iter().flatten().map(|v| *v as f32));
            if let (false, Some(target)) = (next, self.observed(run, step + 1)) {
                windows.push(Window {
                    input,
                    target: vec![target],
                    target_step_of_day: 0,
                });
            }
        }
        let logged = Tensor::stack(&logged_rows, 0);
        if encoded_at.is_empty() {
            return (logged, windows, 0);
        }
        // One forward pass for every row with a complete window.
        let x = Tensor::from_slice(&inputs).reshape([
            encoded_at.len() as i64,
            self.history as i64,
            regions as i64,
        ]);
        let forecast = if next {
            tch::no_grad(|| tuner.model.forward(&x))
        } else {
            tuner.model.forward(&x)
        };
        let h = forecast.select(1, 0).clamp_min(0.0);
        // ĥ / (mean ĥ + 1), as star_features::agent_input::relative_forecast.
        let relative = &h / (h.mean_dim(1, true, Kind::Float) + 1.0);
        let rows = Tensor::from_slice(&encoded_at);
        (
            logged.index_copy(0, &rows, &relative),
            windows,
            encoded_at.len(),
        )
    }

    /// One joint gradient step of the decoder and the encoder; None while the replay is empty.
    pub fn joint_step(&mut self, learner: &mut Learner) -> Option<JointLoss> {
        let tuner = self.tuner.as_ref()?;
        let picks = learner.sample_batch()?;
        let batch: Vec<&Sample> = picks.iter().map(|i| learner.replay_sample(*i)).collect();
        let regions = learner.nets.config.regions as usize;
        let (now, windows, encoded) = self.forecasts(tuner, &batch, regions, false);
        let (next, _, _) = self.forecasts(tuner, &batch, regions, true);
        let rl = learner.loss_with(&batch, Some(&ForecastOverride { now, next }));
        let mae = tuner.loss(&windows);
        let rl_value = rl.double_value(&[]);
        let mae_value = mae.as_ref().map(|m| m.double_value(&[]));
        let loss = match &mae {
            Some(m) => &rl + m * self.mae_weight,
            None => rl,
        };
        learner.zero_grad();
        let tuner = self.tuner.as_mut()?;
        tuner.zero_grad();
        loss.backward();
        learner.apply_gradients();
        // Steps whose windows are all incomplete leave the encoder out of the loss: no step
        // for it then (Adam's momentum would still move it).
        if encoded > 0 {
            tuner.apply_gradients(self.grad_clip);
        }
        Some(JointLoss {
            rl: rl_value,
            mae: mae_value,
            encoded,
        })
    }

    /// Writes the tuned encoder and has the episodes' service serve it; returns its version
    /// (the served one when frozen).
    pub fn publish(&self) -> anyhow::Result<String> {
        match &self.tuner {
            Some(tuner) => {
                let version = tuner.save(&self.tuned_stem)?;
                self.forecaster.load_checkpoint(&self.tuned_stem)?;
                Ok(version)
            }
            None => Ok(self.forecaster.model_version().unwrap_or_default()),
        }
    }

    pub fn tuned_stem(&self) -> &Path {
        &self.tuned_stem
    }

    pub fn stop(self) -> anyhow::Result<()> {
        let Self {
            server, runtime, ..
        } = self;
        runtime.block_on(server.stop())?;
        Ok(())
    }
}
