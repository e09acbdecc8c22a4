//! `star trainer policy`: the separate trainer of the architecture. It reads the transitions
//! every run of a scenario logged (Postgres or SQLite; any policy's runs are off-policy data
//! for the Q-learners), trains a learned kind, and writes a versioned checkpoint that a
//! running `star policy --checkpoint` hot-reloads. With `--follow` it keeps polling for new
//! runs and publishes a new version after each batch of them; a run is read once its
//! transitions have stopped growing for one poll interval (the table has no "finished" flag,
//! and a half-read run would end its last sample early).
use anyhow::Context as _;
use star_domain as d;
use star_marl::{PolicyCheckpoint, PolicyConfig, PolicyKind, PolicyLearner, PolicyMeta};
use star_features::observation::{ObservationFrame, observation_dim};
use star_storage::Store;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Debug, clap::Args)]
pub struct TrainPolicyArgs {
    /// Where the runs were logged (`star sim --database-url`).
    #[arg(long, env = "STAR_DATABASE_URL")]
    pub database_url: String,
    /// The scenario whose runs to learn from (as `star sim` names it, e.g. grid-8x24).
    #[arg(long)]
    pub scenario: String,
    /// The kind to train: star, qmix, dqn, td3 or deeppool.
    #[arg(long, default_value = "star")]
    pub policy: String,
    /// Checkpoint stem written after each round (what `star policy --checkpoint` watches).
    #[arg(long, default_value = "out/models/star")]
    pub checkpoint: PathBuf,
    /// Continue from this checkpoint's weights.
    #[arg(long)]
    pub resume: Option<PathBuf>,
    /// Gradient steps per round (a round: the runs found at one poll).
    #[arg(long, default_value_t = 2_000)]
    pub gradient_steps: usize,
    /// Keep polling for new runs and publish a new checkpoint after each round.
    #[arg(long)]
    pub follow: bool,
    /// How often `--follow` looks for new runs, milliseconds.
    #[arg(long, default_value_t = 10_000)]
    pub poll_ms: u64,
    #[command(flatten)]
    pub learner: crate::train::LearnerArgs,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The network and regions the runs used (TD3 maps its points to their centroids).
    #[command(flatten)]
    pub graph: crate::dispatcher::NetworkRegionArgs,
}

pub async fn run(args: TrainPolicyArgs) -> anyhow::Result<()> {
    let kind = PolicyKind::parse(&args.policy).with_context(|| {
        format!(
            "--policy {}: learns star, qmix, dqn, td3 or deeppool",
            args.policy
        )
    })?;
    anyhow::ensure!(
        args.gradient_steps > 0,
        "--gradient-steps: need at least one"
    );
    let nearest = d::StarParameters::default().nearest_requests as usize;
    let observation_len = observation_dim(nearest);
    let mut config = PolicyConfig::new(
        observation_len as i64,
        args.graph.regions as i64,
        kind.mixer(),
    );
    if kind == PolicyKind::Td3 {
        let (net, regions) = args.graph.load()?;
        config.region_points = ObservationFrame::new(Arc::new(net)).region_points(&regions);
    }
    let settings = args.learner.settings(args.seed);
    let mut learner =
        PolicyLearner::new(kind, config, settings.clone()).map_err(anyhow::Error::msg)?;
    if let Some(stem) = &args.resume {
        let checkpoint = PolicyCheckpoint::load(stem)?;
        anyhow::ensure!(
            checkpoint.kind == kind,
            "--resume {}: a '{}' checkpoint, not '{kind}'",
            stem.display(),
            checkpoint.kind
        );
        learner
            .resume(&checkpoint, stem)
            .map_err(|e| anyhow::anyhow!("--resume {e}"))?;
    }
    let store = Store::connect(&args.database_url).await?;
    // Runs read so far, and runs seen growing at the last poll (with their row counts).
    let mut done: std::collections::HashSet<d::RunId> = Default::default();
    let mut pending: HashMap<d::RunId, usize> = HashMap::new();
    let (mut runs_used, mut samples_used, mut skipped) = (0usize, 0usize, 0usize);
    loop {
        let mut fresh = 0;
        for run in store.runs_of_scenario(&args.scenario).await? {
            if done.contains(&run) {
                continue;
            }
            let transitions = store.transitions(&run).await?;
            if args.follow
                && pending.insert(run.clone(), transitions.len()) != Some(transitions.len())
            {
                continue; // new, or still growing: read it at a later poll
            }
            pending.remove(&run);
            done.insert(run.clone());
            match PolicyLearner::samples(kind, &transitions, settings.gamma, observation_len) {
                Ok(samples) => {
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
        if fresh > 0 {
            let losses: Vec<f64> = (0..args.gradient_steps)
                .filter_map(|_| learner.train_step())
                .collect();
            let mean_loss =
                (!losses.is_empty()).then(|| losses.iter().sum::<f64>() / losses.len() as f64);
            let version = format!(
                "{kind}-{}-r{runs_used}-g{}",
                args.scenario,
                learner.gradient_steps()
            );
            let meta = PolicyMeta {
                version: version.clone(),
                kind: kind.name().into(),
                scenario: args.scenario.clone(),
                episodes: runs_used as u64,
                gradient_steps: learner.gradient_steps(),
                metrics: serde_json::json!({ "runs": runs_used, "samples": samples_used, "skipped_runs": skipped, "mean_loss": mean_loss }),
                config: learner.config().clone(),
            };
            learner.save(&meta, &args.checkpoint)?;
            println!(
                "{version}: {fresh} new runs, {samples_used} samples in all, mean loss {} → {}",
                mean_loss.map_or("-".into(), |l| format!("{l:.4}")),
                args.checkpoint.display()
            );
        }
        if !args.follow {
            anyhow::ensure!(
                runs_used > 0,
                "--scenario {}: no usable runs in {} ({skipped} skipped)",
                args.scenario,
                star_sumo_bridge::simulation::redact(&args.database_url)
            );
            return Ok(());
        }
        tokio::select! {
            () = tokio::time::sleep(std::time::Duration::from_millis(args.poll_ms.max(100))) => {}
            () = star_runtime::shutdown_signal() => return Ok(()),
        }
    }
}
