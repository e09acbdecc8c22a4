//! Tower layers of the gRPC server stack, outermost first:
//! [`RpcTraceLayer`] → [`GrpcErrorLayer`] → load shed → global concurrency limit → [`DeadlineLayer`] → services.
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

/// Turns errors of the layers below into gRPC statuses: load shedding becomes
/// RESOURCE_EXHAUSTED, anything else INTERNAL with the cause logged, not sent.
#[derive(Debug, Clone, Copy, Default)]
pub struct GrpcErrors;

pub type GrpcErrorLayer = CallLayer<GrpcErrors>;

impl AroundCall for GrpcErrors {
    fn around<B>(
        &self,
        req: http::Request<B>,
        next: impl FnOnce(http::Request<B>) -> CallFuture,
    ) -> CallFuture {
        let fut = next(req);
        Box::pin(async move {
            match fut.await {
                Ok(response) => Ok(response),
                Err(e) if e.is::<tower::load_shed::error::Overloaded>() => {
                    tracing::warn!("request shed: concurrency limit reached");
                    Ok(
                        tonic::Status::resource_exhausted("server overloaded; retry with backoff")
                            .into_http(),
                    )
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
/// trace (one trace per decision step: bridge → Dispatch, bridge → Rebalance → Predict).
#[derive(Debug, Clone, Copy, Default)]
pub struct TraceContextInterceptor;

impl tonic::service::Interceptor for TraceContextInterceptor {
    fn call(
        &mut self,
        mut request: tonic::Request<()>,
    ) -> Result<tonic::Request<()>, tonic::Status> {
        inject_trace_context(request.metadata_mut());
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
                tracing::debug!(
                    rpc.method = %method,
                    grpc.status = %status,
                    duration_ms = started.elapsed().as_secs_f64() * 1e3,
                    "rpc finished"
                );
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

    #[tokio::test(start_paused = true)]
    async fn callers_deadline_wins_when_earlier() {
        let request = http::Request::builder()
            .header("grpc-timeout", "50m")
            .body(())
            .unwrap();
        let started = tokio::time::Instant::now();
        let response = never_answers(Duration::from_secs(5))
            .oneshot(request)
            .await
            .unwrap();
        assert_eq!(grpc_status(&response), Some("4"), "DEADLINE_EXCEEDED");
        assert_eq!(started.elapsed(), Duration::from_millis(50));
    }

    #[tokio::test(start_paused = true)]
    async fn server_default_caps_a_later_caller_deadline() {
        let request = http::Request::builder()
            .header("grpc-timeout", "1H")
            .body(())
            .unwrap();
        let started = tokio::time::Instant::now();
        let response = never_answers(Duration::from_secs(5))
            .oneshot(request)
            .await
            .unwrap();
        assert_eq!(grpc_status(&response), Some("4"));
        assert_eq!(started.elapsed(), Duration::from_secs(5));
    }

    #[tokio::test(start_paused = true)]
    async fn overload_becomes_resource_exhausted() {
        let failing = tower::service_fn(|_req: http::Request<()>| async {
            Err::<HttpResponse, BoxError>(Box::new(tower::load_shed::error::Overloaded::new()))
        });
        let response = GrpcErrorLayer::default()
            .layer(failing)
            .oneshot(http::Request::new(()))
            .await
            .unwrap();
        assert_eq!(grpc_status(&response), Some("8"), "RESOURCE_EXHAUSTED");
        let failing = tower::service_fn(|_req: http::Request<()>| async {
            Err::<HttpResponse, BoxError>("boom".into())
        });
        let response = GrpcErrorLayer::default()
            .layer(failing)
            .oneshot(http::Request::new(()))
            .await
            .unwrap();
        assert_eq!(grpc_status(&response), Some("13"), "INTERNAL");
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
