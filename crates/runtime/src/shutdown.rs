/// Resolves on SIGINT or SIGTERM: the signal every service drains on. The handlers are
/// installed when this is called, not when the future is first polled: a service that has
/// said it listens and is stopped before its server first polls the future (a loaded
/// machine, a quick `kill`) must still drain, not die of the signal's default action.
pub fn shutdown_signal() -> impl Future<Output = ()> + Send + 'static {
    #[cfg(unix)]
    {
        use tokio::signal::unix::{Signal, SignalKind, signal};
        let interrupt = signal(SignalKind::interrupt());
        let terminate = signal(SignalKind::terminate());
        // A handler that could not be installed never fires: the other one still does.
        let wait = |handler: std::io::Result<Signal>| async move {
            match handler {
                Ok(mut s) => {
                    s.recv().await;
                }
                Err(_) => std::future::pending::<()>().await,
            }
        };
        async move {
            tokio::select! {
                () = wait(interrupt) => tracing::info!(signal = "SIGINT", "shutdown requested"),
                () = wait(terminate) => tracing::info!(signal = "SIGTERM", "shutdown requested"),
            }
        }
    }
    #[cfg(not(unix))]
    async {
        if tokio::signal::ctrl_c().await.is_err() {
            std::future::pending::<()>().await;
        }
        tracing::info!(signal = "SIGINT", "shutdown requested");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[tokio::test]
    async fn a_stop_signal_sent_before_the_future_is_first_polled_still_drains() {
        let shutdown = shutdown_signal();
        // Were the handler installed on the first poll, this would end the test process.
        let sent = std::process::Command::new("kill")
            .args(["-TERM", &std::process::id().to_string()])
            .status()
            .unwrap();
        assert!(sent.success());
        tokio::time::timeout(std::time::Duration::from_secs(10), shutdown)
            .await
            .expect("the signal resolves the future");
    }
}
