//! A build without libtorch: the heuristic policies only; asking for a learned one is an
//! error that says how to build it.
use super::CheckpointServing;
use star_domain::PolicyChoice;
use star_policy::Rebalancer;
use star_roadnet::{Regions, RoadNetwork};
use star_sumo_bridge::simulation::PolicyHook;
use std::path::{Path, PathBuf};
use std::sync::Arc;

const NEEDS_TORCH: &str = "learned policies need a build with --features torch (scripts/sim.sh builds it unless STAR_FEATURES is set empty)";

/// No learned policy can exist in this build.
pub type Learned = Option<std::convert::Infallible>;

pub fn learned_policies(
    policy: PolicyChoice,
    _checkpoint: Option<&Path>,
    _inputs: &star_sumo_bridge::closed_loop::SimulationInputs,
    _nearest_requests: usize,
) -> anyhow::Result<Learned> {
    anyhow::ensure!(policy.learned().is_none(), "--policy {policy}: {NEEDS_TORCH}");
    Ok(None)
}

pub fn checkpoint_serving(
    policy: PolicyChoice,
    _checkpoint: Option<&Path>,
) -> anyhow::Result<CheckpointServing> {
    anyhow::ensure!(policy.learned().is_none(), "--policy {policy}: {NEEDS_TORCH}");
    Ok(CheckpointServing::default())
}

pub fn serve_learned(learned: Learned) -> Option<PolicyHook> {
    learned.map(|never| match never {})
}

pub fn trained_reach_mask(
    checkpoints: &[PathBuf],
) -> anyhow::Result<Option<star_policy::ReachMask>> {
    anyhow::ensure!(checkpoints.is_empty(), "--checkpoint: {NEEDS_TORCH}");
    Ok(None)
}

pub fn shipped_move_guard(
    checkpoints: &[PathBuf],
) -> anyhow::Result<Option<star_domain::MoveGuardRule>> {
    anyhow::ensure!(checkpoints.is_empty(), "--checkpoint: {NEEDS_TORCH}");
    Ok(None)
}

pub fn serve_checkpoints(
    rebalancer: Rebalancer,
    checkpoints: &[PathBuf],
    _net: &Arc<RoadNetwork>,
    _regions: &Arc<Regions>,
    _nearest_requests: usize,
    _reload_poll: std::time::Duration,
) -> anyhow::Result<Rebalancer> {
    anyhow::ensure!(checkpoints.is_empty(), "--checkpoint: {NEEDS_TORCH}");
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
) -> anyhow::Result<InProcessForecast> {
    anyhow::bail!(
        "--forecast-checkpoint: the STGCN forecaster needs a build with --features torch (scripts/sim.sh builds it unless STAR_FEATURES is set empty)"
    )
}
