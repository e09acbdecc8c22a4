//! The operator's dashboard: a run's fleet on its own road network in a browser, live or
//! replayed, and two runs side by side. [`frames`] turns a run's events into what the page
//! draws; [`server`] serves the page (assets compiled in), the runs as JSON and each run's
//! live feed as server-sent events. `star dashboard` and `star sim --dashboard` drive it.
pub mod frames;
pub mod server;

pub use frames::{Frame, FrameBuilder, NetworkView, VehicleStatus};
pub use server::{Dashboard, DashboardError, RunView, follow, router, serve};
