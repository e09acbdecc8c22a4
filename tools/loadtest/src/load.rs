//! One load: calls sent open loop (on a schedule, latency counted from each call's due
//! instant) or closed loop (C callers back to back), recorded in HDR histograms.
use crate::payload::Payload;
use crate::schedule::Schedule;
use hdrhistogram::Histogram;
use star_proto::pb;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The most calls a load may have in flight: past it the client, not the server, is the
/// bottleneck, and calls are counted as `client_overloaded` instead of sent.
pub const MAX_IN_FLIGHT: usize = 10_000;
/// Per-call deadline.
pub const CALL_DEADLINE: Duration = Duration::from_secs(10);

/// How calls are sent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// Calls per second, sent on schedule whatever the answers.
    OpenLoop { rate: f64 },
    /// Callers, each sending its next call when the last answered.
    ClosedLoop { concurrency: usize },
}

/// The client of one kind of call.
#[derive(Clone)]
pub struct Caller {
    channel: star_runtime::TracedChannel,
    payload: Payload,
}

impl std::fmt::Debug for Caller {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Caller")
            .field("method", &self.payload.method())
            .finish_non_exhaustive()
    }
}

impl Caller {
    pub fn new(channel: star_runtime::TracedChannel, payload: Payload) -> Self {
        Self { channel, payload }
    }

    /// The same channel, calling the server's health check: the calibration load.
    pub fn health_check(&self) -> Self {
        Self {
            channel: self.channel.clone(),
            payload: Payload::Health,
        }
    }

    /// One call; the gRPC status code's name (OK for success).
    pub async fn call(&self) -> String {
        fn named(r: Result<(), tonic::Status>) -> String {
            match r {
                Ok(()) => "OK".into(),
                Err(s) => format!("{:?}", s.code()),
            }
        }
        fn request<T>(message: T) -> tonic::Request<T> {
            let mut req = tonic::Request::new(message);
            req.set_timeout(CALL_DEADLINE);
            req
        }
        let channel = self.channel.clone();
        match &self.payload {
            Payload::Rebalance(p) => {
                let mut c = pb::rebalancing_policy_client::RebalancingPolicyClient::new(channel);
                named(c.rebalance(request(p.clone())).await.map(drop))
            }
            Payload::Dispatch(p) => {
                let mut c = pb::dispatcher_client::DispatcherClient::new(channel)
                    .max_decoding_message_size(64 << 20);
                named(c.dispatch(request(p.clone())).await.map(drop))
            }
            Payload::Predict(p) => {
                let mut c = pb::forecast_client::ForecastClient::new(channel);
                named(c.predict(request(p.clone())).await.map(drop))
            }
            Payload::Health => {
                let mut c = tonic_health::pb::health_client::HealthClient::new(channel);
                let check = tonic_health::pb::HealthCheckRequest {
                    service: String::new(),
                };
                named(c.check(request(check)).await.map(drop))
            }
        }
    }
}

fn histogram() -> Histogram<u64> {
    Histogram::<u64>::new_with_bounds(1, 60_000_000, 3).expect("valid bounds")
}

fn micros(d: Duration) -> u64 {
    (d.as_micros() as u64).clamp(1, 60_000_000)
}

/// What one load measured.
#[derive(Debug)]
pub struct Recorder {
    /// Latency of answered calls (any status), microseconds.
    pub latency: Histogram<u64>,
    /// Latency of the calls answered with an error (shed, deadline, …), microseconds.
    pub failed: Histogram<u64>,
    /// Open loop: how late the generator released each call after it was due,
    /// microseconds — the generator's own share of every latency.
    pub send_lateness: Histogram<u64>,
    pub statuses: BTreeMap<String, u64>,
    /// Per second since the start: calls answered, and their latency histogram.
    pub seconds: Vec<(u64, Histogram<u64>)>,
    pub client_overloaded: u64,
}

impl Recorder {
    fn new(seconds: usize) -> Self {
        Self {
            latency: histogram(),
            failed: histogram(),
            send_lateness: histogram(),
            statuses: BTreeMap::new(),
            seconds: (0..seconds).map(|_| (0, histogram())).collect(),
            client_overloaded: 0,
        }
    }

