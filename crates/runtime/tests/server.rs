//! The shared server stack against a real loopback connection: health, reflection,
//! deadlines, load shedding and graceful drain.
use star_proto::pb;
use star_proto::pb::forecast_client::ForecastClient;
use star_proto::pb::forecast_server::{Forecast, ForecastServer};
use star_runtime::{ServerSettings, spawn_test_server};
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::{Notify, Semaphore};
use tonic::service::Routes;
use tonic::{Code, Request, Response, Status};

/// A Forecast whose ObserveVolumes blocks until the test releases it: lets a test hold calls
/// in flight deterministically.
#[derive(Clone)]
struct GatedForecast {
    entered: Arc<Semaphore>,
    release: Arc<Notify>,
}

#[tonic::async_trait]
impl Forecast for GatedForecast {
    async fn predict(
        &self,
        _: Request<pb::PredictRequest>,
    ) -> Result<Response<pb::PredictResponse>, Status> {
        Ok(Response::new(pb::PredictResponse {
            model_version: "test".into(),
            ..Default::default()
        }))
    }

    async fn observe_volumes(
        &self,
        _: Request<pb::ObserveVolumesRequest>,
    ) -> Result<Response<pb::ObserveVolumesResponse>, Status> {
        self.entered.add_permits(1);
        self.release.notified().await;
        Ok(Response::new(pb::ObserveVolumesResponse { window_len: 1 }))
    }
}

fn gated() -> (GatedForecast, Routes) {
    let service = GatedForecast {
        entered: Arc::new(Semaphore::new(0)),
        release: Arc::new(Notify::new()),
    };
    (service.clone(), Routes::new(ForecastServer::new(service)))
}

const NAME: &str = "star.v1.Forecast";

fn observe() -> pb::ObserveVolumesRequest {
    pb::ObserveVolumesRequest {
        run_id: "r".into(),
        observed: Some(pb::RegionVolumes::default()),
    }
}

#[tokio::test]
async fn answers_health_for_the_server_and_each_service() {
    let (_, routes) = gated();
    let server = spawn_test_server(routes, &[NAME], ServerSettings::default())
        .await
        .unwrap();
    let mut health =
        tonic_health::pb::health_client::HealthClient::new(server.channel().await.unwrap());
    for service in ["", NAME] {
        let reply = health
            .check(tonic_health::pb::HealthCheckRequest {
                service: service.into(),
            })
            .await
            .unwrap()
            .into_inner();
        assert_eq!(
            reply.status(),
            tonic_health::pb::health_check_response::ServingStatus::Serving,
            "{service:?}"
        );
    }
    let unknown = health
        .check(tonic_health::pb::HealthCheckRequest {
            service: "nope".into(),
        })
        .await
        .unwrap_err();
    assert_eq!(unknown.code(), Code::NotFound);
    server.stop().await.unwrap();
}

#[tokio::test]
async fn reflection_lists_every_star_service() {
    use tonic_reflection::pb::v1::ServerReflectionRequest;
    use tonic_reflection::pb::v1::server_reflection_client::ServerReflectionClient;
    use tonic_reflection::pb::v1::server_reflection_request::MessageRequest;
    use tonic_reflection::pb::v1::server_reflection_response::MessageResponse;

    let (_, routes) = gated();
    let server = spawn_test_server(routes, &[NAME], ServerSettings::default())
        .await
        .unwrap();
    let mut client = ServerReflectionClient::new(server.channel().await.unwrap());
    let request = ServerReflectionRequest {
        host: String::new(),
        message_request: Some(MessageRequest::ListServices(String::new())),
    };
    let mut replies = client
        .server_reflection_info(tokio_stream::iter([request]))
        .await
        .unwrap()
        .into_inner();
    let reply = replies.message().await.unwrap().expect("one reply");
    let Some(MessageResponse::ListServicesResponse(list)) = reply.message_response else {
        panic!("{reply:?}")
    };
    let names: Vec<String> = list.service.into_iter().map(|s| s.name).collect();
    for expected in [
        "star.v1.Dispatcher",
        "star.v1.Forecast",
        "star.v1.RebalancingPolicy",
        "grpc.health.v1.Health",
    ] {
        assert!(
            names.iter().any(|n| n == expected),
            "{expected} missing from {names:?}"
        );
    }
}

