//! The STAR encoder: forecasting next-step traffic volume per region.
//!
//! - [`graph`]: the region graph (Gaussian kernel over centroid distances, kept between
//!   road-connected regions) and the Chebyshev basis of its scaled Laplacian;
//! - [`model`]: the STGCN in tch, with its normalisation in the var store;
//! - [`baselines`]: last value, historical average, linear autoregression.
//!
//! - [`dataset`]: days of logged volumes, sliding windows, the split by day, error measures;
//! - [`train`]: training with early stopping, and online fine-tuning ([`train::FineTuner`]);
//! - [`service`]: the `Forecast` gRPC service (rolling windows per run, one model thread that
//!   batches concurrent requests, the stated fallback, checkpoint loading);
//! - [`feed`]: following region volumes on the event bus, and hot-reloading checkpoints.
pub mod baselines;
pub mod dataset;
pub mod feed;
pub mod graph;
pub mod model;
pub mod service;
pub mod train;

pub use graph::{GraphError, Matrix, chebyshev_basis, region_weights, scaled_laplacian};
pub use model::{ModelError, Stgcn, StgcnConfig};
pub use service::{
    CheckpointError, CheckpointMeta, ForecastError, ForecastService, Forecaster, SERVICE_NAME,
    load_model, read_meta, save_checkpoint,
};
