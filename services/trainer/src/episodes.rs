//! Episode training: simulation episodes through the bridge with the learned policy
//! exploring (ε-greedy) and the learner training between episodes on everything logged so
//! far. After each episode its transitions go into the replay (team samples, or each
//! vehicle's own for DeepPool), the learner takes `gradient_steps` steps (double DQN; TD3:
//! critic steps, the actor every second), a new checkpoint is written and the in-process
//! policy service reloads it. Writes the checkpoint (NAME.safetensors + NAME.json) and
//! OUT/learning.csv (reward, service rate and CO2 per passenger per episode).
//!
//! With [`Validation`], every few episodes the current policy also runs greedily on held-out
//! demand (a named scenario's validation split, else seeds no episode uses); the checkpoint
//! with the best mean validation reward is kept as `CHECKPOINT-best` and the curve goes to
//! OUT/validation.csv. The test split is never touched in training.
use crate::joint::Encoder;
use crate::model;
use anyhow::Context as _;
use star_domain::TrainingEnvelope;
use star_features::observation::ObservationFrame;
use star_marl::{LearnerSettings, PolicyKind, PolicyLearner};
use star_policy::learned::LearnedPolicies;
use star_storage::Store;
use star_closed_loop::RunReport;
use star_sumo_bridge::{ScenarioSource, SimulationSpec};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The STGCN the episodes' forecasts come from (served in-process) and, for joint training,
/// how it is tuned.
#[derive(Debug, Clone)]
pub struct EncoderTraining {
    pub checkpoint: PathBuf,
    /// Joint training: where the tuned STGCN is written, its learning rate and λ of
    /// L_RL + λ · MAE. `None`: frozen (ĥ_t as the checkpoint forecasts it).
    pub joint: Option<(PathBuf, f64, f64)>,
}

/// Choosing the checkpoint on held-out demand.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Validation {
    /// Validate after every `every` episodes (and after the last).
    pub every: usize,
    /// Simulations per validation, seeds 0..seeds of the validation split.
    pub seeds: usize,
}

/// Seeds of validation runs outside named scenarios (where a seed is all that makes demand
/// differ): above any episode's seed.
pub const VALIDATION_SEED_BASE: u64 = 1 << 32;

/// The simulation of validation run `i` after episode `episode`: the validation split of a
/// named scenario (else a seed from [`VALIDATION_SEED_BASE`]), in its own directory and its
/// own SQLite store, so that validation runs are never training data.
pub fn validation_spec(sim: &SimulationSpec, episode: usize, i: usize) -> SimulationSpec {
    let mut spec = sim.clone();
    match &mut spec.scenario {
        ScenarioSource::Named { split, .. } => {
            *split = star_scenarios::catalog::Split::Validation;
            spec.seed = i as u64;
        }
        _ => spec.seed = VALIDATION_SEED_BASE + i as u64,
    }
    spec.out = sim.out.join(format!("validation-after-{episode:02}-s{i}"));
    spec.database_url = None;
    spec
}

/// The (fleet, window) of training episode `episode`: the episodes cycle through every pair
/// of `job.fleets` × `job.windows`, fleets fastest (an empty list: the simulation's own).
pub fn episode_conditions(job: &EpisodeTraining, episode: usize) -> (usize, (f64, f64)) {
    conditions(job, episode)
}

/// The (fleet, window) of validation run `i`. With `windows` (a curriculum), the same cycle
/// as the episodes', so that with at least `fleets × windows` validation seeds every
/// condition is validated, and every validation of a training runs the same set; without,
/// the simulation's fleet and window (as before curricula, so earlier trainings reproduce).
pub fn validation_conditions(job: &EpisodeTraining, i: usize) -> (usize, (f64, f64)) {
    match job.windows.is_empty() {
        true => (
            job.simulation.fleet,
            (job.simulation.begin_s, job.simulation.end_s),
        ),
        false => conditions(job, i),
    }
}

