//! The load generator against a real gRPC server on loopback (a health service: every call
//! answers at once), so what is checked is the generator's bookkeeping.
use star_loadtest::{Caller, Payload, Plan, Ramp, Shape};
use std::time::Duration;

async fn health_server() -> String {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let (_reporter, health) = tonic_health::server::health_reporter();
    tokio::spawn(
        tonic::transport::Server::builder()
            .add_service(health)
            .serve_with_incoming(tonic::transport::server::TcpIncoming::from(listener)),
    );
    format!("http://{addr}")
}

async fn caller(target: &str) -> Caller {
    let channel = star_runtime::client_endpoint(target)
        .unwrap()
        .connect()
        .await
        .unwrap();
    Caller::new(star_runtime::traced(channel), Payload::Health)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_open_loop_sends_every_call_on_schedule_and_reports_its_lateness_and_floor() {
    let caller = caller(&health_server().await).await;
    let plan = Plan {
        shape: Shape::OpenLoop { rate: 200.0 },
        ramp: None,
        duration: Duration::from_millis(500),
        calibration: Some(Duration::from_millis(250)),
    };
    let outcome = star_loadtest::run(&caller, plan, |_| {}).await;
    assert_eq!(outcome.summaries.len(), 1);
    let s = &outcome.summaries[0];
    // 200/s for 0.5 s: exactly 100 calls, every one answered OK.
    assert_eq!(s.answered, 100, "{s:?}");
    assert_eq!(s.statuses.get("OK"), Some(&100), "{s:?}");
    assert_eq!(s.client_overloaded, 0);
    assert!(
        0.0 < s.p50_ms && s.p50_ms <= s.p99_ms && s.p99_ms <= s.max_ms,
        "{s:?}"
    );
    // The clock's own lateness is measured, and is inside each latency it delayed.
    let late = s.send_lateness.expect("an open loop measures its lateness");
    assert!(
        late.p50_ms <= late.max_ms && late.max_ms <= s.max_ms,
        "{s:?}"
    );
    // The calibration ran the same schedule against the health check for its own duration.
    let floor = s.floor.as_ref().expect("calibrated");
    assert_eq!(floor.answered, 50, "{floor:?}");
    assert_eq!(floor.rpc, "grpc.health.v1.Health/Check");
    let last = outcome.last.expect("a recorder");
    let per_second: u64 = last.seconds.iter().map(|(n, _)| n).sum();
    assert_eq!(per_second, 100, "every answer is in its second");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_ramp_rises_by_its_factor_and_stops_at_its_ceiling() {
    let caller = caller(&health_server().await).await;
    let plan = Plan {
        shape: Shape::OpenLoop { rate: 40.0 },
        // A bound no loopback call misses: the ramp ends at its ceiling.
        ramp: Some(Ramp {
            factor: 2.0,
            p99_bound_ms: 5_000.0,
            max_rate: 200.0,
        }),
        duration: Duration::from_millis(250),
        calibration: None,
    };
    let mut seen = Vec::new();
    let outcome = star_loadtest::run(&caller, plan, |s| seen.push(s.rate_per_s)).await;
    let rates: Vec<Option<f64>> = outcome.summaries.iter().map(|s| s.rate_per_s).collect();
    assert_eq!(rates, vec![Some(40.0), Some(80.0), Some(160.0)]);
    assert_eq!(seen, rates, "progress sees every load as it ends");
    assert_eq!(outcome.sustained_rate, Some(160.0));
    assert!(outcome.summaries.iter().all(|s| s.floor.is_none()));
    assert_eq!(outcome.summaries[1].answered, 20);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_ramp_that_fails_its_first_rate_sustains_none() {
    let caller = caller(&health_server().await).await;
    let plan = Plan {
        shape: Shape::OpenLoop { rate: 40.0 },
        // No call answers in under a microsecond: the first rate already fails.
        ramp: Some(Ramp {
            factor: 2.0,
            p99_bound_ms: 0.0,
            max_rate: 1_000.0,
        }),
        duration: Duration::from_millis(100),
        calibration: None,
    };
    let outcome = star_loadtest::run(&caller, plan, |_| {}).await;
    assert_eq!(outcome.summaries.len(), 1);
    assert_eq!(outcome.sustained_rate, None);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_closed_loop_keeps_its_callers_busy_for_the_duration() {
    let caller = caller(&health_server().await).await;
    let plan = Plan {
        shape: Shape::ClosedLoop { concurrency: 2 },
        ramp: None,
        duration: Duration::from_millis(200),
        calibration: Some(Duration::from_millis(100)),
    };
    let outcome = star_loadtest::run(&caller, plan, |_| {}).await;
    let s = &outcome.summaries[0];
    assert_eq!(s.concurrency, Some(2));
    assert!(s.answered > 2, "{s:?}");
    assert!(s.send_lateness.is_none(), "a closed loop has no schedule");
    assert!(s.floor.as_ref().is_some_and(|f| f.answered > 0));
}
