//! `star loadtest`: decision latency of a running service under load, like wrk2/ghz for this
//! API. Open loop (`--rate`): calls are sent on a fixed schedule and each latency is counted
//! from when the call was due, not when it went out, so a slow server cannot hide its queue
//! (coordinated omission). Closed loop (`--concurrency`): C callers, each sending its next
//! call when the last answered. HDR histograms give p50/p90/p99/p99.9/max; the report is
//! JSON and CSV, with latency over time as a plot. `--ramp` raises the rate until p99
//! passes a bound and reports the highest rate that stayed under it.
use crate::dispatcher::NetworkRegionArgs;
use anyhow::Context as _;
use hdrhistogram::Histogram;
use rand::{Rng as _, SeedableRng as _};
use star_domain as d;
use star_proto::pb;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Rpc {
    Rebalance,
    Dispatch,
    Predict,
}

#[derive(Debug, clap::Args)]
pub struct LoadtestArgs {
    /// The service to load (`http://HOST:PORT`; `https://` with STAR_TLS_CA).
    #[arg(long)]
    pub target: String,
    /// The call to send.
    #[arg(long, value_enum)]
    pub rpc: Rpc,
    /// Open loop: calls per second, sent on schedule whatever the answers.
    #[arg(long, conflicts_with = "concurrency")]
    pub rate: Option<f64>,
    /// Closed loop: callers, each waiting for its answer before the next call.
    #[arg(long)]
    pub concurrency: Option<usize>,
    /// How long each load (each rate of a ramp) runs, e.g. 30s, 2m.
    #[arg(long, default_value = "30s", value_parser = parse_duration)]
    pub duration: Duration,
    /// Vehicles in each Rebalance (all idle) or Dispatch call.
    #[arg(long, default_value_t = 100)]
    pub fleet: usize,
    /// Open requests in each call.
    #[arg(long, default_value_t = 20)]
    pub requests: usize,
    /// Rebalance: the policy to ask for (none, random, ha, star, …).
    #[arg(long, default_value = "ha")]
    pub policy: String,
    /// Payloads recorded from this `star sim` output directory: its network (the newest
    /// `*.net.xml` there or in its `scenario/`, unless --net names one), `--requests`
    /// consecutive requests of its demand (`*.person.xml`) as the open requests, and the
    /// vehicles at the drop-offs of its other requests (where a fleet waits); default:
    /// random positions on the built-in grid (or --net).
    #[arg(long)]
    pub payload_from: Option<PathBuf>,
    /// Ramp: start at --rate (default 50/s), multiply by --ramp-factor after each
    /// --duration, stop when p99 exceeds --p99-bound-ms (or at --ramp-max).
    #[arg(long)]
    pub ramp: bool,
    #[arg(long, default_value_t = 1.5)]
    pub ramp_factor: f64,
    #[arg(long, default_value_t = 5.0)]
    pub p99_bound_ms: f64,
    #[arg(long, default_value_t = 20_000.0)]
    pub ramp_max: f64,
    /// Seed of the payloads.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Report directory: report.json, seconds.csv, latency.svg.
    #[arg(long, default_value = "out/loadtest")]
    pub out: PathBuf,
    #[command(flatten)]
    pub network: NetworkRegionArgs,
}

fn parse_duration(s: &str) -> Result<Duration, String> {
    let (number, unit) = s
        .find(|c: char| !c.is_ascii_digit() && c != '.')
        .map_or((s, "s"), |i| s.split_at(i));
    let value: f64 = number
        .parse()
        .map_err(|_| format!("'{s}': a duration such as 30s, 500ms or 2m"))?;
    let seconds = match unit {
        "ms" => value / 1e3,
        "s" => value,
        "m" => value * 60.0,
        _ => return Err(format!("'{s}': unit ms, s or m")),
    };
    if !(seconds > 0.0 && seconds <= 3_600.0) {
        return Err(format!("'{s}': between 1 ms and one hour"));
    }
    Ok(Duration::from_secs_f64(seconds))
}

/// The most calls a test may have in flight: past it the client, not the server, is the
/// bottleneck, and calls are counted as `client_overloaded` instead of sent.
const MAX_IN_FLIGHT: usize = 10_000;
/// Per-call deadline.
const CALL_DEADLINE: Duration = Duration::from_secs(10);

