//! The dispatcher: every decision step, assigns open requests to vehicles and orders each
//! vehicle's stops, maximising passengers served and then minimising expected CO2, under hard
//! capacity, waiting-time and detour limits (paper Eq. 1–8).

pub mod model;
pub mod resolve;
pub mod schedule;
pub mod solve;

pub use solve::{CancelOnDrop, Cutoff, Solution, SolverConfig, solve};
pub mod service;

pub use service::{DispatchError, Dispatcher, DispatcherService, SERVICE_NAME};
