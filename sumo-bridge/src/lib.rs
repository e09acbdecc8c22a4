//! The bridge to the SUMO traffic simulator.
//!
//! The closed decision loop (Algorithm 1) with the paper's metrics, and the simulation
//! harness that runs it with the services in the loop ([`simulation`]). Scenarios are built by
//! `star-scenarios`, SUMO is launched and spoken to by `star-traci`; both are re-exported here
//! at their old paths.

pub mod calibration;
pub mod closed_loop;
pub mod metrics;
pub mod simulation;
// The TraCI client and the SUMO install live in `star-traci`, the scenarios in
// `star-scenarios`; kept at their old paths.
pub use star_scenarios::{
    catalog, demand, friction, od_demand, parking, requests, scenario, trip_records, zones,
};
pub use star_traci as traci;
pub use star_traci::sumo;
pub mod tripinfo;

pub use requests::{RideRequest, load_person_requests};
pub use scenario::{GridSpec, Scenario, ScenarioError};
pub use simulation::{FleetStart, ScenarioManifest, ScenarioSource, Simulation, SimulationSpec};
pub use sumo::{SumoError, SumoInstall};
pub use traci::{Reservation, SubscriptionResult, TraciClient, TraciError, Value};