    fn record(&mut self, second: usize, latency: Duration, status: String) {
        let us = micros(latency);
        let _ = self.latency.record(us);
        if status != "OK" {
            let _ = self.failed.record(us);
        }
        if let Some((n, h)) = self.seconds.get_mut(second) {
            *n += 1;
            let _ = h.record(us);
        }
        *self.statuses.entry(status).or_default() += 1;
    }
}

fn lock(recorder: &Mutex<Recorder>) -> std::sync::MutexGuard<'_, Recorder> {
    recorder
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Percentiles of a histogram in milliseconds.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Percentiles {
    pub p50_ms: f64,
    pub p90_ms: f64,
    pub p99_ms: f64,
    pub p999_ms: f64,
    pub max_ms: f64,
}

impl Percentiles {
    pub fn of(h: &Histogram<u64>) -> Self {
        let ms = |q: f64| h.value_at_quantile(q) as f64 / 1e3;
        Self {
            p50_ms: ms(0.5),
            p90_ms: ms(0.9),
            p99_ms: ms(0.99),
            p999_ms: ms(0.999),
            max_ms: h.max() as f64 / 1e3,
        }
    }
}

/// The figures of one load.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Summary {
    pub mode: String,
    pub rate_per_s: Option<f64>,
    pub concurrency: Option<usize>,
    pub duration_s: f64,
    pub answered: u64,
    pub throughput_per_s: f64,
    pub p50_ms: f64,
    pub p90_ms: f64,
    pub p99_ms: f64,
    pub p999_ms: f64,
    pub max_ms: f64,
    /// p99 of the calls answered with an error: how fast a shed call is told.
    pub failed_p99_ms: Option<f64>,
    pub statuses: BTreeMap<String, u64>,
    pub client_overloaded: u64,
    /// Open loop: how late the generator released calls after they were due (already
    /// inside every latency above).
    pub send_lateness: Option<Percentiles>,
    /// The same shape of load against the server's health check, run right after: the floor
    /// that the generator, transport and server framework put under every latency above.
    pub floor: Option<Floor>,
}

/// A calibration load's result.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Floor {
    pub rpc: String,
    pub answered: u64,
    pub p50_ms: f64,
    pub p99_ms: f64,
    pub max_ms: f64,
}

impl Summary {
    /// True when every call was sent and answered OK within `p99_bound_ms` at p99.
    pub fn sustained(&self, p99_bound_ms: f64) -> bool {
        self.p99_ms <= p99_bound_ms
            && self.client_overloaded == 0
            && self.statuses.keys().all(|k| k == "OK")
    }

    /// One line for the terminal.
    pub fn line(&self) -> String {
        let mut line = format!(
            "{}{}: {} answered, {:.0}/s; p50 {:.2} ms, p90 {:.2}, p99 {:.2}, p99.9 {:.2}, max {:.2}; {:?}",
            self.mode,
            self.rate_per_s.map_or_else(
                || format!(" ×{}", self.concurrency.unwrap_or(1)),
                |r| format!(" {r:.0}/s")
            ),
            self.answered,
            self.throughput_per_s,
            self.p50_ms,
            self.p90_ms,
            self.p99_ms,
            self.p999_ms,
            self.max_ms,
            self.statuses,
        );
        if self.client_overloaded > 0 {
            line += &format!(", {} not sent (client overloaded)", self.client_overloaded);
        }
        if let Some(late) = &self.send_lateness {
            line += &format!(
                "\n    sent late: p50 {:.3} ms, p99 {:.3}, max {:.3}",
                late.p50_ms, late.p99_ms, late.max_ms
            );
        }
        if let Some(floor) = &self.floor {
            line += &format!(
                "\n    floor ({} at the same load): p50 {:.2} ms, p99 {:.2}, max {:.2}",
                floor.rpc, floor.p50_ms, floor.p99_ms, floor.max_ms
            );
        }
        line
    }
}

