//! Hot reload of a model checkpoint: a service calls its loader again when the checkpoint's
//! metadata file changes or when told to (SIGHUP).
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, SystemTime};
use tokio::sync::Notify;

fn stamp(file: &std::path::Path) -> Option<(SystemTime, u64)> {
    let meta = std::fs::metadata(file).ok()?;
    Some((meta.modified().ok()?, meta.len()))
}

/// Calls `load` (on a blocking thread) whenever `file` changes — its modification time and
/// size are looked at every `interval`: a stat poll works on every filesystem, container
/// volumes included, where change notifications do not — or when `reload` is notified. A
/// load that fails is logged and the service keeps what it has; `load` returns the loaded
/// version for the log. Runs until the task is dropped. Writers should write the watched
/// file last, by rename, so a change means a complete checkpoint.
pub async fn watch_and_reload<F, E>(file: PathBuf, interval: Duration, reload: Arc<Notify>, load: F)
where
    F: Fn() -> Result<String, E> + Send + Sync + 'static,
    E: std::fmt::Display + Send + 'static,
{
    let load = Arc::new(load);
    let mut seen = stamp(&file);
    let mut ticks = tokio::time::interval(interval);
    ticks.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    loop {
        let forced = tokio::select! {
            _ = ticks.tick() => false,
            () = reload.notified() => true,
        };
        let now = stamp(&file);
        if !forced && (now.is_none() || now == seen) {
            continue;
        }
        seen = now;
        let load = Arc::clone(&load);
        match tokio::task::spawn_blocking(move || load()).await {
            Ok(Ok(version)) => {
                tracing::info!(file = %file.display(), %version, "checkpoint reloaded")
            }
            Ok(Err(error)) => {
                tracing::warn!(file = %file.display(), %error, "checkpoint not reloaded; keeping the current one")
            }
            Err(e) => {
                tracing::warn!(file = %file.display(), error = %e, "checkpoint reload panicked; keeping the current one")
            }
        }
    }
}

/// A `Notify` that SIGHUP triggers, for [`watch_and_reload`].
pub fn reload_on_hangup() -> std::io::Result<Arc<Notify>> {
    let reload = Arc::new(Notify::new());
    let mut hangup = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::hangup())?;
    let notify = Arc::clone(&reload);
    tokio::spawn(async move {
        while hangup.recv().await.is_some() {
            tracing::info!("SIGHUP: reloading checkpoints");
            notify.notify_waiters();
            notify.notify_one();
        }
    });
    Ok(reload)
}
