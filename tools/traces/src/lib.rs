//! A small OpenTelemetry trace store and viewer (`star traces`). It receives OTLP/gRPC
//! exports (what every `star` service sends to `OTEL_EXPORTER_OTLP_ENDPOINT`), keeps the
//! newest traces in memory (optionally appending every span to a JSON-lines file), and
//! shows them over HTTP: `/` as span trees, `/api/traces` and `/api/traces/ID` as JSON.
//! It is what `docker compose up` runs where no collector or Jaeger image can be pulled;
//! any OTLP backend (the OpenTelemetry collector, Jaeger, Tempo) takes its place unchanged.
use anyhow::Context as _;
use axum::extract::{Path as UrlPath, Query, State};
use axum::http::StatusCode;
use axum::response::{Html, IntoResponse, Json, Response};
use opentelemetry_proto::tonic::collector::trace::v1::trace_service_server::{
    TraceService, TraceServiceServer,
};
use opentelemetry_proto::tonic::collector::trace::v1::{
    ExportTracePartialSuccess, ExportTraceServiceRequest, ExportTraceServiceResponse,
};
use opentelemetry_proto::tonic::common::v1::{AnyValue, KeyValue, any_value};
use serde::Serialize;
use star_runtime::{GrpcServer, ServerSettings, shutdown_signal};
use std::collections::{HashMap, VecDeque};
use std::fmt::Write as _;
use std::io::Write as _;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

pub const SERVICE_NAME: &str = "opentelemetry.proto.collector.trace.v1.TraceService";

/// One span as stored and served.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct SpanRecord {
    pub trace_id: String,
    pub span_id: String,
    /// None for a trace's root.
    pub parent_span_id: Option<String>,
    /// The exporting process's `service.name`.
    pub service: String,
    pub name: String,
    pub start_unix_nano: u64,
    pub duration_ns: u64,
    pub attributes: serde_json::Map<String, serde_json::Value>,
    /// OTLP status: 0 unset, 1 ok, 2 error.
    pub status_code: i32,
}

/// A trace with its spans in arrival order.
#[derive(Debug, Clone, Serialize)]
pub struct TraceRecord {
    pub trace_id: String,
    pub services: Vec<String>,
    pub spans: Vec<SpanRecord>,
}

/// The newest traces, bounded by count.
#[derive(Debug)]
pub struct TraceStore {
    max_traces: usize,
    traces: HashMap<String, Vec<SpanRecord>>,
    /// Trace ids, oldest first (by their first span's arrival).
    order: VecDeque<String>,
}

impl TraceStore {
    pub fn new(max_traces: usize) -> Self {
        Self {
            max_traces: max_traces.max(1),
            traces: HashMap::new(),
            order: VecDeque::new(),
        }
    }

    pub fn insert(&mut self, span: SpanRecord) {
        match self.traces.get_mut(&span.trace_id) {
            Some(spans) => spans.push(span),
            None => {
                self.order.push_back(span.trace_id.clone());
                self.traces.insert(span.trace_id.clone(), vec![span]);
                while self.order.len() > self.max_traces {
                    if let Some(oldest) = self.order.pop_front() {
                        self.traces.remove(&oldest);
                    }
                }
            }
        }
    }

    pub fn get(&self, trace_id: &str) -> Option<TraceRecord> {
        self.traces
            .get(trace_id)
            .map(|spans| record(trace_id, spans))
    }

    /// Newest first; with `service`, only traces that have a span of it.
    pub fn newest(&self, limit: usize, service: Option<&str>) -> Vec<TraceRecord> {
        self.order
            .iter()
            .rev()
            .filter_map(|id| self.traces.get(id).map(|spans| (id, spans)))
            .filter(|(_, spans)| service.is_none_or(|s| spans.iter().any(|sp| sp.service == s)))
            .take(limit)
            .map(|(id, spans)| record(id, spans))
            .collect()
    }
}

