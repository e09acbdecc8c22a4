//! The bridge to the SUMO traffic simulator.
//!
//! Today: finding the SUMO installation and building the built-in default scenario network.
//! The TraCI client and the decision loop build on these.

pub mod scenario;
pub mod sumo;

pub use scenario::{GridSpec, Scenario, ScenarioError};
pub use sumo::{SumoError, SumoInstall};