fn conditions(job: &EpisodeTraining, k: usize) -> (usize, (f64, f64)) {
    let sim = &job.simulation;
    let fleet = match job.fleets.len() {
        0 => sim.fleet,
        n => job.fleets[k % n],
    };
    let window = match job.windows.len() {
        0 => (sim.begin_s, sim.end_s),
        n => job.windows[(k / job.fleets.len().max(1)) % n],
    };
    (fleet, window)
}

/// One validation of the curve: means over its runs.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ValidationRecord {
    /// Episodes trained before it.
    pub episodes: usize,
    pub runs: usize,
    pub reward: f64,
    pub service_rate: Option<f64>,
    pub co2_per_passenger_kg: Option<f64>,
    /// The best so far: its checkpoint was copied to `CHECKPOINT-best`.
    pub best: bool,
}

/// One training job.
#[derive(Debug, Clone)]
pub struct EpisodeTraining {
    pub kind: PolicyKind,
    pub episodes: usize,
    pub gradient_steps: usize,
    /// Checkpoint stem written after every episode.
    pub checkpoint: PathBuf,
    /// Fleet sizes the episodes cycle through (empty: the simulation's fleet for all).
    pub fleets: Vec<usize>,
    /// Windows (begin, end seconds, as `SimulationSpec::begin_s`/`end_s`) the episodes cycle
    /// through (empty: the simulation's window for all). With `fleets`, the episodes cycle
    /// through every (fleet, window) pair: a curriculum over times of day and fleet sizes.
    pub windows: Vec<(f64, f64)>,
    pub resume: Option<PathBuf>,
    /// The learner's settings, ε schedule included.
    pub settings: LearnerSettings,
    pub encoder: Option<EncoderTraining>,
    /// Validation on held-out demand and keeping the best checkpoint (None: the last one).
    pub validation: Option<Validation>,
    /// The simulation of every episode (seed, fleet and output directory vary per episode;
    /// the runs share its database, by default `OUT/star.sqlite`).
    pub simulation: SimulationSpec,
}

/// One row of the learning curve.
#[derive(Debug, Clone, serde::Serialize)]
pub struct EpisodeRecord {
    pub episode: usize,
    pub fleet: usize,
    pub epsilon: f64,
    pub reward: f64,
    pub service_rate: Option<f64>,
    pub co2_per_passenger_kg: Option<f64>,
    pub samples: usize,
    pub mean_loss: Option<f64>,
    /// Joint training: the encoder's mean MAE (normalised scale) over the episode's steps.
    pub mean_forecast_mae: Option<f64>,
    /// Joint training: sampled states whose ĥ the encoder recomputed (the others, with fewer
    /// than N_h logged steps before them, kept the logged forecast).
    pub encoded_states: Option<usize>,
    /// The forecast checkpoint the next episode acts on.
    pub encoder_version: Option<String>,
    pub simulate_s: f64,
    pub learn_s: f64,
}

/// The scenario name a checkpoint records: the named scenario, the network file, or the grid.
pub fn scenario_name(spec: &SimulationSpec) -> String {
    match &spec.scenario {
        ScenarioSource::Named { name, .. } => name.clone(),
        ScenarioSource::Files { net, .. } => net
            .file_name()
            .map_or_else(|| "network".into(), |n| n.to_string_lossy().into_owned()),
        ScenarioSource::Grid { size } => {
            let grid = star_scenarios::GridSpec::default();
            let (a, s) = size.unwrap_or((grid.avenues, grid.streets));
            format!("grid-{a}x{s}")
        }
    }
}

