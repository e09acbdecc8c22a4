//! Serving learned checkpoints, for a simulation run and for the policy service: which
//! checkpoint a policy is served from ([`checkpoint_stem`], the shipped models), what its JSON
//! says about serving it ([`CheckpointServing`]: regions, reach mask, move guard, training
//! envelope), and a whole run prepared from them ([`prepare`]).
//!
//! This is the one seam of the `torch` feature for code every build has. With the feature it
//! loads checkpoints through libtorch; without it the same functions exist and refuse a learned
//! policy with an error that says how to get one.
use star_domain::{LearnedPolicy, PolicyChoice};
use std::path::{Path, PathBuf};

#[cfg(feature = "torch")]
#[path = "torch.rs"]
mod imp;

#[cfg(not(feature = "torch"))]
#[path = "light.rs"]
mod imp;

mod prepare;

pub use imp::{
    InProcessForecast, Learned, checkpoint_serving, learned_policies, serve_checkpoints,
    serve_forecast, serve_learned, shipped_move_guard, trained_reach_mask,
};
pub use prepare::{PreparedRun, prepare};

/// Whether this build serves learned policies (star, qmix, dqn, td3, deeppool).
pub const BUILT_WITH_TORCH: bool = cfg!(feature = "torch");

/// Where the shipped STAR checkpoint of the default scenario lives, relative to the
/// repository.
pub const SHIPPED_STAR_CHECKPOINT: &str = "models/star-grid-8x24";

/// Why a checkpoint could not be served. `flag` is the command-line flag that named it, so
/// that the message points at what to change.
#[derive(Debug, thiserror::Error)]
pub enum ServingError {
    #[error("--policy {policy}: give its checkpoint with --policy-checkpoint")]
    NoCheckpoint { policy: PolicyChoice },
    #[error("{flag}: {what} need a build with --features torch (scripts/sim.sh builds it unless STAR_FEATURES is set empty)")]
    NeedsTorch {
        flag: String,
        what: &'static str,
    },
    #[error("{flag} {}: {message}", stem.display())]
    Checkpoint {
        flag: &'static str,
        stem: PathBuf,
        message: String,
    },
    #[error(
        "policy {policy}: its checkpoint was trained in another idle world than --idle {idle}: {reason}; \
         run it with the --idle it was trained in, or pass --allow-idle-mismatch to serve it anyway \
         (the run records it as outside its envelope)"
    )]
    IdleMismatch {
        policy: PolicyChoice,
        idle: star_domain::IdleMode,
        reason: String,
    },
    /// Building or starting what serves it (the simulation, a loopback server).
    #[error(transparent)]
    Setup(#[from] anyhow::Error),
}

/// What a learned policy's checkpoint says about serving it (all None for a heuristic).
#[derive(Debug, Default)]
pub struct CheckpointServing {
    /// The network and regions it was trained on (None: not recorded).
    pub regions: Option<star_sumo_bridge::simulation::CheckpointRegions>,
    /// The reach mask it was trained under.
    pub reach_mask: Option<star_policy::ReachMask>,
    /// The move guard it ships with (`PolicyMeta::move_guard`).
    pub move_guard: Option<star_domain::MoveGuardRule>,
    /// Whether a learned checkpoint is served at all (and so the run checked against its
    /// envelope).
    pub learned: bool,
    /// The conditions it was trained and validated in (None: not recorded).
    pub envelope: Option<star_domain::TrainingEnvelope>,
}

/// The checkpoint a learned `policy` is served from: `checkpoint`, or the shipped STAR one
/// (None for a heuristic policy).
pub fn checkpoint_stem(
    policy: PolicyChoice,
    checkpoint: Option<&Path>,
) -> Result<Option<PathBuf>, ServingError> {
    let Some(kind) = policy.learned() else {
        return Ok(None);
    };
    Ok(Some(match (checkpoint, kind) {
        (Some(stem), _) => stem.to_owned(),
        (None, LearnedPolicy::Star) => shipped_star_checkpoint(),
        (None, _) => return Err(ServingError::NoCheckpoint { policy }),
    }))
}

