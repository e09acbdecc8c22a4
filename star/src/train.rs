//! `star train`: flags → [`star_trainer::episodes::EpisodeTraining`] (simulation episodes
//! through the bridge, the learner training between them; see that module), each episode
//! run by `star sim`'s [`crate::sim::simulate`], and OUT/learning.svg plotted after each.
//! Outputs: the checkpoint (NAME.safetensors + NAME.json), OUT/learning.csv and
//! OUT/learning.svg (reward, service rate and CO2 per passenger per episode).
use crate::sim::SimArgs;
use star_marl::LearnerSettings;
use star_trainer::episodes::{EncoderTraining, EpisodeRecord, EpisodeTraining};
use std::path::PathBuf;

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
    /// Windows the episodes cycle through, BEGIN-END each (seconds as --begin/--end, or HH:MM
    /// of the scenario day), e.g. `02:00-02:30,08:00-08:30,12:00-12:30,18:00-18:30`: a
    /// curriculum over times of day (default: --begin/--end for all). With --fleets, the
    /// episodes cycle through every (fleet, window) pair, and the validation runs through the
    /// same pairs (give at least fleets × windows --validation-seeds to validate each).
    #[arg(long, value_delimiter = ',', value_parser = parse_window)]
    pub windows: Vec<(f64, f64)>,
    /// Continue from this checkpoint's weights instead of fresh ones.
    #[arg(long)]
    pub resume: Option<PathBuf>,
    /// Validate every N episodes (and after the last): the current policy, greedy, on
    /// `--validation-seeds` runs of the validation split (named scenarios; elsewhere seeds
    /// from 2^32, which no episode uses); the best mean reward is kept as CHECKPOINT-best and
    /// the curve written to OUT/validation.csv. 0: no validation (the last checkpoint).
    #[arg(long, default_value_t = 0)]
    pub validate_every: usize,
    /// Runs per validation (with --validate-every).
    #[arg(long, default_value_t = 3)]
    pub validation_seeds: usize,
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
    /// with `star forecast --checkpoint` beside the policy. With --validate-every, the encoder
    /// of the best validated policy (CHECKPOINT-best) is kept as TUNED-best.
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
    /// Decision steps a sample's return sums before it bootstraps (n-step returns; 1: from
    /// the next decision step).
    #[arg(long, default_value_t = LearnerSettings::default().n_step,
          value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=1000))]
    pub n_step: usize,
    /// What every reward is multiplied by before the learner sees it (keeps Q-values near unit
    /// size: the team reward sums to about −100 per 90 s step at fleet 100).
    #[arg(long, default_value_t = LearnerSettings::default().reward_scale,
          value_parser = positive_number)]
    pub reward_scale: f64,
    #[arg(long, default_value_t = LearnerSettings::default().learning_rate)]
    pub learning_rate: f64,
}

impl LearnerArgs {
    /// Settings with these values and the defaults for the rest.
    pub fn settings(&self, seed: u64) -> LearnerSettings {
        LearnerSettings {
            gamma: self.gamma,
            n_step: self.n_step,
            reward_scale: self.reward_scale,
            learning_rate: self.learning_rate,
            batch_size: self.batch_size,
            replay_capacity: self.replay_capacity,
            seed,
            ..LearnerSettings::default()
        }
    }
}

