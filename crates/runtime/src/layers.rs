//! Tower layers of the gRPC server stack, outermost first:
//! [`RpcTraceLayer`] → [`GrpcErrorLayer`] → [`AdmissionLayer`] (concurrency limit, shedding;
//! health and reflection pass) → [`DeadlineLayer`] → services.
use futures::future::BoxFuture;
use opentelemetry::propagation::{Extractor, Injector};
use std::task::{Context, Poll};
use std::time::{Duration, Instant};
use tonic::body::Body;
use tower::{BoxError, Layer, Service};
use tracing::Instrument as _;
use tracing_opentelemetry::OpenTelemetrySpanExt as _;

type HttpResponse = http::Response<Body>;

/// Parses a `grpc-timeout` header value ("100m", "5S", …) into a duration.
pub(crate) fn parse_grpc_timeout(value: &str) -> Option<Duration> {
    if value.is_empty() || value.len() > 9 {
        return None;
    }
    let (digits, unit) = value.split_at(value.len() - 1);
    let amount: u64 = digits.parse().ok()?;
    Some(match unit {
        "H" => Duration::from_secs(amount.checked_mul(3600)?),
        "M" => Duration::from_secs(amount.checked_mul(60)?),
        "S" => Duration::from_secs(amount),
        "m" => Duration::from_millis(amount),
        "u" => Duration::from_micros(amount),
        "n" => Duration::from_nanos(amount),
        _ => return None,
    })
}

/// The boxed answer of one call, as every layer of this stack returns it.
pub type CallFuture = BoxFuture<'static, Result<HttpResponse, BoxError>>;

/// What one layer of the stack does around a call: it may look at the request, must pass it
/// on through `next` (the services below), and shapes the answer. The layers differ only in
/// this; [`CallLayer`] and [`CallService`] are the tower plumbing they share.
pub trait AroundCall: Clone {
    fn around<B>(
        &self,
        req: http::Request<B>,
        next: impl FnOnce(http::Request<B>) -> CallFuture,
    ) -> CallFuture;
}

/// A tower layer that runs `A` around every call.
#[derive(Debug, Clone, Default)]
pub struct CallLayer<A>(A);

impl<A> CallLayer<A> {
    /// The layer that runs `around` around every call.
    pub fn of(around: A) -> Self {
        Self(around)
    }
}

impl<S, A: AroundCall> Layer<S> for CallLayer<A> {
    type Service = CallService<S, A>;
    fn layer(&self, inner: S) -> Self::Service {
        CallService {
            inner,
            around: self.0.clone(),
        }
    }
}

#[derive(Debug, Clone)]
pub struct CallService<S, A> {
    inner: S,
    around: A,
}

impl<S, B, A> Service<http::Request<B>> for CallService<S, A>
where
    S: Service<http::Request<B>, Response = HttpResponse>,
    S::Error: Into<BoxError>,
    S::Future: Send + 'static,
    A: AroundCall,
{
    type Response = HttpResponse;
    type Error = BoxError;
    type Future = CallFuture;

    fn poll_ready(&mut self, cx: &mut Context<'_>) -> Poll<Result<(), Self::Error>> {
        // Readiness errors surface from `call` (load shedding reports them there).
        self.inner.poll_ready(cx).map_err(Into::into)
    }

    fn call(&mut self, req: http::Request<B>) -> Self::Future {
        let inner = &mut self.inner;
        self.around.around(req, |req| {
            let fut = inner.call(req);
            Box::pin(async move { fut.await.map_err(Into::into) })
        })
    }
}

/// Bounds each call by the earlier of the client's `grpc-timeout` and the server default,
/// answering DEADLINE_EXCEEDED when it passes.
#[derive(Debug, Clone)]
pub struct Deadline {
    default: Duration,
}

pub type DeadlineLayer = CallLayer<Deadline>;

impl DeadlineLayer {
    pub fn new(default: Duration) -> Self {
        CallLayer(Deadline { default })
    }
}