/// The checkpoint `--policy star` is served from on the named `scenario` without
/// `--policy-checkpoint`: the scenario's own shipped `models/star-SCENARIO` where there is one
/// (and `STAR_POLICY_CHECKPOINT` does not say otherwise); None leaves the default of
/// [`checkpoint_stem`] (the default scenario's checkpoint).
pub fn shipped_star_for_scenario(policy: PolicyChoice, scenario: Option<&str>) -> Option<PathBuf> {
    if policy != PolicyChoice::Learned(LearnedPolicy::Star)
        || std::env::var_os("STAR_POLICY_CHECKPOINT").is_some()
    {
        return None;
    }
    shipped_model(&format!("star-{}", scenario?))
}

/// The shipped STAR checkpoint: `STAR_POLICY_CHECKPOINT`, else [`shipped_model`]'s.
fn shipped_star_checkpoint() -> PathBuf {
    if let Some(stem) = std::env::var_os("STAR_POLICY_CHECKPOINT") {
        return PathBuf::from(stem);
    }
    let name = Path::new(SHIPPED_STAR_CHECKPOINT)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    shipped_model(&name).unwrap_or_else(|| PathBuf::from(SHIPPED_STAR_CHECKPOINT))
}

/// The stem of the shipped model `models/NAME` (NAME.json + NAME.safetensors): in the
/// working directory, else in the repository of the running binary (`target/PROFILE/star`
/// of a checkout, so that `scripts/sim.sh` finds it from any directory). None if neither
/// has it.
pub fn shipped_model(name: &str) -> Option<PathBuf> {
    let relative = Path::new("models").join(name);
    if star_runtime::stem_file(&relative, "json").exists() {
        return Some(relative);
    }
    let exe = std::env::current_exe().ok()?;
    exe.ancestors()
        .skip(1)
        .map(|dir| dir.join(&relative))
        .find(|stem| star_runtime::stem_file(stem, "json").exists())
}

/// Where a run's learned policy gets ĥ_t from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ForecastChoice {
    /// No forecaster: ĥ_t is the observed h_t (or `--forecast-addr`'s service).
    Observed,
    /// This STGCN checkpoint, served in-process.
    Checkpoint(PathBuf),
    /// The shipped `models/stgcn-SCENARIO` of the run's scenario where the build can serve
    /// it and the policy is learned, else [`Self::Observed`].
    ShippedForScenario,
}

impl ForecastChoice {
    /// `--forecast-checkpoint`: a stem, `none`, or absent (the shipped one).
    pub fn from_flag(flag: Option<&Path>) -> Self {
        match flag {
            None => Self::ShippedForScenario,
            Some(p) if p == Path::new("none") => Self::Observed,
            Some(p) => Self::Checkpoint(p.to_owned()),
        }
    }