/// Runs the episodes. `simulate` runs one episode's simulation with the learned policies the
/// in-process policy service must serve; `progress` sees the learning curve after each
/// episode (the CLI plots it).
pub fn train(
    job: &EpisodeTraining,
    mut simulate: impl FnMut(SimulationSpec, Arc<LearnedPolicies>) -> anyhow::Result<RunReport>,
    mut progress: impl FnMut(&[EpisodeRecord]) -> anyhow::Result<()>,
) -> anyhow::Result<Vec<EpisodeRecord>> {
    let kind = job.kind;
    anyhow::ensure!(job.episodes > 0, "--episodes: need at least one");
    anyhow::ensure!(
        job.fleets.iter().all(|f| *f > 0),
        "--fleets: every fleet needs at least one vehicle"
    );
    for (begin, end) in &job.windows {
        anyhow::ensure!(
            begin.is_finite() && end.is_finite() && *begin >= 0.0 && begin < end,
            "--windows: {begin}-{end} is not a window (need 0 <= begin < end)"
        );
    }
    anyhow::ensure!(
        job.simulation.bare_dispatch.is_none(),
        "--bare: training needs the closed loop"
    );
    anyhow::ensure!(
        job.encoder.as_ref().is_none_or(|e| e.joint.is_none()) || kind != PolicyKind::Td3,
        "--encoder joint: supported for the Q-learners (star, qmix, dqn, deeppool), not td3"
    );
    anyhow::ensure!(
        job.encoder.is_none() || job.simulation.services.forecast.is_none(),
        "--forecast-checkpoint and --forecast-addr: give one"
    );
    let sim = &job.simulation;
    let nearest = sim.params.nearest_requests as usize;
    // The scenario's network and regions, built once up front: the checkpoint records them
    // (what its actions mean), TD3 needs the region centroids and the in-process forecaster
    // the region graph.
    let (net, net_regions) = sim.network_and_regions()?;
    let serves_on = star_policy::learned::serves_on(&net, &net_regions);
    // K as the scenario's regions have it (one source: the spec's count only asks for it).
    let regions = net_regions.count();
    let region_points = (kind == PolicyKind::Td3)
        .then(|| ObservationFrame::new(Arc::clone(&net)).region_points(&net_regions));
    let config = model::policy_config(kind, regions, nearest, region_points);
    let settings = job.settings.clone();
    let mut learner = model::learner(
        kind,
        config.clone(),
        settings.clone(),
        job.resume.as_deref(),
    )?;
    std::fs::create_dir_all(&sim.out)
        .with_context(|| format!("cannot create {}", sim.out.display()))?;
    let database_url = sim.database_url_or_default();
    let scenario = scenario_name(sim);
    let mut encoder = match &job.encoder {
        Some(e) => Some(Encoder::start(
            &net,
            &net_regions,
            &e.checkpoint,
            e.joint.clone(),
            settings.grad_clip,
        )?),
        None => None,
    };
    let learned = Arc::new(LearnedPolicies::new(regions, nearest).on(&net, &net_regions));
    let save = |learner: &PolicyLearner,
                episodes: usize,
                metrics: serde_json::Value,
                envelope: Option<&TrainingEnvelope>|
     -> anyhow::Result<String> {
        let version = format!(
            "{kind}-{scenario}-e{episodes}-g{}",
            learner.gradient_steps()
        );
        model::save_checkpoint(
            learner,
            kind,
            &version,
            &scenario,
            episodes,
            metrics,
            Some(serves_on.clone()),
            star_marl::TrainedWith {
                reach_mask_s: sim.reach_mask.map(|m| m.reach_s),
                reach_mask_stays: sim.reach_mask.is_some_and(|m| m.masked_stays),
                ..model::trained_with(sim.params.reward_name())
            },
            envelope.cloned(),
            &job.checkpoint,
        )?;
        learned.load(&job.checkpoint)?;
        Ok(version)
    };
    save(&learner, 0, serde_json::Value::Null, None)?;
    // Every run it learned from or was validated on: where it is known to work.
    let mut envelope: Option<TrainingEnvelope> = None;
    let mut include = |report: &RunReport| {
        let run = report.conditions();
        match envelope.as_mut() {
            Some(e) => e.include(&run),
            None => envelope = TrainingEnvelope::of(&[run]),
        }
        envelope.clone()
    };
    // One runtime for every store call: a connection pool stays bound to the runtime it was
    // opened on (each episode's simulation runs on its own).
    let store_runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let store = store_runtime.block_on(Store::connect(&database_url))?;
    let observation_len = config.observation_dim as usize;
    let mut records: Vec<EpisodeRecord> = Vec::new();
    let mut validations: Vec<ValidationRecord> = Vec::new();
    if let Some(v) = &job.validation {
        anyhow::ensure!(
            v.every > 0 && v.seeds > 0,
            "--validate-every and --validation-seeds: need at least one"
        );
    }
    for episode in 0..job.episodes {
        let epsilon = settings.epsilon(episode);
        learned.set_epsilon(epsilon);
        let mut spec = sim.clone();
        spec.seed = sim.seed + episode as u64;
        (spec.fleet, (spec.begin_s, spec.end_s)) = episode_conditions(job, episode);
        spec.out = sim.out.join(format!("episode-{episode:02}"));
        spec.database_url = Some(database_url.clone());
        if let Some(encoder) = &encoder {
            spec.services.forecast = Some(encoder.url());
        }
        let started = std::time::Instant::now();
        println!(
            "== episode {episode}: ε = {epsilon:.2}, seed {}, fleet {}, {}–{} s",
            spec.seed, spec.fleet, spec.begin_s, spec.end_s
        );
        let fleet = spec.fleet;
        let report = simulate(spec, Arc::clone(&learned))?;
        let simulate_s = started.elapsed().as_secs_f64();
        let run = star_domain::RunId(report.run.clone());
        let transitions = store_runtime.block_on(store.transitions(&run))?;
        let samples =
            PolicyLearner::samples(kind, &transitions, settings.returns(), observation_len)
                .map_err(anyhow::Error::msg)?;
        let sample_count = samples.len();
        learner.push(samples);
        let started = std::time::Instant::now();
        let (losses, maes, encoded): (Vec<f64>, Vec<f64>, Option<usize>) =
            match (&mut encoder, &mut learner) {
                (Some(encoder), PolicyLearner::Q(q)) if encoder.is_joint() => {
                    encoder.add_run(&run, store_runtime.block_on(store.region_volumes(&run))?);
                    let steps: Vec<_> = (0..job.gradient_steps)
                        .filter_map(|_| encoder.joint_step(q))
                        .collect();
                    (
                        steps.iter().map(|s| s.rl).collect(),
                        steps.iter().filter_map(|s| s.mae).collect(),
                        Some(steps.iter().map(|s| s.encoded).sum()),
                    )
                }
                (_, learner) => (
                    (0..job.gradient_steps)
                        .filter_map(|_| learner.train_step())
                        .collect(),
                    Vec::new(),
                    None,
                ),
            };
        let encoder_version = encoder.as_ref().map(Encoder::publish).transpose()?;
        let learn_s = started.elapsed().as_secs_f64();
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let record = EpisodeRecord {
            episode,
            fleet,
            epsilon,
            reward: report.steps.iter().map(|s| s.reward).sum(),
            service_rate: report.metrics.service_rate,
            co2_per_passenger_kg: report.metrics.co2_per_passenger_kg,
            samples: sample_count,
            mean_loss: mean(&losses),
            mean_forecast_mae: mean(&maes),
            encoded_states: encoded,
            encoder_version,
            simulate_s,
            learn_s,
        };
        let known = include(&report);
        let version = save(
            &learner,
            episode + 1,
            serde_json::to_value(&record)?,
            known.as_ref(),
        )?;
        println!(
            "episode {episode}: reward {:.1}  service {}  loss {}  → {version}",
            record.reward,
            record
                .service_rate
                .map_or("-".into(), |v| format!("{v:.3}")),
            record.mean_loss.map_or("-".into(), |v| format!("{v:.4}"))
        );
        records.push(record);
        write_learning_csv(&sim.out, &records)?;
        progress(&records)?;
        if let Some(v) = &job.validation {
            let trained = episode + 1;
            if trained % v.every == 0 || trained == job.episodes {
                learned.set_epsilon(0.0);
                let mut runs = Vec::with_capacity(v.seeds);
                for i in 0..v.seeds {
                    let mut spec = validation_spec(sim, episode, i);
                    (spec.fleet, (spec.begin_s, spec.end_s)) = validation_conditions(job, i);
                    if let Some(encoder) = &encoder {
                        spec.services.forecast = Some(encoder.url());
                    }
                    println!(
                        "== validation after episode {episode}: run {i} (seed {})",
                        spec.seed
                    );
                    let report = simulate(spec, Arc::clone(&learned))?;
                    include(&report);
                    runs.push(report);
                }
                let record = validation_record(trained, &runs, &validations);
                if record.best {
                    copy_checkpoint(&job.checkpoint, &best_stem(&job.checkpoint))?;
                    // The best policy is served with the encoder it was validated with, not
                    // the one later episodes go on tuning.
                    if let Some(encoder) = encoder.as_ref().filter(|e| e.is_joint()) {
                        let tuned = encoder.tuned_stem();
                        copy_checkpoint(tuned, &best_stem(tuned))?;
                    }
                }
                println!(
                    "validation after {trained} episodes: reward {:.1}{}",
                    record.reward,
                    if record.best { " (best so far)" } else { "" }
                );
                validations.push(record);
                write_validation_csv(&sim.out, &validations)?;
            }
        }
    }
    if let Some(encoder) = encoder {
        if encoder.is_joint() {
            println!(
                "tuned encoder: {} (serve it with star forecast --checkpoint)",
                encoder.tuned_stem().display()
            );
        }
        encoder.stop()?;
    }
    Ok(records)
}

