//! `dns:///HOST:PORT` balances calls across every address HOST has and follows them as they
//! change (replicas behind a headless Service): two servers on 127.0.0.1 and 127.0.0.2 at
//! the same port stand in for two pods.
use star_proto::pb;
use star_proto::pb::forecast_client::ForecastClient;
use star_proto::pb::forecast_server::{Forecast, ForecastServer};
use star_runtime::{GrpcServer, ServerSettings, balanced_channel};
use std::collections::HashSet;
use std::net::SocketAddr;
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tonic::{Request, Response, Status};

/// Answers ObserveVolumes with its own number, so a caller sees which replica answered.
#[derive(Clone)]
struct Replica(u32);

#[tonic::async_trait]
impl Forecast for Replica {
    async fn predict(
        &self,
        _: Request<pb::PredictRequest>,
    ) -> Result<Response<pb::PredictResponse>, Status> {
        Err(Status::unimplemented("not here"))
    }

    async fn observe_volumes(
        &self,
        _: Request<pb::ObserveVolumesRequest>,
    ) -> Result<Response<pb::ObserveVolumesResponse>, Status> {
        Ok(Response::new(pb::ObserveVolumesResponse {
            window_len: self.0,
        }))
    }
}

async fn serve(addr: SocketAddr, replica: u32) -> (SocketAddr, tokio::sync::oneshot::Sender<()>) {
    let server = GrpcServer::bind(addr, ServerSettings::default())
        .await
        .unwrap();
    let bound = server.local_addr();
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    tokio::spawn(server.serve(
        tonic::service::Routes::new(ForecastServer::new(Replica(replica))),
        &["star.v1.Forecast"],
        async move {
            let _ = stopped.await;
        },
    ));
    (bound, stop)
}

async fn replicas_answering(
    client: &mut ForecastClient<tonic::transport::Channel>,
    calls: usize,
) -> HashSet<u32> {
    let mut seen = HashSet::new();
    for _ in 0..calls {
        let reply = client
            .observe_volumes(pb::ObserveVolumesRequest::default())
            .await
            .unwrap();
        seen.insert(reply.into_inner().window_len);
    }
    seen
}

#[tokio::test]
async fn calls_are_spread_over_every_address_and_follow_them_as_they_change() {
    let (first, _stop_first) = serve("127.0.0.1:0".parse().unwrap(), 1).await;
    let second_addr = SocketAddr::new("127.0.0.2".parse().unwrap(), first.port());
    let (second, _stop_second) = serve(second_addr, 2).await;
    let addresses = Arc::new(Mutex::new(HashSet::from([first, second])));
    let resolver = {
        let addresses = Arc::clone(&addresses);
        move |host: String, port: u16| {
            let addresses = Arc::clone(&addresses);
            async move {
                assert_eq!((host.as_str(), port), ("replicas.test", first.port()));
                Ok(addresses.lock().unwrap().clone())
            }
        }
    };
    let url = format!("dns:///replicas.test:{}", first.port());
    let channel = balanced_channel(&url, Duration::from_millis(100), resolver)
        .await
        .unwrap();
    let mut client = ForecastClient::new(channel);
    assert_eq!(
        replicas_answering(&mut client, 50).await,
        HashSet::from([1, 2]),
        "both replicas serve"
    );
    // The second replica leaves the name (scaled down): after a re-resolution only the
    // first answers.
    addresses.lock().unwrap().remove(&second);
    tokio::time::sleep(Duration::from_millis(500)).await;
    assert_eq!(
        replicas_answering(&mut client, 30).await,
        HashSet::from([1])
    );
    // A lookup that finds nothing keeps the last addresses.
    addresses.lock().unwrap().clear();
    tokio::time::sleep(Duration::from_millis(300)).await;
    assert_eq!(
        replicas_answering(&mut client, 10).await,
        HashSet::from([1])
    );
}
