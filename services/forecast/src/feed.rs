//! What keeps a running forecaster current: region volumes followed from the event bus, and
//! the checkpoint reloaded when the trainer writes a new one.
use crate::service::Forecaster;
use star_domain as d;
use star_events::{EventBus, StreamPosition};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::Notify;

/// Events taken per read of the volumes stream.
const READ_BATCH: usize = 1_000;
/// How long one read waits for new events before asking again.
const READ_WAIT: Duration = Duration::from_secs(5);

/// Feeds every run's region-volume events from `bus` into `forecaster`'s windows, starting
/// after `from` (`StreamPosition::start()`: everything the bounded stream still holds, so a
/// restarted forecaster has full windows at once). Runs until the task is dropped; a bus
/// outage is logged and retried, a malformed event (wrong K) logged and skipped.
pub async fn follow_volumes(
    forecaster: Arc<Forecaster>,
    bus: Arc<dyn EventBus>,
    from: StreamPosition,
) {
    let mut position = from;
    loop {
        match bus.read_volumes(&position, READ_BATCH, READ_WAIT).await {
            Ok(events) => {
                for (at, event) in events {
                    position = at;
                    if let d::EventPayload::RegionVolumes(observed) = event.payload {
                        let observation = d::VolumeObservation {
                            run: event.run,
                            observed,
                        };
                        if let Err(error) = forecaster.observe(&observation) {
                            tracing::warn!(run = %observation.run, position = %position.0, %error, "volume event skipped");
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

/// Reloads the checkpoint `stem` when its JSON side file changes (looked at every
/// `interval`) or when `reload` is notified (SIGHUP in `star forecast`); a checkpoint that
/// fails to load is logged and the current model kept. Runs until dropped.
pub async fn watch_checkpoint(
    forecaster: Arc<Forecaster>,
    stem: PathBuf,
    interval: Duration,
    reload: Arc<Notify>,
) {
    let file = star_runtime::stem_file(&stem, "json");
    star_runtime::watch_and_reload(file, interval, reload, move || {
        forecaster.load_checkpoint(&stem)
    })
    .await;
}
