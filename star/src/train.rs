//! `star train`: simulation episodes through the bridge with the learned policy exploring
//! (ε-greedy) and the learner training between episodes on everything logged so far — the
//! separate trainer of the architecture, here driving its own episodes. After each episode
//! its transitions go into the replay (team samples, or each vehicle's own for DeepPool), the
//! learner takes `--gradient-steps` steps (double DQN; TD3: critic steps, the actor every
//! second),
//! a new checkpoint is written and the in-process policy service reloads it. Outputs: the
//! checkpoint (NAME.safetensors + NAME.json), OUT/learning.csv and OUT/learning.svg (reward,
//! service rate and CO2 per passenger per episode).
use crate::sim::SimArgs;
use anyhow::Context as _;
use star_marl::{
    LearnerSettings, PolicyCheckpoint, PolicyConfig, PolicyKind, PolicyLearner, PolicyMeta,
};
use star_policy::learned::LearnedPolicies;
use star_features::observation::{ObservationFrame, observation_dim};
use star_storage::Store;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Debug, clap::Args)]
pub struct TrainArgs {
    /// Episodes to simulate.
    #[arg(long, default_value_t = 20)]
    pub episodes: usize,
    /// Gradient steps after each episode.
    #[arg(long, default_value_t = 300)]
    pub gradient_steps: usize,
    /// Checkpoint stem written after every episode (what `star policy --checkpoint` and
    /// `star sim --policy-checkpoint` load).
    #[arg(long, default_value = "out/train/policy")]
    pub checkpoint: PathBuf,
    /// Fleet sizes the episodes cycle through (default: --fleet for all), so one shared agent
    /// network learns what every fleet size needs.
    #[arg(long, value_delimiter = ',')]
    pub fleets: Vec<usize>,
    /// Continue from this checkpoint's weights instead of fresh ones.
    #[arg(long)]
    pub resume: Option<PathBuf>,
    #[command(flatten)]
    pub learner: LearnerArgs,
    #[arg(long, default_value_t = LearnerSettings::default().epsilon_start)]
    pub epsilon_start: f64,
    #[arg(long, default_value_t = LearnerSettings::default().epsilon_end)]
    pub epsilon_end: f64,
    /// The encoder: `frozen` (ĥ_t as logged) or `joint` (the STGCN of --forecast-checkpoint
    /// recomputes ĥ_t for every sampled step and learns from the RL loss plus
    /// --mae-weight × its MAE; not for td3).
    #[arg(long, default_value = "frozen", value_parser = ["frozen", "joint"])]
    pub encoder: String,
    /// STGCN checkpoint the episodes' forecasts come from (served in-process); required by
    /// `--encoder joint`. Without it, ĥ_t is the observed h_t.
    #[arg(long)]
    pub forecast_checkpoint: Option<PathBuf>,
    /// Where `--encoder joint` writes the tuned STGCN (default: CHECKPOINT-encoder); serve it
    /// with `star forecast --checkpoint` beside the policy.
    #[arg(long)]
    pub tuned_forecast: Option<PathBuf>,
    /// λ of the joint loss L_RL + λ · MAE.
    #[arg(long, default_value_t = 1.0)]
    pub mae_weight: f64,
    #[arg(long, default_value_t = 1e-4)]
    pub encoder_learning_rate: f64,
    /// Episodes over which ε falls linearly (default: 60 % of --episodes).
    #[arg(long)]
    pub epsilon_decay_episodes: Option<usize>,
    /// The simulation of each episode: --policy is the learned kind (star, qmix, dqn, td3 or
    /// deeppool);
    /// --out holds the episodes (OUT/episode-EE) and, by default, the database OUT/star.sqlite.
    #[command(flatten)]
    pub sim: SimArgs,
}

/// The learner's settings both trainers take (`star train`, `star trainer policy`).
#[derive(Debug, clap::Args)]
pub struct LearnerArgs {
    #[arg(long, default_value_t = LearnerSettings::default().replay_capacity)]
    pub replay_capacity: usize,
    #[arg(long, default_value_t = LearnerSettings::default().batch_size)]
    pub batch_size: usize,
    /// Discount per 90 s decision step.
    #[arg(long, default_value_t = LearnerSettings::default().gamma)]
    pub gamma: f64,
    #[arg(long, default_value_t = LearnerSettings::default().learning_rate)]
    pub learning_rate: f64,
}