impl AroundCall for Deadline {
    fn around<B>(
        &self,
        req: http::Request<B>,
        next: impl FnOnce(http::Request<B>) -> CallFuture,
    ) -> CallFuture {
        let client = req
            .headers()
            .get("grpc-timeout")
            .and_then(|v| v.to_str().ok())
            .and_then(parse_grpc_timeout);
        let limit = client.map_or(self.default, |c| c.min(self.default));
        let fut = next(req);
        Box::pin(async move {
            match tokio::time::timeout(limit, fut).await {
                Ok(result) => result,
                Err(_) => Ok(tonic::Status::deadline_exceeded(format!(
                    "deadline of {limit:?} exceeded"
                ))
                .into_http()),
            }
        })
    }
}

/// Counts events and writes one WARN line per second at most, with the count since the
/// last line: a flood of shed or rejected calls leaves a trace without a line per call.
#[derive(Debug)]
pub struct RateLimitedLog {
    what: &'static str,
    state: std::sync::Mutex<(u64, Option<Instant>)>,
}

impl RateLimitedLog {
    pub const INTERVAL: Duration = Duration::from_secs(1);

    pub const fn new(what: &'static str) -> Self {
        Self {
            what,
            state: std::sync::Mutex::new((0, None)),
        }
    }

    /// Counts one event; returns the count written if this call wrote the line.
    pub fn note(&self, detail: &str) -> Option<u64> {
        let mut state = self
            .state
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        state.0 += 1;
        let due = state.1.is_none_or(|at| at.elapsed() >= Self::INTERVAL);
        if !due {
            return None;
        }
        let count = std::mem::take(&mut state.0);
        state.1 = Some(Instant::now());
        tracing::warn!(count, last = %detail, "{} (count since the last such line)", self.what);
        Some(count)
    }
}

/// The paths of the services that answer whatever the load: health probes must see a busy
/// server as alive, and reflection is metadata.
fn is_exempt(path: &str) -> bool {
    path.starts_with("/grpc.health.v1.Health/") || path.starts_with("/grpc.reflection.")
}

/// Admits at most `limit` calls at once and sheds the rest at once with RESOURCE_EXHAUSTED
/// naming the limit (queueing them would only make every caller late); health and
/// reflection calls are never counted or shed.
#[derive(Debug, Clone)]
pub struct Admission {
    permits: std::sync::Arc<tokio::sync::Semaphore>,
    limit: usize,
}

pub type AdmissionLayer = CallLayer<Admission>;

static SHED: RateLimitedLog = RateLimitedLog::new("calls shed: concurrency limit reached");

impl AdmissionLayer {
    pub fn new(limit: usize) -> Self {
        CallLayer(Admission {
            permits: std::sync::Arc::new(tokio::sync::Semaphore::new(limit)),
            limit,
        })
    }
}

impl AroundCall for Admission {
    fn around<B>(
        &self,
        req: http::Request<B>,
        next: impl FnOnce(http::Request<B>) -> CallFuture,
    ) -> CallFuture {
        if is_exempt(req.uri().path()) {
            return next(req);
        }
        match std::sync::Arc::clone(&self.permits).try_acquire_owned() {
            Ok(permit) => {
                let fut = next(req);
                let in_flight = metrics::gauge!("star_rpc_in_flight");
                in_flight.increment(1.0);
                Box::pin(async move {
                    let result = fut.await;
                    drop(permit);
                    in_flight.decrement(1.0);
                    result
                })
            }
            Err(_) => {
                SHED.note(req.uri().path());
                metrics::counter!("star_rpc_shed_total", "method" => req.uri().path().to_owned())
                    .increment(1);
                let limit = self.limit;
                Box::pin(async move {
                    Ok(tonic::Status::resource_exhausted(format!(
                        "server overloaded: {limit} calls in flight (max-concurrent-requests); \
                         retry with backoff"
                    ))
                    .into_http())
                })
            }
        }
    }
}

/// Longest grpc-message this server sends: messages may quote what the caller sent, and a
/// caller's megabyte must not come back as a megabyte trailer.
pub const MAX_STATUS_MESSAGE_BYTES: usize = 512;

/// `message` cut to at most `max` bytes on a character boundary, marked when cut.
pub fn truncate_message(message: &str, max: usize) -> std::borrow::Cow<'_, str> {
    if message.len() <= max {
        return message.into();
    }
    let mut end = max.saturating_sub(3);
    while !message.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}...", &message[..end]).into()
}

