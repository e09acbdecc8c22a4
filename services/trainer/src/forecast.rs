//! The STGCN forecaster trained on logged region volumes, and scored with other checkpoints
//! against the baselines (last value, historical average, AR(3)) on held-out days
//! (`star trainer forecast`).
//!
//! Each logged run of a scenario is one day; days are split in order into train, validation
//! and test, so no window of a test day is ever seen in training or model choice.
use anyhow::Context as _;
use star_forecast::baselines::{HistoricalAverage, LinearAutoregressive};
use star_forecast::dataset::{Day, Errors, Window, errors, split_by_day};
use star_forecast::train::{EpochReport, TrainSettings, train};
use star_forecast::{Matrix, StgcnConfig, save_checkpoint};
use star_storage::Store;
use std::path::{Path, PathBuf};

/// A scenario's logged days, split, as windows of the STGCN's history and horizon.
#[derive(Debug)]
pub struct HeldOutDays {
    scenario: String,
    config: StgcnConfig,
    /// Days in each split: train, validation, test.
    days: [usize; 3],
    /// The training days' volumes, which the baselines are fitted on.
    history: Vec<Vec<Vec<f64>>>,
    train: Vec<Window>,
    validation: Vec<Window>,
    test: Vec<Window>,
}

/// An STGCN trained here, its checkpoint written.
#[derive(Debug)]
pub struct TrainedStgcn {
    // Keeps the weights alive: the model's tensors live in this store.
    _vs: tch::nn::VarStore,
    model: star_forecast::Stgcn,
    pub version: String,
    pub best_epoch: usize,
    /// Per epoch: train, validation and test MAE.
    pub curve: Vec<(usize, [f64; 3])>,
}

/// One forecaster's errors on the test windows.
#[derive(Debug)]
pub struct Score {
    pub forecaster: String,
    pub errors: Errors,
}

impl HeldOutDays {
    /// Every run `store` logged for `scenario`, one day each, split in order; the region
    /// count is the region graph's (`basis`), and the runs must have logged as many.
    pub async fn load(
        store: &Store,
        scenario: &str,
        validation_days: usize,
        test_days: usize,
        basis: &[Matrix],
    ) -> anyhow::Result<Self> {
        let runs = store.runs_of_scenario(scenario).await?;
        let mut days = Vec::with_capacity(runs.len());
        for run in &runs {
            days.push(Day::from_logged(store.region_volumes(run).await?));
        }
        let (train_days, validation, test) = split_by_day(&days, validation_days, test_days)
            .with_context(|| {
                format!(
                    "{} runs of '{scenario}': need {} or more",
                    days.len(),
                    validation_days + test_days + 1
                )
            })?;
        let regions = basis.first().map_or(0, |m| m.n);
        let config = StgcnConfig::new(regions as i64);
        let (h, p) = (config.history as usize, config.horizon as usize);
        let windows = |set: &[Day]| {
            set.iter()
                .flat_map(|d| d.windows(h, p))
                .collect::<Vec<Window>>()
        };
        let this = Self {
            scenario: scenario.to_owned(),
            config,
            days: [train_days.len(), validation.len(), test.len()],
            history: train_days.iter().map(|d| d.volumes.clone()).collect(),
            train: windows(train_days),
            validation: windows(validation),
            test: windows(test),
        };
        anyhow::ensure!(
            !this.test.is_empty(),
            "the {} test day(s) of '{scenario}' have no window of {h} + {p} steps: log longer runs",
            test.len()
        );
        let logged = this.test[0].target[0].len();
        anyhow::ensure!(
            logged == regions,
            "the runs of '{scenario}' logged {logged} region volumes per step, the region graph \
             has {regions} regions: give the runs' --regions or --scenario-from"
        );
        Ok(this)
    }

    /// Days and windows per split, for the log.
    pub fn summary(&self) -> String {
        format!(
            "{} days: {} / {} / {} windows (train / validation / test)",
            self.days.iter().sum::<usize>(),
            self.train.len(),
            self.validation.len(),
            self.test.len()
        )
    }

    /// Trains the STGCN (the epoch with the best validation MAE is kept) and writes its
    /// checkpoint to `stem`; `on_epoch` sees every epoch.
    pub fn train_stgcn(
        &self,
        basis: &[Matrix],
        settings: &TrainSettings,
        stem: &Path,
        on_epoch: impl FnMut(&EpochReport),
    ) -> anyhow::Result<TrainedStgcn> {
        let trained = train(
            self.config.clone(),
            basis,
            &self.train,
            &self.validation,
            &self.test,
            settings,
            on_epoch,
        )?;
        let version = format!("stgcn-{}-e{}", self.scenario, trained.best_epoch);
        save_checkpoint(&trained.vs, &trained.model, stem, &version)?;
        Ok(TrainedStgcn {
            curve: trained
                .epochs
                .iter()
                .map(|e| (e.epoch, [e.train_mae, e.validation_mae, e.test_mae]))
                .collect(),
            _vs: trained.vs,
            model: trained.model,
            version,
            best_epoch: trained.best_epoch,
        })
    }