#[tokio::test]
async fn server_default_deadline_bounds_calls_without_one() {
    let (_, routes) = gated();
    let settings = ServerSettings {
        request_timeout_ms: 50,
        ..ServerSettings::default()
    };
    let server = spawn_test_server(routes, &[NAME], settings).await.unwrap();
    let mut client = ForecastClient::new(server.channel().await.unwrap());
    let err = client.observe_volumes(observe()).await.unwrap_err();
    assert_eq!(err.code(), Code::DeadlineExceeded, "{err:?}");
    // Fast calls are unaffected.
    assert_eq!(
        client
            .predict(pb::PredictRequest::default())
            .await
            .unwrap()
            .into_inner()
            .model_version,
        "test"
    );
}

#[tokio::test]
async fn excess_calls_are_shed_not_queued() {
    let (service, routes) = gated();
    let settings = ServerSettings {
        max_concurrent_requests: 2,
        ..ServerSettings::default()
    };
    let server = spawn_test_server(routes, &[NAME], settings).await.unwrap();
    let channel = server.channel().await.unwrap();
    let in_flight: Vec<_> = (0..2)
        .map(|_| {
            let mut client = ForecastClient::new(channel.clone());
            tokio::spawn(async move { client.observe_volumes(observe()).await })
        })
        .collect();
    // Both held calls are inside the handler: the limit is reached.
    let _ = service.entered.acquire_many(2).await.unwrap();
    let err = ForecastClient::new(channel.clone())
        .predict(pb::PredictRequest::default())
        .await
        .unwrap_err();
    assert_eq!(err.code(), Code::ResourceExhausted, "{err:?}");
    service.release.notify_waiters();
    for call in in_flight {
        assert_eq!(call.await.unwrap().unwrap().into_inner().window_len, 1);
    }
    // Capacity is back once they finished.
    ForecastClient::new(channel)
        .predict(pb::PredictRequest::default())
        .await
        .unwrap();
}

#[tokio::test]
async fn shutdown_lets_in_flight_calls_finish() {
    let (service, routes) = gated();
    let server = spawn_test_server(routes, &[NAME], ServerSettings::default())
        .await
        .unwrap();
    let mut client = ForecastClient::new(server.channel().await.unwrap());
    let call = tokio::spawn(async move { client.observe_volumes(observe()).await });
    let _ = service.entered.acquire().await.unwrap();
    let stopping = tokio::spawn(server.stop());
    tokio::time::sleep(Duration::from_millis(50)).await;
    assert!(
        !stopping.is_finished(),
        "the server must wait for the in-flight call"
    );
    service.release.notify_waiters();
    assert_eq!(call.await.unwrap().unwrap().into_inner().window_len, 1);
    stopping.await.unwrap().unwrap();
}

#[tokio::test]
async fn drain_deadline_bounds_shutdown() {
    let (service, routes) = gated();
    let settings = ServerSettings {
        shutdown_grace_ms: 100,
        request_timeout_ms: 60_000,
        ..ServerSettings::default()
    };
    let server = spawn_test_server(routes, &[NAME], settings).await.unwrap();
    let mut client = ForecastClient::new(server.channel().await.unwrap());
    let _call = tokio::spawn(async move { client.observe_volumes(observe()).await });
    let _ = service.entered.acquire().await.unwrap();
    // Never released: stop must still return, after the grace period.
    tokio::time::timeout(Duration::from_secs(10), server.stop())
        .await
        .expect("stop returns")
        .unwrap();
}
