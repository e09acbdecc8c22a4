//! `Predict` latency over loopback gRPC at 1, 16 and 64 concurrent clients, against two
//! baselines measured in the same process: the forward pass alone, and `ObserveVolumes` (a
//! loopback round trip that runs no model). Prints p50 / p99 per row.
//!
//! `cargo bench -p star-forecast --bench predict [-- REQUESTS_PER_CLIENT]`
use star_forecast::{
    ForecastService, Forecaster, Matrix, SERVICE_NAME, Stgcn, StgcnConfig, chebyshev_basis,
    save_checkpoint, scaled_laplacian,
};
use star_proto::pb;
use star_runtime::{ServerSettings, spawn_test_server};
use std::sync::Arc;
use std::time::{Duration, Instant};

const K: usize = 13;

fn ring_basis() -> Vec<Matrix> {
    chebyshev_basis(&scaled_laplacian(&Matrix::ring(K)).unwrap(), 3).unwrap()
}

fn percentiles(mut samples: Vec<Duration>) -> (f64, f64) {
    samples.sort();
    let at =
        |q: f64| samples[((samples.len() - 1) as f64 * q).round() as usize].as_secs_f64() * 1e3;
    (at(0.5), at(0.99))
}

fn main() {
    let per_client: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(500);
    tch::set_num_threads(1);
    let dir = tempfile::tempdir().unwrap();
    let stem = dir.path().join("bench");
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let mut model = Stgcn::new(&vs.root(), StgcnConfig::new(K as i64), &ring_basis()).unwrap();
    model.set_normalisation(10.0, 5.0);
    save_checkpoint(&vs, &model, &stem, "bench").unwrap();
    let forecaster = Arc::new(Forecaster::new(ring_basis(), 12));
    forecaster.load_checkpoint(&stem).unwrap();

    // Forward pass alone.
    let input = tch::Tensor::ones([1, 12, K as i64], (tch::Kind::Float, tch::Device::Cpu));
    let forward: Vec<Duration> = (0..2000)
        .map(|_| {
            let t = Instant::now();
            let _ = tch::no_grad(|| model.forward(&input));
            t.elapsed()
        })
        .collect();
    let (p50, p99) = percentiles(forward);
    println!(
        "{:<28} p50 {p50:>7.3} ms  p99 {p99:>7.3} ms",
        "forward pass (batch 1)"
    );

    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .unwrap();
    rt.block_on(async {
        let routes = tonic::service::Routes::new(
            ForecastService::new(Arc::clone(&forecaster)).into_server(),
        );
        let settings = ServerSettings {
            max_concurrent_requests: 1024,
            ..ServerSettings::default()
        };
        let server = spawn_test_server(routes, &[SERVICE_NAME], settings)
            .await
            .unwrap();
        let channel = server.channel().await.unwrap();
        let mut client = pb::forecast_client::ForecastClient::new(channel.clone());
        for step in 1..=12u64 {
            let observed = pb::RegionVolumes {
                step,
                time_s: step as f64 * 90.0,
                volumes: vec![step as f64; K],
            };
            client
                .observe_volumes(pb::ObserveVolumesRequest {
                    run_id: "bench".into(),
                    observed: Some(observed),
                })
                .await
                .unwrap();
        }
        for clients in [1usize, 16, 64] {
            for (name, predict) in [("ObserveVolumes", false), ("Predict", true)] {
                let tasks: Vec<_> = (0..clients)
                    .map(|c| {
                        let mut client = pb::forecast_client::ForecastClient::new(channel.clone());
                        tokio::spawn(async move {
                            let mut samples = Vec::with_capacity(per_client);
                            for i in 0..per_client {
                                let t = Instant::now();
                                if predict {
                                    let request = pb::PredictRequest {
                                        run_id: "bench".into(),
                                        history: vec![],
                                        horizon_steps: None,
                                    };
                                    let f = client.predict(request).await.unwrap().into_inner();
                                    assert_eq!(f.source, pb::ForecastSource::Model as i32);
                                } else {
                                    // Its own run, so the benchmark's window stays as it is.
                                    let observed = pb::RegionVolumes {
                                        step: i as u64,
                                        time_s: 0.0,
                                        volumes: vec![1.0; K],
                                    };
                                    let run_id = format!("observe-{c}");
                                    client
                                        .observe_volumes(pb::ObserveVolumesRequest {
                                            run_id,
                                            observed: Some(observed),
                                        })
                                        .await
                                        .unwrap();
                                }
                                samples.push(t.elapsed());
                            }
                            samples
                        })
                    })
                    .collect();
                let mut all = Vec::new();
                for task in tasks {
                    all.extend(task.await.unwrap());
                }
                let (p50, p99) = percentiles(all);
                println!(
                    "{:<28} p50 {p50:>7.3} ms  p99 {p99:>7.3} ms",
                    format!("{name}, {clients} clients")
                );
            }
        }
        server.stop().await.unwrap();
    });
}
