//! The forecaster kept current: batched concurrent requests, checkpoints hot-reloaded under
//! load without losing a request, and region volumes followed from the event bus.
use star_domain as d;
use star_events::{EventBus, InProcessBus, StreamPosition};
use star_forecast::feed::{follow_volumes, watch_checkpoint};
use star_forecast::{
    Forecaster, Matrix, Stgcn, StgcnConfig, chebyshev_basis, save_checkpoint, scaled_laplacian,
};
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::Notify;

const K: usize = 4;

fn basis() -> Vec<Matrix> {
    chebyshev_basis(&scaled_laplacian(&Matrix::ring(K)).unwrap(), 3).unwrap()
}

/// A random model with its normalisation, saved as checkpoint `version` at `stem`.
fn write_checkpoint(
    stem: &std::path::Path,
    seed: i64,
    version: &str,
) -> (tch::nn::VarStore, Stgcn) {
    tch::manual_seed(seed);
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let mut model = Stgcn::new(&vs.root(), StgcnConfig::new(K as i64), &basis()).unwrap();
    model.set_normalisation(15.0, 5.0);
    save_checkpoint(&vs, &model, stem, version).unwrap();
    (vs, model)
}

fn history(offset: f64) -> Vec<d::RegionVolumes> {
    (1..=12u64)
        .map(|s| d::RegionVolumes {
            step: s,
            time_s: s as f64 * 90.0,
            volumes: (0..K)
                .map(|r| offset + (s as usize * r) as f64 % 7.0)
                .collect(),
        })
        .collect()
}

fn query(run: &str, history: Vec<d::RegionVolumes>) -> d::PredictQuery {
    d::PredictQuery {
        run: d::RunId(run.into()),
        history,
        horizon_steps: None,
    }
}

