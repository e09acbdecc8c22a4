//! Trace context crosses a call: a client on a [`star_runtime::TracedChannel`] sends the
//! calling span's W3C `traceparent`, and the server's RPC span continues that trace.
use opentelemetry::trace::{TraceContextExt as _, TracerProvider as _};
use star_proto::pb;
use star_proto::pb::forecast_client::ForecastClient;
use star_proto::pb::forecast_server::{Forecast, ForecastServer};
use star_runtime::{ServerSettings, spawn_test_server, traced};
use std::sync::{Arc, Mutex};
use tonic::service::Routes;
use tonic::{Request, Response, Status};
use tracing::Instrument as _;
use tracing_opentelemetry::OpenTelemetrySpanExt as _;
use tracing_subscriber::layer::SubscriberExt as _;

fn trace_id(span: &tracing::Span) -> opentelemetry::trace::TraceId {
    span.context().span().span_context().trace_id()
}

/// Records the trace its handler ran in.
#[derive(Clone, Default)]
struct RecordingForecast {
    seen: Arc<Mutex<Vec<opentelemetry::trace::TraceId>>>,
}

#[tonic::async_trait]
impl Forecast for RecordingForecast {
    async fn predict(
        &self,
        _: Request<pb::PredictRequest>,
    ) -> Result<Response<pb::PredictResponse>, Status> {
        self.seen
            .lock()
            .unwrap()
            .push(trace_id(&tracing::Span::current()));
        Ok(Response::new(pb::PredictResponse::default()))
    }

    async fn observe_volumes(
        &self,
        _: Request<pb::ObserveVolumesRequest>,
    ) -> Result<Response<pb::ObserveVolumesResponse>, Status> {
        Ok(Response::new(pb::ObserveVolumesResponse { window_len: 1 }))
    }
}

#[tokio::test]
async fn a_traced_client_call_continues_the_callers_trace_on_the_server() {
    opentelemetry::global::set_text_map_propagator(
        opentelemetry_sdk::propagation::TraceContextPropagator::new(),
    );
    let provider = opentelemetry_sdk::trace::SdkTracerProvider::builder().build();
    let subscriber = tracing_subscriber::registry()
        .with(tracing_opentelemetry::layer().with_tracer(provider.tracer("test")));
    tracing::subscriber::set_global_default(subscriber).unwrap();

    let service = RecordingForecast::default();
    let server = spawn_test_server(
        Routes::new(ForecastServer::new(service.clone())),
        &["star.v1.Forecast"],
        ServerSettings::default(),
    )
    .await
    .unwrap();
    let channel = server.channel().await.unwrap();

    let step = tracing::info_span!("decision_step", step = 1);
    let caller = trace_id(&step);
    assert_ne!(caller, opentelemetry::trace::TraceId::INVALID);
    let mut client = ForecastClient::new(traced(channel.clone()));
    client
        .predict(pb::PredictRequest::default())
        .instrument(step.clone())
        .await
        .unwrap();
    // A plain channel carries nothing: the server starts a trace of its own.
    let mut untraced = ForecastClient::new(channel);
    untraced
        .predict(pb::PredictRequest::default())
        .instrument(step)
        .await
        .unwrap();

    let seen = service.seen.lock().unwrap().clone();
    assert_eq!(seen.len(), 2);
    assert_eq!(seen[0], caller, "the server span joins the caller's trace");
    assert_ne!(seen[1], caller, "without propagation the traces are apart");
}
