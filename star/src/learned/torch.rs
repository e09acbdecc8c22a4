//! Learned policies through libtorch (`--features torch`).
use super::{CheckpointServing, checkpoint_stem};
use star_domain::PolicyChoice;
use anyhow::Context as _;
use star_policy::Rebalancer;
use star_policy::learned::LearnedPolicies;
use star_roadnet::{Regions, RoadNetwork};
use star_sumo_bridge::simulation::{CheckpointRegions, PolicyHook};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Learned policies the in-process policy service serves (a trainer passes its own, whose
/// checkpoint and exploration it updates between episodes).
pub type Learned = Option<Arc<LearnedPolicies>>;

/// Loads the checkpoint `policy` is served from, on this run's network and regions.
pub fn learned_policies(
    policy: PolicyChoice,
    checkpoint: Option<&Path>,
    inputs: &star_sumo_bridge::closed_loop::SimulationInputs,
    nearest_requests: usize,
) -> anyhow::Result<Learned> {
    let Some(stem) = checkpoint_stem(policy, checkpoint)? else {
        return Ok(None);
    };
    let learned = Arc::new(
        LearnedPolicies::new(inputs.regions.count(), nearest_requests)
            .on(&inputs.net, &inputs.regions),
    );
    let (kind, version) = learned
        .load(&stem)
        .with_context(|| format!("--policy-checkpoint {}", stem.display()))?;
    anyhow::ensure!(
        kind == policy.name(),
        "--policy-checkpoint {}: a '{kind}' checkpoint, not '{policy}'",
        stem.display(),
    );
    println!("policy {kind}: checkpoint {version}");
    Ok(Some(learned))
}

/// The regions and reach mask `policy`'s checkpoint was trained with.
pub fn checkpoint_serving(
    policy: PolicyChoice,
    checkpoint: Option<&Path>,
) -> anyhow::Result<CheckpointServing> {
    let Some(stem) = checkpoint_stem(policy, checkpoint)? else {
        return Ok(CheckpointServing::default());
    };
    let meta = star_marl::PolicyMeta::read(&stem)
        .with_context(|| format!("--policy-checkpoint {}", stem.display()))?;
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
) -> anyhow::Result<Option<star_policy::ReachMask>> {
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
) -> anyhow::Result<Option<star_domain::MoveGuardRule>> {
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
) -> anyhow::Result<Option<(&Path, T)>> {
    for stem in checkpoints {
        let meta = star_marl::PolicyMeta::read(stem)
            .map_err(|e| anyhow::anyhow!("--checkpoint {}: {e}", stem.display()))?;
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
) -> anyhow::Result<Rebalancer> {
    if checkpoints.is_empty() {
        return Ok(rebalancer);
    }
    let learned =
        Arc::new(LearnedPolicies::new(regions.count(), nearest_requests).on(net, regions));
    let reload = star_runtime::reload_on_hangup()?;
    for stem in checkpoints {
        let (kind, version) = learned.load(stem)?;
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
) -> anyhow::Result<InProcessForecast> {
    use star_forecast::{
        ForecastService, Forecaster, chebyshev_basis, region_weights, scaled_laplacian,
    };
    let context = || format!("--forecast-checkpoint {}", stem.display());
    let basis = chebyshev_basis(
        &scaled_laplacian(&region_weights(net, regions).with_context(context)?)
            .with_context(context)?,
        FORECAST_KS,
    )
    .with_context(context)?;
    let forecaster = Arc::new(Forecaster::new(basis, FORECAST_HISTORY_STEPS));
    let version = forecaster.load_checkpoint(stem).with_context(context)?;
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()?;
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