fn record(trace_id: &str, spans: &[SpanRecord]) -> TraceRecord {
    let mut services: Vec<String> = spans.iter().map(|s| s.service.clone()).collect();
    services.sort();
    services.dedup();
    TraceRecord {
        trace_id: trace_id.to_owned(),
        services,
        spans: spans.to_vec(),
    }
}

fn hex(bytes: &[u8]) -> String {
    bytes
        .iter()
        .fold(String::with_capacity(2 * bytes.len()), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}

fn json_value(value: Option<&AnyValue>) -> serde_json::Value {
    use serde_json::Value;
    match value.and_then(|v| v.value.as_ref()) {
        Some(any_value::Value::StringValue(s)) => Value::from(s.as_str()),
        Some(any_value::Value::BoolValue(b)) => Value::from(*b),
        Some(any_value::Value::IntValue(i)) => Value::from(*i),
        Some(any_value::Value::DoubleValue(d)) => Value::from(*d),
        Some(any_value::Value::ArrayValue(a)) => {
            Value::Array(a.values.iter().map(|v| json_value(Some(v))).collect())
        }
        Some(any_value::Value::KvlistValue(kv)) => Value::Object(attributes(&kv.values)),
        Some(any_value::Value::BytesValue(b)) => Value::from(hex(b)),
        Some(any_value::Value::StringValueStrindex(i)) => Value::from(*i),
        None => Value::Null,
    }
}

fn attributes(kvs: &[KeyValue]) -> serde_json::Map<String, serde_json::Value> {
    kvs.iter()
        .map(|kv| (kv.key.clone(), json_value(kv.value.as_ref())))
        .collect()
}

/// The spans of one export, and how many were refused for malformed ids (a trace id is 16
/// bytes and not all zero, a span id 8; a parent id is empty or 8).
pub fn spans_of(request: &ExportTraceServiceRequest) -> (Vec<SpanRecord>, usize) {
    let mut spans = Vec::new();
    let mut rejected = 0;
    for resource_spans in &request.resource_spans {
        let resource = resource_spans
            .resource
            .as_ref()
            .map(|r| attributes(&r.attributes))
            .unwrap_or_default();
        let service = resource
            .get("service.name")
            .and_then(|v| v.as_str())
            .unwrap_or("unknown")
            .to_owned();
        for span in resource_spans.scope_spans.iter().flat_map(|s| &s.spans) {
            let ids_ok = span.trace_id.len() == 16
                && span.trace_id.iter().any(|&b| b != 0)
                && span.span_id.len() == 8
                && (span.parent_span_id.is_empty() || span.parent_span_id.len() == 8);
            if !ids_ok {
                rejected += 1;
                continue;
            }
            spans.push(SpanRecord {
                trace_id: hex(&span.trace_id),
                span_id: hex(&span.span_id),
                parent_span_id: (!span.parent_span_id.is_empty())
                    .then(|| hex(&span.parent_span_id)),
                service: service.clone(),
                name: span.name.clone(),
                start_unix_nano: span.start_time_unix_nano,
                duration_ns: span
                    .end_time_unix_nano
                    .saturating_sub(span.start_time_unix_nano),
                attributes: attributes(&span.attributes),
                status_code: span.status.as_ref().map_or(0, |s| s.code),
            });
        }
    }
    (spans, rejected)
}

#[derive(Clone)]
struct Receiver {
    store: Arc<Mutex<TraceStore>>,
    spans_out: Option<Arc<Mutex<std::fs::File>>>,
}

#[tonic::async_trait]
impl TraceService for Receiver {
    async fn export(
        &self,
        request: tonic::Request<ExportTraceServiceRequest>,
    ) -> Result<tonic::Response<ExportTraceServiceResponse>, tonic::Status> {
        let (spans, rejected) = spans_of(request.get_ref());
        if let Some(file) = &self.spans_out {
            let mut lines = Vec::new();
            for span in &spans {
                serde_json::to_writer(&mut lines, span)
                    .map_err(|e| tonic::Status::internal(format!("cannot encode a span: {e}")))?;
                lines.push(b'\n');
            }
            // Written before the export is acknowledged: an OK means the spans are on disk.
            let mut file = file
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            file.write_all(&lines)
                .and_then(|()| file.flush())
                .map_err(|e| tonic::Status::unavailable(format!("cannot write spans: {e}")))?;
        }
        metrics::counter!("star_traces_spans_received_total").increment(spans.len() as u64);
        {
            let mut store = locked(&self.store);
            for span in spans {
                store.insert(span);
            }
        }
        let partial_success = (rejected > 0).then(|| ExportTracePartialSuccess {
            rejected_spans: rejected as i64,
            error_message: format!(
                "{rejected} span(s) refused: trace_id must be 16 non-zero bytes, span_id and parent_span_id 8"
            ),
        });
        Ok(tonic::Response::new(ExportTraceServiceResponse {
            partial_success,
        }))
    }
}

#[derive(Debug, serde::Deserialize)]
struct ListQuery {
    /// Traces to return, newest first (default 20, at most 1,000).
    limit: Option<usize>,
    /// Only traces with a span of this service.
    service: Option<String>,
}

const MAX_LIST: usize = 1_000;

fn list(store: &TraceStore, query: &ListQuery) -> Result<Vec<TraceRecord>, Response> {
    let limit = query.limit.unwrap_or(20);
    if limit == 0 || limit > MAX_LIST {
        return Err((
            StatusCode::BAD_REQUEST,
            Json(
                serde_json::json!({"error": format!("limit must be 1..={MAX_LIST}, got {limit}")}),
            ),
        )
            .into_response());
    }
    Ok(store.newest(limit, query.service.as_deref()))
}

/// The store, also after a panic elsewhere: each insert is whole, so it stays consistent.
fn locked(store: &Mutex<TraceStore>) -> std::sync::MutexGuard<'_, TraceStore> {
    store
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn http_app(store: Arc<Mutex<TraceStore>>) -> axum::Router {
    axum::Router::new()
        .route(
            "/api/traces",
            axum::routing::get(
                |State(store): State<Arc<Mutex<TraceStore>>>, Query(query): Query<ListQuery>| async move {
                    let store = locked(&store);
                    match list(&store, &query) {
                        Ok(traces) => Json(serde_json::json!({ "traces": traces })).into_response(),
                        Err(response) => response,
                    }
                },
            ),
        )
        .route(
            "/api/traces/{trace_id}",
            axum::routing::get(
                |State(store): State<Arc<Mutex<TraceStore>>>, UrlPath(trace_id): UrlPath<String>| async move {
                    let store = locked(&store);
                    match store.get(&trace_id.to_ascii_lowercase()) {
                        Some(trace) => Json(trace).into_response(),
                        None => (
                            StatusCode::NOT_FOUND,
                            Json(serde_json::json!({"error": format!("no trace {trace_id}")})),
                        )
                            .into_response(),
                    }
                },
            ),
        )
        .route(
            "/",
            axum::routing::get(
                |State(store): State<Arc<Mutex<TraceStore>>>, Query(query): Query<ListQuery>| async move {
                    let store = locked(&store);
                    match list(&store, &query) {
                        Ok(traces) => Html(render_html(&traces)).into_response(),
                        Err(response) => response,
                    }
                },
            ),
        )
        .with_state(store)
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Each trace as an indented span tree: service, span name, duration, attributes.
pub fn render_html(traces: &[TraceRecord]) -> String {
    let mut html = String::from(
        "<!doctype html><meta charset=utf-8><title>STAR traces</title>\
         <style>body{font:14px monospace;margin:1em}details{margin:.5em 0}\
         .svc{color:#06c}.dur{color:#777}</style><h1>STAR traces (newest first)</h1>",
    );
    for trace in traces {
        let _ = write!(
            html,
            "<details><summary>{} — {} span(s): {}</summary><pre>",
            escape(&trace.trace_id),
            trace.spans.len(),
            escape(&trace.services.join(", "))
        );
        let mut children: HashMap<&str, Vec<&SpanRecord>> = HashMap::new();
        for span in &trace.spans {
            if let Some(parent) = span.parent_span_id.as_deref() {
                children.entry(parent).or_default().push(span);
            }
        }
        let ids: std::collections::HashSet<&str> =
            trace.spans.iter().map(|s| s.span_id.as_str()).collect();
        // Roots: no parent, or a parent not (yet) received.
        let mut stack: Vec<(&SpanRecord, usize)> = trace
            .spans
            .iter()
            .filter(|s| s.parent_span_id.as_deref().is_none_or(|p| !ids.contains(p)))
            .map(|s| (s, 0))
            .collect();
        stack.reverse();
        while let Some((span, depth)) = stack.pop() {
            let attrs: Vec<String> = span
                .attributes
                .iter()
                .filter(|(k, _)| !k.starts_with("code.") && !k.starts_with("thread."))
                .map(|(k, v)| format!("{k}={v}"))
                .collect();
            let _ = writeln!(
                html,
                "{}<span class=svc>{}</span> {} <span class=dur>{:.3} ms</span> {}",
                "  ".repeat(depth),
                escape(&span.service),
                escape(&span.name),
                span.duration_ns as f64 / 1e6,
                escape(&attrs.join(" "))
            );
            let mut kids = children.remove(span.span_id.as_str()).unwrap_or_default();
            kids.sort_by_key(|c| std::cmp::Reverse(c.start_unix_nano));
            stack.extend(kids.into_iter().map(|c| (c, depth + 1)));
        }
        html.push_str("</pre></details>");
    }
    html
}

/// Where and how the trace store serves.
#[derive(Debug)]
pub struct Settings {
    /// Where OTLP/gRPC exports are received.
    pub otlp_listen: SocketAddr,
    /// Where the trace view (`/`) and its JSON API (`/api/traces`) are served.
    pub http_listen: SocketAddr,
    /// Traces kept in memory; the oldest is dropped first.
    pub max_traces: usize,
    /// Every span received is appended to this JSON-lines file.
    pub spans_out: Option<PathBuf>,
    pub server: ServerSettings,
}

/// Serves until a shutdown signal.
pub async fn serve(args: Settings) -> anyhow::Result<()> {
    let spans_out = match &args.spans_out {
        Some(path) => {
            if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("cannot create {}", dir.display()))?;
            }
            let file = std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(path)
                .with_context(|| format!("cannot open --spans-out {}", path.display()))?;
            Some(Arc::new(Mutex::new(file)))
        }
        None => None,
    };
    let store = Arc::new(Mutex::new(TraceStore::new(args.max_traces)));
    args.server
        .auth
        .check_bind(args.http_listen, None, false)
        .context("--http-listen")?;
    let http = tokio::net::TcpListener::bind(args.http_listen)
        .await
        .with_context(|| format!("failed to bind --http-listen {}", args.http_listen))?;
    let server = GrpcServer::bind(args.otlp_listen, args.server).await?;
    tracing::info!(otlp = %server.local_addr(), http = %http.local_addr()?, "serving traces");
    let app = http_app(Arc::clone(&store));
    tokio::spawn(async move {
        if let Err(e) = axum::serve(http, app).await {
            tracing::error!(error = %e, "the trace view stopped");
        }
    });
    let receiver = Receiver { store, spans_out };
    server
        .serve(
            tonic::service::Routes::new(TraceServiceServer::new(receiver)),
            &[SERVICE_NAME],
            shutdown_signal(),
        )
        .await
}