    /// The test-window errors of `trained` (as "STGCN"), of each compared checkpoint
    /// (`NAME`, stem) and of the three baselines, in that order.
    pub fn score(
        &self,
        trained: Option<&TrainedStgcn>,
        compare: &[(String, PathBuf)],
        basis: &[Matrix],
    ) -> anyhow::Result<Vec<Score>> {
        let h = self.config.history as usize;
        let mut rows: Vec<(String, Vec<Vec<f64>>)> = Vec::new();
        if let Some(trained) = trained {
            rows.push(("STGCN".to_owned(), self.first_step(&trained.model)?));
        }
        for (name, stem) in compare {
            let (_vs, model, meta) = star_forecast::load_model(stem, basis)
                .with_context(|| format!("--compare {name}={}", stem.display()))?;
            anyhow::ensure!(
                meta.config.history as usize == h,
                "--compare {name}: {} has N_h = {}, the table's windows {h}",
                meta.version,
                meta.config.history
            );
            rows.push((name.clone(), self.first_step(&model)?));
        }
        let average = HistoricalAverage::fit(&self.history);
        let autoregressive = LinearAutoregressive::fit(&self.history, 3)
            .context("too little data for the AR baseline")?;
        let last = |w: &Window| w.input[h - 1].clone();
        rows.extend([
            (
                "last value".to_owned(),
                self.test.iter().map(last).collect(),
            ),
            (
                "historical average".to_owned(),
                self.test
                    .iter()
                    .map(|w| {
                        average
                            .predict(w.target_step_of_day)
                            .map_or_else(|| last(w), <[f64]>::to_vec)
                    })
                    .collect(),
            ),
            (
                "linear AR(3)".to_owned(),
                self.test
                    .iter()
                    .map(|w| autoregressive.predict(&w.input).expect("N_h >= 3"))
                    .collect(),
            ),
        ]);
        rows.into_iter()
            .map(|(forecaster, forecasts)| {
                let errors = errors(
                    forecasts
                        .iter()
                        .zip(&self.test)
                        .map(|(f, w)| (f.as_slice(), w.target[0].as_slice())),
                )
                .context("no test windows")?;
                Ok(Score { forecaster, errors })
            })
            .collect()
    }

    /// The held-out table: one row per forecaster, with the first one's MAE gain over each.
    pub fn table(&self, scores: &[Score]) -> String {
        let [train, validation, test] = self.days;
        let reference = &scores[0];
        let mut table = format!(
            "Test days of '{}' ({} days: {train} train / {validation} validation / {test} test; \
             {} test windows)\n\n| forecaster | MAE | RMSE | MAPE % | {}'s MAE gain |\n|---|---|---|---|---|\n",
            self.scenario,
            train + validation + test,
            self.test.len(),
            reference.forecaster
        );
        for (i, s) in scores.iter().enumerate() {
            let gain = if i == 0 {
                "—".to_owned()
            } else {
                format!(
                    "{:+.1} %",
                    100.0 * (1.0 - reference.errors.mae / s.errors.mae)
                )
            };
            table.push_str(&format!(
                "| {} | {:.3} | {:.3} | {:.1} | {gain} |\n",
                s.forecaster, s.errors.mae, s.errors.rmse, s.errors.mape
            ));
        }
        table
    }

    /// The scores as JSON: the scenario, the trained version, the compared checkpoints, the
    /// split and every forecaster's errors.
    pub fn scores_json(
        &self,
        scores: &[Score],
        trained: Option<&TrainedStgcn>,
        compare: &[(String, PathBuf)],
    ) -> serde_json::Value {
        let [train, validation, test] = self.days;
        serde_json::json!({
            "scenario": self.scenario,
            "version": trained.map(|t| &t.version),
            "best_epoch": trained.map(|t| t.best_epoch),
            "compared": compare
                .iter()
                .map(|(name, stem)| serde_json::json!({"name": name, "checkpoint": stem}))
                .collect::<Vec<_>>(),
            "days": { "train": train, "validation": validation, "test": test },
            "test_windows": self.test.len(),
            "errors": scores
                .iter()
                .map(|s| serde_json::json!({
                    "forecaster": s.forecaster,
                    "mae": s.errors.mae,
                    "rmse": s.errors.rmse,
                    "mape_percent": s.errors.mape,
                }))
                .collect::<Vec<_>>(),
        })
    }

    /// The first forecast step of `model` for every test window, one row of K volumes each.
    fn first_step(&self, model: &star_forecast::Stgcn) -> anyhow::Result<Vec<Vec<f64>>> {
        let (x, _) = star_forecast::train::tensors(&self.test);
        let predicted = tch::no_grad(|| model.forward(&x)); // [windows, horizon, K]
        let per_window = predicted.size()[1..].iter().product::<i64>() as usize;
        let regions = self.test[0].target[0].len();
        let predicted: Vec<f32> = Vec::<f32>::try_from(predicted.reshape([-1]))?;
        Ok(predicted
            .chunks(per_window)
            .map(|c| c[..regions].iter().map(|v| f64::from(*v)).collect())
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_gives_each_forecasters_errors_and_the_first_ones_mae_gain_over_it() {
        let days = HeldOutDays {
            scenario: "grid-5x8".to_owned(),
            config: StgcnConfig::new(2),
            days: [3, 1, 1],
            history: vec![],
            train: vec![],
            validation: vec![],
            test: vec![],
        };
        let score = |forecaster: &str, mae: f64| Score {
            forecaster: forecaster.to_owned(),
            errors: Errors {
                mae,
                rmse: 2.0 * mae,
                mape: 10.0,
            },
        };
        let table = days.table(&[score("STGCN", 0.9), score("last value", 1.2)]);
        assert!(
            table.starts_with(
                "Test days of 'grid-5x8' (5 days: 3 train / 1 validation / 1 test; 0 test windows)"
            ),
            "{table}"
        );
        assert!(
            table.contains("| STGCN | 0.900 | 1.800 | 10.0 | — |"),
            "{table}"
        );
        // 1 − 0.9 / 1.2 = 25 % lower MAE than the last value.
        assert!(
            table.contains("| last value | 1.200 | 2.400 | 10.0 | +25.0 % |"),
            "{table}"
        );
    }
}
