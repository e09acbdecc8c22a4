//! A build without libtorch: the heuristic policies only; asking for a learned one is an
//! error that says how to build it.
use super::{CheckpointServing, ServingError};
use star_domain::PolicyChoice;
use star_policy::Rebalancer;
use star_roadnet::{Regions, RoadNetwork};
use star_sumo_bridge::simulation::PolicyHook;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// No learned policy can exist in this build.
pub type Learned = Option<std::convert::Infallible>;

fn heuristic_only(policy: PolicyChoice) -> Result<(), ServingError> {
    match policy.learned() {
        None => Ok(()),
        Some(_) => Err(ServingError::NeedsTorch {
            flag: format!("--policy {policy}"),
            what: "learned policies",
        }),
    }
}

fn no_checkpoints(checkpoints: &[PathBuf]) -> Result<(), ServingError> {
    match checkpoints.is_empty() {
        true => Ok(()),
        false => Err(ServingError::NeedsTorch {
            flag: "--checkpoint".into(),
            what: "learned policies",
        }),
    }
}

pub fn learned_policies(
    policy: PolicyChoice,
    _checkpoint: Option<&Path>,
    _inputs: &star_closed_loop::SimulationInputs,
    _nearest_requests: usize,
) -> Result<(Learned, Option<String>), ServingError> {
    heuristic_only(policy)?;
    Ok((None, None))
}

pub fn checkpoint_serving(
    policy: PolicyChoice,
    _checkpoint: Option<&Path>,
) -> Result<CheckpointServing, ServingError> {
    heuristic_only(policy)?;
    Ok(CheckpointServing::default())
}

pub fn serve_learned(learned: Learned) -> Option<PolicyHook> {
    learned.map(|never| match never {})
}

pub fn trained_reach_mask(
    checkpoints: &[PathBuf],
) -> Result<Option<star_policy::ReachMask>, ServingError> {
    no_checkpoints(checkpoints)?;
    Ok(None)
}

pub fn shipped_move_guard(
    checkpoints: &[PathBuf],
) -> Result<Option<star_domain::MoveGuardRule>, ServingError> {
    no_checkpoints(checkpoints)?;
    Ok(None)
}

pub fn serve_checkpoints(
    rebalancer: Rebalancer,
    checkpoints: &[PathBuf],
    _net: &Arc<RoadNetwork>,
    _regions: &Arc<Regions>,
    _nearest_requests: usize,
    _reload_poll: std::time::Duration,
) -> Result<Rebalancer, ServingError> {
    no_checkpoints(checkpoints)?;
    Ok(rebalancer)
}

/// Never built: a light build serves no STGCN.
#[derive(Debug)]
pub enum InProcessForecast {}

impl InProcessForecast {
    pub fn url(&self) -> &str {
        match *self {}
    }

    pub fn version(&self) -> &str {
        match *self {}
    }
}

pub fn serve_forecast(
    _stem: &Path,
    _net: &RoadNetwork,
    _regions: &Regions,
) -> Result<InProcessForecast, ServingError> {
    Err(ServingError::NeedsTorch {
        flag: "--forecast-checkpoint".into(),
        what: "the STGCN forecaster",
    })
}