/// One kind of call, ready to send many times.
#[derive(Debug, Clone)]
enum Payload {
    Rebalance(pb::RebalanceRequest),
    Dispatch(pb::DispatchRequest),
    Predict(pb::PredictRequest),
}

fn payload(args: &LoadtestArgs) -> anyhow::Result<Payload> {
    let (net, regions) = match (&args.payload_from, &args.network.net) {
        (Some(dir), None) => NetworkRegionArgs {
            net: Some(newest_file(dir, ".net.xml")?),
            ..args.network.clone()
        }
        .load()?,
        _ => args.network.load()?,
    };
    let mut rng = rand::rngs::StdRng::seed_from_u64(args.seed);
    let now = 30_000.0;
    let (requests, positions) = match &args.payload_from {
        Some(dir) => recorded_moment(dir, &net, args, now, &mut rng)?,
        None => random_moment(&net, args, now, &mut rng)?,
    };
    Ok(match args.rpc {
        Rpc::Rebalance => Payload::Rebalance(
            d::RebalanceQuery {
                run: d::RunId("loadtest".into()),
                now_s: now,
                policy: Some(args.policy.clone()),
                vehicles: positions
                    .into_iter()
                    .enumerate()
                    .map(|(i, p)| d::IdleVehicle {
                        vehicle: d::VehicleId(format!("load-v{i}")),
                        position: p,
                        idle_time_s: 300.0,
                        onboard_count: 0,
                    })
                    .collect(),
                open_requests: requests,
                observations: Vec::new(),
                forecast: None,
                explain: false,
                seed: args.seed,
                // The last step's region volumes: what `ha` and the learned policies read.
                recent_volumes: vec![d::RegionVolumes {
                    step: 0,
                    time_s: now,
                    volumes: (0..regions.count())
                        .map(|_| rng.random_range(0.0..20.0))
                        .collect(),
                }],
                observation_params: Some(d::ObservationParams::from(&d::StarParameters::default())),
            }
            .into(),
        ),
        Rpc::Dispatch => Payload::Dispatch(
            d::DispatchProblem {
                now_s: now,
                vehicles: positions
                    .into_iter()
                    .enumerate()
                    .map(|(i, p)| d::Vehicle {
                        id: d::VehicleId(format!("load-v{i}")),
                        position: p,
                        capacity: d::ServiceLimits::DEFAULT_CAPACITY,
                        onboard: Vec::new(),
                        assigned: Vec::new(),
                        planned_stops: Vec::new(),
                    })
                    .collect(),
                requests,
                limits: d::ServiceLimits::default(),
                time_budget: None,
                method: d::DispatchMethod::Exact,
                tie_break: d::TieBreak::Co2,
                edge_travel_times: Vec::new(),
                travel_time_version: None,
            }
            .into(),
        ),
        Rpc::Predict => Payload::Predict(
            d::PredictQuery {
                run: d::RunId("loadtest".into()),
                history: (0..d::StarParameters::DEFAULT_HISTORY_STEPS as u64)
                    .map(|step| d::RegionVolumes {
                        step,
                        time_s: step as f64 * 90.0,
                        volumes: (0..regions.count())
                            .map(|_| rng.random_range(0.0..20.0))
                            .collect(),
                    })
                    .collect(),
                horizon_steps: Some(1),
            }
            .into(),
        ),
    })
}

/// Open requests and vehicle positions drawn at random on the network.
fn random_moment(
    net: &star_roadnet::RoadNetwork,
    args: &LoadtestArgs,
    now: f64,
    rng: &mut rand::rngs::StdRng,
) -> anyhow::Result<(Vec<d::Request>, Vec<d::Position>)> {
    let edges: Vec<&star_roadnet::Edge> =
        net.edges().iter().filter(|e| e.in_main_component).collect();
    anyhow::ensure!(!edges.is_empty(), "the network has no routable edge");
    let mut position = || {
        let e = edges[rng.random_range(0..edges.len())];
        d::Position::new(e.id.clone(), rng.random_range(0.0..1.0) * e.length_m)
    };
    let requests = (0..args.requests)
        .map(|i| d::Request {
            id: d::RequestId(format!("load-r{i}")),
            request_time_s: now - 30.0,
            pickup: position(),
            dropoff: position(),
            passengers: 1,
        })
        .collect();
    let positions = (0..args.fleet).map(|_| position()).collect();
    Ok((requests, positions))
}

