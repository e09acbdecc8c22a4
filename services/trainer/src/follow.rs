//! The follow-trainer: reads the transitions every run of a scenario logged (Postgres or
//! SQLite; any policy's runs are off-policy data for the Q-learners), trains a learned kind,
//! and writes a versioned checkpoint that a running policy service hot-reloads. With
//! `follow` it keeps polling for new runs and publishes a new version after each batch of
//! them; a run is read once the bridge has marked it completed (`runs.completed_at`), so no
//! run is learned from in part. A round that found no new transition publishes nothing.
//!
//! The observation's shape (k request slots) is the logged runs': the learner is built for
//! the first usable run's k, and a later run logged with another k is skipped (counted).
use crate::model;
use star_domain as d;
use star_marl::{LearnerSettings, PolicyKind, PolicyLearner};
use star_storage::Store;
use std::collections::HashSet;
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
    // Runs read so far.
    let mut done: HashSet<d::RunId> = HashSet::new();
    let (mut runs_used, mut samples_used, mut skipped) = (0usize, 0usize, 0usize);
    let mut rewards: std::collections::BTreeSet<String> = Default::default();
    tokio::pin!(stop);
    loop {
        let (mut fresh, mut fresh_samples) = (0, 0);
        for run in store.runs_of_scenario(&spec.scenario).await? {
            if done.contains(&run) {
                continue;
            }
            // Following, a run is read once the bridge marked it completed: a run whose row
            // count merely stood still between two polls may be between slow decision steps
            // (a busy machine, a large scenario), and read then it would be learned from in
            // part and never again.
            if spec.follow && !store.completed(&run).await? {
                continue;
            }
            let transitions = store.transitions(&run).await?;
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
                spec.settings.returns(),
                observation_len,
            ) {
                Ok(samples) => {
                    rewards.insert(logged.reward_name());
                    samples_used += samples.len();
                    fresh_samples += samples.len();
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
        // A round publishes only what it learned: runs without a transition add nothing.
        if let (true, Some((_, learner))) = (fresh_samples > 0, &mut learner) {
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
                // It learns from whatever runs were logged; their conditions are not known
                // here.
                None,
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