pub fn run(args: TrainArgs) -> anyhow::Result<()> {
    let kind = star_trainer::model::parse_kind(args.sim.policy.name())?;
    let joint = args.encoder == "joint";
    anyhow::ensure!(
        !joint || args.forecast_checkpoint.is_some(),
        "--encoder joint: give the STGCN to tune with --forecast-checkpoint"
    );
    anyhow::ensure!(
        args.mae_weight.is_finite() && args.mae_weight >= 0.0,
        "--mae-weight: need a non-negative number"
    );
    let encoder = args.forecast_checkpoint.as_ref().map(|stem| {
        let tuned = args.tuned_forecast.clone().unwrap_or_else(|| {
            let name = args
                .checkpoint
                .file_name()
                .map_or_else(|| "policy".into(), |n| n.to_string_lossy().into_owned());
            args.checkpoint.with_file_name(format!("{name}-encoder"))
        });
        EncoderTraining {
            checkpoint: stem.clone(),
            joint: joint.then_some((tuned, args.encoder_learning_rate, args.mae_weight)),
        }
    });
    let job = EpisodeTraining {
        kind,
        episodes: args.episodes,
        gradient_steps: args.gradient_steps,
        checkpoint: args.checkpoint.clone(),
        fleets: args.fleets.clone(),
        windows: args.windows.clone(),
        resume: args.resume.clone(),
        settings: LearnerSettings {
            epsilon_start: args.epsilon_start,
            epsilon_end: args.epsilon_end,
            epsilon_decay_episodes: args
                .epsilon_decay_episodes
                .unwrap_or((args.episodes * 3).div_ceil(5)),
            ..args.learner.settings(args.sim.seed)
        },
        encoder,
        validation: (args.validate_every > 0).then_some(star_trainer::episodes::Validation {
            every: args.validate_every,
            seeds: args.validation_seeds,
        }),
        simulation: args.sim.spec(),
    };
    let out = job.simulation.out.clone();
    star_trainer::episodes::train(
        &job,
        |spec, learned| crate::sim::simulate(spec, None, Some(learned)),
        |records| write_learning_curve(&out, records),
    )?;
    println!(
        "checkpoint: {}  learning curve: {}",
        args.checkpoint.display(),
        out.join("learning.svg").display()
    );
    Ok(())
}

/// OUT/learning.svg: reward, service rate and CO2 per passenger per episode.
fn write_learning_curve(out: &std::path::Path, records: &[EpisodeRecord]) -> anyhow::Result<()> {
    let series = |f: &dyn Fn(&EpisodeRecord) -> Option<f64>| {
        records
            .iter()
            .map(|r| (r.episode, f(r).unwrap_or(f64::NAN)))
            .collect::<Vec<_>>()
    };
    star_eval::plot::write_panels_svg(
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

/// One `--windows` entry: BEGIN-END, each seconds or HH:MM[:SS].
fn parse_window(text: &str) -> Result<(f64, f64), String> {
    let time = |t: &str| -> Result<f64, String> {
        let parts: Vec<&str> = t.trim().split(':').collect();
        let numbers: Vec<f64> = parts
            .iter()
            .map(|p| {
                p.parse::<f64>()
                    .map_err(|_| format!("'{t}' is not seconds or HH:MM"))
            })
            .collect::<Result<_, _>>()?;
        match numbers.as_slice() {
            [s] => Ok(*s),
            [h, m] => Ok(h * 3600.0 + m * 60.0),
            [h, m, s] => Ok(h * 3600.0 + m * 60.0 + s),
            _ => Err(format!("'{t}' is not seconds or HH:MM")),
        }
    };
    let (begin, end) = text
        .split_once('-')
        .ok_or_else(|| format!("'{text}': need BEGIN-END"))?;
    let (begin, end) = (time(begin)?, time(end)?);
    if !(begin.is_finite() && end.is_finite() && begin >= 0.0 && begin < end) {
        return Err(format!("'{text}': need 0 <= BEGIN < END"));
    }
    Ok((begin, end))
}

/// A flag's value that must be a positive, finite number.
fn positive_number(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        Ok(v) => Err(format!("need a positive number, got {v}")),
        Err(e) => Err(e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::parse_window;

    #[test]
    fn windows_are_seconds_or_clock_times_and_bad_ones_are_named() {
        assert_eq!(parse_window("28800-30600"), Ok((28_800.0, 30_600.0)));
        assert_eq!(parse_window("08:00-08:30"), Ok((28_800.0, 30_600.0)));
        assert_eq!(parse_window("17:00:30-20:00"), Ok((61_230.0, 72_000.0)));
        // A multi-day requests file: seconds past the first day.
        assert_eq!(parse_window("925200-936000"), Ok((925_200.0, 936_000.0)));
        assert!(
            parse_window("08:00")
                .unwrap_err()
                .contains("need BEGIN-END")
        );
        assert!(
            parse_window("09:00-08:00")
                .unwrap_err()
                .contains("BEGIN < END")
        );
        assert!(
            parse_window("8h-9h")
                .unwrap_err()
                .contains("'8h' is not seconds or HH:MM")
        );
    }
}