/// Where the best validated checkpoint is kept: `STEM-best`.
pub fn best_stem(stem: &Path) -> PathBuf {
    let name = stem
        .file_name()
        .map_or_else(|| "policy".into(), |n| n.to_string_lossy().into_owned());
    stem.with_file_name(format!("{name}-best"))
}

/// Means of one validation's runs, `best` when its reward beats every earlier validation's.
fn validation_record(
    episodes: usize,
    runs: &[RunReport],
    earlier: &[ValidationRecord],
) -> ValidationRecord {
    let n = runs.len() as f64;
    let mean = |values: Vec<Option<f64>>| -> Option<f64> {
        let known: Vec<f64> = values.into_iter().flatten().collect();
        (!known.is_empty()).then(|| known.iter().sum::<f64>() / known.len() as f64)
    };
    let reward = runs
        .iter()
        .map(|r| r.steps.iter().map(|s| s.reward).sum::<f64>())
        .sum::<f64>()
        / n;
    ValidationRecord {
        episodes,
        runs: runs.len(),
        reward,
        service_rate: mean(runs.iter().map(|r| r.metrics.service_rate).collect()),
        co2_per_passenger_kg: mean(
            runs.iter()
                .map(|r| r.metrics.co2_per_passenger_kg)
                .collect(),
        ),
        best: earlier.iter().all(|e| reward > e.reward),
    }
}

