//! The learning library's errors.
use crate::nets::PolicyConfig;
use std::path::PathBuf;

/// Why a network or learner could not be built, loaded or run.
#[derive(Debug, thiserror::Error)]
pub enum NetError {
    #[error("invalid policy configuration {0:?}")]
    InvalidConfig(Box<PolicyConfig>),
    #[error("td3 needs one centroid per region: {centroids} for K = {regions}")]
    Td3Centroids { centroids: usize, regions: i64 },
    #[error("a linear layer's weights of shape {0:?}")]
    LayerShape(Vec<i64>),
    #[error("{inputs} inputs for {rows} rows of {input_dim}")]
    Inputs {
        inputs: usize,
        rows: usize,
        input_dim: usize,
    },
    #[error("allowed regions: {values} values for {agents} agents × {regions} regions")]
    AllowedRegions {
        values: usize,
        agents: usize,
        regions: usize,
    },
    #[error("{}: its configuration differs from this run's", .0.display())]
    ConfigMismatch(PathBuf),
    #[error(transparent)]
    Checkpoint(#[from] crate::CheckpointError),
    #[error("libtorch: {0}")]
    Torch(#[from] tch::TchError),
    #[error("weights: {0}")]
    Shape(#[from] ndarray::ShapeError),
}

/// Why logged transitions could not be turned into samples.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SampleError {
    #[error(
        "run {run} step {step}: observation of {vehicle} has {features} features, the policy {expected}"
    )]
    ObservationLength {
        run: String,
        step: u64,
        vehicle: String,
        features: usize,
        expected: usize,
    },
    #[error("run {run} step {step}: action for {vehicle} without its observation")]
    ActionWithoutObservation {
        run: String,
        step: u64,
        vehicle: String,
    },
    #[error(
        "run {run} has no per-vehicle rewards (logged before they were recorded); independent learners need them"
    )]
    NoVehicleRewards { run: String },
}
