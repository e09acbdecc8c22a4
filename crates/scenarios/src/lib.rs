//! Scenarios: what a run drives, before any vehicle moves.
//!
//! The built-in grid ([`scenario`]), generated demand and background ([`demand`]), real demand
//! from OD rates ([`od_demand`]) and trip records ([`trip_records`]) in TLC zones ([`zones`]),
//! person requests ([`requests`]), legal parking places from OpenStreetMap ([`parking`]),
//! street friction ([`friction`]) and the catalogue of named scenarios ([`catalog`]). It
//! depends on the SUMO installation (`star-traci`) only to run SUMO's own tools (netgenerate,
//! duarouter); the closed loop and the harness that drive a scenario are in `star-sumo-bridge`.

pub mod catalog;
pub mod demand;
pub mod friction;
pub mod od_demand;
pub mod parking;
pub mod requests;
pub mod scenario;
pub mod trip_records;
pub mod zones;

pub use requests::{RideRequest, load_person_requests};
pub use scenario::{GridSpec, Scenario, ScenarioError};