    /// The checkpoint to serve for a run of `policy` on `scenario` (None: no forecaster).
    pub fn checkpoint(&self, policy: PolicyChoice, scenario: &str) -> Option<PathBuf> {
        match self {
            Self::Observed => None,
            Self::Checkpoint(stem) => Some(stem.clone()),
            Self::ShippedForScenario => (BUILT_WITH_TORCH && policy.learned().is_some())
                .then(|| shipped_model(&format!("stgcn-{scenario}")))
                .flatten(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(name: &str) -> PolicyChoice {
        PolicyChoice::parse(name).unwrap()
    }

    #[test]
    fn star_defaults_to_the_shipped_checkpoint_and_other_learned_policies_need_one() {
        let stem = checkpoint_stem(p("star"), None).unwrap().unwrap();
        assert!(
            stem.ends_with(SHIPPED_STAR_CHECKPOINT),
            "{}",
            stem.display()
        );
        let err = checkpoint_stem(p("qmix"), None).unwrap_err().to_string();
        assert!(err.contains("--policy-checkpoint"), "{err}");
        assert_eq!(checkpoint_stem(p("ha"), None).unwrap(), None);
        let given = Path::new("x/my-star");
        assert_eq!(
            checkpoint_stem(p("star"), Some(given)).unwrap().as_deref(),
            Some(given)
        );
    }

    #[test]
    fn star_on_a_named_scenario_with_its_own_shipped_checkpoint_is_served_from_it() {
        let stem = shipped_star_for_scenario(p("star"), Some("lower-manhattan-weekday")).unwrap();
        assert!(
            stem.ends_with("models/star-lower-manhattan-weekday"),
            "{}",
            stem.display()
        );
        assert_eq!(
            shipped_star_for_scenario(p("star"), Some("no-such-scenario")),
            None
        );
        assert_eq!(shipped_star_for_scenario(p("star"), None), None);
        assert_eq!(
            shipped_star_for_scenario(p("qmix"), Some("lower-manhattan-weekday")),
            None
        );
    }

    #[test]
    fn the_shipped_forecast_goes_to_learned_policies_of_scenarios_that_have_one() {
        let shipped = ForecastChoice::from_flag(None);
        assert_eq!(shipped.checkpoint(p("ha"), "grid-8x24"), None);
        assert_eq!(
            shipped.checkpoint(p("star"), "a-scenario-with-no-stgcn"),
            None
        );
        let grid = shipped.checkpoint(p("star"), "grid-8x24");
        assert_eq!(grid.is_some(), BUILT_WITH_TORCH, "{grid:?}");
        assert_eq!(
            ForecastChoice::from_flag(Some(Path::new("none"))).checkpoint(p("star"), "grid-8x24"),
            None
        );
        assert_eq!(
            ForecastChoice::from_flag(Some(Path::new("mine"))).checkpoint(p("ha"), "x"),
            Some(PathBuf::from("mine"))
        );
    }

    /// A failure to build what serves the policy reads as the failure itself, once, however
    /// the caller prints its chain (`star` prints `{:#}`).
    #[test]
    fn a_setup_error_reads_once() {
        let inner = anyhow::anyhow!("address in use").context("forecaster");
        let e = anyhow::Error::from(ServingError::from(inner));
        assert_eq!(format!("{e:#}"), "forecaster: address in use");
    }

    /// A light build refuses a learned policy with the flag to change and how to get one,
    /// and serves heuristics unchanged.
    #[cfg(not(feature = "torch"))]
    #[test]
    fn a_light_build_refuses_learned_policies_and_says_how_to_build_them() {
        let err = checkpoint_serving(p("star"), None).unwrap_err().to_string();
        assert!(
            err.contains("--policy star") && err.contains("--features torch"),
            "{err}"
        );
        assert!(!checkpoint_serving(p("ha"), None).unwrap().learned);
        let err = trained_reach_mask(&[PathBuf::from("x")])
            .unwrap_err()
            .to_string();
        assert!(err.contains("--checkpoint"), "{err}");
    }

    /// `star policy` without `--move-guard` serves the rule the first checkpoint that ships
    /// one ships with: the shipped Lower Manhattan STAR's `demand`, the grid's none.
    #[cfg(feature = "torch")]
    #[test]
    fn the_policy_service_takes_the_move_guard_a_checkpoint_ships_with() {
        let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
        let grid = models.join("star-grid-8x24");
        let manhattan = models.join("star-lower-manhattan-weekday");
        assert_eq!(
            shipped_move_guard(&[grid.clone(), manhattan]).unwrap(),
            Some(star_domain::MoveGuardRule::Demand)
        );
        assert_eq!(shipped_move_guard(&[grid]).unwrap(), None);
        let missing = shipped_move_guard(&[models.join("no-such-checkpoint")])
            .unwrap_err()
            .to_string();
        assert!(
            missing.contains("--checkpoint") && missing.contains("no-such-checkpoint"),
            "{missing}"
        );
    }
}
