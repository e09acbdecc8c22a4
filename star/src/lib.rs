//! The `star` command's subcommands as a library: `main.rs` parses the flags and calls one of
//! these; tests link them directly. Serving learned checkpoints is `star_serving`'s, the one
//! seam of the `torch` feature for code every build has; the modules below that are wholly
//! learned (training, serving forecasts) exist only with it.
pub mod collect;
pub mod dashboard;
pub mod dispatcher;
pub mod eval;
#[cfg(feature = "torch")]
pub mod forecast;
pub mod loadtest;
pub mod network;
pub mod policy;
pub mod report;
pub mod scenario;
pub mod sim;
pub mod traces;
#[cfg(feature = "torch")]
pub mod train;
#[cfg(feature = "torch")]
pub mod trainer_policy;
