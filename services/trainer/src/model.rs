//! What both trainers share: parsing the learned kind, building its learner (fresh or resumed
//! from a checkpoint of the same kind) and saving a versioned checkpoint.
use star_features::observation::observation_dim;
use star_marl::{
    LearnerSettings, PolicyCheckpoint, PolicyConfig, PolicyKind, PolicyLearner, PolicyMeta,
    ServesOn, TrainedWith,
};
use std::path::Path;

/// The learned kind named `name` (`--policy`).
pub fn parse_kind(name: &str) -> anyhow::Result<PolicyKind> {
    PolicyKind::parse(name)
        .ok_or_else(|| anyhow::anyhow!("--policy {name}: learns star, qmix, dqn, td3 or deeppool"))
}

/// The network shape of `kind` over `regions`, for observations of `nearest_requests` (k)
/// request slots (TD3 also needs the regions' points, which map its actor's target to the
/// nearest region).
pub fn policy_config(
    kind: PolicyKind,
    regions: usize,
    nearest_requests: usize,
    region_points: Option<Vec<[f32; 2]>>,
) -> PolicyConfig {
    let mut config = PolicyConfig::new(
        observation_dim(nearest_requests) as i64,
        regions as i64,
        kind.mixer(),
    );
    if let Some(points) = region_points {
        config.region_points = points;
    }
    config
}

/// A learner of `kind`, with fresh weights or those of `resume` (which must be of `kind`).
pub fn learner(
    kind: PolicyKind,
    config: PolicyConfig,
    settings: LearnerSettings,
    resume: Option<&Path>,
) -> anyhow::Result<PolicyLearner> {
    let mut learner = PolicyLearner::new(kind, config, settings).map_err(anyhow::Error::msg)?;
    if let Some(stem) = resume {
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
    Ok(learner)
}

/// Writes `learner` to `stem` (NAME.safetensors, then NAME.json by rename, which is what a
/// running service watches) as version `version` of `scenario`, after `episodes` episodes or
/// runs; `metrics` go into the JSON, and `serves_on` the network and regions it was trained
/// on (None when the trainer does not know them), `trained_with` how, and `envelope` the
/// conditions of the runs it learned and was validated on (None: not known).
/// [`TrainedWith`] of this process: `reward` ([`star_domain::StarParameters::reward_name`]),
/// its command line (arguments with spaces quoted) and the trainer's version.
pub fn trained_with(reward: String) -> TrainedWith {
    let command = std::env::args()
        .map(|a| {
            if a.contains(char::is_whitespace) {
                format!("'{a}'")
            } else {
                a
            }
        })
        .collect::<Vec<_>>()
        .join(" ");
    TrainedWith {
        reward,
        command,
        software: format!("star-trainer {}", env!("CARGO_PKG_VERSION")),
        reach_mask_s: None,
        reach_mask_stays: false,
    }
}

#[allow(clippy::too_many_arguments)]
pub fn save_checkpoint(
    learner: &PolicyLearner,
    kind: PolicyKind,
    version: &str,
    scenario: &str,
    episodes: usize,
    metrics: serde_json::Value,
    serves_on: Option<ServesOn>,
    trained_with: TrainedWith,
    envelope: Option<star_domain::TrainingEnvelope>,
    stem: &Path,
) -> anyhow::Result<()> {
    let meta = PolicyMeta {
        version: version.to_owned(),
        kind: kind.name().into(),
        scenario: scenario.to_owned(),
        episodes: episodes as u64,
        gradient_steps: learner.gradient_steps(),
        metrics,
        config: learner.config().clone(),
        serves_on,
        trained_with: Some(trained_with),
        envelope,
        move_guard: None,
    };
    learner.save(&meta, stem)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_parse_and_unknown_ones_name_the_flag() {
        assert_eq!(parse_kind("qmix").unwrap(), PolicyKind::Qmix);
        let e = format!("{:#}", parse_kind("ha").unwrap_err());
        assert!(e.contains("--policy ha"), "{e}");
    }

    #[test]
    fn a_checkpoint_of_another_kind_is_refused_on_resume() {
        let dir = tempfile::tempdir().unwrap();
        let stem = dir.path().join("dqn");
        let config = policy_config(PolicyKind::Dqn, 4, 3, None);
        let dqn = learner(
            PolicyKind::Dqn,
            config.clone(),
            LearnerSettings::default(),
            None,
        )
        .unwrap();
        save_checkpoint(
            &dqn,
            PolicyKind::Dqn,
            "dqn-test",
            "toy",
            0,
            serde_json::Value::Null,
            None,
            trained_with("paper".into()),
            None,
            &stem,
        )
        .unwrap();
        let resumed = learner(
            PolicyKind::Dqn,
            config,
            LearnerSettings::default(),
            Some(&stem),
        )
        .unwrap();
        assert_eq!(resumed.gradient_steps(), 0);
        let star = policy_config(PolicyKind::Star, 4, 3, None);
        let e = learner(
            PolicyKind::Star,
            star,
            LearnerSettings::default(),
            Some(&stem),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("a 'dqn' checkpoint, not 'star'"), "{e}");
    }
}
