//! `Forecast/Predict` and `ObserveVolumes` over loopback gRPC.
use star_forecast::{
    ForecastService, Forecaster, Matrix, SERVICE_NAME, Stgcn, StgcnConfig, chebyshev_basis,
    save_checkpoint, scaled_laplacian,
};
use star_proto::pb;
use star_runtime::{ServerSettings, spawn_test_server};
use std::sync::Arc;

const K: usize = 4;

fn basis() -> Vec<Matrix> {
    chebyshev_basis(&scaled_laplacian(&Matrix::ring(K)).unwrap(), 3).unwrap()
}

fn volumes(step: u64, base: f64) -> pb::RegionVolumes {
    pb::RegionVolumes {
        step,
        time_s: step as f64 * 90.0,
        volumes: (0..K).map(|r| base + r as f64).collect(),
    }
}

async fn client(
    forecaster: Arc<Forecaster>,
) -> (
    star_runtime::TestServer,
    pb::forecast_client::ForecastClient<tonic::transport::Channel>,
) {
    let routes = tonic::service::Routes::new(ForecastService::new(forecaster).into_server());
    let server = spawn_test_server(routes, &[SERVICE_NAME], ServerSettings::default())
        .await
        .unwrap();
    let channel = server.channel().await.unwrap();
    (server, pb::forecast_client::ForecastClient::new(channel))
}

async fn observe(
    c: &mut pb::forecast_client::ForecastClient<tonic::transport::Channel>,
    run: &str,
    v: pb::RegionVolumes,
) -> u32 {
    c.observe_volumes(pb::ObserveVolumesRequest {
        run_id: run.into(),
        observed: Some(v),
    })
    .await
    .unwrap()
    .into_inner()
    .window_len
}

fn predict(run: &str) -> pb::PredictRequest {
    pb::PredictRequest {
        run_id: run.into(),
        history: vec![],
        horizon_steps: None,
    }
}

#[tokio::test]
async fn without_a_checkpoint_the_forecast_is_the_stated_average() {
    let (_server, mut c) = client(Arc::new(Forecaster::new(basis(), 12))).await;
    let err = c.predict(predict("r")).await.unwrap_err();
    assert_eq!(err.code(), tonic::Code::FailedPrecondition, "{err:?}");

    assert_eq!(observe(&mut c, "r", volumes(1, 10.0)).await, 1);
    assert_eq!(observe(&mut c, "r", volumes(2, 20.0)).await, 2);
    // A retried step replaces the earlier value.
    assert_eq!(observe(&mut c, "r", volumes(2, 30.0)).await, 2);
    let f = c.predict(predict("r")).await.unwrap().into_inner();
    assert_eq!(f.source, pb::ForecastSource::HistoricalAverage as i32);
    assert!(
        f.fallback_reason
            .as_deref()
            .is_some_and(|m| m.contains("no checkpoint")),
        "{:?}",
        f.fallback_reason
    );
    assert_eq!(f.forecast.len(), 1);
    assert_eq!(f.forecast[0].step, 3);
    assert_eq!(f.forecast[0].volumes, vec![20.0, 21.0, 22.0, 23.0]);
    // Runs are separate.
    assert_eq!(
        c.predict(predict("other")).await.unwrap_err().code(),
        tonic::Code::FailedPrecondition
    );

    let bad = pb::RegionVolumes {
        step: 3,
        time_s: 0.0,
        volumes: vec![1.0; K + 1],
    };
    let err = c
        .observe_volumes(pb::ObserveVolumesRequest {
            run_id: "r".into(),
            observed: Some(bad),
        })
        .await
        .unwrap_err();
    assert_eq!(err.code(), tonic::Code::InvalidArgument);
    assert!(
        err.message().contains("observed.volumes"),
        "{}",
        err.message()
    );
    let err = c
        .observe_volumes(pb::ObserveVolumesRequest {
            run_id: String::new(),
            observed: Some(volumes(1, 1.0)),
        })
        .await
        .unwrap_err();
    assert!(
        err.code() == tonic::Code::InvalidArgument && err.message().contains("run_id"),
        "{err:?}"
    );
}

#[tokio::test]
async fn a_loaded_checkpoint_forecasts_once_the_window_is_full() {
    let dir = tempfile::tempdir().unwrap();
    let stem = dir.path().join("stgcn-v1");
    tch::manual_seed(3);
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let mut model = Stgcn::new(&vs.root(), StgcnConfig::new(K as i64), &basis()).unwrap();
    model.set_normalisation(15.0, 5.0);
    save_checkpoint(&vs, &model, &stem, "stgcn-v1").unwrap();

    let forecaster = Arc::new(Forecaster::new(basis(), 12));
    assert_eq!(forecaster.load_checkpoint(&stem).unwrap(), "stgcn-v1");
    let (_server, mut c) = client(Arc::clone(&forecaster)).await;
    for step in 1..=11 {
        observe(&mut c, "r", volumes(step, step as f64)).await;
    }
    let f = c.predict(predict("r")).await.unwrap().into_inner();
    assert_eq!(
        f.source,
        pb::ForecastSource::HistoricalAverage as i32,
        "11 of 12 steps is not enough"
    );
    assert!(
        f.fallback_reason
            .as_deref()
            .is_some_and(|m| m.contains("11 of N_h = 12")),
        "{:?}",
        f.fallback_reason
    );

    assert_eq!(observe(&mut c, "r", volumes(12, 12.0)).await, 12);
    assert_eq!(
        observe(&mut c, "r", volumes(13, 13.0)).await,
        12,
        "the window keeps N_h steps"
    );
    let f = c.predict(predict("r")).await.unwrap().into_inner();
    assert_eq!(
        (f.source, f.model_version.as_str()),
        (pb::ForecastSource::Model as i32, "stgcn-v1")
    );
    // The same numbers as the model itself on steps 2..=13.
    let input: Vec<f32> = (2..=13)
        .flat_map(|s| (0..K).map(move |r| (s as f64 + r as f64) as f32))
        .collect();
    let direct = model.forward(&tch::Tensor::from_slice(&input).reshape([1, 12, K as i64]));
    let direct = Vec::<f32>::try_from(direct.reshape([-1])).unwrap();
    for (got, want) in f.forecast[0].volumes.iter().zip(direct) {
        assert!(
            (got - f64::from(want).max(0.0)).abs() < 1e-4,
            "{got} vs {want}"
        );
    }
    let err = c
        .predict(pb::PredictRequest {
            horizon_steps: Some(2),
            ..predict("r")
        })
        .await
        .unwrap_err();
    assert!(
        err.code() == tonic::Code::InvalidArgument && err.message().contains("horizon_steps"),
        "{err:?}"
    );

    // A checkpoint for another region count is refused and the loaded one stays.
    let other = Forecaster::new(
        chebyshev_basis(
            &scaled_laplacian(&{
                let mut w = Matrix::zeros(3);
                for (i, j) in [(0, 1), (1, 2)] {
                    w.set(i, j, 1.0);
                    w.set(j, i, 1.0);
                }
                w
            })
            .unwrap(),
            3,
        )
        .unwrap(),
        12,
    );
    assert!(
        other
            .load_checkpoint(&stem)
            .unwrap_err()
            .to_string()
            .contains("4 regions")
    );
    assert!(
        forecaster
            .load_checkpoint(&dir.path().join("missing"))
            .unwrap_err()
            .to_string()
            .contains("missing.json")
    );
}
