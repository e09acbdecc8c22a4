//! The STAR decoder (issue #6): decentralised agents that share one network, the mixers that
//! combine their values during centralised training, and the baselines trained the same way.
//!
//! - [`kind`]: the learned policies by name (star, qmix, dqn, deeppool, td3);
//! - an agent's input (its observation o_v and the forecast ĥ_t) and the global state s_t the
//!   mixers condition on come from [`star_features::agent_input`];
//! - [`nets`]: the agent network Q_v(o_v, ·) over the K regions (parameters shared across
//!   vehicles, so one model serves any fleet size), the STAR attention mixer, the QMIX
//!   hypernetwork mixer, and the uniform "no mixer" ablation (DQN);
//! - [`learner`]: samples of decision steps built from logged transitions (team samples, or
//!   DeepPool's per-vehicle ones), a bounded replay, the double-DQN loss with a target
//!   network, ε-greedy exploration;
//! - [`td3`]: the TD3 ablation (actor → target point → nearest region, twin critics);
//! - [`trainer`]: one learner interface over all kinds;
//! - [`checkpoint`]: versioned safetensors + JSON checkpoints.
mod acting;
pub mod checkpoint;
pub mod error;
pub mod kind;
pub mod learner;
pub mod nets;
mod samples;
pub mod td3;
pub mod trainer;

pub use checkpoint::{
    AgentNets, CheckpointError, PolicyCheckpoint, PolicyMeta, ServesOn, TrainedWith,
};
pub use error::{NetError, SampleError};
pub use kind::PolicyKind;
pub use learner::{Learner, LearnerSettings, Returns, Sample};
pub use nets::{MixerKind, PolicyConfig, PolicyNets};
pub use trainer::PolicyLearner;