/// Runs one load of `caller` for `duration`.
pub async fn run_load(caller: &Caller, shape: Shape, duration: Duration) -> (Summary, Recorder) {
    let seconds = duration.as_secs_f64().ceil() as usize + 1;
    let recorder = Arc::new(Mutex::new(Recorder::new(seconds)));
    let in_flight = Arc::new(tokio::sync::Semaphore::new(MAX_IN_FLIGHT));
    let start;
    match shape {
        Shape::OpenLoop { rate } => {
            let schedule = Schedule::at_rate(rate, duration);
            start = schedule.start;
            let runtime = tokio::runtime::Handle::current();
            let (caller, recorder, in_flight) = (
                caller.clone(),
                Arc::clone(&recorder),
                Arc::clone(&in_flight),
            );
            // The clock runs on a thread of its own so that its spinning never holds up a
            // call's task, and a call's task never delays the clock.
            let clock = std::thread::spawn(move || {
                schedule.run(|_, due| {
                    let late = Instant::now().duration_since(due);
                    let Ok(permit) = Arc::clone(&in_flight).try_acquire_owned() else {
                        lock(&recorder).client_overloaded += 1;
                        return;
                    };
                    let _ = lock(&recorder).send_lateness.record(micros(late));
                    let (caller, recorder) = (caller.clone(), Arc::clone(&recorder));
                    runtime.spawn(async move {
                        let status = caller.call().await;
                        let second = due.duration_since(schedule.start).as_secs() as usize;
                        lock(&recorder).record(second, due.elapsed(), status);
                        // The recorder goes before the permit: all permits back means
                        // nobody holds the recorder any more.
                        drop(recorder);
                        drop(permit);
                    });
                });
            });
            let _ = tokio::task::spawn_blocking(move || clock.join()).await;
        }
        Shape::ClosedLoop { concurrency } => {
            start = Instant::now();
            let end = start + duration;
            for _ in 0..concurrency {
                let (caller, recorder) = (caller.clone(), Arc::clone(&recorder));
                let permit = Arc::clone(&in_flight)
                    .try_acquire_owned()
                    .expect("concurrency is at most MAX_IN_FLIGHT");
                tokio::spawn(async move {
                    while Instant::now() < end {
                        let sent = Instant::now();
                        let status = caller.call().await;
                        let second = sent.duration_since(start).as_secs() as usize;
                        lock(&recorder).record(second, sent.elapsed(), status);
                    }
                    drop(recorder);
                    drop(permit);
                });
            }
        }
    }
    // Every call holds a permit until it is recorded: all of them back means all answered.
    let _all = in_flight
        .acquire_many(MAX_IN_FLIGHT as u32)
        .await
        .expect("the semaphore is never closed");
    let elapsed = start.elapsed().as_secs_f64();
    let recorder = Arc::into_inner(recorder)
        .expect("every call has been recorded")
        .into_inner()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let p = Percentiles::of(&recorder.latency);
    let (rate_per_s, concurrency) = match shape {
        Shape::OpenLoop { rate } => (Some(rate), None),
        Shape::ClosedLoop { concurrency } => (None, Some(concurrency)),
    };
    let summary = Summary {
        mode: if rate_per_s.is_some() {
            "open loop".into()
        } else {
            "closed loop".into()
        },
        rate_per_s,
        concurrency,
        duration_s: elapsed,
        answered: recorder.latency.len(),
        throughput_per_s: recorder.latency.len() as f64 / elapsed,
        p50_ms: p.p50_ms,
        p90_ms: p.p90_ms,
        p99_ms: p.p99_ms,
        p999_ms: p.p999_ms,
        max_ms: p.max_ms,
        failed_p99_ms: (!recorder.failed.is_empty())
            .then(|| recorder.failed.value_at_quantile(0.99) as f64 / 1e3),
        statuses: recorder.statuses.clone(),
        client_overloaded: recorder.client_overloaded,
        send_lateness: (!recorder.send_lateness.is_empty())
            .then(|| Percentiles::of(&recorder.send_lateness)),
        floor: None,
    };
    (summary, recorder)
}

/// The same shape of load against the server's health check for `duration`.
pub async fn calibrate(caller: &Caller, shape: Shape, duration: Duration) -> Floor {
    let health = caller.health_check();
    let (s, _) = run_load(&health, shape, duration).await;
    Floor {
        rpc: Payload::Health.method().into(),
        answered: s.answered,
        p50_ms: s.p50_ms,
        p99_ms: s.p99_ms,
        max_ms: s.max_ms,
    }
}
