//! Prometheus `/metrics` on a second listener (`--metrics-listen ADDR`): the process's
//! `metrics` recorder rendered in the text exposition format. Every server records RED
//! metrics per RPC (`star_rpc_requests_total{method,status}`,
//! `star_rpc_duration_seconds{method}`), calls in flight and shed; each service adds its own
//! (solve time and status, model version and reloads, forecast batch size, bridge steps).
//! Without `--metrics-listen` no recorder is installed and recording costs nothing.
use anyhow::Context as _;
use metrics_exporter_prometheus::{Matcher, PrometheusBuilder, PrometheusHandle};
use std::net::SocketAddr;
use std::sync::OnceLock;

/// Where the `/metrics` endpoint listens.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct MetricsSettings {
    /// Serve Prometheus metrics at http://ADDR/metrics (e.g. 127.0.0.1:9464); off when
    /// unset. They carry counts and timings only, never a request's content.
    #[arg(long, env = "STAR_METRICS_LISTEN")]
    pub metrics_listen: Option<SocketAddr>,
}

/// Latency buckets (seconds) of every `*_seconds` histogram: 0.1 ms to 10 s.
const SECONDS_BUCKETS: &[f64] = &[
    0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5,
    5.0, 10.0,
];
/// Buckets of count-valued histograms (`*_size`, `*_count_per_call`): 1 to 10,000.
const SIZE_BUCKETS: &[f64] = &[
    1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0, 10000.0,
];

static HANDLE: OnceLock<PrometheusHandle> = OnceLock::new();

/// The process's recorder, installed on first use (one per process, whatever the number of
/// servers in it: tests and `star sim` run several).
fn handle() -> anyhow::Result<&'static PrometheusHandle> {
    if let Some(handle) = HANDLE.get() {
        return Ok(handle);
    }
    let recorder = PrometheusBuilder::new()
        .set_buckets_for_metric(Matcher::Suffix("_seconds".into()), SECONDS_BUCKETS)
        .context("bad histogram buckets")?
        .set_buckets_for_metric(Matcher::Suffix("_size".into()), SIZE_BUCKETS)
        .context("bad histogram buckets")?
        .build_recorder();
    let handle = recorder.handle();
    // Another thread may have won the race: its recorder stands, and so does its handle.
    if metrics::set_global_recorder(recorder).is_ok() {
        let _ = HANDLE.set(handle);
        describe();
    }
    HANDLE
        .get()
        .context("another metrics recorder is installed in this process")
}

fn describe() {
    metrics::describe_counter!(
        "star_rpc_requests_total",
        "RPCs answered, by method and gRPC status code"
    );
    metrics::describe_histogram!(
        "star_rpc_duration_seconds",
        metrics::Unit::Seconds,
        "time from a call's arrival to its answer, by method"
    );
    metrics::describe_gauge!("star_rpc_in_flight", "calls admitted and not yet answered");
    metrics::describe_counter!(
        "star_rpc_shed_total",
        "calls shed with RESOURCE_EXHAUSTED at the concurrency limit, by method"
    );
}

/// A running `/metrics` endpoint; stops when dropped.
#[derive(Debug)]
pub struct MetricsEndpoint {
    pub addr: SocketAddr,
    task: tokio::task::JoinHandle<()>,
}

impl Drop for MetricsEndpoint {
    fn drop(&mut self) {
        self.task.abort();
    }
}

impl MetricsSettings {
    /// Installs the recorder and serves `/metrics` when `--metrics-listen` is set; logs and
    /// prints the address it bound (port 0 picks one).
    pub async fn serve(&self) -> anyhow::Result<Option<MetricsEndpoint>> {
        let Some(addr) = self.metrics_listen else {
            return Ok(None);
        };
        serve_metrics(addr).await.map(Some)
    }
}

/// A `/metrics` endpoint served by a runtime of its own, for programs that are not async
/// at the top (`star sim`); stops when dropped.
#[derive(Debug)]
pub struct BackgroundMetrics {
    pub addr: SocketAddr,
    // Field order: the endpoint's task is aborted before its runtime goes.
    _endpoint: MetricsEndpoint,
    _runtime: tokio::runtime::Runtime,
}

impl MetricsSettings {
    /// [`Self::serve`] on a one-thread runtime of its own.
    pub fn serve_in_background(&self) -> anyhow::Result<Option<BackgroundMetrics>> {
        let Some(addr) = self.metrics_listen else {
            return Ok(None);
        };
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(1)
            .thread_name("metrics")
            .enable_all()
            .build()
            .context("cannot start the metrics runtime")?;
        let endpoint = runtime.block_on(serve_metrics(addr))?;
        Ok(Some(BackgroundMetrics {
            addr: endpoint.addr,
            _endpoint: endpoint,
            _runtime: runtime,
        }))
    }
}

/// Serves the process's metrics at `http://ADDR/metrics`.
pub async fn serve_metrics(addr: SocketAddr) -> anyhow::Result<MetricsEndpoint> {
    let handle = handle()?;
    let listener = tokio::net::TcpListener::bind(addr)
        .await
        .with_context(|| format!("failed to bind the metrics listener {addr}"))?;
    let addr = listener
        .local_addr()
        .context("the metrics listener has no address")?;
    let app = axum::Router::new().route(
        "/metrics",
        axum::routing::get(move || async move {
            (
                [(
                    http::header::CONTENT_TYPE,
                    "text/plain; version=0.0.4; charset=utf-8",
                )],
                handle.render(),
            )
        }),
    );
    let task = tokio::spawn(async move {
        if let Err(e) = axum::serve(listener, app).await {
            tracing::error!(error = %e, "metrics endpoint failed");
        }
    });
    tracing::info!(%addr, "serving Prometheus metrics at /metrics");
    Ok(MetricsEndpoint { addr, task })
}

#[cfg(test)]
mod tests {
    use super::*;
    use tokio::io::{AsyncReadExt as _, AsyncWriteExt as _};

    /// GET /metrics over plain HTTP/1.1; the body.
    async fn scrape(addr: SocketAddr) -> String {
        let mut stream = tokio::net::TcpStream::connect(addr).await.unwrap();
        stream
            .write_all(b"GET /metrics HTTP/1.1\r\nHost: test\r\nConnection: close\r\n\r\n")
            .await
            .unwrap();
        let mut response = String::new();
        stream.read_to_string(&mut response).await.unwrap();
        assert!(response.starts_with("HTTP/1.1 200"), "{response}");
        response
    }

    #[tokio::test]
    async fn the_endpoint_renders_what_was_recorded_with_histogram_buckets() {
        let endpoint = serve_metrics("127.0.0.1:0".parse().unwrap()).await.unwrap();
        metrics::counter!("star_test_calls_total", "kind" => "unit").increment(3);
        metrics::histogram!("star_test_wait_seconds").record(0.003);
        let body = scrape(endpoint.addr).await;
        assert!(
            body.contains("star_test_calls_total{kind=\"unit\"} 3"),
            "{body}"
        );
        // Rendered as a histogram (buckets), not a summary: rates and quantiles aggregate
        // across replicas.
        assert!(
            body.contains("star_test_wait_seconds_bucket{le=\"0.005\"} 1"),
            "{body}"
        );
        assert!(
            body.contains("star_test_wait_seconds_bucket{le=\"0.0025\"} 0"),
            "{body}"
        );
    }
}