static REJECTED: RateLimitedLog = RateLimitedLog::new("calls rejected as invalid");

/// Turns errors of the layers below into gRPC statuses (anything unexpected INTERNAL with
/// the cause logged, not sent), answers an undecodable body INVALID_ARGUMENT (tonic says
/// INTERNAL: the fault is the caller's), caps every status message at
/// [`MAX_STATUS_MESSAGE_BYTES`], and logs rejected calls, rate-limited.
#[derive(Debug, Clone, Copy, Default)]
pub struct GrpcErrors;

pub type GrpcErrorLayer = CallLayer<GrpcErrors>;

/// What tonic's codec says when a body does not decode (its status is INTERNAL).
const DECODE_FAILURE: &str = "failed to decode";
/// What tonic says when a body is over the decoding limit (its status is OUT_OF_RANGE).
const TOO_LARGE: &str = "decoded message length too large";

fn shape_status(response: &mut HttpResponse, path: &str) {
    // Errors answered before any message carry their status in the headers.
    let Some(status) = tonic::Status::from_header_map(response.headers()) else {
        return;
    };
    let decode_failure =
        status.code() == tonic::Code::Internal && status.message().contains(DECODE_FAILURE);
    // tonic's OUT_OF_RANGE for a body over max_decoding_message_size: a limit, so say which.
    let too_large =
        status.code() == tonic::Code::OutOfRange && status.message().contains(TOO_LARGE);
    let capped = truncate_message(status.message(), MAX_STATUS_MESSAGE_BYTES);
    let shaped = match (decode_failure, capped.len() < status.message().len()) {
        _ if too_large => Some(tonic::Status::resource_exhausted(format!(
            "request body over this server's limit (--max-message-bytes): {capped}"
        ))),
        (true, _) => Some(tonic::Status::invalid_argument(format!(
            "request body does not decode as this method's message: {capped}"
        ))),
        (false, true) => Some(tonic::Status::new(status.code(), capped.into_owned())),
        (false, false) => None,
    };
    let code = shaped.as_ref().map_or(status.code(), tonic::Status::code);
    if let Some(shaped) = shaped {
        // Re-encoded by tonic, so grpc-message is percent-encoded as the protocol asks.
        let fresh = shaped.into_http::<Body>();
        let headers = response.headers_mut();
        for name in ["grpc-status", "grpc-message"] {
            match fresh.headers().get(name) {
                Some(v) => headers.insert(name, v.clone()),
                None => headers.remove(name),
            };
        }
    }
    if matches!(
        code,
        tonic::Code::InvalidArgument | tonic::Code::OutOfRange | tonic::Code::ResourceExhausted
    ) {
        REJECTED.note(&format!("{path}: {code:?}"));
    }
}

impl AroundCall for GrpcErrors {
    fn around<B>(
        &self,
        req: http::Request<B>,
        next: impl FnOnce(http::Request<B>) -> CallFuture,
    ) -> CallFuture {
        let path = req.uri().path().to_owned();
        let fut = next(req);
        Box::pin(async move {
            match fut.await {
                Ok(mut response) => {
                    shape_status(&mut response, &path);
                    Ok(response)
                }
                Err(e) => {
                    tracing::error!(error = %e, "request failed inside the server stack");
                    Ok(tonic::Status::internal("internal error").into_http())
                }
            }
        })
    }
}

struct HeaderExtractor<'a>(&'a http::HeaderMap);

impl Extractor for HeaderExtractor<'_> {
    fn get(&self, key: &str) -> Option<&str> {
        self.0.get(key).and_then(|v| v.to_str().ok())
    }
    fn keys(&self) -> Vec<&str> {
        self.0.keys().map(http::HeaderName::as_str).collect()
    }
}

struct MetadataInjector<'a>(&'a mut tonic::metadata::MetadataMap);

impl Injector for MetadataInjector<'_> {
    fn set(&mut self, key: &str, value: String) {
        if let (Ok(key), Ok(value)) = (
            tonic::metadata::MetadataKey::from_bytes(key.as_bytes()),
            tonic::metadata::MetadataValue::try_from(value.as_str()),
        ) {
            self.0.insert(key, value);
        }
    }
}