fn direct(model: &Stgcn, history: &[d::RegionVolumes]) -> Vec<f64> {
    let flat: Vec<f32> = history
        .iter()
        .flat_map(|h| h.volumes.iter().map(|v| *v as f32))
        .collect();
    let out =
        tch::no_grad(|| model.forward(&tch::Tensor::from_slice(&flat).reshape([1, 12, K as i64])));
    Vec::<f32>::try_from(out.reshape([-1]))
        .unwrap()
        .into_iter()
        .map(|v| f64::from(v).max(0.0))
        .collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn concurrent_requests_share_batches_and_each_gets_its_own_forecast() {
    let dir = tempfile::tempdir().unwrap();
    let (_vs, model) = write_checkpoint(&dir.path().join("m"), 5, "v1");
    let forecaster = Arc::new(Forecaster::new(basis(), 12));
    forecaster.load_checkpoint(&dir.path().join("m")).unwrap();
    let tasks: Vec<_> = (0..32)
        .map(|i| {
            let forecaster = Arc::clone(&forecaster);
            tokio::spawn(async move {
                forecaster
                    .predict(&query("r", history(i as f64 * 3.0)))
                    .await
                    .unwrap()
            })
        })
        .collect();
    for (i, task) in tasks.into_iter().enumerate() {
        let f = task.await.unwrap();
        assert_eq!(f.model_version, "v1");
        let want = direct(&model, &history(i as f64 * 3.0));
        for (got, want) in f.steps[0].volumes.iter().zip(&want) {
            assert!(
                (got - want).abs() < 1e-4,
                "request {i}: {got} vs {want} — batching mixed up requests"
            );
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_new_checkpoint_is_picked_up_under_load_without_losing_a_request() {
    let dir = tempfile::tempdir().unwrap();
    let stem = dir.path().join("stgcn");
    write_checkpoint(&stem, 1, "v1");
    let forecaster = Arc::new(Forecaster::new(basis(), 12));
    forecaster.load_checkpoint(&stem).unwrap();
    let reload = Arc::new(Notify::new());
    let watcher = tokio::spawn(watch_checkpoint(
        Arc::clone(&forecaster),
        stem.clone(),
        Duration::from_millis(50),
        Arc::clone(&reload),
    ));

    let stop = Arc::new(std::sync::atomic::AtomicBool::new(false));
    let clients: Vec<_> = (0..8)
        .map(|c| {
            let (forecaster, stop) = (Arc::clone(&forecaster), Arc::clone(&stop));
            tokio::spawn(async move {
                let mut versions = Vec::new();
                while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                    let f = forecaster
                        .predict(&query(&format!("c{c}"), history(c as f64)))
                        .await
                        .expect("no request fails during a reload");
                    versions.push(f.model_version);
                    tokio::task::yield_now().await;
                }
                versions
            })
        })
        .collect();
    tokio::time::sleep(Duration::from_millis(100)).await;
    let (_vs, v2) = write_checkpoint(&stem, 2, "v2");
    let deadline = tokio::time::Instant::now() + Duration::from_secs(10);
    while forecaster.model_version().as_deref() != Some("v2") {
        assert!(
            tokio::time::Instant::now() < deadline,
            "the watcher did not reload the new checkpoint"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    tokio::time::sleep(Duration::from_millis(100)).await;
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    for client in clients {
        let versions = client.await.unwrap();
        let first_v2 = versions
            .iter()
            .position(|v| v == "v2")
            .expect("every client ends on v2");
        assert!(
            versions[..first_v2].iter().all(|v| v == "v1")
                && versions[first_v2..].iter().all(|v| v == "v2"),
            "{versions:?}"
        );
    }
    let f = forecaster
        .predict(&query("after", history(1.0)))
        .await
        .unwrap();
    for (got, want) in f.steps[0].volumes.iter().zip(direct(&v2, &history(1.0))) {
        assert!((got - want).abs() < 1e-4, "served by the new weights");
    }

    // A broken checkpoint is refused and the current model stays; a forced reload
    // (SIGHUP in `star forecast`) loads again even when nothing changed on disk.
    std::fs::write(stem.with_extension("json"), "{ not json").unwrap();
    tokio::time::sleep(Duration::from_millis(200)).await;
    assert_eq!(forecaster.model_version().as_deref(), Some("v2"));
    write_checkpoint(&stem, 3, "v3");
    reload.notify_one();
    let deadline = tokio::time::Instant::now() + Duration::from_secs(10);
    while forecaster.model_version().as_deref() != Some("v3") {
        assert!(tokio::time::Instant::now() < deadline, "v3 not loaded");
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    watcher.abort();
}

#[tokio::test]
async fn region_volumes_on_the_bus_fill_the_run_windows() {
    let bus = Arc::new(InProcessBus::new(1000));
    let forecaster = Arc::new(Forecaster::new(basis(), 12));
    let follower = tokio::spawn(follow_volumes(
        Arc::clone(&forecaster),
        bus.clone() as Arc<dyn EventBus>,
        StreamPosition::start(),
    ));
    let run = d::RunId("bus-run".into());
    for (i, h) in history(0.0).into_iter().enumerate() {
        let event = d::Event {
            run: run.clone(),
            sequence: i as u64 + 1,
            sim_time_s: h.time_s,
            payload: d::EventPayload::RegionVolumes(h),
        };
        bus.publish(&event).await.unwrap();
    }
    // One malformed event (wrong K) is skipped, not fatal.
    let bad = d::RegionVolumes {
        step: 99,
        time_s: 0.0,
        volumes: vec![1.0; K + 2],
    };
    bus.publish(&d::Event {
        run: run.clone(),
        sequence: 13,
        sim_time_s: 0.0,
        payload: d::EventPayload::RegionVolumes(bad),
    })
    .await
    .unwrap();
    let deadline = tokio::time::Instant::now() + Duration::from_secs(10);
    while forecaster.window_len(&run) < 12 {
        assert!(
            tokio::time::Instant::now() < deadline,
            "window has {} steps",
            forecaster.window_len(&run)
        );
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    let f = forecaster.predict(&query("bus-run", vec![])).await.unwrap();
    assert_eq!(
        f.steps[0].step, 13,
        "forecasts the step after the last one on the bus"
    );
    let mean0 = history(0.0).iter().map(|h| h.volumes[0]).sum::<f64>() / 12.0;
    assert_eq!(
        f.steps[0].volumes[0], mean0,
        "no checkpoint: the average of the followed window"
    );
    follower.abort();
}