#[cfg(test)]
mod tests {
    use super::*;
    use opentelemetry_proto::tonic::resource::v1::Resource;
    use opentelemetry_proto::tonic::trace::v1::{ResourceSpans, ScopeSpans, Span};

    fn kv(key: &str, value: any_value::Value) -> KeyValue {
        KeyValue {
            key: key.to_owned(),
            value: Some(AnyValue { value: Some(value) }),
            ..Default::default()
        }
    }

    fn export(service: &str, spans: Vec<Span>) -> ExportTraceServiceRequest {
        ExportTraceServiceRequest {
            resource_spans: vec![ResourceSpans {
                resource: Some(Resource {
                    attributes: vec![kv(
                        "service.name",
                        any_value::Value::StringValue(service.into()),
                    )],
                    ..Default::default()
                }),
                scope_spans: vec![ScopeSpans {
                    spans,
                    ..Default::default()
                }],
                ..Default::default()
            }],
        }
    }

    fn span(trace: u8, id: u8, parent: Option<u8>, name: &str) -> Span {
        Span {
            trace_id: vec![trace; 16],
            span_id: vec![id; 8],
            parent_span_id: parent.map(|p| vec![p; 8]).unwrap_or_default(),
            name: name.to_owned(),
            start_time_unix_nano: 1_000,
            end_time_unix_nano: 3_500,
            attributes: vec![kv("step", any_value::Value::IntValue(7))],
            ..Default::default()
        }
    }

