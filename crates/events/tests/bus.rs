//! Both buses behave the same: ordered, resumable, bounded; Redis against the real server.
use star_domain as d;
use star_events::{EventBus, InProcessBus, RedisBus, StreamPosition};
use std::time::Duration;

fn event(run: &d::RunId, sequence: u64) -> d::Event {
    d::Event {
        run: run.clone(),
        sequence,
        sim_time_s: sequence as f64 * 90.0,
        payload: d::EventPayload::RegionVolumes(d::RegionVolumes {
            step: sequence,
            time_s: 0.0,
            volumes: vec![sequence as f64; 3],
        }),
    }
}

fn unique_run(name: &str) -> d::RunId {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_nanos();
    d::RunId(format!("test-{name}-{nanos}-{}", std::process::id()))
}

async fn ordered_and_resumable(bus: &dyn EventBus, run: &d::RunId) {
    for s in 1..=5 {
        bus.publish(&event(run, s)).await.unwrap();
    }
    let first = bus
        .read(run, &StreamPosition::start(), 3, Duration::ZERO)
        .await
        .unwrap();
    assert_eq!(
        first.iter().map(|(_, e)| e.sequence).collect::<Vec<_>>(),
        [1, 2, 3]
    );
    assert_eq!(first[0].1, event(run, 1), "decodes to the published event");
    let rest = bus
        .read(run, &first[2].0, 10, Duration::ZERO)
        .await
        .unwrap();
    assert_eq!(
        rest.iter().map(|(_, e)| e.sequence).collect::<Vec<_>>(),
        [4, 5]
    );
    let none = bus
        .read(run, &rest[1].0, 10, Duration::from_millis(50))
        .await
        .unwrap();
    assert!(none.is_empty());
    let other = bus
        .read(
            &d::RunId("someone-else".into()),
            &StreamPosition::start(),
            10,
            Duration::ZERO,
        )
        .await
        .unwrap();
    assert!(other.is_empty(), "runs do not see each other's events");
}

#[tokio::test]
async fn in_process_bus_is_ordered_resumable_and_bounded() {
    ordered_and_resumable(&InProcessBus::new(100), &unique_run("mem")).await;
    let bus = InProcessBus::new(4);
    let run = unique_run("mem-bounded");
    for s in 1..=5 {
        bus.publish(&event(&run, s)).await.unwrap();
    }
    let kept = bus
        .read(&run, &StreamPosition::start(), 100, Duration::ZERO)
        .await
        .unwrap();
    assert_eq!(
        kept.iter().map(|(_, e)| e.sequence).collect::<Vec<_>>(),
        [2, 3, 4, 5],
        "only the last 4 are kept"
    );
}

#[tokio::test]
async fn in_process_read_wakes_on_publish() {
    let bus = std::sync::Arc::new(InProcessBus::new(10));
    let run = unique_run("wake");
    let reader = {
        let (bus, run) = (bus.clone(), run.clone());
        tokio::spawn(async move {
            bus.read(&run, &StreamPosition::start(), 10, Duration::from_secs(10))
                .await
        })
    };
    tokio::time::sleep(Duration::from_millis(20)).await;
    bus.publish(&event(&run, 1)).await.unwrap();
    let got = tokio::time::timeout(Duration::from_secs(5), reader)
        .await
        .unwrap()
        .unwrap()
        .unwrap();
    assert_eq!(got.len(), 1);
}

fn redis_url() -> String {
    std::env::var("REDIS_URL").unwrap_or_else(|_| "redis://127.0.0.1:6379".into())
}

#[tokio::test]
async fn redis_stream_is_ordered_resumable_and_bounded() {
    let bus = RedisBus::connect(&redis_url(), 100)
        .await
        .expect("Redis must be running (scripts/bootstrap.sh services)");
    ordered_and_resumable(&bus, &unique_run("redis")).await;
    let bounded = RedisBus::connect(&redis_url(), 3).await.unwrap();
    let run = unique_run("redis-bounded");
    for s in 1..=5 {
        bounded.publish(&event(&run, s)).await.unwrap();
    }
    assert_eq!(
        bounded.len(&run).await.unwrap(),
        3,
        "MAXLEN bounds the stream"
    );
    let kept = bounded
        .read(&run, &StreamPosition::start(), 100, Duration::ZERO)
        .await
        .unwrap();
    assert_eq!(
        kept.iter().map(|(_, e)| e.sequence).collect::<Vec<_>>(),
        [3, 4, 5]
    );
}