/// A moment of a recorded run: `--requests` consecutive requests of its demand (from a
/// seeded start) open at once, and `--fleet` vehicles at the drop-offs of its requests.
fn recorded_moment(
    dir: &std::path::Path,
    net: &star_roadnet::RoadNetwork,
    args: &LoadtestArgs,
    now: f64,
    rng: &mut rand::rngs::StdRng,
) -> anyhow::Result<(Vec<d::Request>, Vec<d::Position>)> {
    let file = newest_file(dir, ".person.xml")?;
    let on_network = |edge: &str| {
        net.edge_idx(edge)
            .ok()
            .filter(|&e| net.edge(e).in_main_component)
            .map(|e| net.edge(e))
    };
    let demand: Vec<(&star_roadnet::Edge, f64, &star_roadnet::Edge)> =
        star_sumo_bridge::load_person_requests(&file, None)?
            .iter()
            .filter_map(|r| {
                Some((
                    on_network(&r.from_edge)?,
                    r.depart_pos_m,
                    on_network(&r.to_edge)?,
                ))
            })
            .collect();
    anyhow::ensure!(
        !demand.is_empty(),
        "--payload-from {}: none of its requests is on the network's main component",
        file.display()
    );
    let start = rng.random_range(0..demand.len());
    let requests = (0..args.requests)
        .map(|i| {
            let (from, offset, to) = demand[(start + i) % demand.len()];
            d::Request {
                id: d::RequestId(format!("load-r{i}")),
                request_time_s: now - 30.0,
                pickup: d::Position::new(from.id.clone(), offset.clamp(0.0, from.length_m)),
                dropoff: d::Position::new(to.id.clone(), to.length_m / 2.0),
                passengers: 1,
            }
        })
        .collect();
    let positions = (0..args.fleet)
        .map(|_| {
            let (_, _, to) = demand[rng.random_range(0..demand.len())];
            d::Position::new(to.id.clone(), rng.random_range(0.0..1.0) * to.length_m)
        })
        .collect();
    Ok((requests, positions))
}

/// The newest `*SUFFIX` (or `*SUFFIX.gz`) file in `dir` or `dir/scenario` (a `star sim`
/// output directory keeps its scenario there; the network it ran on is written last).
fn newest_file(dir: &std::path::Path, suffix: &str) -> anyhow::Result<PathBuf> {
    anyhow::ensure!(
        dir.is_dir(),
        "--payload-from {}: not a directory",
        dir.display()
    );
    let mut found: Vec<(std::time::SystemTime, PathBuf)> = Vec::new();
    for folder in [dir.to_owned(), dir.join("scenario")] {
        let Ok(entries) = std::fs::read_dir(&folder) else {
            continue;
        };
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if name.ends_with(suffix) || name.ends_with(&format!("{suffix}.gz")) {
                let modified = entry
                    .metadata()
                    .and_then(|m| m.modified())
                    .unwrap_or(std::time::UNIX_EPOCH);
                found.push((modified, entry.path()));
            }
        }
    }
    found
        .into_iter()
        .max()
        .map(|(_, path)| path)
        .with_context(|| {
            format!(
                "--payload-from {}: no *{suffix} file there or in its scenario/ (a `star sim` output directory has one)",
                dir.display()
            )
        })
}

/// The client of one kind of call.
#[derive(Clone)]
struct Caller {
    channel: star_runtime::TracedChannel,
    payload: Payload,
}

impl Caller {
    /// One call; the gRPC status code's name (OK for success).
    async fn call(&self) -> String {
        fn named(r: Result<(), tonic::Status>) -> String {
            match r {
                Ok(()) => "OK".into(),
                Err(s) => format!("{:?}", s.code()),
            }
        }
        match &self.payload {
            Payload::Rebalance(p) => {
                let mut req = tonic::Request::new(p.clone());
                req.set_timeout(CALL_DEADLINE);
                let mut c = pb::rebalancing_policy_client::RebalancingPolicyClient::new(
                    self.channel.clone(),
                );
                named(c.rebalance(req).await.map(drop))
            }
            Payload::Dispatch(p) => {
                let mut req = tonic::Request::new(p.clone());
                req.set_timeout(CALL_DEADLINE);
                let mut c = pb::dispatcher_client::DispatcherClient::new(self.channel.clone())
                    .max_decoding_message_size(64 << 20);
                named(c.dispatch(req).await.map(drop))
            }
            Payload::Predict(p) => {
                let mut req = tonic::Request::new(p.clone());
                req.set_timeout(CALL_DEADLINE);
                let mut c = pb::forecast_client::ForecastClient::new(self.channel.clone());
                named(c.predict(req).await.map(drop))
            }
        }
    }
}

