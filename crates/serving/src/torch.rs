//! Learned policies and the STGCN through libtorch (`--features torch`).
use super::{CheckpointServing, ServingError, checkpoint_stem};
use star_domain::PolicyChoice;
use star_policy::Rebalancer;
use star_policy::learned::LearnedPolicies;
use star_roadnet::{Regions, RoadNetwork};
use star_sumo_bridge::simulation::{CheckpointRegions, PolicyHook};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Learned policies the in-process policy service serves (a trainer passes its own, whose
/// checkpoint and exploration it updates between episodes).
pub type Learned = Option<Arc<LearnedPolicies>>;

fn bad(flag: &'static str, stem: &Path, message: impl std::fmt::Display) -> ServingError {
    ServingError::Checkpoint {
        flag,
        stem: stem.to_owned(),
        message: message.to_string(),
    }
}

/// Loads the checkpoint `policy` is served from, on this run's network and regions; with it,
/// what was loaded (`policy KIND: checkpoint VERSION`).
pub fn learned_policies(
    policy: PolicyChoice,
    checkpoint: Option<&Path>,
    inputs: &star_closed_loop::SimulationInputs,
    nearest_requests: usize,
) -> Result<(Learned, Option<String>), ServingError> {
    let Some(stem) = checkpoint_stem(policy, checkpoint)? else {
        return Ok((None, None));
    };
    let learned = Arc::new(
        LearnedPolicies::new(inputs.regions.count(), nearest_requests)
            .on(&inputs.net, &inputs.regions),
    );
    let (kind, version) = learned
        .load(&stem)
        .map_err(|e| bad("--policy-checkpoint", &stem, e))?;
    if kind != policy.name() {
        return Err(bad(
            "--policy-checkpoint",
            &stem,
            format!("a '{kind}' checkpoint, not '{policy}'"),
        ));
    }
    Ok((
        Some(learned),
        Some(format!("policy {kind}: checkpoint {version}")),
    ))
}

/// The regions and reach mask `policy`'s checkpoint was trained with.
pub fn checkpoint_serving(
    policy: PolicyChoice,
    checkpoint: Option<&Path>,
) -> Result<CheckpointServing, ServingError> {
    let Some(stem) = checkpoint_stem(policy, checkpoint)? else {
        return Ok(CheckpointServing::default());
    };
    let meta =
        star_marl::PolicyMeta::read(&stem).map_err(|e| bad("--policy-checkpoint", &stem, e))?;
    let trained = meta.trained_with.as_ref();
    Ok(CheckpointServing {
        learned: true,
        envelope: meta.envelope.clone(),
        move_guard: meta.move_guard,
        regions: meta.serves_on.map(|s| CheckpointRegions {
            network: s.network,
            centroids: s.region_centroids,
        }),
        reach_mask: trained.and_then(|t| {
            Some(star_policy::ReachMask {
                reach_s: t.reach_mask_s?,
                masked_stays: t.reach_mask_stays,
            })
        }),
    })
}

/// The in-process policy service's hook that serves `learned`.
pub fn serve_learned(learned: Learned) -> Option<PolicyHook> {
    learned.map(|l| Box::new(move |r: Rebalancer| r.with_learned(l)) as PolicyHook)
}

/// The reach mask the first of `checkpoints` that was trained under one was trained with: its
/// Q-values beyond the mask were never learned, so the service applies it unless told
/// otherwise (`--reach-mask`).
pub fn trained_reach_mask(
    checkpoints: &[PathBuf],
) -> Result<Option<star_policy::ReachMask>, ServingError> {
    let found = first_recorded(checkpoints, |meta| {
        let t = meta.trained_with?;
        Some(star_policy::ReachMask {
            reach_s: t.reach_mask_s?,
            masked_stays: t.reach_mask_stays,
        })
    })?;
    Ok(found.map(|(stem, mask)| {
        tracing::info!(checkpoint = %stem.display(), reach_s = mask.reach_s, "serving under the reach mask the checkpoint was trained with");
        mask
    }))
}

/// The move guard the first of `checkpoints` that ships with one ships with
/// (`PolicyMeta::move_guard`): what the service applies unless told otherwise (`--move-guard`).
pub fn shipped_move_guard(
    checkpoints: &[PathBuf],
) -> Result<Option<star_domain::MoveGuardRule>, ServingError> {
    let found = first_recorded(checkpoints, |meta| meta.move_guard)?;
    Ok(found.map(|(stem, rule)| {
        tracing::info!(checkpoint = %stem.display(), %rule, "the checkpoint ships with a move guard");
        rule
    }))
}

/// The first of `checkpoints` whose JSON records what `pick` reads, with its stem.
fn first_recorded<T>(
    checkpoints: &[PathBuf],
    pick: impl Fn(star_marl::PolicyMeta) -> Option<T>,
) -> Result<Option<(&Path, T)>, ServingError> {
    for stem in checkpoints {
        let meta = star_marl::PolicyMeta::read(stem).map_err(|e| bad("--checkpoint", stem, e))?;
        if let Some(found) = pick(meta) {
            return Ok(Some((stem.as_path(), found)));
        }
    }
    Ok(None)
}

/// `rebalancer` serving `checkpoints` (none: unchanged), each reloaded when the trainer writes
/// a new version (polled every `reload_poll`) or on SIGHUP. Spawns the watchers on the
/// current tokio runtime.
pub fn serve_checkpoints(
    rebalancer: Rebalancer,
    checkpoints: &[PathBuf],
    net: &Arc<RoadNetwork>,
    regions: &Arc<Regions>,
    nearest_requests: usize,
    reload_poll: std::time::Duration,
) -> Result<Rebalancer, ServingError> {
    if checkpoints.is_empty() {
        return Ok(rebalancer);
    }
    let learned =
        Arc::new(LearnedPolicies::new(regions.count(), nearest_requests).on(net, regions));
    let reload = star_runtime::reload_on_hangup()
        .map_err(|e| anyhow::anyhow!("cannot watch for SIGHUP: {e}"))?;
    for stem in checkpoints {
        let (kind, version) = learned
            .load(stem)
            .map_err(|e| bad("--checkpoint", stem, e))?;
        tracing::info!(%kind, %version, "checkpoint loaded");
        let (watched, stem) = (Arc::clone(&learned), stem.clone());
        tokio::spawn(star_runtime::watch_and_reload(
            star_runtime::stem_file(&stem, "json"),
            reload_poll,
            Arc::clone(&reload),
            move || watched.load(&stem).map(|(_, version)| version),
        ));
    }
    Ok(rebalancer.with_learned(learned))
}

/// An STGCN forecaster served on loopback for one `star sim` run, on its own runtime (the
/// run's loop blocks its thread on TraCI); it stops when dropped.
#[derive(Debug)]
pub struct InProcessForecast {
    url: String,
    version: String,
    _runtime: tokio::runtime::Runtime,
}

impl InProcessForecast {
    pub fn url(&self) -> &str {
        &self.url
    }

    pub fn version(&self) -> &str {
        &self.version
    }
}

/// Serves the STGCN checkpoint `stem` on the run's network and regions, on loopback.
pub fn serve_forecast(
    stem: &Path,
    net: &RoadNetwork,
    regions: &Regions,
) -> Result<InProcessForecast, ServingError> {
    use star_forecast::{
        ForecastService, Forecaster, chebyshev_basis, region_weights, scaled_laplacian,
    };
    let flag = "--forecast-checkpoint";
    let weights = region_weights(net, regions).map_err(|e| bad(flag, stem, e))?;
    let laplacian = scaled_laplacian(&weights).map_err(|e| bad(flag, stem, e))?;
    let basis = chebyshev_basis(&laplacian, FORECAST_KS).map_err(|e| bad(flag, stem, e))?;
    let forecaster = Arc::new(Forecaster::new(basis, FORECAST_HISTORY_STEPS));
    let version = forecaster
        .load_checkpoint(stem)
        .map_err(|e| bad(flag, stem, e))?;
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .map_err(|e| anyhow::anyhow!("cannot start the forecaster's runtime: {e}"))?;
    let server = runtime.block_on(star_runtime::GrpcServer::bind(
        std::net::SocketAddr::from(([127, 0, 0, 1], 0)),
        star_runtime::ServerSettings::default(),
    ))?;
    let url = format!("http://{}", server.local_addr());
    let routes = tonic::service::Routes::new(ForecastService::new(forecaster).into_server());
    runtime.spawn(async move {
        let served = server
            .serve(
                routes,
                &[star_forecast::SERVICE_NAME],
                std::future::pending(),
            )
            .await;
        if let Err(e) = served {
            tracing::error!("in-process forecast service stopped: {e:#}");
        }
    });
    Ok(InProcessForecast {
        url,
        version,
        _runtime: runtime,
    })
}

/// The forecast service's Chebyshev basis size and history (N_h), as `star forecast`'s
/// defaults: what the shipped STGCNs were trained with.
const FORECAST_KS: usize = 3;
const FORECAST_HISTORY_STEPS: usize = 12;