/// Adds the current span's W3C `traceparent` to an outgoing call's metadata.
pub fn inject_trace_context(metadata: &mut tonic::metadata::MetadataMap) {
    let cx = tracing::Span::current().context();
    opentelemetry::global::get_text_map_propagator(|p| {
        p.inject_context(&cx, &mut MetadataInjector(metadata))
    });
}

/// The client side of trace propagation: every call made through a [`TracedChannel`]
/// carries the calling span's W3C `traceparent`, so the server's RPC span joins the caller's
/// trace (one trace per decision step: bridge → Dispatch, bridge → Rebalance → Predict), and
/// the process's bearer token when it has one ([`crate::auth::client_token`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct TraceContextInterceptor;

impl tonic::service::Interceptor for TraceContextInterceptor {
    fn call(
        &mut self,
        mut request: tonic::Request<()>,
    ) -> Result<tonic::Request<()>, tonic::Status> {
        inject_trace_context(request.metadata_mut());
        if let Some(token) = crate::auth::client_token() {
            request
                .metadata_mut()
                .insert("authorization", token.clone());
        }
        Ok(request)
    }
}

/// A channel whose calls carry the caller's trace context.
pub type TracedChannel = tonic::service::interceptor::InterceptedService<
    tonic::transport::Channel,
    TraceContextInterceptor,
>;

/// `channel` with trace propagation: pass it to a generated client's `new`.
pub fn traced(channel: tonic::transport::Channel) -> TracedChannel {
    tonic::service::interceptor::InterceptedService::new(channel, TraceContextInterceptor)
}

/// One span per RPC, parented on the caller's `traceparent`, and one structured event with
/// the method, gRPC status and duration when it ends: the per-RPC rate/error/latency record.
#[derive(Debug, Clone, Copy, Default)]
pub struct RpcTrace;

pub type RpcTraceLayer = CallLayer<RpcTrace>;