/// What one load measured.
#[derive(Debug, Default)]
struct Recorder {
    /// Latency of answered calls (any status), microseconds.
    latency: Option<Histogram<u64>>,
    /// Latency of the calls answered with an error (shed, deadline, …), microseconds.
    failed: Option<Histogram<u64>>,
    statuses: BTreeMap<String, u64>,
    /// Per second since the start: calls answered, and their latency histogram.
    seconds: Vec<(u64, Histogram<u64>)>,
    client_overloaded: u64,
}

impl Recorder {
    fn new(seconds: usize) -> Self {
        let hist = || Histogram::<u64>::new_with_bounds(1, 60_000_000, 3).expect("valid bounds");
        Self {
            latency: Some(hist()),
            failed: Some(hist()),
            statuses: BTreeMap::new(),
            seconds: (0..seconds).map(|_| (0, hist())).collect(),
            client_overloaded: 0,
        }
    }

    fn record(&mut self, second: usize, latency: Duration, status: String) {
        let us = (latency.as_micros() as u64).clamp(1, 60_000_000);
        if let Some(h) = &mut self.latency {
            let _ = h.record(us);
        }
        if status != "OK"
            && let Some(h) = &mut self.failed
        {
            let _ = h.record(us);
        }
        if let Some((n, h)) = self.seconds.get_mut(second) {
            *n += 1;
            let _ = h.record(us);
        }
        *self.statuses.entry(status).or_default() += 1;
    }
}

/// The figures of one load.
#[derive(Debug, serde::Serialize)]
struct Summary {
    mode: String,
    rate_per_s: Option<f64>,
    concurrency: Option<usize>,
    duration_s: f64,
    answered: u64,
    throughput_per_s: f64,
    p50_ms: f64,
    p90_ms: f64,
    p99_ms: f64,
    p999_ms: f64,
    max_ms: f64,
    /// p99 of the calls answered with an error: how fast a shed call is told.
    failed_p99_ms: Option<f64>,
    statuses: BTreeMap<String, u64>,
    client_overloaded: u64,
}

async fn run_load(
    caller: &Caller,
    rate: Option<f64>,
    concurrency: Option<usize>,
    duration: Duration,
) -> (Summary, Recorder) {
    let seconds = duration.as_secs_f64().ceil() as usize + 1;
    let recorder = Arc::new(Mutex::new(Recorder::new(seconds)));
    let start = Instant::now();
    let in_flight = Arc::new(tokio::sync::Semaphore::new(MAX_IN_FLIGHT));
    let mut tasks = tokio::task::JoinSet::new();
    match (rate, concurrency) {
        (Some(rate), _) => {
            let interval = Duration::from_secs_f64(1.0 / rate);
            let total = (duration.as_secs_f64() * rate).round() as u64;
            for i in 0..total {
                // When this call is due: its latency counts from here.
                let due = start + interval.mul_f64(i as f64);
                tokio::time::sleep_until(due.into()).await;
                let Ok(permit) = Arc::clone(&in_flight).try_acquire_owned() else {
                    recorder
                        .lock()
                        .unwrap_or_else(std::sync::PoisonError::into_inner)
                        .client_overloaded += 1;
                    continue;
                };
                let (caller, recorder) = (caller.clone(), Arc::clone(&recorder));
                tasks.spawn(async move {
                    let status = caller.call().await;
                    let second = due.duration_since(start).as_secs() as usize;
                    recorder
                        .lock()
                        .unwrap_or_else(std::sync::PoisonError::into_inner)
                        .record(second, due.elapsed(), status);
                    drop(permit);
                });
            }
        }
        (None, c) => {
            let end = start + duration;
            for _ in 0..c.unwrap_or(1) {
                let (caller, recorder) = (caller.clone(), Arc::clone(&recorder));
                tasks.spawn(async move {
                    while Instant::now() < end {
                        let sent = Instant::now();
                        let status = caller.call().await;
                        let second = sent.duration_since(start).as_secs() as usize;
                        recorder
                            .lock()
                            .unwrap_or_else(std::sync::PoisonError::into_inner)
                            .record(second, sent.elapsed(), status);
                    }
                });
            }
        }
    }
    while tasks.join_next().await.is_some() {}
    let elapsed = start.elapsed().as_secs_f64();
    let recorder = Arc::into_inner(recorder)
        .expect("every task has ended")
        .into_inner()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let h = recorder.latency.as_ref().expect("made with a histogram");
    let ms = |q: f64| h.value_at_quantile(q) as f64 / 1e3;
    let summary = Summary {
        mode: if rate.is_some() {
            "open loop".into()
        } else {
            "closed loop".into()
        },
        rate_per_s: rate,
        concurrency,
        duration_s: elapsed,
        answered: h.len(),
        throughput_per_s: h.len() as f64 / elapsed,
        p50_ms: ms(0.5),
        p90_ms: ms(0.9),
        p99_ms: ms(0.99),
        p999_ms: ms(0.999),
        max_ms: h.max() as f64 / 1e3,
        failed_p99_ms: recorder
            .failed
            .as_ref()
            .filter(|f| !f.is_empty())
            .map(|f| f.value_at_quantile(0.99) as f64 / 1e3),
        statuses: recorder.statuses.clone(),
        client_overloaded: recorder.client_overloaded,
    };
    (summary, recorder)
}

