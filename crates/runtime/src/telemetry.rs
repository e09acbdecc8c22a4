//! `tracing` with `RUST_LOG` filtering, text or JSON logs, and OpenTelemetry export over OTLP
//! when (and only when) an endpoint is configured.
use anyhow::Context as _;
use opentelemetry::trace::TracerProvider as _;
use opentelemetry_otlp::{WithExportConfig as _, WithTonicConfig as _};
use opentelemetry_sdk::propagation::TraceContextPropagator;
use opentelemetry_sdk::trace::SdkTracerProvider;
use tracing_subscriber::layer::SubscriberExt as _;
use tracing_subscriber::util::SubscriberInitExt as _;
use tracing_subscriber::{EnvFilter, Layer as _};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum LogFormat {
    #[default]
    Text,
    Json,
}

#[derive(Debug, Clone, clap::Args)]
pub struct TelemetrySettings {
    /// Log format on stderr.
    #[arg(long, env = "STAR_LOG_FORMAT", value_enum, default_value_t = LogFormat::Text, global = true)]
    pub log_format: LogFormat,
    /// OTLP/gRPC endpoint for traces (e.g. http://127.0.0.1:4317); off when unset.
    #[arg(long, env = "OTEL_EXPORTER_OTLP_ENDPOINT", global = true)]
    pub otlp_endpoint: Option<String>,
}

/// Flushes pending spans when dropped.
#[must_use = "dropping the guard immediately stops span export"]
#[derive(Debug)]
pub struct TelemetryGuard {
    provider: Option<SdkTracerProvider>,
    /// Where the OTLP exporter's gRPC channel runs: a runtime of its own, since spans are
    /// exported from the SDK's batch thread, in synchronous commands (`star sim`) as in
    /// services, and outlive any runtime a command builds. Dropped after the flush.
    _export_runtime: Option<tokio::runtime::Runtime>,
}

impl Drop for TelemetryGuard {
    fn drop(&mut self) {
        if let Some(provider) = self.provider.take()
            && let Err(e) = provider.shutdown()
        {
            eprintln!("failed to flush OpenTelemetry spans: {e}");
        }
    }
}

/// The process's bearer token, when it has one, goes with its span exports too: a trace
/// store that is a `star` service (`star traces`) asks for it like every other.
fn exporter_metadata() -> tonic::metadata::MetadataMap {
    let mut metadata = tonic::metadata::MetadataMap::new();
    if let Some(token) = crate::auth::client_token() {
        metadata.insert("authorization", token.clone());
    }
    metadata
}

/// Installs the global subscriber. `service_name` labels exported spans; `default_filter`
/// applies to the logs when `RUST_LOG` is not set (`info` for services, quieter for
/// interactive tools). Exported spans have a filter of their own (`STAR_TRACE_FILTER`,
/// default `info`): a quiet `star sim` still exports its `decision_step` spans, whose
/// context every call of the step carries.
pub fn init_telemetry(
    settings: &TelemetrySettings,
    service_name: &str,
    default_filter: &str,
) -> anyhow::Result<TelemetryGuard> {
    let filter =
        EnvFilter::try_from_default_env().unwrap_or_else(|_| EnvFilter::new(default_filter));
    let fmt = match settings.log_format {
        LogFormat::Text => tracing_subscriber::fmt::layer()
            .with_writer(std::io::stderr)
            .boxed(),
        LogFormat::Json => tracing_subscriber::fmt::layer()
            .json()
            .with_writer(std::io::stderr)
            .boxed(),
    };
    // W3C traceparent in gRPC metadata, whether or not spans are exported.
    opentelemetry::global::set_text_map_propagator(TraceContextPropagator::new());
    let (otel, provider, export_runtime) = match &settings.otlp_endpoint {
        Some(endpoint) => {
            let runtime = tokio::runtime::Builder::new_multi_thread()
                .worker_threads(1)
                .thread_name("otlp-export")
                .enable_all()
                .build()
                .context("failed to start the OTLP export runtime")?;
            // The channel's connection tasks are spawned on the runtime entered here.
            let exporter = {
                let _entered = runtime.enter();
                opentelemetry_otlp::SpanExporter::builder()
                    .with_tonic()
                    .with_endpoint(endpoint.clone())
                    .with_metadata(exporter_metadata())
                    .build()
                    .context("failed to build the OTLP span exporter")?
            };
            let provider = SdkTracerProvider::builder()
                .with_batch_exporter(exporter)
                .with_resource(
                    opentelemetry_sdk::Resource::builder()
                        .with_service_name(service_name.to_owned())
                        .build(),
                )
                .build();
            let tracer = provider.tracer(service_name.to_owned());
            opentelemetry::global::set_tracer_provider(provider.clone());
            let spans = EnvFilter::try_from_env("STAR_TRACE_FILTER")
                .unwrap_or_else(|_| EnvFilter::new("info"));
            (
                Some(
                    tracing_opentelemetry::layer()
                        .with_tracer(tracer)
                        .with_filter(spans),
                ),
                Some(provider),
                Some(runtime),
            )
        }
        None => (None, None, None),
    };
    tracing_subscriber::registry()
        .with(fmt.with_filter(filter))
        .with(otel)
        .try_init()
        .context("failed to install the tracing subscriber")?;
    Ok(TelemetryGuard {
        provider,
        _export_runtime: export_runtime,
    })
}
