//! The STAR decoder (issue #6): decentralised agents that share one Q-network, and the
//! mixers that combine their values during centralised training.
//!
//! - [`features`]: an agent's input (its observation o_v and the forecast ĥ_t) and the global
//!   state s_t the mixers condition on;
//! - [`nets`]: the agent network Q_v(o_v, ·) over the K regions (parameters shared across
//!   vehicles, so one model serves any fleet size), the STAR attention mixer, the QMIX
//!   hypernetwork mixer, and the uniform "no mixer" ablation (DQN);
//! - [`learner`]: samples of decision steps built from logged transitions, a bounded replay,
//!   the double-DQN loss with a target network, ε-greedy exploration;
//! - [`checkpoint`]: versioned safetensors + JSON checkpoints.
pub mod checkpoint;
pub mod features;
pub mod learner;
pub mod nets;

pub use checkpoint::{CheckpointError, PolicyCheckpoint, PolicyMeta};
pub use learner::{Learner, LearnerSettings, Sample};
pub use nets::{MixerKind, PolicyConfig, PolicyNets};
