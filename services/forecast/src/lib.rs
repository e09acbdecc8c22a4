//! The STAR encoder: forecasting next-step traffic volume per region.
//!
//! - [`graph`]: the region graph (Gaussian kernel over centroid distances, kept between
//!   road-connected regions) and the Chebyshev basis of its scaled Laplacian;
//! - [`model`]: the STGCN in tch, with its normalisation in the var store;
//! - [`baselines`]: last value, historical average, linear autoregression.
//!
//! - [`service`]: the `Forecast` gRPC service (rolling windows per run, the model or the
//!   stated fallback, checkpoint loading).
//!
//! The dataset builder, `star forecast collect` and the trainer build on these (issue #5).
pub mod baselines;
pub mod dataset;
pub mod graph;
pub mod model;
pub mod service;
pub mod train;

pub use graph::{GraphError, Matrix, chebyshev_basis, region_weights, scaled_laplacian};
pub use model::{Stgcn, StgcnConfig};
pub use service::{CheckpointMeta, ForecastService, Forecaster, SERVICE_NAME, save_checkpoint};
