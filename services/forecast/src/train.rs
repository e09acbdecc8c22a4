//! Training the STGCN: MAE loss on the normalised scale, Adam, early stopping on validation
//! MAE (the best epoch's weights are kept).
use crate::dataset::Window;
use crate::graph::Matrix;
use crate::model::{Stgcn, StgcnConfig};
use tch::nn::{self, OptimizerConfig as _};
use tch::{Device, Kind, Tensor};

#[derive(Debug, Clone, PartialEq)]
pub struct TrainSettings {
    pub max_epochs: usize,
    pub learning_rate: f64,
    pub batch_size: usize,
    /// Epochs without a better validation MAE before stopping.
    pub patience: usize,
    pub seed: i64,
}

impl Default for TrainSettings {
    fn default() -> Self {
        Self {
            max_epochs: 100,
            learning_rate: 1e-3,
            batch_size: 32,
            patience: 10,
            seed: 0,
        }
    }
}

/// MAE in volume units, per epoch.
#[derive(Debug, Clone, PartialEq)]
pub struct EpochReport {
    pub epoch: usize,
    pub train_mae: f64,
    pub validation_mae: f64,
    /// On the held-out test windows (NaN without any); reported only, never used to choose.
    pub test_mae: f64,
}

#[derive(Debug)]
pub struct Trained {
    pub vs: nn::VarStore,
    pub model: Stgcn,
    pub epochs: Vec<EpochReport>,
    pub best_epoch: usize,
}

/// `[n, steps, regions]` tensors of the windows' inputs and targets.
pub fn tensors(windows: &[Window]) -> (Tensor, Tensor) {
    let stack = |pick: &dyn Fn(&Window) -> &Vec<Vec<f64>>| {
        let rows = pick(&windows[0]).len() as i64;
        let regions = pick(&windows[0])[0].len() as i64;
        let flat: Vec<f32> = windows
            .iter()
            .flat_map(|w| pick(w).iter().flatten().map(|v| *v as f32))
            .collect();
        Tensor::from_slice(&flat).reshape([windows.len() as i64, rows, regions])
    };
    (stack(&|w| &w.input), stack(&|w| &w.target))
}

/// Mean absolute error of `model` on `windows`, in volume units.
pub fn mae(model: &Stgcn, windows: &[Window]) -> f64 {
    if windows.is_empty() {
        return f64::NAN;
    }
    let (x, y) = tensors(windows);
    tch::no_grad(|| {
        (model.forward(&x) - y)
            .abs()
            .mean(Kind::Float)
            .double_value(&[])
    })
}

