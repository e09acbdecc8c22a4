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

/// The services a reflection reply lists, asked in v1 or v1alpha.
macro_rules! listed_services {
    ($version:ident, $channel:expr) => {{
        use tonic_reflection::pb::$version::ServerReflectionRequest;
        use tonic_reflection::pb::$version::server_reflection_client::ServerReflectionClient;
        use tonic_reflection::pb::$version::server_reflection_request::MessageRequest;
        use tonic_reflection::pb::$version::server_reflection_response::MessageResponse;
        let request = ServerReflectionRequest {
            host: String::new(),
            message_request: Some(MessageRequest::ListServices(String::new())),
        };
        let mut replies = ServerReflectionClient::new($channel)
            .server_reflection_info(tokio_stream::iter([request]))
            .await
            .unwrap()
            .into_inner();
        let reply = replies.message().await.unwrap().expect("one reply");
        let Some(MessageResponse::ListServicesResponse(list)) = reply.message_response else {
            panic!("{reply:?}")
        };
        let mut names: Vec<String> = list.service.into_iter().map(|s| s.name).collect();
        names.sort();
        names
    }};
}

#[tokio::test]
async fn reflection_speaks_v1_and_v1alpha_and_lists_what_this_server_serves() {
    let (_, routes) = gated();
    let server = spawn_test_server(routes, &[NAME], ServerSettings::default())
        .await
        .unwrap();
    let channel = server.channel().await.unwrap();
    let expected = vec!["grpc.health.v1.Health".to_owned(), NAME.to_owned()];
    assert_eq!(listed_services!(v1, channel.clone()), expected);
    assert_eq!(
        listed_services!(v1alpha, channel),
        expected,
        "v1alpha clients"
    );
}

#[tokio::test]
async fn health_answers_while_every_slot_is_busy() {
    let (service, routes) = gated();
    let settings = ServerSettings {
        max_concurrent_requests: 1,
        ..ServerSettings::default()
    };
    let server = spawn_test_server(routes, &[NAME], settings).await.unwrap();
    let channel = server.channel().await.unwrap();
    let mut held = ForecastClient::new(channel.clone());
    let call = tokio::spawn(async move { held.observe_volumes(observe()).await });
    let _ = service.entered.acquire().await.unwrap();
    let mut health = tonic_health::pb::health_client::HealthClient::new(channel.clone());
    for _ in 0..3 {
        let reply = health
            .check(tonic_health::pb::HealthCheckRequest {
                service: NAME.into(),
            })
            .await
            .expect("a liveness probe is not shed");
        assert_eq!(
            reply.into_inner().status(),
            tonic_health::pb::health_check_response::ServingStatus::Serving
        );
    }
    let shed = ForecastClient::new(channel)
        .predict(pb::PredictRequest::default())
        .await
        .unwrap_err();
    assert_eq!(shed.code(), Code::ResourceExhausted);
    service.release.notify_waiters();
    call.await.unwrap().unwrap();
}

#[tokio::test]
async fn an_undecodable_body_is_invalid_argument_not_internal() {
    let (_, routes) = gated();
    let server = spawn_test_server(routes, &[NAME], ServerSettings::default())
        .await
        .unwrap();
    let channel = server.channel().await.unwrap();
    // The bytes of a field-1 varint that never ends: no message decodes from them.
    let mut grpc = tonic::client::Grpc::new(channel);
    grpc.ready().await.unwrap();
    let err = grpc
        .unary::<_, pb::PredictResponse, _>(
            Request::new(RawBytes(vec![0x08, 0xff, 0xff, 0xff])),
            http::uri::PathAndQuery::from_static("/star.v1.Forecast/Predict"),
            RawCodec,
        )
        .await
        .unwrap_err();
    assert_eq!(err.code(), Code::InvalidArgument, "{err:?}");
    assert!(
        err.message().contains("does not decode"),
        "{}",
        err.message()
    );
}

/// Bytes sent as they are: a client that writes a body no message decodes from.
struct RawBytes(Vec<u8>);

#[derive(Default)]
struct RawCodec;