/// Copies a checkpoint's files to `to` (weights first, the JSON a service watches last,
/// each by rename).
fn copy_checkpoint(from: &Path, to: &Path) -> anyhow::Result<()> {
    for extension in ["safetensors", "critic.safetensors", "json"] {
        let source = star_runtime::stem_file(from, extension);
        if source.exists() {
            star_runtime::write_by_rename(&star_runtime::stem_file(to, extension), |partial| {
                std::fs::copy(&source, partial)
                    .map(drop)
                    .map_err(|e| star_runtime::WriteError {
                        file: source.clone(),
                        message: e.to_string(),
                    })
            })?;
        }
    }
    Ok(())
}

/// OUT/validation.csv, one row per validation.
fn write_validation_csv(out: &Path, records: &[ValidationRecord]) -> anyhow::Result<()> {
    let mut csv = String::from("episodes,runs,reward,service_rate,co2_per_passenger_kg,best\n");
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.6}"));
    for r in records {
        csv.push_str(&format!(
            "{},{},{:.4},{},{},{}\n",
            r.episodes,
            r.runs,
            r.reward,
            opt(r.service_rate),
            opt(r.co2_per_passenger_kg),
            r.best
        ));
    }
    std::fs::write(out.join("validation.csv"), csv)?;
    Ok(())
}

