//! The same behaviour from both backends, against a real Postgres (own schema per test) and
//! a real SQLite file.
use sqlx::postgres::PgConnectOptions;
use star_domain as d;
use star_storage::{EvalCell, RunInfo, Store, StoreError};
use std::str::FromStr as _;

fn run_info(id: &str) -> RunInfo {
    RunInfo {
        run: d::RunId(id.into()),
        scenario: "grid-8x24".into(),
        policy: "ha".into(),
        seed: 7,
        parameters: serde_json::to_value(d::StarParameters::default()).unwrap(),
    }
}

fn transition(run: &str, step: u64) -> d::Transition {
    let state = |x: f64| d::GlobalState {
        forecast: vec![x; 13],
        observations: vec![d::Observation {
            vehicle: d::VehicleId("v1".into()),
            features: vec![x as f32, 1.0],
        }],
        fleet_per_km: vec![x / 2.0; 13],
        allowed_regions: vec![vec![0, x as u32]],
    };
    d::Transition {
        run: d::RunId(run.into()),
        step,
        state: state(step as f64),
        actions: vec![d::AgentAction {
            vehicle: d::VehicleId("v1".into()),
            region: 4,
        }],
        reward: d::Reward {
            total: -0.25,
            idle: -1.0,
            service_rate: 0.5,
        },
        vehicle_rewards: vec![d::VehicleReward {
            vehicle: d::VehicleId("v1".into()),
            total: 0.5,
            idle: -0.5,
            pickups: step as u32,
        }],
        next_state: state(step as f64 + 1.0),
    }
}

async fn behaves(store: &Store) {
    store.create_run(&run_info("a")).await.unwrap();
    store.create_run(&run_info("b")).await.unwrap();
    // Re-running with the same id never overwrites the earlier run.
    assert!(matches!(
        store.create_run(&run_info("a")).await,
        Err(StoreError::AlreadyExists { .. })
    ));
    let runs = store.runs_of_scenario("grid-8x24").await.unwrap();
    assert_eq!(runs, vec![d::RunId("a".into()), d::RunId("b".into())]);
    assert!(
        store
            .runs_of_scenario("elsewhere")
            .await
            .unwrap()
            .is_empty()
    );

    // A run is not completed until it says so.
    let a = d::RunId("a".into());
    assert!(!store.completed(&a).await.unwrap());
    store.mark_completed(&a).await.unwrap();
    assert!(store.completed(&a).await.unwrap());
    assert!(!store.completed(&d::RunId("b".into())).await.unwrap());
    assert!(matches!(
        store.mark_completed(&d::RunId("nope".into())).await,
        Err(StoreError::UnknownRun(_))
    ));

    for step in 1..=3 {
        store.log_transition(&transition("a", step)).await.unwrap();
    }
    store.log_transition(&transition("b", 1)).await.unwrap();
    let err = store
        .log_transition(&d::Transition {
            reward: d::Reward {
                total: 9.0,
                idle: 9.0,
                service_rate: 9.0,
            },
            ..transition("a", 2)
        })
        .await;
    assert!(
        matches!(err, Err(StoreError::AlreadyExists { .. })),
        "{err:?}"
    );
    assert!(
        matches!(store.log_transition(&transition("ghost", 1)).await, Err(StoreError::UnknownRun(r)) if r == "ghost")
    );

    let a = store.transitions(&d::RunId("a".into())).await.unwrap();
    assert_eq!(
        a,
        (1..=3).map(|s| transition("a", s)).collect::<Vec<_>>(),
        "read back exactly, first write kept"
    );
    assert_eq!(
        store
            .transitions(&d::RunId("b".into()))
            .await
            .unwrap()
            .len(),
        1
    );

    let volumes = |step| d::RegionVolumes {
        step,
        time_s: step as f64 * 90.0,
        volumes: vec![1.5, 0.0, 3.0],
    };
    store
        .log_region_volumes(&d::RunId("a".into()), &volumes(2))
        .await
        .unwrap();
    store
        .log_region_volumes(&d::RunId("a".into()), &volumes(1))
        .await
        .unwrap();
    assert!(
        store
            .log_region_volumes(&d::RunId("a".into()), &volumes(1))
            .await
            .is_err()
    );
    assert_eq!(
        store.region_volumes(&d::RunId("a".into())).await.unwrap(),
        vec![volumes(1), volumes(2)]
    );
    assert!(
        store
            .region_volumes(&d::RunId("b".into()))
            .await
            .unwrap()
            .is_empty()
    );

    // Evaluation cells: one row per (fleet, policy, seed); a cell run again replaces its
    // own row and no other evaluation's.
    let cell = |fleet, policy: &str, seed| EvalCell {
        fleet,
        policy: policy.into(),
        seed,
    };
    let metrics = |co2: f64| serde_json::json!({ "co2_per_passenger_kg": co2 });
    store
        .record_eval_result("sweep", &cell(10, "star@eco", 1001), &metrics(0.9))
        .await
        .unwrap();
    store
        .record_eval_result("sweep", &cell(10, "none", 1001), &metrics(0.8))
        .await
        .unwrap();
    store
        .record_eval_result("sweep", &cell(10, "star@eco", 1001), &metrics(0.7))
        .await
        .unwrap();
    store
        .record_eval_result("other", &cell(10, "none", 1001), &metrics(5.0))
        .await
        .unwrap();
    assert_eq!(
        store.eval_results("sweep").await.unwrap(),
        vec![
            (cell(10, "none", 1001), metrics(0.8)),
            (cell(10, "star@eco", 1001), metrics(0.7)),
        ]
    );
    assert!(store.eval_results("nothing").await.unwrap().is_empty());

    // A run's events per step come back in step and publishing order, written once.
    let event = |sequence: u64| d::Event {
        run: d::RunId("b".into()),
        sequence,
        sim_time_s: sequence as f64,
        payload: d::EventPayload::RequestRejected {
            request: d::RequestId(format!("q{sequence}")),
            reason: d::RejectionReason::WaitExceeded,
        },
    };
    let b = d::RunId("b".into());
    store.log_step_events(&b, 2, &[event(3), event(4)]).await.unwrap();
    store.log_step_events(&b, 1, &[event(1), event(2)]).await.unwrap();
    assert!(matches!(
        store.log_step_events(&b, 1, &[event(9)]).await,
        Err(StoreError::AlreadyExists { .. })
    ));
    assert_eq!(
        store.run_events(&b).await.unwrap(),
        (1..=4).map(event).collect::<Vec<_>>()
    );
    assert!(matches!(
        store.log_step_events(&d::RunId("nobody".into()), 1, &[event(1)]).await,
        Err(StoreError::UnknownRun(_))
    ));
}

