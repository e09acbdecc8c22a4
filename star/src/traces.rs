//! `star traces`: flags → `star_traces::serve` (the OTLP trace store and viewer).
use std::net::SocketAddr;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct TracesArgs {
    /// Where OTLP/gRPC exports are received (what the services' OTEL_EXPORTER_OTLP_ENDPOINT
    /// names).
    #[arg(
        long,
        env = "STAR_TRACES_OTLP_LISTEN",
        default_value = "127.0.0.1:4317"
    )]
    pub otlp_listen: SocketAddr,
    /// Where the trace view (`/`) and its JSON API (`/api/traces`) are served.
    #[arg(
        long,
        env = "STAR_TRACES_HTTP_LISTEN",
        default_value = "127.0.0.1:16686"
    )]
    pub http_listen: SocketAddr,
    /// Traces kept in memory; the oldest is dropped first.
    #[arg(long, default_value_t = 10_000)]
    pub max_traces: usize,
    /// Append every span received to this JSON-lines file (kept whole: nothing is dropped).
    #[arg(long)]
    pub spans_out: Option<PathBuf>,
    #[command(flatten)]
    pub server: star_runtime::ServerSettings,
}

pub async fn run(args: TracesArgs) -> anyhow::Result<()> {
    star_traces::serve(star_traces::Settings {
        otlp_listen: args.otlp_listen,
        http_listen: args.http_listen,
        max_traces: args.max_traces,
        spans_out: args.spans_out,
        server: args.server,
    })
    .await
}