pub fn run(args: LoadtestArgs) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.rate.is_some() || args.concurrency.is_some() || args.ramp,
        "give --rate R (open loop), --concurrency C (closed loop) or --ramp"
    );
    if let Some(r) = args.rate {
        anyhow::ensure!(
            r.is_finite() && r > 0.0 && r <= 100_000.0,
            "--rate: between 0 and 100,000 calls/s, got {r}"
        );
    }
    anyhow::ensure!(
        args.concurrency
            .is_none_or(|c| (1..=MAX_IN_FLIGHT).contains(&c)),
        "--concurrency: 1 ..= {MAX_IN_FLIGHT}"
    );
    anyhow::ensure!(args.ramp_factor > 1.0, "--ramp-factor: above 1");
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let payload = payload(&args)?;
    let runtime = tokio::runtime::Runtime::new()?;
    runtime.block_on(async {
        let channel = star_runtime::client_endpoint(&args.target)?
            .connect_timeout(Duration::from_secs(5))
            .connect()
            .await
            .with_context(|| format!("cannot reach {}", star_domain::redact_url(&args.target)))?;
        let caller = Caller {
            channel: star_runtime::traced(channel),
            payload,
        };
        // Warm up (connections, caches) before anything is measured.
        for _ in 0..3 {
            caller.call().await;
        }
        let mut summaries = Vec::new();
        let mut last = None;
        if args.ramp {
            let mut rate = args.rate.unwrap_or(50.0);
            let mut sustained = None;
            while rate <= args.ramp_max {
                let (s, recorder) = run_load(&caller, Some(rate), None, args.duration).await;
                println!(
                    "rate {rate:.1}/s: p99 {:.2} ms, throughput {:.0}/s, {:?}",
                    s.p99_ms, s.throughput_per_s, s.statuses
                );
                let ok = s.p99_ms <= args.p99_bound_ms
                    && s.client_overloaded == 0
                    && s.statuses.keys().all(|k| k == "OK");
                summaries.push(s);
                last = Some(recorder);
                if !ok {
                    break;
                }
                sustained = Some(rate);
                rate *= args.ramp_factor;
            }
            println!(
                "highest rate with p99 <= {} ms and every call OK: {}",
                args.p99_bound_ms,
                sustained.map_or("none (even the first rate failed)".into(), |r| format!(
                    "{r:.1}/s"
                ))
            );
        } else {
            let (s, recorder) = run_load(&caller, args.rate, args.concurrency, args.duration).await;
            summaries.push(s);
            last = Some(recorder);
        }
        write_report(&args, &summaries, last.as_ref())
    })
}