#[tokio::test]
async fn sqlite_file_store() {
    let dir = tempfile::tempdir().unwrap();
    let url = format!("sqlite://{}", dir.path().join("star.db").display());
    behaves(&Store::connect(&url).await.unwrap()).await;
    // Reopening the file keeps the rows and does not re-apply migrations destructively.
    let again = Store::connect(&url).await.unwrap();
    assert_eq!(
        again
            .transitions(&d::RunId("a".into()))
            .await
            .unwrap()
            .len(),
        3
    );
}

#[tokio::test]
async fn postgres_store() {
    let url = std::env::var("DATABASE_URL")
        .unwrap_or_else(|_| "postgres://postgres@127.0.0.1:5432/postgres".into());
    let admin = sqlx::PgPool::connect(&url)
        .await
        .expect("PostgreSQL must be running (scripts/bootstrap.sh services)");
    let schema = format!(
        "star_test_{}_{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap()
            .as_nanos()
    );
    sqlx::query(&format!("CREATE SCHEMA {schema}"))
        .execute(&admin)
        .await
        .unwrap();
    let options = PgConnectOptions::from_str(&url)
        .unwrap()
        .options([("search_path", schema.as_str())]);
    behaves(&Store::postgres(options).await.unwrap()).await;
    sqlx::query(&format!("DROP SCHEMA {schema} CASCADE"))
        .execute(&admin)
        .await
        .unwrap();
}

#[tokio::test]
async fn bad_urls_and_absent_servers_are_clear_errors() {
    let err = Store::connect("mysql://x").await.unwrap_err();
    assert!(
        err.to_string()
            .contains("expected postgres://… or sqlite://FILE"),
        "{err}"
    );
    let err = Store::connect("postgres://nobody@127.0.0.1:1/db")
        .await
        .unwrap_err();
    assert!(matches!(err, StoreError::Unavailable(_)), "{err}");
    // A mistyped scheme or a malformed URL never prints the password it carries.
    for url in [
        "postgress://star:s3cret-pw@db.internal/star",
        "postgres://star:s3cret-pw@db.internal:notaport/star",
        "postgres://star:s3cret-pw@127.0.0.1:1/star",
    ] {
        let err = Store::connect(url).await.unwrap_err();
        let shown = format!("{err} {err:?}");
        assert!(!shown.contains("s3cret-pw"), "{url}: {shown}");
    }
}
