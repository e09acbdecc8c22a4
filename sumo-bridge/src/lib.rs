//! The bridge to the SUMO traffic simulator.
//!
//! Today: finding the SUMO installation, building the built-in default scenario network, and
//! a TraCI client; the decision loop builds on these.

pub mod demand;
pub mod requests;
pub mod scenario;
pub mod sumo;
pub mod traci;

pub use requests::{RideRequest, load_person_requests};
pub use scenario::{GridSpec, Scenario, ScenarioError};
pub use sumo::{SumoError, SumoInstall};
pub use traci::{Reservation, SubscriptionResult, TraciClient, TraciError, Value};
