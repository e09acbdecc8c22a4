//! What keeps a running forecaster current: region volumes followed from the event bus, and
//! the checkpoint reloaded when the trainer writes a new one.
use crate::service::Forecaster;
use star_domain as d;
use star_events::{EventBus, StreamPosition};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, SystemTime};
use tokio::sync::Notify;

/// Events taken per read of the volumes stream.
const READ_BATCH: usize = 1_000;
/// How long one read waits for new events before asking again.
const READ_WAIT: Duration = Duration::from_secs(5);

/// Feeds every run's region-volume events from `bus` into `forecaster`'s windows, starting
/// after `from` (`StreamPosition::start()`: everything the bounded stream still holds, so a
/// restarted forecaster has full windows at once). Runs until the task is dropped; a bus
/// outage is logged and retried, a malformed event (wrong K) logged and skipped.
pub async fn follow_volumes(forecaster: Arc<Forecaster>, bus: Arc<dyn EventBus>, from: StreamPosition) {
    let mut position = from;
    loop {
        match bus.read_volumes(&position, READ_BATCH, READ_WAIT).await {
            Ok(events) => {
                for (at, event) in events {
                    position = at;
                    if let d::EventPayload::RegionVolumes(observed) = event.payload {
                        let observation = d::VolumeObservation { run: event.run, observed };
                        if let Err(status) = forecaster.observe(&observation) {
                            tracing::warn!(run = %observation.run, position = %position.0, error = %status.message(), "volume event skipped");
                        }
                    }
                }
            }
            Err(e) => {
                tracing::warn!(error = %e, "reading region volumes from the bus failed; retrying in 1 s");
                tokio::time::sleep(Duration::from_secs(1)).await;
            }
        }
    }
}

fn stamp(file: &std::path::Path) -> Option<(SystemTime, u64)> {
    let meta = std::fs::metadata(file).ok()?;
    Some((meta.modified().ok()?, meta.len()))
}

/// Reloads the checkpoint `stem` when its JSON side file changes (looked at every `interval`;
/// a stat poll works on every filesystem, container volumes included, where change
/// notifications do not) or when `reload` is notified (SIGHUP in `star forecast`). A
/// checkpoint that fails to load is logged and the current model kept. Runs until dropped.
pub async fn watch_checkpoint(forecaster: Arc<Forecaster>, stem: PathBuf, interval: Duration, reload: Arc<Notify>) {
    let meta = stem.with_extension("json");
    let mut seen = stamp(&meta);
    let mut ticks = tokio::time::interval(interval);
    ticks.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    loop {
        let forced = tokio::select! {
            _ = ticks.tick() => false,
            () = reload.notified() => true,
        };
        let now = stamp(&meta);
        if !forced && (now.is_none() || now == seen) {
            continue;
        }
        seen = now;
        let (forecaster, stem) = (Arc::clone(&forecaster), stem.clone());
        // Loading reads files and builds tensors: off the async workers.
        match tokio::task::spawn_blocking(move || forecaster.load_checkpoint(&stem)).await {
            Ok(Ok(version)) => tracing::info!(%version, "checkpoint reloaded"),
            Ok(Err(e)) => tracing::warn!(error = %e, "checkpoint not reloaded; keeping the current model"),
            Err(e) => tracing::warn!(error = %e, "checkpoint reload panicked; keeping the current model"),
        }
    }
}
