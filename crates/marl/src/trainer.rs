//! One learner interface over the kinds: Q-learners (STAR, QMIX, DQN on team samples;
//! DeepPool on per-vehicle samples) and TD3, so `star train` drives them the same way.
use crate::checkpoint::{self, CheckpointError, PolicyCheckpoint, PolicyMeta};
use crate::error::{NetError, SampleError};
use crate::kind::PolicyKind;
use crate::learner::{
    Learner, LearnerSettings, Returns, Sample, independent_samples_from_run, samples_from_run,
};
use crate::nets::PolicyConfig;
use crate::td3::Td3Learner;
use star_domain as d;
use std::path::Path;

#[derive(Debug)]
pub enum PolicyLearner {
    Q(Learner),
    Td3(Td3Learner),
}

impl PolicyLearner {
    /// A fresh learner of `kind`; `config.mixer` is set from the kind, and TD3 needs
    /// `config.region_points`.
    pub fn new(
        kind: PolicyKind,
        config: PolicyConfig,
        settings: LearnerSettings,
    ) -> Result<Self, NetError> {
        let config = PolicyConfig {
            mixer: kind.mixer(),
            ..config
        };
        match kind {
            PolicyKind::Td3 => Td3Learner::new(config, settings).map(Self::Td3),
            _ => Learner::new(config, settings).map(Self::Q),
        }
    }

    /// The samples `kind` learns from in one run's transitions.
    pub fn samples(
        kind: PolicyKind,
        transitions: &[d::Transition],
        returns: Returns,
        observation_dim: usize,
    ) -> Result<Vec<Sample>, SampleError> {
        if kind.independent() {
            independent_samples_from_run(transitions, returns, observation_dim)
        } else {
            samples_from_run(transitions, returns, observation_dim)
        }
    }

    pub fn config(&self) -> &PolicyConfig {
        match self {
            Self::Q(l) => &l.nets.config,
            Self::Td3(l) => &l.actor.config,
        }
    }

    pub fn push(&mut self, samples: Vec<Sample>) {
        match self {
            Self::Q(l) => l.push(samples),
            Self::Td3(l) => l.push(samples),
        }
    }

    pub fn train_step(&mut self) -> Option<f64> {
        match self {
            Self::Q(l) => l.train_step(),
            Self::Td3(l) => l.train_step(),
        }
    }

    pub fn gradient_steps(&self) -> u64 {
        match self {
            Self::Q(l) => l.gradient_steps,
            Self::Td3(l) => l.gradient_steps,
        }
    }

    /// Continues from a checkpoint of the same configuration.
    pub fn resume(&mut self, checkpoint: &PolicyCheckpoint, stem: &Path) -> Result<(), NetError> {
        if &checkpoint.meta.config != self.config() {
            return Err(NetError::ConfigMismatch(stem.to_owned()));
        }
        match self {
            Self::Q(l) => l.load_weights(&checkpoint.vs),
            Self::Td3(l) => {
                let critics = checkpoint.load_critics(stem)?;
                l.load_weights(&checkpoint.vs, &critics)
            }
        }
    }

    pub fn save(&self, meta: &PolicyMeta, stem: &Path) -> Result<(), CheckpointError> {
        match self {
            Self::Q(l) => checkpoint::save(&l.vs, meta, stem),
            Self::Td3(l) => {
                checkpoint::save_critics(&l.critic_vs, stem)?;
                checkpoint::save(&l.actor_vs, meta, stem)
            }
        }
    }
}