#[tokio::test]
async fn redis_blocking_read_sees_a_later_publish() {
    let bus = RedisBus::connect(&redis_url(), 100).await.unwrap();
    let run = unique_run("redis-block");
    let reader = {
        let (bus, run) = (bus.clone(), run.clone());
        tokio::spawn(async move {
            bus.read(
                &run,
                &StreamPosition("$".into()),
                10,
                Duration::from_secs(5),
            )
            .await
        })
    };
    tokio::time::sleep(Duration::from_millis(100)).await;
    bus.publish(&event(&run, 7)).await.unwrap();
    let got = reader.await.unwrap().unwrap();
    assert_eq!(got.iter().map(|(_, e)| e.sequence).collect::<Vec<_>>(), [7]);
}

#[tokio::test]
async fn an_unreachable_redis_is_an_error_not_a_hang() {
    let result = tokio::time::timeout(
        Duration::from_secs(20),
        RedisBus::connect("redis://127.0.0.1:1", 10),
    )
    .await;
    assert!(matches!(result, Ok(Err(_))), "connect must fail fast");
}

/// Region volumes of every run, and nothing else, reach the shared volumes stream.
async fn volumes_of_all_runs_share_one_stream(bus: &dyn EventBus) {
    let (a, b) = (unique_run("volumes-a"), unique_run("volumes-b"));
    let other = d::Event {
        payload: d::EventPayload::RequestRejected {
            request: d::RequestId("r".into()),
            reason: d::RejectionReason::WaitExceeded,
        },
        ..event(&a, 1)
    };
    bus.publish(&other).await.unwrap();
    bus.publish(&event(&a, 2)).await.unwrap();
    bus.publish(&event(&b, 1)).await.unwrap();
    let all = bus
        .read_volumes(&StreamPosition::start(), 100_000, Duration::ZERO)
        .await
        .unwrap();
    let ours: Vec<(String, u64)> = all
        .iter()
        .filter(|(_, e)| e.run == a || e.run == b)
        .map(|(_, e)| (e.run.0.clone(), e.sequence))
        .collect();
    assert_eq!(ours, [(a.0.clone(), 2), (b.0.clone(), 1)]);
    assert_eq!(
        bus.read(&a, &StreamPosition::start(), 10, Duration::ZERO)
            .await
            .unwrap()
            .len(),
        2,
        "the run's own stream has both"
    );
    let last = all.last().unwrap().0.clone();
    assert!(
        bus.read_volumes(&last, 10, Duration::ZERO)
            .await
            .unwrap()
            .is_empty(),
        "resumes after the last one"
    );
}

#[tokio::test]
async fn in_process_volumes_of_all_runs_share_one_stream() {
    volumes_of_all_runs_share_one_stream(&InProcessBus::new(100)).await;
}

#[tokio::test]
async fn redis_volumes_of_all_runs_share_one_stream() {
    volumes_of_all_runs_share_one_stream(&RedisBus::connect(&redis_url(), 100).await.unwrap())
        .await;
}

/// A publish retried (its answer lost, or replayed after an outage) is on the stream once.
async fn a_retried_publish_is_on_the_stream_once(bus: &dyn EventBus) {
    let run = unique_run("retried");
    for s in [1, 2, 2, 1, 3, 3] {
        bus.publish(&event(&run, s)).await.unwrap();
    }
    let kept = bus
        .read(&run, &StreamPosition::start(), 100, Duration::ZERO)
        .await
        .unwrap();
    assert_eq!(
        kept.iter().map(|(_, e)| e.sequence).collect::<Vec<_>>(),
        [1, 2, 3]
    );
    let volumes = bus
        .read_volumes(&StreamPosition::start(), 100_000, Duration::ZERO)
        .await
        .unwrap();
    assert_eq!(
        volumes.iter().filter(|(_, e)| e.run == run).count(),
        3,
        "the shared volumes stream has each once too"
    );
}

#[tokio::test]
async fn in_process_retried_publish_is_on_the_stream_once() {
    a_retried_publish_is_on_the_stream_once(&InProcessBus::new(100)).await;
}

#[tokio::test]
async fn redis_retried_publish_is_on_the_stream_once() {
    a_retried_publish_is_on_the_stream_once(&RedisBus::connect(&redis_url(), 100).await.unwrap())
        .await;
}