    #[test]
    fn spans_keep_their_service_parent_duration_and_attributes() {
        let (spans, rejected) = spans_of(&export("star-sim", vec![span(1, 2, Some(3), "rpc")]));
        assert_eq!(rejected, 0);
        assert_eq!(
            spans,
            vec![SpanRecord {
                trace_id: "01".repeat(16),
                span_id: "02".repeat(8),
                parent_span_id: Some("03".repeat(8)),
                service: "star-sim".into(),
                name: "rpc".into(),
                start_unix_nano: 1_000,
                duration_ns: 2_500,
                attributes: [("step".to_owned(), serde_json::json!(7))]
                    .into_iter()
                    .collect(),
                status_code: 0,
            }]
        );
    }

    #[test]
    fn spans_with_malformed_ids_are_counted_as_rejected() {
        let mut short = span(1, 2, None, "short trace id");
        short.trace_id.truncate(15);
        let zero = span(0, 2, None, "all-zero trace id");
        let mut bad_parent = span(1, 2, None, "parent of 3 bytes");
        bad_parent.parent_span_id = vec![1, 2, 3];
        let good = span(1, 4, None, "good");
        let (spans, rejected) = spans_of(&export("x", vec![short, zero, bad_parent, good]));
        assert_eq!(rejected, 3);
        assert_eq!(spans.len(), 1);
        assert_eq!(spans[0].name, "good");
    }

