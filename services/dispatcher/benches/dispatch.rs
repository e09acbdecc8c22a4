//! Dispatch solve time (p50/p99), service rate and peak memory on the Lower Manhattan
//! network, with requests resampled from the real FHV requests, for 10/100/1,000 vehicles ×
//! 5/50/300 new requests per step and the three methods.
//!
//! Run: `cargo bench -p star-dispatcher --bench dispatch [-- SAMPLES]` (default 10 steps per
//! cell; data from `$STAR_DATA_DIR`, default `../shared/data`). Service rate is requests
//! served / requests offered in the step; the exact method's is also given relative to GR's.
use rand::{Rng, SeedableRng};
use star_dispatcher::{Dispatcher, SolverConfig};
use star_domain as d;
use star_roadnet::RoadNetwork;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

fn data_dir() -> PathBuf {
    std::env::var_os("STAR_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"))
}

/// (pickup edge, pickup offset, drop-off edge) of every request in the file.
fn real_requests(path: &std::path::Path) -> Vec<(String, f64, String)> {
    star_sumo_bridge::load_person_requests(path, None)
        .unwrap_or_else(|e| panic!("{e}"))
        .into_iter()
        .map(|r| (r.from_edge, r.depart_pos_m, r.to_edge))
        .collect()
}

fn peak_rss_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

fn reset_peak_rss() {
    // Linux: "5" resets the peak resident set size of the process.
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

fn step(
    net: &RoadNetwork,
    pool: &[(String, f64, String)],
    fleet: usize,
    requests: usize,
    seed: u64,
    method: d::DispatchMethod,
) -> d::DispatchProblem {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let main: Vec<&star_roadnet::Edge> =
        net.edges().iter().filter(|e| e.in_main_component).collect();
    let now = 10_000.0;
    let at = |rng: &mut rand::rngs::StdRng| {
        let e = main[rng.random_range(0..main.len())];
        d::Position::new(e.id.clone(), rng.random_range(0.0..e.length_m))
    };
    let vehicles = (0..fleet)
        .map(|i| {
            let position = at(&mut rng);
            let onboard = if rng.random_bool(0.3) {
                vec![d::OnboardRequest {
                    request: d::Request {
                        id: d::RequestId(format!("on{i}")),
                        request_time_s: now - 100.0,
                        pickup: position.clone(),
                        dropoff: at(&mut rng),
                        passengers: 1,
                    },
                    pickup_time_s: now,
                }]
            } else {
                Vec::new()
            };
            d::Vehicle {
                id: d::VehicleId(format!("v{i}")),
                position,
                capacity: 3,
                onboard,
                assigned: vec![],
                planned_stops: vec![],
            }
        })
        .collect();
    let mut reqs = Vec::with_capacity(requests);
    while reqs.len() < requests {
        let (from, offset, to) = &pool[rng.random_range(0..pool.len())];
        let (Ok(a), Ok(b)) = (net.edge_idx(from), net.edge_idx(to)) else {
            continue;
        };
        if !net.edge(a).in_main_component || !net.edge(b).in_main_component || a == b {
            continue;
        }
        reqs.push(d::Request {
            id: d::RequestId(format!("r{}", reqs.len())),
            request_time_s: now - rng.random_range(0.0..90.0),
            pickup: d::Position::new(from.clone(), offset.min(net.edge(a).length_m)),
            dropoff: d::Position::new(to.clone(), net.edge(b).length_m / 2.0),
            passengers: 1,
        });
    }
    d::DispatchProblem {
        now_s: now,
        vehicles,
        requests: reqs,
        limits: d::ServiceLimits::default(),
        time_budget: Some(Duration::from_millis(900)),
        method,
        tie_break: d::TieBreak::Co2,
        edge_travel_times: vec![],
        travel_time_version: None,
    }
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() as f64 - 1.0) * p).round() as usize]
}

fn main() {
    let samples: u64 = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(10);
    let dir = data_dir().join("lower-manhattan");
    let net =
        Arc::new(RoadNetwork::load(dir.join("osm.net.xml.gz")).unwrap_or_else(|e| panic!("{e}")));
    let pool = real_requests(&dir.join("requests-days00-20.person.xml"));
    println!(
        "network: {}; {} real requests to resample; {samples} steps per cell",
        net.summary(),
        pool.len()
    );
    let dispatcher = Dispatcher::new(
        Arc::clone(&net),
        SolverConfig::default(),
        Duration::from_secs(1),
    );
    // Warm the free-flow travel-time rows once, as a long-running service has them.
    let warm = step(&net, &pool, 1000, 300, 999, d::DispatchMethod::Greedy);
    let _ = dispatcher.dispatch(&warm);
    println!(
        "{:>6} {:>5} {:>10} {:>9} {:>9} {:>8} {:>9} {:>8}",
        "fleet", "req", "method", "p50 ms", "p99 ms", "served", "vs GR", "peak MB"
    );
    let progress = indicatif::ProgressBar::new(9 * 3 * samples);
    progress.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} steps {elapsed}")
            .expect("valid template"),
    );
    for fleet in [10, 100, 1000] {
        for requests in [5, 50, 300] {
            let mut gr_rate = f64::NAN;
            for method in [
                d::DispatchMethod::Greedy,
                d::DispatchMethod::Reference,
                d::DispatchMethod::Exact,
            ] {
                reset_peak_rss();
                let mut times = Vec::new();
                let (mut served, mut offered) = (0usize, 0usize);
                let mut timed_out = 0;
                for s in 0..samples {
                    let problem = step(&net, &pool, fleet, requests, s, method);
                    let started = Instant::now();
                    let outcome = dispatcher.dispatch(&problem).expect("valid instance");
                    times.push(started.elapsed().as_secs_f64() * 1e3);
                    served += outcome.stats.requests_served as usize;
                    offered += requests;
                    timed_out += usize::from(outcome.stats.timed_out);
                    progress.inc(1);
                }
                times.sort_by(f64::total_cmp);
                let rate = served as f64 / offered as f64;
                if method == d::DispatchMethod::Greedy {
                    gr_rate = rate;
                }
                progress.suspend(|| {
                    println!(
                        "{fleet:>6} {requests:>5} {:>10} {:>9.1} {:>9.1} {:>8.3} {:>9} {:>8.0}{}",
                        format!("{method:?}").to_lowercase(),
                        percentile(&times, 0.5),
                        percentile(&times, 0.99),
                        rate,
                        format!("{:+.3}", rate - gr_rate),
                        peak_rss_mb(),
                        if timed_out > 0 {
                            format!("  ({timed_out} budget-limited)")
                        } else {
                            String::new()
                        }
                    )
                });
            }
        }
    }
    progress.finish_and_clear();
}