/// Why training could not run.
#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    #[error("need training and validation windows, got {train} and {validation}")]
    NoWindows { train: usize, validation: usize },
    #[error(transparent)]
    Model(#[from] crate::ModelError),
    #[error("libtorch: {0}")]
    Torch(#[from] tch::TchError),
}

/// Trains a fresh model; `on_epoch` sees each epoch's report (a progress bar, a log line).
pub fn train(
    config: StgcnConfig,
    basis: &[Matrix],
    train: &[Window],
    validation: &[Window],
    test: &[Window],
    settings: &TrainSettings,
    mut on_epoch: impl FnMut(&EpochReport),
) -> Result<Trained, TrainError> {
    if train.is_empty() || validation.is_empty() {
        return Err(TrainError::NoWindows {
            train: train.len(),
            validation: validation.len(),
        });
    }
    tch::manual_seed(settings.seed);
    let mut vs = nn::VarStore::new(Device::Cpu);
    let mut model = Stgcn::new(&vs.root(), config, basis)?;
    let (x, y) = tensors(train);
    // Normalisation statistics from the training inputs only.
    let (mean, std) = (
        x.mean(Kind::Double).double_value(&[]),
        x.std(true).double_value(&[]),
    );
    model.set_normalisation(mean, std);
    let mut best = nn::VarStore::new(Device::Cpu);
    let _shadow = Stgcn::new(&best.root(), model.config.clone(), basis)?;
    let mut opt = nn::Adam::default().build(&vs, settings.learning_rate)?;
    let n = train.len() as i64;
    let mut epochs = Vec::new();
    let (mut best_mae, mut best_epoch) = (f64::INFINITY, 0);
    for epoch in 1..=settings.max_epochs {
        let order = Tensor::randperm(n, (Kind::Int64, Device::Cpu));
        for start in (0..n).step_by(settings.batch_size.max(1)) {
            let len = (settings.batch_size as i64).min(n - start);
            let idx = order.narrow(0, start, len);
            opt.backward_step(&model.loss(&x.index_select(0, &idx), &y.index_select(0, &idx)));
        }
        let report = EpochReport {
            epoch,
            train_mae: mae(&model, train),
            validation_mae: mae(&model, validation),
            test_mae: mae(&model, test),
        };
        on_epoch(&report);
        if report.validation_mae < best_mae {
            (best_mae, best_epoch) = (report.validation_mae, epoch);
            best.copy(&vs)?;
        }
        epochs.push(report);
        if epoch - best_epoch >= settings.patience {
            break;
        }
    }
    vs.copy(&best)?;
    Ok(Trained {
        vs,
        model,
        epochs,
        best_epoch,
    })
}

/// Online fine-tuning of a trained model (Algorithm 1, line 13): each [`FineTuner::step`] is
/// one Adam step of the MAE loss on a batch of recent windows. The joint trainer can instead
/// add [`FineTuner::loss`] to its own objective and step its optimiser over [`FineTuner::vs`].
#[derive(Debug)]
pub struct FineTuner {
    pub vs: nn::VarStore,
    pub model: Stgcn,
    opt: nn::Optimizer,
    /// Steps taken since the checkpoint.
    pub steps: u64,
    pub base_version: String,
}

impl FineTuner {
    pub fn from_checkpoint(
        stem: &std::path::Path,
        basis: &[Matrix],
        learning_rate: f64,
    ) -> Result<Self, crate::service::CheckpointError> {
        let (vs, model, meta) = crate::service::load_model(stem, basis)?;
        let opt = nn::Adam::default().build(&vs, learning_rate).map_err(|e| {
            crate::service::CheckpointError::Mismatch {
                version: meta.version.clone(),
                message: e.to_string(),
            }
        })?;
        Ok(Self {
            vs,
            model,
            opt,
            steps: 0,
            base_version: meta.version,
        })
    }

    /// The MAE loss on `windows` (normalised scale), with its graph for backpropagation.
    pub fn loss(&self, windows: &[Window]) -> Option<Tensor> {
        if windows.is_empty() {
            return None;
        }
        let (x, y) = tensors(windows);
        Some(self.model.loss(&x, &y))
    }

    /// One optimiser step on `windows`; returns the loss before it (None for no windows).
    pub fn step(&mut self, windows: &[Window]) -> Option<f64> {
        let loss = self.loss(windows)?;
        let value = loss.double_value(&[]);
        self.opt.backward_step(&loss);
        self.steps += 1;
        Some(value)
    }

    /// For a joint objective: clear the encoder's gradients before its backward pass…
    pub fn zero_grad(&mut self) {
        self.opt.zero_grad();
    }

    /// …and apply them (clipped to norm `clip`) after it; counts as one fine-tuning step.
    /// Returns false, changing nothing, when the backward pass did not reach the model.
    pub fn apply_gradients(&mut self, clip: f64) -> bool {
        if !self
            .vs
            .trainable_variables()
            .iter()
            .any(|v| v.grad().defined())
        {
            return false;
        }
        self.opt.clip_grad_norm(clip);
        self.opt.step();
        self.steps += 1;
        true
    }

    /// Writes the fine-tuned model as checkpoint `stem`, version `BASE+ftSTEPS`, which a
    /// watching service reloads.
    pub fn save(&self, stem: &std::path::Path) -> Result<String, crate::service::CheckpointError> {
        let version = format!("{}+ft{}", self.base_version, self.steps);
        crate::service::save_checkpoint(&self.vs, &self.model, stem, &version)?;
        Ok(version)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::Day;
    use crate::graph::{chebyshev_basis, scaled_laplacian};

    #[test]
    fn training_beats_the_last_value_on_a_periodic_signal_and_keeps_the_best_epoch() {
        let k = 3;
        let basis = chebyshev_basis(&scaled_laplacian(&Matrix::ring(k)).unwrap(), 2).unwrap();
        let day = |offset: f64| Day {
            volumes: (0..80)
                .map(|t| {
                    (0..k)
                        .map(|r| 30.0 + 10.0 * ((t as f64 + offset) * 0.5 + r as f64).sin())
                        .collect()
                })
                .collect(),
        };
        let train_windows = [day(0.0), day(3.0)]
            .iter()
            .flat_map(|d| d.windows(12, 1))
            .collect::<Vec<_>>();
        let validation = day(7.0).windows(12, 1);
        let config = StgcnConfig {
            regions: k as i64,
            ks: 2,
            ..StgcnConfig::new(k as i64)
        };
        let settings = TrainSettings {
            max_epochs: 40,
            learning_rate: 3e-3,
            patience: 5,
            ..TrainSettings::default()
        };
        let mut seen = 0;
        let trained = train(
            config,
            &basis,
            &train_windows,
            &validation,
            &[],
            &settings,
            |_| seen += 1,
        )
        .unwrap();
        assert_eq!(seen, trained.epochs.len());
        let best = trained
            .epochs
            .iter()
            .map(|e| e.validation_mae)
            .fold(f64::INFINITY, f64::min);
        assert!(
            (mae(&trained.model, &validation) - best).abs() < 1e-6,
            "the best epoch's weights are kept"
        );
        let last_value = crate::dataset::errors(
            validation
                .iter()
                .map(|w| (&w.input[11][..], &w.target[0][..])),
        )
        .unwrap()
        .mae;
        assert!(
            best < last_value / 2.0,
            "STGCN MAE {best} vs last value {last_value}"
        );
    }

    #[test]
    fn fine_tuning_a_checkpoint_lowers_the_loss_on_new_data_and_saves_a_new_version() {
        let k = 3;
        let basis = chebyshev_basis(&scaled_laplacian(&Matrix::ring(k)).unwrap(), 2).unwrap();
        let day = |level: f64| Day {
            volumes: (0..40)
                .map(|t| {
                    (0..k)
                        .map(|r| level + 5.0 * ((t as f64) * 0.5 + r as f64).sin())
                        .collect()
                })
                .collect(),
        };
        let config = StgcnConfig {
            regions: k as i64,
            ks: 2,
            ..StgcnConfig::new(k as i64)
        };
        let settings = TrainSettings {
            max_epochs: 5,
            learning_rate: 3e-3,
            ..TrainSettings::default()
        };
        let trained = train(
            config,
            &basis,
            &day(20.0).windows(12, 1),
            &day(20.0).windows(12, 1),
            &[],
            &settings,
            |_| {},
        )
        .unwrap();
        let dir = tempfile::tempdir().unwrap();
        let stem = dir.path().join("stgcn");
        crate::service::save_checkpoint(&trained.vs, &trained.model, &stem, "v1").unwrap();

        // Traffic has shifted: the same shape at a higher level.
        let shifted = day(35.0).windows(12, 1);
        let mut tuner = FineTuner::from_checkpoint(&stem, &basis, 3e-3).unwrap();
        let before = mae(&tuner.model, &shifted);
        assert!(tuner.step(&[]).is_none(), "no windows, no step");
        for _ in 0..30 {
            tuner.step(&shifted).unwrap();
        }
        let after = mae(&tuner.model, &shifted);
        assert!(after < before * 0.8, "MAE {before} -> {after}");
        assert_eq!(tuner.save(&stem).unwrap(), "v1+ft30");
        let (_, reloaded, meta) = crate::service::load_model(&stem, &basis).unwrap();
        assert_eq!(meta.version, "v1+ft30");
        assert!(
            (mae(&reloaded, &shifted) - after).abs() < 1e-9,
            "the saved checkpoint is the tuned model"
        );
    }
}