    #[test]
    fn the_store_groups_by_trace_lists_newest_first_and_drops_the_oldest() {
        let mut store = TraceStore::new(2);
        for (service, trace, id) in [("a", 1, 1), ("b", 1, 2), ("a", 2, 3), ("c", 3, 4)] {
            let (spans, _) = spans_of(&export(service, vec![span(trace, id, None, "s")]));
            spans.into_iter().for_each(|s| store.insert(s));
        }
        assert!(
            store.get(&"01".repeat(16)).is_none(),
            "trace 1 was the oldest of three"
        );
        let newest = store.newest(10, None);
        let ids: Vec<&str> = newest.iter().map(|t| t.trace_id.as_str()).collect();
        assert_eq!(ids, vec!["03".repeat(16), "02".repeat(16)]);
        assert_eq!(store.newest(10, Some("a")).len(), 1);
        assert_eq!(store.newest(1, None).len(), 1);
    }

    #[test]
    fn a_list_limit_out_of_range_is_a_bad_request() {
        let store = TraceStore::new(4);
        for limit in [0, MAX_LIST + 1] {
            let query = ListQuery {
                limit: Some(limit),
                service: None,
            };
            let response = list(&store, &query).unwrap_err();
            assert_eq!(response.status(), StatusCode::BAD_REQUEST);
        }
    }

    #[test]
    fn the_view_nests_children_under_parents_and_escapes_names() {
        let (spans, _) = spans_of(&export(
            "svc",
            vec![span(1, 1, None, "root<step>"), span(1, 2, Some(1), "child")],
        ));
        let trace = record(&spans[0].trace_id.clone(), &spans);
        let html = render_html(&[trace]);
        assert!(html.contains("root&lt;step&gt;"));
        let root = html.find("root&lt;").unwrap();
        let child = html.find("  <span class=svc>svc</span> child").unwrap();
        assert!(
            child > root,
            "the child is indented below its parent: {html}"
        );
    }
}
