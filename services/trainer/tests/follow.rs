//! The follow-trainer learns the observation shape (k) from the runs it reads: a run logged
//! with k = 5 gives a checkpoint for k = 5, and a later run with another k is skipped.
//! Following, it reads a run only once the bridge marked it completed.
use star_domain as d;
use star_features::observation::observation_dim;
use star_marl::{LearnerSettings, PolicyKind, PolicyMeta};
use star_storage::{RunInfo, Store};
use star_trainer::follow::{FollowTraining, run};
use std::time::Duration;

const REGIONS: usize = 4;

fn state(run: &str, dim: usize, step: u64) -> d::GlobalState {
    d::GlobalState {
        forecast: vec![1.0; REGIONS],
        observations: (0..2)
            .map(|v| d::Observation {
                vehicle: d::VehicleId(format!("{run}-v{v}")),
                features: vec![0.1 * step as f32; dim],
            })
            .collect(),
        fleet_per_km: vec![],
        allowed_regions: vec![],
    }
}

async fn log_run(store: &Store, run: &str, nearest_requests: u32) {
    let params = d::StarParameters {
        nearest_requests,
        ..d::StarParameters::default()
    };
    store
        .create_run(&RunInfo {
            run: d::RunId(run.into()),
            scenario: "toy".into(),
            policy: "ha".into(),
            seed: 0,
            parameters: serde_json::to_value(&params).unwrap(),
        })
        .await
        .unwrap();
    let dim = observation_dim(nearest_requests as usize);
    for step in 1..=4 {
        store
            .log_transition(&d::Transition {
                run: d::RunId(run.into()),
                step,
                state: state(run, dim, step - 1),
                actions: (0..2)
                    .map(|v| d::AgentAction {
                        vehicle: d::VehicleId(format!("{run}-v{v}")),
                        region: v,
                    })
                    .collect(),
                reward: d::Reward {
                    total: 0.5,
                    idle: 0.0,
                    service_rate: 1.0,
                },
                vehicle_rewards: vec![],
                next_state: state(run, dim, step),
            })
            .await
            .unwrap();
    }
}

/// DQN on the toy runs of `url`, two gradient steps a round, polling every 10 ms.
fn training(url: String, checkpoint: &std::path::Path, follow: bool) -> FollowTraining {
    FollowTraining {
        database_url: url,
        scenario: "toy".into(),
        kind: PolicyKind::Dqn,
        regions: REGIONS,
        region_points: None,
        serves_on: None,
        settings: LearnerSettings {
            batch_size: 4,
            ..LearnerSettings::default()
        },
        checkpoint: checkpoint.to_owned(),
        resume: None,
        gradient_steps: 2,
        follow,
        poll: Duration::from_millis(10),
    }
}

#[tokio::test]
async fn the_learner_takes_k_from_the_logged_runs() {
    let dir = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", dir.path().join("runs.sqlite").display());
    let store = Store::connect(&url).await.unwrap();
    log_run(&store, "k5-a", 5).await;
    log_run(&store, "k5-b", 5).await;
    log_run(&store, "k3", 3).await;
    let checkpoint = dir.path().join("followed");
    run(training(url, &checkpoint, false), std::future::pending())
        .await
        .unwrap();
    let meta: PolicyMeta =
        serde_json::from_str(&std::fs::read_to_string(checkpoint.with_extension("json")).unwrap())
            .unwrap();
    assert_eq!(meta.config.observation_dim as usize, observation_dim(5));
    assert_eq!(meta.metrics["runs"], 2, "{}", meta.metrics);
    assert_eq!(
        meta.metrics["skipped_runs"], 1,
        "the k = 3 run does not fit: {}",
        meta.metrics
    );
}

/// A run still going (its rows standing still between slow decision steps) is not read;
/// once marked completed it is, whole, and one version is published.
#[tokio::test]
async fn following_reads_a_run_only_once_it_is_completed() {
    let dir = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", dir.path().join("runs.sqlite").display());
    let store = Store::connect(&url).await.unwrap();
    log_run(&store, "slow", 5).await;
    let checkpoint = dir.path().join("followed");
    let (stop_tx, stop_rx) = tokio::sync::oneshot::channel::<()>();
    let trainer = tokio::spawn(run(training(url, &checkpoint, true), async {
        let _ = stop_rx.await;
    }));
    // Many polls with the run's rows unchanged: nothing is read, nothing published.
    tokio::time::sleep(Duration::from_millis(300)).await;
    let meta_file = checkpoint.with_extension("json");
    assert!(!meta_file.exists(), "a run still going was learned from");
    store
        .mark_completed(&d::RunId("slow".into()))
        .await
        .unwrap();
    let waited = std::time::Instant::now();
    while !meta_file.exists() {
        assert!(
            waited.elapsed() < Duration::from_secs(20),
            "the completed run was never read"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    // The whole run: 4 transitions (the metadata file is written last).
    let meta: PolicyMeta =
        serde_json::from_str(&std::fs::read_to_string(&meta_file).unwrap()).unwrap();
    assert_eq!(meta.metrics["runs"], 1, "{}", meta.metrics);
    assert_eq!(meta.metrics["samples"], 4, "{}", meta.metrics);
    stop_tx.send(()).unwrap();
    trainer.await.unwrap().unwrap();
}