impl AroundCall for RpcTrace {
    fn around<B>(
        &self,
        req: http::Request<B>,
        next: impl FnOnce(http::Request<B>) -> CallFuture,
    ) -> CallFuture {
        let method = req.uri().path().to_owned();
        let parent = opentelemetry::global::get_text_map_propagator(|p| {
            p.extract(&HeaderExtractor(req.headers()))
        });
        let span = tracing::info_span!("rpc", rpc.method = %method, otel.kind = "server");
        let _ = span.set_parent(parent);
        let started = Instant::now();
        let fut = next(req);
        Box::pin(
            async move {
                let result = fut.await;
                // Errors answered before any message carry grpc-status in the headers; a
                // successful unary reply carries it in the trailers, i.e. OK.
                let status = match &result {
                    Ok(r) => r
                        .headers()
                        .get("grpc-status")
                        .and_then(|v| v.to_str().ok())
                        .unwrap_or("0")
                        .to_owned(),
                    Err(_) => "transport".to_owned(),
                };
                let elapsed = started.elapsed();
                tracing::debug!(
                    rpc.method = %method,
                    grpc.status = %status,
                    duration_ms = elapsed.as_secs_f64() * 1e3,
                    "rpc finished"
                );
                // A path no service serves (UNIMPLEMENTED) is labelled "other": a caller's
                // made-up paths must not grow the label set without bound.
                let label = if status == "12" {
                    "other".to_owned()
                } else {
                    method
                };
                metrics::histogram!("star_rpc_duration_seconds", "method" => label.clone())
                    .record(elapsed.as_secs_f64());
                metrics::counter!("star_rpc_requests_total", "method" => label, "status" => status)
                    .increment(1);
                result
            }
            .instrument(span),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tower::ServiceExt as _;

    fn grpc_status(response: &HttpResponse) -> Option<&str> {
        response
            .headers()
            .get("grpc-status")
            .and_then(|v| v.to_str().ok())
    }

    /// A handler that never answers, behind the deadline layer.
    fn never_answers(
        default: Duration,
    ) -> CallService<
        impl Service<http::Request<()>, Response = HttpResponse, Error = BoxError, Future = impl Send>,
        Deadline,
    > {
        DeadlineLayer::new(default).layer(tower::service_fn(|_req: http::Request<()>| async {
            std::future::pending::<Result<HttpResponse, BoxError>>().await
        }))
    }

    /// `request` through a handler that never answers, behind a deadline layer whose server
    /// default is `default`: the response, and how long it took. In real time (tokio's paused
    /// clock would need its `test-util` feature, and that one feature made the light build
    /// compile most of the workspace again); whichever deadline fired is told apart by a
    /// 600-fold gap, so a loaded machine cannot blur it.
    async fn deadline_response(
        default: Duration,
        request: http::Request<()>,
    ) -> (HttpResponse, Duration) {
        let started = std::time::Instant::now();
        let response = tokio::time::timeout(Duration::from_secs(120), {
            never_answers(default).oneshot(request)
        })
        .await
        .expect("neither deadline fired within two minutes")
        .unwrap();
        (response, started.elapsed())
    }

    #[tokio::test]
    async fn callers_deadline_wins_when_earlier() {
        let request = http::Request::builder()
            .header("grpc-timeout", "100m")
            .body(())
            .unwrap();
        let (response, took) = deadline_response(Duration::from_secs(60), request).await;
        assert_eq!(grpc_status(&response), Some("4"), "DEADLINE_EXCEEDED");
        assert!(
            took >= Duration::from_millis(100),
            "fired before the caller's 100 ms: {took:?}"
        );
        assert!(
            took < Duration::from_secs(60),
            "the server's 60 s fired, not the caller's 100 ms"
        );
    }

    #[tokio::test]
    async fn server_default_caps_a_later_caller_deadline() {
        let request = http::Request::builder()
            .header("grpc-timeout", "1H")
            .body(())
            .unwrap();
        let (response, took) = deadline_response(Duration::from_millis(100), request).await;
        assert_eq!(grpc_status(&response), Some("4"), "DEADLINE_EXCEEDED");
        assert!(
            took >= Duration::from_millis(100),
            "fired before the server's 100 ms: {took:?}"
        );
    }

    /// A handler that answers with `status` before any message, as tonic does for errors.
    fn answers(
        status: tonic::Status,
    ) -> impl Service<
        http::Request<()>,
        Response = HttpResponse,
        Error = BoxError,
        Future = impl Send,
    > + Clone {
        tower::service_fn(move |_req: http::Request<()>| {
            let status = status.clone();
            async move { Ok::<_, BoxError>(status.into_http()) }
        })
    }

    fn call_to(path: &str) -> http::Request<()> {
        http::Request::builder().uri(path).body(()).unwrap()
    }

    #[tokio::test]
    async fn stack_errors_become_internal_and_undecodable_bodies_invalid_argument() {
        let failing = tower::service_fn(|_req: http::Request<()>| async {
            Err::<HttpResponse, BoxError>("boom".into())
        });
        let response = GrpcErrorLayer::default()
            .layer(failing)
            .oneshot(http::Request::new(()))
            .await
            .unwrap();
        assert_eq!(grpc_status(&response), Some("13"), "INTERNAL");
        // What tonic's codec answers for a body that is not the method's message.
        let undecodable = answers(tonic::Status::internal(
            "failed to decode Protobuf message: buffer underflow",
        ));
        let response = GrpcErrorLayer::default()
            .layer(undecodable)
            .oneshot(call_to("/star.v1.Dispatcher/Dispatch"))
            .await
            .unwrap();
        let status = tonic::Status::from_header_map(response.headers()).unwrap();
        assert_eq!(status.code(), tonic::Code::InvalidArgument);
        assert!(
            status.message().contains("does not decode"),
            "{}",
            status.message()
        );
        // A real INTERNAL stays INTERNAL.
        let response = GrpcErrorLayer::default()
            .layer(answers(tonic::Status::internal("model not loaded")))
            .oneshot(call_to("/x"))
            .await
            .unwrap();
        assert_eq!(grpc_status(&response), Some("13"));
    }

    #[tokio::test]
    async fn a_callers_megabyte_does_not_come_back_as_a_megabyte_trailer() {
        let huge = "x".repeat(1 << 20);
        let response = GrpcErrorLayer::default()
            .layer(answers(tonic::Status::invalid_argument(format!(
                "policy: unknown policy '{huge}'"
            ))))
            .oneshot(call_to("/star.v1.RebalancingPolicy/Rebalance"))
            .await
            .unwrap();
        let status = tonic::Status::from_header_map(response.headers()).unwrap();
        assert_eq!(status.code(), tonic::Code::InvalidArgument);
        assert!(status.message().len() <= MAX_STATUS_MESSAGE_BYTES);
        assert!(status.message().starts_with("policy: unknown policy 'xxx"));
        assert!(status.message().ends_with("..."));
        // Short messages pass as they are, multi-byte characters are cut on a boundary.
        assert_eq!(truncate_message("short", 512), "short");
        assert_eq!(truncate_message("ééééé", 7), "éé...");
    }

    #[tokio::test]
    async fn admission_sheds_past_the_limit_but_never_health_or_reflection() {
        let (release, released) = tokio::sync::watch::channel(false);
        let blocking = tower::service_fn(move |_req: http::Request<()>| {
            let mut released = released.clone();
            async move {
                let _ = released.wait_for(|r| *r).await;
                Ok::<_, BoxError>(tonic::Status::ok("").into_http())
            }
        });
        let admission = AdmissionLayer::new(2);
        let busy = |path: &str| admission.layer(blocking.clone()).oneshot(call_to(path));
        let first = tokio::spawn(busy("/star.v1.Dispatcher/Dispatch"));
        let second = tokio::spawn(busy("/star.v1.Dispatcher/Dispatch"));
        for _ in 0..10 {
            tokio::task::yield_now().await;
        }
        // Both permits are held: the third call is shed at once, naming the limit.
        let shed =
            tokio::time::timeout(Duration::from_secs(5), busy("/star.v1.Dispatcher/Dispatch"))
                .await
                .expect("shed at once, not queued")
                .unwrap();
        let status = tonic::Status::from_header_map(shed.headers()).unwrap();
        assert_eq!(status.code(), tonic::Code::ResourceExhausted);
        assert!(
            status.message().contains("2 calls in flight"),
            "{}",
            status.message()
        );
        // Health and reflection pass while the server is full (their handler here blocks
        // too, so passing means they were not shed: they are still pending).
        for path in [
            "/grpc.health.v1.Health/Check",
            "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo",
        ] {
            let pending = tokio::time::timeout(Duration::from_millis(50), busy(path)).await;
            assert!(pending.is_err(), "{path} was admitted past the limit");
        }
        release.send(true).unwrap();
        for call in [first, second] {
            assert_eq!(grpc_status(&call.await.unwrap().unwrap()), Some("0"));
        }
        // Permits come back when calls end.
        assert_eq!(
            grpc_status(&busy("/star.v1.Dispatcher/Dispatch").await.unwrap()),
            Some("0")
        );
    }

    #[test]
    fn a_flood_of_events_writes_one_line_per_interval() {
        let log = RateLimitedLog::new("test events");
        assert_eq!(log.note("a"), Some(1), "the first event is written");
        let written: Vec<u64> = (0..1000).filter_map(|_| log.note("b")).collect();
        assert!(
            written.is_empty(),
            "within the interval nothing more is written"
        );
    }

    #[test]
    fn grpc_timeout_units() {
        assert_eq!(parse_grpc_timeout("100m"), Some(Duration::from_millis(100)));
        assert_eq!(parse_grpc_timeout("5S"), Some(Duration::from_secs(5)));
        assert_eq!(parse_grpc_timeout("2M"), Some(Duration::from_secs(120)));
        assert_eq!(parse_grpc_timeout("1H"), Some(Duration::from_secs(3600)));
        assert_eq!(parse_grpc_timeout("7u"), Some(Duration::from_micros(7)));
        assert_eq!(parse_grpc_timeout("9n"), Some(Duration::from_nanos(9)));
        assert_eq!(parse_grpc_timeout("10x"), None);
        assert_eq!(parse_grpc_timeout("m"), None);
        assert_eq!(parse_grpc_timeout("1234567890S"), None);
    }
}