impl LearnerArgs {
    /// Settings with these values and the defaults for the rest.
    pub fn settings(&self, seed: u64) -> LearnerSettings {
        LearnerSettings {
            gamma: self.gamma,
            learning_rate: self.learning_rate,
            batch_size: self.batch_size,
            replay_capacity: self.replay_capacity,
            seed,
            ..LearnerSettings::default()
        }
    }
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

pub fn run(args: TrainArgs) -> anyhow::Result<()> {
    let kind = PolicyKind::parse(&args.sim.policy).with_context(|| {
        format!(
            "--policy {}: star train learns star, qmix, dqn, td3 or deeppool",
            args.sim.policy
        )
    })?;
    anyhow::ensure!(args.episodes > 0, "--episodes: need at least one");
    anyhow::ensure!(
        args.fleets.iter().all(|f| *f > 0),
        "--fleets: every fleet needs at least one vehicle"
    );
    anyhow::ensure!(!args.sim.bare, "--bare: training needs the closed loop");
    let joint = args.encoder == "joint";
    anyhow::ensure!(
        !joint || args.forecast_checkpoint.is_some(),
        "--encoder joint: give the STGCN to tune with --forecast-checkpoint"
    );
    anyhow::ensure!(
        !joint || kind != PolicyKind::Td3,
        "--encoder joint: supported for the Q-learners (star, qmix, dqn, deeppool), not td3"
    );
    anyhow::ensure!(
        args.forecast_checkpoint.is_none() || args.sim.forecast_addr.is_none(),
        "--forecast-checkpoint and --forecast-addr: give one"
    );
    anyhow::ensure!(
        args.mae_weight.is_finite() && args.mae_weight >= 0.0,
        "--mae-weight: need a non-negative number"
    );
    let regions = args.sim.regions;
    let nearest = star_domain::StarParameters::default().nearest_requests as usize;
    let mut config = PolicyConfig::new(
        observation_dim(nearest) as i64,
        regions as i64,
        kind.mixer(),
    );
    // The scenario's network and regions, built once, for whoever needs them up front: TD3
    // (region centroids) and the in-process forecaster (its graph).
    let network = (kind == PolicyKind::Td3 || args.forecast_checkpoint.is_some())
        .then(|| args.sim.spec().network_and_regions())
        .transpose()?;
    if let (PolicyKind::Td3, Some((net, regions))) = (kind, &network) {
        config.region_points = ObservationFrame::new(Arc::clone(net)).region_points(regions);
    }
    let settings = LearnerSettings {
        epsilon_start: args.epsilon_start,
        epsilon_end: args.epsilon_end,
        epsilon_decay_episodes: args
            .epsilon_decay_episodes
            .unwrap_or((args.episodes * 3).div_ceil(5)),
        ..args.learner.settings(args.sim.seed)
    };
    let mut learner =
        PolicyLearner::new(kind, config.clone(), settings.clone()).map_err(anyhow::Error::msg)?;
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
    std::fs::create_dir_all(&args.sim.out)
        .with_context(|| format!("cannot create {}", args.sim.out.display()))?;
    let database_url = args.sim.database_url_or_default();
    let scenario = match (&args.sim.net, args.sim.grid) {
        (Some(net), _) => net
            .file_name()
            .map_or_else(|| "network".into(), |n| n.to_string_lossy().into_owned()),
        (None, Some((a, s))) => format!("grid-{a}x{s}"),
        (None, None) => {
            let grid = star_sumo_bridge::GridSpec::default();
            format!("grid-{}x{}", grid.avenues, grid.streets)
        }
    };
    let mut encoder = match (&args.forecast_checkpoint, &network) {
        (Some(stem), Some((net, regions))) => {
            let tuned = args.tuned_forecast.clone().unwrap_or_else(|| {
                let name = args
                    .checkpoint
                    .file_name()
                    .map_or_else(|| "policy".into(), |n| n.to_string_lossy().into_owned());
                args.checkpoint.with_file_name(format!("{name}-encoder"))
            });
            let joint = joint.then_some((tuned, args.encoder_learning_rate, args.mae_weight));
            Some(crate::joint::Encoder::start(
                net,
                regions,
                stem,
                joint,
                settings.grad_clip,
            )?)
        }
        _ => None,
    };
    let learned = Arc::new(LearnedPolicies::new(regions, nearest));
    let save = |learner: &PolicyLearner,
                episodes: usize,
                metrics: serde_json::Value|
     -> anyhow::Result<String> {
        let version = format!(
            "{kind}-{scenario}-e{episodes}-g{}",
            learner.gradient_steps()
        );
        let meta = PolicyMeta {
            version: version.clone(),
            kind: kind.name().into(),
            scenario: scenario.clone(),
            episodes: episodes as u64,
            gradient_steps: learner.gradient_steps(),
            metrics,
            config: learner.config().clone(),
        };
        learner.save(&meta, &args.checkpoint)?;
        learned.load(&args.checkpoint).map_err(anyhow::Error::msg)?;
        Ok(version)
    };
    save(&learner, 0, serde_json::Value::Null)?;
    // One runtime for every store call: a connection pool stays bound to the runtime it was
    // opened on (each episode's simulation runs on its own).
    let store_runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let store = store_runtime.block_on(Store::connect(&database_url))?;
    let observation_len = config.observation_dim as usize;
    let mut records: Vec<EpisodeRecord> = Vec::new();
    let bar = indicatif::ProgressBar::new(args.episodes as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] episode {pos}/{len}  {msg}",
        )
        .expect("valid template"),
    );
    for episode in 0..args.episodes {
        let epsilon = settings.epsilon(episode);
        learned.set_epsilon(epsilon);
        let mut sim = args.sim.spec();
        sim.seed = args.sim.seed + episode as u64;
        if !args.fleets.is_empty() {
            sim.fleet = args.fleets[episode % args.fleets.len()];
        }
        sim.out = args.sim.out.join(format!("episode-{episode:02}"));
        sim.database_url = Some(database_url.clone());
        if let Some(encoder) = &encoder {
            sim.services.forecast = Some(encoder.url());
        }
        let started = std::time::Instant::now();
        bar.suspend(|| {
            println!(
                "== episode {episode}: ε = {epsilon:.2}, seed {}, fleet {}",
                sim.seed, sim.fleet
            )
        });
        let sim_fleet = sim.fleet;
        let report = bar
            .suspend(|| crate::sim::simulate(sim, None, Some(Arc::clone(&learned))))?;
        let simulate_s = started.elapsed().as_secs_f64();
        let run = star_domain::RunId(report.run.clone());
        let transitions = store_runtime.block_on(store.transitions(&run))?;
        let samples = PolicyLearner::samples(kind, &transitions, settings.gamma, observation_len)
            .map_err(anyhow::Error::msg)?;
        let sample_count = samples.len();
        learner.push(samples);
        let started = std::time::Instant::now();
        let (losses, maes, encoded): (Vec<f64>, Vec<f64>, Option<usize>) =
            match (&mut encoder, &mut learner) {
                (Some(encoder), PolicyLearner::Q(q)) if encoder.is_joint() => {
                    encoder.add_run(&run, store_runtime.block_on(store.region_volumes(&run))?);
                    let steps: Vec<_> = (0..args.gradient_steps)
                        .filter_map(|_| encoder.joint_step(q))
                        .collect();
                    (
                        steps.iter().map(|s| s.rl).collect(),
                        steps.iter().filter_map(|s| s.mae).collect(),
                        Some(steps.iter().map(|s| s.encoded).sum()),
                    )
                }
                (_, learner) => (
                    (0..args.gradient_steps)
                        .filter_map(|_| learner.train_step())
                        .collect(),
                    Vec::new(),
                    None,
                ),
            };
        let encoder_version = encoder
            .as_ref()
            .map(crate::joint::Encoder::publish)
            .transpose()?;
        let learn_s = started.elapsed().as_secs_f64();
        let record = EpisodeRecord {
            episode,
            fleet: sim_fleet,
            epsilon,
            reward: report.steps.iter().map(|s| s.reward).sum(),
            service_rate: report.metrics.service_rate,
            co2_per_passenger_kg: report.metrics.co2_per_passenger_kg,
            samples: sample_count,
            mean_loss: (!losses.is_empty())
                .then(|| losses.iter().sum::<f64>() / losses.len() as f64),
            mean_forecast_mae: (!maes.is_empty())
                .then(|| maes.iter().sum::<f64>() / maes.len() as f64),
            encoded_states: encoded,
            encoder_version,
            simulate_s,
            learn_s,
        };
        let version = save(&learner, episode + 1, serde_json::to_value(&record)?)?;
        bar.inc(1);
        bar.set_message(format!(
            "reward {:.1}  service {}  loss {}  → {version}",
            record.reward,
            record
                .service_rate
                .map_or("-".into(), |v| format!("{v:.3}")),
            record.mean_loss.map_or("-".into(), |v| format!("{v:.4}"))
        ));
        records.push(record);
        write_learning_curve(&args.sim.out, &records)?;
    }
    bar.finish();
    println!(
        "checkpoint: {}  learning curve: {}",
        args.checkpoint.display(),
        args.sim.out.join("learning.svg").display()
    );
    if let Some(encoder) = encoder {
        if encoder.is_joint() {
            println!(
                "tuned encoder: {} (serve it with star forecast --checkpoint)",
                encoder.tuned_stem().display()
            );
        }
        encoder.stop()?;
    }
    Ok(())
}

fn write_learning_curve(out: &std::path::Path, records: &[EpisodeRecord]) -> anyhow::Result<()> {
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
    let series = |f: &dyn Fn(&EpisodeRecord) -> Option<f64>| {
        records
            .iter()
            .map(|r| (r.episode, f(r).unwrap_or(f64::NAN)))
            .collect::<Vec<_>>()
    };
    crate::plot::write_panels_svg(
        &out.join("learning.svg"),
        "learning curve",
        "episode",
        &[
            ("reward (sum over the episode)", series(&|r| Some(r.reward))),
            ("service rate", series(&|r| r.service_rate)),
            (
                "CO2 per passenger (kg)",
                series(&|r| r.co2_per_passenger_kg),
            ),
        ],
    )
}
