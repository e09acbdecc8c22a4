//! What every STAR service shares: typed server settings, telemetry, the gRPC server
//! bootstrap (health, reflection, deadlines, load shedding, graceful shutdown) and a test
//! helper that runs a service on `127.0.0.1:0`.

mod auth;
mod balance;
mod layers;
mod limits;
mod prometheus;
mod reload;
mod server;
mod shutdown;
mod telemetry;
mod tls;

pub use auth::{AuthSettings, BearerAuthLayer, Secret, TOKEN_ENV, TOKEN_FILE_ENV, client_token};
pub use balance::{
    DNS_SCHEME, RERESOLVE_EVERY, balanced_channel, dns_balanced_channel, is_dns_target,
};
pub use layers::{
    AdmissionLayer, AroundCall, CallFuture, CallLayer, CallService, DeadlineLayer, GrpcErrorLayer,
    MAX_STATUS_MESSAGE_BYTES, RateLimitedLog, RpcTraceLayer, TraceContextInterceptor,
    TracedChannel, inject_trace_context, traced, truncate_message,
};
pub use limits::CallLimits;
pub use prometheus::{BackgroundMetrics, MetricsEndpoint, MetricsSettings, serve_metrics};
pub use reload::{reload_on_hangup, watch_and_reload};
pub use star_files::{WriteError, stem_file, write_by_rename};
pub use server::{
    GrpcServer, LoopbackServer, ServerSettings, TestServer, spawn_loopback_server,
    spawn_test_server,
};
pub use shutdown::shutdown_signal;
pub use telemetry::{LogFormat, TelemetryGuard, TelemetrySettings, init_telemetry};
pub use tls::{CLIENT_CA_ENV, CLIENT_CERT_ENV, CLIENT_KEY_ENV, TlsSettings, client_endpoint};

/// Exit code for bad configuration (sysexits EX_USAGE / EX_CONFIG family).
pub const EXIT_BAD_CONFIG: i32 = 64;
