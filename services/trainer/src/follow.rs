//! The follow-trainer: reads the transitions every run of a scenario logged (Postgres or
//! SQLite; any policy's runs are off-policy data for the Q-learners), trains a learned kind,
//! and writes a versioned checkpoint that a running policy service hot-reloads. With
//! `follow` it keeps polling for new runs and publishes a new version after each batch of
//! them; a run is read once its transitions have stopped growing for one poll interval (the
//! table has no "finished" flag, and a half-read run would end its last sample early).
//!
//! The observation's shape (k request slots) is the logged runs': the learner is built for
//! the first usable run's k, and a later run logged with another k is skipped (counted).
use crate::model;
use star_domain as d;
use star_marl::{LearnerSettings, PolicyKind, PolicyLearner};
use star_storage::Store;
use std::collections::{HashMap, HashSet};
use std::path::PathBuf;
use std::time::Duration;

/// What the follow-trainer learns from and where it publishes.
#[derive(Debug, Clone)]
pub struct FollowTraining {
    pub database_url: String,
    /// The scenario whose runs to learn from (as the bridge names it, e.g. grid-8x24).
    pub scenario: String,
    pub kind: PolicyKind,
    pub regions: usize,
    /// TD3's region points (None for the Q-learners).
    pub region_points: Option<Vec<[f32; 2]>>,
    /// The network and regions the runs used, recorded in the checkpoint.
    pub serves_on: Option<star_marl::ServesOn>,
    pub settings: LearnerSettings,
    /// Checkpoint stem written after each round.
    pub checkpoint: PathBuf,
    pub resume: Option<PathBuf>,
    /// Gradient steps per round (a round: the runs found at one poll).
    pub gradient_steps: usize,
    /// Keep polling for new runs (until `stop` resolves).
    pub follow: bool,
    pub poll: Duration,
}

/// Trains until the runs are used up (or, with `follow`, until `stop` resolves).
pub async fn run(
    spec: FollowTraining,
    stop: impl std::future::Future<Output = ()>,
) -> anyhow::Result<()> {
    anyhow::ensure!(
        spec.gradient_steps > 0,
        "--gradient-steps: need at least one"
    );
    // Built at the first usable run, for its k (a resumed checkpoint must fit it).
    let mut learner: Option<(usize, PolicyLearner)> = None;
    let store = Store::connect(&spec.database_url).await?;
    // Runs read so far, and runs seen growing at the last poll (with their row counts).
    let mut done: HashSet<d::RunId> = HashSet::new();
    let mut pending: HashMap<d::RunId, usize> = HashMap::new();
    let (mut runs_used, mut samples_used, mut skipped) = (0usize, 0usize, 0usize);
    let mut rewards: std::collections::BTreeSet<String> = Default::default();
    tokio::pin!(stop);
    loop {
        let mut fresh = 0;
        for run in store.runs_of_scenario(&spec.scenario).await? {
            if done.contains(&run) {
                continue;
            }
            let transitions = store.transitions(&run).await?;
            if spec.follow
                && pending.insert(run.clone(), transitions.len()) != Some(transitions.len())
            {
                continue; // new, or still growing: read it at a later poll
            }
            pending.remove(&run);
            done.insert(run.clone());
            let logged = logged_parameters(&store, &run).await?;
            let k = logged.nearest_requests as usize;
            let (learner_k, learner) = match &mut learner {
                Some(built) => built,
                None => {
                    let config = model::policy_config(
                        spec.kind,
                        spec.regions,
                        k,
                        spec.region_points.clone(),
                    );
                    let built = model::learner(
                        spec.kind,
                        config,
                        spec.settings.clone(),
                        spec.resume.as_deref(),
                    )?;
                    learner.insert((k, built))
                }
            };
            if k != *learner_k {
                skipped += 1;
                tracing::warn!(%run, k, learner_k = *learner_k, "run skipped: logged with another number of request slots");
                continue;
            }
            let observation_len = learner.config().observation_dim as usize;
            match PolicyLearner::samples(
                spec.kind,
                &transitions,
                spec.settings.gamma,
                observation_len,
            ) {
                Ok(samples) => {
                    rewards.insert(logged.reward_name());
                    samples_used += samples.len();
                    runs_used += 1;
                    fresh += 1;
                    learner.push(samples);
                }
                Err(reason) => {
                    skipped += 1;
                    tracing::warn!(%run, %reason, "run skipped");
                }
            }
        }
        if let (true, Some((_, learner))) = (fresh > 0, &mut learner) {
            let losses: Vec<f64> = (0..spec.gradient_steps)
                .filter_map(|_| learner.train_step())
                .collect();
            let mean_loss =
                (!losses.is_empty()).then(|| losses.iter().sum::<f64>() / losses.len() as f64);
            let version = format!(
                "{}-{}-r{runs_used}-g{}",
                spec.kind,
                spec.scenario,
                learner.gradient_steps()
            );
            model::save_checkpoint(
                learner,
                spec.kind,
                &version,
                &spec.scenario,
                runs_used,
                serde_json::json!({ "runs": runs_used, "samples": samples_used, "skipped_runs": skipped, "mean_loss": mean_loss }),
                spec.serves_on.clone(),
                // The rewards of the runs it learned from (one, unless runs were mixed).
                model::trained_with(rewards.iter().cloned().collect::<Vec<_>>().join("; ")),
                &spec.checkpoint,
            )?;
            println!(
                "{version}: {fresh} new runs, {samples_used} samples in all, mean loss {} → {}",
                mean_loss.map_or("-".into(), |l| format!("{l:.4}")),
                spec.checkpoint.display()
            );
        }
        if !spec.follow {
            anyhow::ensure!(
                runs_used > 0,
                "--scenario {}: no usable runs in {} ({skipped} skipped)",
                spec.scenario,
                star_domain::redact_url(&spec.database_url)
            );
            return Ok(());
        }
        tokio::select! {
            () = tokio::time::sleep(spec.poll.max(Duration::from_millis(100))) => {}
            () = &mut stop => return Ok(()),
        }
    }
}

/// The parameters `run` logged (k of its observations, its reward; fields recorded later
/// read as their defaults from older runs).
async fn logged_parameters(store: &Store, run: &d::RunId) -> anyhow::Result<d::StarParameters> {
    let info = store.run_info(run).await?;
    serde_json::from_value(info.parameters)
        .map_err(|e| anyhow::anyhow!("run '{run}': unreadable parameters: {e}"))
}
