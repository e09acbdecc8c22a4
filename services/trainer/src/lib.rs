//! The trainer of the architecture: everything that turns logged experience into checkpoints
//! the policy (and forecast) services hot-reload.
//!
//! - [`episodes`]: episode training — simulations through the bridge with the learned policy
//!   exploring (ε-greedy), the learner training between episodes on everything logged so far
//!   (`star train`);
//! - [`joint`]: joint encoder–decoder training, the STGCN tuned by the RL loss plus λ·MAE;
//! - [`follow`]: the follow-trainer over Postgres/SQLite — reads every run a scenario logged,
//!   trains, publishes a versioned checkpoint, and with `follow` keeps polling
//!   (`star trainer policy`);
//! - [`forecast`]: the STGCN trained on logged region volumes and scored against the
//!   baselines on held-out days (`star trainer forecast`);
//! - [`model`]: what both trainers share — the kind, the learner (fresh or resumed) and
//!   checkpoint saving.
pub mod episodes;
pub mod follow;
pub mod forecast;
pub mod joint;
pub mod model;