fn write_report(
    args: &LoadtestArgs,
    summaries: &[Summary],
    last: Option<&Recorder>,
) -> anyhow::Result<()> {
    let report = serde_json::json!({
        "target": star_domain::redact_url(&args.target),
        "rpc": format!("{:?}", args.rpc).to_lowercase(),
        "fleet": args.fleet,
        "requests": args.requests,
        "loads": summaries,
    });
    std::fs::write(
        args.out.join("report.json"),
        serde_json::to_string_pretty(&report)? + "\n",
    )?;
    let mut csv = String::from(
        "rate_per_s,concurrency,answered,throughput_per_s,p50_ms,p90_ms,p99_ms,p999_ms,max_ms,not_ok\n",
    );
    for s in summaries {
        let not_ok: u64 = s
            .statuses
            .iter()
            .filter(|(k, _)| *k != "OK")
            .map(|(_, n)| n)
            .sum();
        csv.push_str(&format!(
            "{},{},{},{:.1},{:.3},{:.3},{:.3},{:.3},{:.3},{}\n",
            s.rate_per_s.map_or(String::new(), |r| format!("{r:.1}")),
            s.concurrency.map_or(String::new(), |c| c.to_string()),
            s.answered,
            s.throughput_per_s,
            s.p50_ms,
            s.p90_ms,
            s.p99_ms,
            s.p999_ms,
            s.max_ms,
            not_ok + s.client_overloaded
        ));
    }
    std::fs::write(args.out.join("loads.csv"), csv)?;
    if let Some(recorder) = last {
        let mut seconds = String::from("second,answered,p50_ms,p99_ms,max_ms\n");
        let mut points = Vec::new();
        for (i, (n, h)) in recorder
            .seconds
            .iter()
            .enumerate()
            .filter(|(_, (n, _))| *n > 0)
        {
            let q = |q: f64| h.value_at_quantile(q) as f64 / 1e3;
            seconds.push_str(&format!(
                "{i},{n},{:.3},{:.3},{:.3}\n",
                q(0.5),
                q(0.99),
                h.max() as f64 / 1e3
            ));
            points.push((i, [q(0.5), q(0.99), h.max() as f64 / 1e3]));
        }
        std::fs::write(args.out.join("seconds.csv"), seconds)?;
        crate::plot::write_lines_svg(
            &args.out.join("latency.svg"),
            &format!("{:?} latency over time (last load)", args.rpc),
            "second",
            "latency (ms)",
            &["p50", "p99", "max"],
            &points,
        )?;
    }
    for s in summaries {
        println!(
            "{}{}: {} answered, {:.0}/s; p50 {:.2} ms, p90 {:.2}, p99 {:.2}, p99.9 {:.2}, max {:.2}; {:?}{}",
            s.mode,
            s.rate_per_s.map_or_else(
                || format!(" ×{}", s.concurrency.unwrap_or(1)),
                |r| format!(" {r:.0}/s")
            ),
            s.answered,
            s.throughput_per_s,
            s.p50_ms,
            s.p90_ms,
            s.p99_ms,
            s.p999_ms,
            s.max_ms,
            s.statuses,
            if s.client_overloaded > 0 {
                format!(", {} not sent (client overloaded)", s.client_overloaded)
            } else {
                String::new()
            }
        );
    }
    println!(
        "report: {0}/report.json, {0}/loads.csv, {0}/seconds.csv, {0}/latency.svg",
        args.out.display()
    );
    Ok(())
}

#[derive(Debug, clap::Args)]
pub struct HealthArgs {
    /// The service (`http://HOST:PORT`).
    #[arg(long)]
    pub target: String,
    /// The service name to ask about (default "": the whole server).
    #[arg(long, default_value = "")]
    pub service: String,
    /// How long to wait for an answer.
    #[arg(long, default_value = "2s", value_parser = parse_duration)]
    pub timeout: Duration,
}

/// `star health`: Ok when the service answers SERVING within the timeout.
pub async fn health(args: HealthArgs) -> anyhow::Result<()> {
    let check = async {
        let channel = star_runtime::client_endpoint(&args.target)?
            .connect()
            .await?;
        let reply = tonic_health::pb::health_client::HealthClient::new(channel)
            .check(tonic_health::pb::HealthCheckRequest {
                service: args.service.clone(),
            })
            .await?
            .into_inner();
        anyhow::Ok(reply.status())
    };
    let status = tokio::time::timeout(args.timeout, check)
        .await
        .map_err(|_| {
            anyhow::anyhow!(
                "{}: no answer within {:?}",
                star_domain::redact_url(&args.target),
                args.timeout
            )
        })??;
    println!("{status:?}");
    anyhow::ensure!(
        status == tonic_health::pb::health_check_response::ServingStatus::Serving,
        "{} is {status:?}",
        star_domain::redact_url(&args.target)
    );
    Ok(())
}