/// OUT/learning.csv, one row per episode.
fn write_learning_csv(out: &Path, records: &[EpisodeRecord]) -> anyhow::Result<()> {
    let mut csv = String::from(
        "episode,epsilon,reward,service_rate,co2_per_passenger_kg,samples,mean_loss,mean_forecast_mae,simulate_s,learn_s,fleet\n",
    );
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.6}"));
    for r in records {
        csv.push_str(&format!(
            "{},{:.4},{:.4},{},{},{},{},{},{:.2},{:.2},{}\n",
            r.episode,
            r.epsilon,
            r.reward,
            opt(r.service_rate),
            opt(r.co2_per_passenger_kg),
            r.samples,
            opt(r.mean_loss),
            opt(r.mean_forecast_mae),
            r.simulate_s,
            r.learn_s,
            r.fleet
        ));
    }
    std::fs::write(out.join("learning.csv"), csv)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job(fleets: Vec<usize>, windows: Vec<(f64, f64)>) -> EpisodeTraining {
        let mut simulation = SimulationSpec::new(ScenarioSource::Grid { size: None }, "out/t");
        (simulation.fleet, simulation.begin_s, simulation.end_s) = (7, 100.0, 200.0);
        EpisodeTraining {
            kind: PolicyKind::Star,
            episodes: 12,
            gradient_steps: 1,
            checkpoint: "out/t/policy".into(),
            fleets,
            windows,
            resume: None,
            settings: LearnerSettings::default(),
            encoder: None,
            validation: None,
            simulation,
        }
    }

    /// A curriculum: the episodes cycle through every (fleet, window) pair, fleets fastest,
    /// and the validation runs through the same pairs; without windows, validation stays at
    /// the simulation's fleet and window, as before curricula.
    #[test]
    fn a_curriculum_cycles_every_fleet_and_window_pair() {
        let (night, peak) = ((7_200.0, 9_000.0), (28_800.0, 30_600.0));
        let both = job(vec![10, 100], vec![night, peak]);
        let seen: Vec<_> = (0..5).map(|e| episode_conditions(&both, e)).collect();
        assert_eq!(
            seen,
            [
                (10, night),
                (100, night),
                (10, peak),
                (100, peak),
                (10, night)
            ]
        );
        assert_eq!(validation_conditions(&both, 3), (100, peak));
        // Windows alone: the simulation's fleet in every one.
        let windows = job(vec![], vec![night, peak]);
        assert_eq!(episode_conditions(&windows, 1), (7, peak));
        assert_eq!(validation_conditions(&windows, 2), (7, night));
        // Fleets alone: episodes cycle them; validation keeps --fleet and the window.
        let fleets = job(vec![5, 10], vec![]);
        assert_eq!(episode_conditions(&fleets, 1), (10, (100.0, 200.0)));
        assert_eq!(validation_conditions(&fleets, 1), (7, (100.0, 200.0)));
        // Nothing given: the simulation's own.
        assert_eq!(
            episode_conditions(&job(vec![], vec![]), 3),
            (7, (100.0, 200.0))
        );
    }

    #[test]
    fn checkpoints_name_their_scenario() {
        let out = "out/t";
        let named = SimulationSpec::new(
            ScenarioSource::Named {
                name: "lower-manhattan-weekday".into(),
                split: star_scenarios::catalog::Split::Train,
                market_share: None,
            },
            out,
        );
        assert_eq!(scenario_name(&named), "lower-manhattan-weekday");
        let grid = SimulationSpec::new(ScenarioSource::Grid { size: Some((5, 8)) }, out);
        assert_eq!(scenario_name(&grid), "grid-5x8");
        let default = SimulationSpec::new(ScenarioSource::Grid { size: None }, out);
        assert_eq!(scenario_name(&default), "grid-8x24");
        let files = SimulationSpec::new(
            ScenarioSource::Files {
                net: "d/osm.net.xml.gz".into(),
                requests: "r.xml".into(),
            },
            out,
        );
        assert_eq!(scenario_name(&files), "osm.net.xml.gz");
    }
}