impl tonic::codec::Codec for RawCodec {
    type Encode = RawBytes;
    type Decode = pb::PredictResponse;
    type Encoder = RawEncoder;
    type Decoder = tonic_prost::ProstDecoder<pb::PredictResponse>;
    fn encoder(&mut self) -> Self::Encoder {
        RawEncoder
    }
    fn decoder(&mut self) -> Self::Decoder {
        tonic_prost::ProstDecoder::default()
    }
}

struct RawEncoder;

impl tonic::codec::Encoder for RawEncoder {
    type Item = RawBytes;
    type Error = Status;
    fn encode(
        &mut self,
        item: RawBytes,
        dst: &mut tonic::codec::EncodeBuf<'_>,
    ) -> Result<(), Status> {
        use bytes::BufMut as _;
        dst.put_slice(&item.0);
        Ok(())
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

/// A CA, a server certificate for 127.0.0.1/localhost and a client certificate, as PEM
/// files in `dir`: (ca, server cert, server key, client cert, client key).
fn certificates(dir: &std::path::Path) -> [std::path::PathBuf; 5] {
    use rcgen::{BasicConstraints, CertificateParams, IsCa, Issuer, KeyPair};
    let ca_key = KeyPair::generate().unwrap();
    let mut ca_params = CertificateParams::new(Vec::<String>::new()).unwrap();
    ca_params.is_ca = IsCa::Ca(BasicConstraints::Unconstrained);
    let ca = ca_params.self_signed(&ca_key).unwrap();
    let issuer = Issuer::new(ca_params, ca_key);
    let leaf = |names: Vec<String>| {
        let key = KeyPair::generate().unwrap();
        let cert = CertificateParams::new(names)
            .unwrap()
            .signed_by(&key, &issuer)
            .unwrap();
        (cert.pem(), key.serialize_pem())
    };
    let (server_cert, server_key) = leaf(vec!["localhost".into(), "127.0.0.1".into()]);
    let (client_cert, client_key) = leaf(vec!["bridge".into()]);
    let files = [
        ("ca.pem", ca.pem()),
        ("server.pem", server_cert),
        ("server.key", server_key),
        ("client.pem", client_cert),
        ("client.key", client_key),
    ];
    files.map(|(name, pem)| {
        let path = dir.join(name);
        std::fs::write(&path, pem).unwrap();
        path
    })
}

/// Binds and serves `routes` with `settings` on 127.0.0.1:0; returns the address.
async fn serve_with(
    settings: ServerSettings,
) -> (std::net::SocketAddr, tokio::sync::oneshot::Sender<()>) {
    let (_, routes) = gated();
    let server = star_runtime::GrpcServer::bind(([127, 0, 0, 1], 0).into(), settings)
        .await
        .unwrap();
    let addr = server.local_addr();
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    tokio::spawn(server.serve(routes, &[NAME], async {
        let _ = stopped.await;
    }));
    (addr, stop)
}

#[tokio::test]
async fn mutual_tls_serves_callers_with_a_certificate_of_the_ca_and_no_one_else() {
    use tonic::transport::{Certificate, ClientTlsConfig, Endpoint, Identity};
    let dir = tempfile::tempdir().unwrap();
    let [ca, cert, key, client_cert, client_key] = certificates(dir.path());
    let settings = ServerSettings {
        tls: star_runtime::TlsSettings {
            tls_cert: Some(cert),
            tls_key: Some(key),
            tls_client_ca: Some(ca.clone()),
        },
        ..ServerSettings::default()
    };
    let (addr, _stop) = serve_with(settings).await;
    let url = format!("https://localhost:{}", addr.port());
    let trust = ClientTlsConfig::new()
        .ca_certificate(Certificate::from_pem(std::fs::read(&ca).unwrap()))
        .domain_name("localhost");
    let with_identity = trust.clone().identity(Identity::from_pem(
        std::fs::read(&client_cert).unwrap(),
        std::fs::read(&client_key).unwrap(),
    ));
    let channel = Endpoint::from_shared(url.clone())
        .unwrap()
        .tls_config(with_identity)
        .unwrap()
        .connect()
        .await
        .unwrap();
    ForecastClient::new(channel)
        .predict(pb::PredictRequest::default())
        .await
        .expect("a caller with the CA's certificate is served over TLS");
    // Without a client certificate the handshake (or the first call) fails.
    let refused = async {
        let channel = Endpoint::from_shared(url.clone())?
            .tls_config(trust)?
            .connect()
            .await?;
        ForecastClient::new(channel)
            .predict(pb::PredictRequest::default())
            .await
            .map_err(|e| Box::new(e) as Box<dyn std::error::Error>)?;
        Ok::<_, Box<dyn std::error::Error>>(())
    };
    assert!(
        refused.await.is_err(),
        "a caller without a certificate is refused"
    );
    // Plaintext to a TLS port fails too.
    let plain = async {
        let channel = Endpoint::from_shared(format!("http://127.0.0.1:{}", addr.port()))?
            .connect()
            .await?;
        ForecastClient::new(channel)
            .predict(pb::PredictRequest::default())
            .await
            .map_err(|e| Box::new(e) as Box<dyn std::error::Error>)?;
        Ok::<_, Box<dyn std::error::Error>>(())
    };
    assert!(plain.await.is_err());
}

#[tokio::test]
async fn a_bearer_token_is_required_of_every_call_but_health() {
    let dir = tempfile::tempdir().unwrap();
    let token_file = dir.path().join("token");
    std::fs::write(&token_file, "fleet-s3cret\n").unwrap();
    let settings = ServerSettings {
        auth: star_runtime::AuthSettings {
            auth_token_file: Some(token_file),
            allow_unauthenticated: false,
        },
        ..ServerSettings::default()
    };
    let (addr, _stop) = serve_with(settings).await;
    let channel = tonic::transport::Endpoint::from_shared(format!("http://{addr}"))
        .unwrap()
        .connect()
        .await
        .unwrap();
    let call = |token: Option<&'static str>| {
        let channel = channel.clone();
        async move {
            let mut request = Request::new(pb::PredictRequest::default());
            if let Some(t) = token {
                request
                    .metadata_mut()
                    .insert("authorization", t.parse().unwrap());
            }
            ForecastClient::new(channel).predict(request).await
        }
    };
    for token in [
        None,
        Some("Bearer wrong"),
        Some("fleet-s3cret"),
        Some("Bearer fleet-s3cret-"),
    ] {
        let err = call(token).await.unwrap_err();
        assert_eq!(err.code(), Code::Unauthenticated, "{token:?}");
        assert!(
            !err.message().contains("fleet-s3cret"),
            "the token is never echoed"
        );
    }
    call(Some("Bearer fleet-s3cret"))
        .await
        .expect("the right token is served");
    let health = tonic_health::pb::health_client::HealthClient::new(channel)
        .check(tonic_health::pb::HealthCheckRequest {
            service: NAME.into(),
        })
        .await
        .expect("probes need no token");
    assert_eq!(
        health.into_inner().status(),
        tonic_health::pb::health_check_response::ServingStatus::Serving
    );
}

#[tokio::test]
async fn no_listener_beyond_loopback_without_authentication() {
    let err = star_runtime::GrpcServer::bind(([0, 0, 0, 0], 0).into(), ServerSettings::default())
        .await
        .unwrap_err();
    assert!(err.to_string().contains("without authentication"), "{err}");
    let allowed = ServerSettings {
        auth: star_runtime::AuthSettings {
            auth_token_file: None,
            allow_unauthenticated: true,
        },
        ..ServerSettings::default()
    };
    star_runtime::GrpcServer::bind(([0, 0, 0, 0], 0).into(), allowed)
        .await
        .expect("told explicitly");
}

#[tokio::test]
async fn a_taken_metrics_port_fails_the_bind_before_the_server_says_it_listens() {
    // Held for the test: `--metrics-listen` on it cannot be bound.
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let settings = ServerSettings {
        metrics: star_runtime::MetricsSettings {
            metrics_listen: Some(taken.local_addr().unwrap()),
        },
        ..ServerSettings::default()
    };
    let err = star_runtime::GrpcServer::bind(([127, 0, 0, 1], 0).into(), settings)
        .await
        .unwrap_err();
    assert!(
        format!("{err:#}").contains("failed to bind the metrics listener"),
        "{err:#}"
    );
}
