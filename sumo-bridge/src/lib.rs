//! The bridge to the SUMO traffic simulator: the simulation harness ([`simulation`]) that runs
//! the closed loop with its services in the loop, in-process on loopback gRPC or remote, and
//! the planner's calibration against SUMO ([`calibration`]).
//!
//! The loop itself (Algorithm 1, behind the `FleetServices` port) and the paper's metrics are
//! `star-closed-loop`; scenarios are built by `star-scenarios`; SUMO is launched and spoken to
//! by `star-traci`. All three are re-exported here at their old paths.

pub mod calibration;
pub mod simulation;
pub use star_closed_loop::{self as closed_loop, metrics};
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
