//! What a rebalancing agent sees, defined once for everyone who builds or reads it: the
//! bridge (which logs observations with its transitions), the policy service (which builds
//! them from an operator's raw fleet state) and the learners (which read them).
//!
//! - [`observation`]: o_v from a vehicle and the open requests, normalised by the network's
//!   frame and by [`ObservationParams`] (N, W, k), which travel with each Rebalance call;
//! - [`agent_input`]: o_v followed by the relative forecast (an agent network's input), and
//!   the global state s_t of the mixers;
//! - [`reach`]: the action mask, the regions a vehicle reaches in time (applied by the policy,
//!   logged by the bridge for the learner).
pub mod agent_input;
pub mod observation;
pub mod reach;

pub use reach::{ReachMask, ReachMaskError, ReachMasker};
pub use star_domain::ObservationParams;
