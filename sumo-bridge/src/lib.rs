//! The bridge to the SUMO traffic simulator.
//!
//! Finding the SUMO installation, building scenarios, a TraCI client, the closed decision
//! loop (Algorithm 1) with the paper's metrics, and the simulation harness that runs it with
//! the services in the loop ([`simulation`]).

pub mod calibration;
pub mod catalog;
pub mod closed_loop;
pub mod demand;
pub mod friction;
pub mod metrics;
pub mod od_demand;
pub mod parking;
pub mod requests;
pub mod scenario;
pub mod simulation;
// The TraCI client and the SUMO install live in `star-traci`; kept at their old paths.
pub use star_traci as traci;
pub use star_traci::sumo;
pub mod trip_records;
pub mod tripinfo;
pub mod zones;

pub use requests::{RideRequest, load_person_requests};
pub use scenario::{GridSpec, Scenario, ScenarioError};
pub use simulation::{FleetStart, ScenarioManifest, ScenarioSource, Simulation, SimulationSpec};
pub use sumo::{SumoError, SumoInstall};
pub use traci::{Reservation, SubscriptionResult, TraciClient, TraciError, Value};
