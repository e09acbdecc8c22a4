//! Dispatch solve time (p50/p99), service rate and peak memory on the Lower Manhattan
//! network, with requests resampled from the real FHV requests, for fleets × new requests
//! per step (default 10/100/1,000 × 5/50/300) and the three methods, on the same instances.
//!
//! Run: `cargo bench -p star-dispatcher --bench dispatch [-- SAMPLES] [--fleets 500,1000,2000]
//! [--requests 100,300,600] [--csv FILE] [--svg FILE]` (default 10 steps per cell; data from
//! `$STAR_DATA_DIR`, default `../shared/data`). Service rate is requests served / requests
//! offered in the step; the exact method's is also given relative to GR's, with the steps on
//! which it served fewer than GR (it must never: GR is one of its incumbents). The exact
//! method's phases (median ms) say where its budget goes. `--csv` writes one row per step and
//! method; `--svg` plots p50 solve time against fleet size, log-log, one line per method and
//! request count. `--live` gives every step its own live travel times (each routable edge's
//! free-flow time × a factor drawn in [1, 1.5], under a new version), as the closed loop does
//! every decision step: the dispatcher then computes its travel-time rows afresh per call.
use rand::{Rng, SeedableRng};
use star_dispatcher::{Cutoff, Dispatcher, SolverConfig};
use star_domain as d;
use star_roadnet::RoadNetwork;
use std::io::Write as _;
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
    star_scenarios::load_person_requests(path, None)
        .unwrap_or_else(|e| panic!("{e}"))
        .into_iter()
        .map(|r| (r.from_edge, r.depart_pos_m, r.to_edge))
        .collect()
}

fn peak_rss_mb() -> f64 {
    star_traci::peak_rss_mib(std::process::id()).unwrap_or(f64::NAN)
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
    live: bool,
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
    let edge_travel_times = if live {
        net.edges()
            .iter()
            .filter(|e| e.routable)
            .map(|e| d::EdgeTravelTime {
                edge: d::EdgeId::from(e.id.as_str()),
                travel_time_s: e.free_flow_time_s() * rng.random_range(1.0..1.5),
            })
            .collect()
    } else {
        Vec::new()
    };
    d::DispatchProblem {
        now_s: now,
        vehicles,
        requests: reqs,
        limits: d::ServiceLimits::default(),
        time_budget: Some(Duration::from_millis(900)),
        method,
        tie_break: d::TieBreak::Co2,
        edge_travel_times,
        // A new version per call: each is another decision step's snapshot.
        travel_time_version: live.then(|| format!("{fleet}-{requests}-{seed}-{method:?}")),
    }
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() as f64 - 1.0) * p).round() as usize]
}

/// Command-line options after `--`.
struct Options {
    samples: u64,
    fleets: Vec<usize>,
    requests: Vec<usize>,
    csv: Option<PathBuf>,
    svg: Option<PathBuf>,
    live: bool,
}

fn list(flag: &str, value: Option<String>) -> Vec<usize> {
    let value = value.unwrap_or_else(|| panic!("{flag} needs a comma-separated list"));
    value
        .split(',')
        .map(|x| {
            x.trim()
                .parse()
                .unwrap_or_else(|_| panic!("{flag}: {x:?} is not a count"))
        })
        .collect()
}

fn options() -> Options {
    let mut o = Options {
        samples: 10,
        fleets: vec![10, 100, 1000],
        requests: vec![5, 50, 300],
        csv: None,
        svg: None,
        live: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--fleets" => o.fleets = list("--fleets", args.next()),
            "--requests" => o.requests = list("--requests", args.next()),
            "--csv" => o.csv = args.next().map(PathBuf::from),
            "--svg" => o.svg = args.next().map(PathBuf::from),
            "--live" => o.live = true,
            // cargo bench passes --bench to every harness = false target.
            "--bench" => {}
            other => {
                o.samples = other
                    .parse()
                    .unwrap_or_else(|_| panic!("unknown argument {other:?}"))
            }
        }
    }
    o
}

const METHODS: [d::DispatchMethod; 3] = [
    d::DispatchMethod::Greedy,
    d::DispatchMethod::Reference,
    d::DispatchMethod::Exact,
];

fn name(method: d::DispatchMethod) -> String {
    format!("{method:?}").to_lowercase()
}

/// One method's steps in one cell.
struct Cell {
    fleet: usize,
    requests: usize,
    method: d::DispatchMethod,
    times_ms: Vec<f64>,
    served: Vec<u32>,
    /// Expected CO2 (g) of every vehicle's plan after the step.
    co2_g: Vec<f64>,
}

fn main() {
    let o = options();
    let dir = data_dir().join("lower-manhattan");
    let net =
        Arc::new(RoadNetwork::load(dir.join("osm.net.xml.gz")).unwrap_or_else(|e| panic!("{e}")));
    let pool = real_requests(&dir.join("requests-days00-20.person.xml"));
    println!(
        "network: {}; {} real requests to resample; {} steps per cell; {} rayon threads; {}",
        net.summary(),
        pool.len(),
        o.samples,
        rayon::current_num_threads(),
        if o.live {
            "live travel times per step"
        } else {
            "free-flow travel times (rows warm)"
        }
    );
    let dispatcher = Dispatcher::new(
        Arc::clone(&net),
        SolverConfig::default(),
        Duration::from_secs(1),
    );
    // Warm the free-flow travel-time rows, as a long-running service has them: ten steps of
    // 2,000 vehicles stand on nearly every edge, so no cell pays for rows another did not.
    for seed in 990..1000 {
        let warm = step(
            &net,
            &pool,
            2000,
            300,
            seed,
            d::DispatchMethod::Greedy,
            false,
        );
        let _ = dispatcher.dispatch(&warm);
    }
    println!(
        "{:>6} {:>5} {:>10} {:>9} {:>9} {:>8} {:>9} {:>8}  exact: steps below GR; CO2 vs GR; phases p50 ms",
        "fleet", "req", "method", "p50 ms", "p99 ms", "served", "vs GR", "peak MB"
    );
    let cells = o.fleets.len() * o.requests.len();
    let progress = indicatif::ProgressBar::new((cells * METHODS.len()) as u64 * o.samples);
    progress.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} steps {elapsed}")
            .expect("valid template"),
    );
    let mut csv = o.csv.as_ref().map(|path| {
        let mut w = std::io::BufWriter::new(
            std::fs::File::create(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())),
        );
        writeln!(
            w,
            "fleet,requests,method,sample,solve_ms,served,expected_co2_g,timed_out,phases_ms"
        )
        .expect("write csv");
        w
    });
    let mut results: Vec<Cell> = Vec::new();
    for &fleet in &o.fleets {
        for &requests in &o.requests {
            let mut gr: Vec<u32> = Vec::new();
            let mut gr_co2: Vec<f64> = Vec::new();
            for method in METHODS {
                reset_peak_rss();
                let mut cell = Cell {
                    fleet,
                    requests,
                    method,
                    times_ms: Vec::new(),
                    served: Vec::new(),
                    co2_g: Vec::new(),
                };
                let mut timed_out = 0;
                let mut phases: Vec<(&'static str, Vec<f64>)> = Vec::new();
                for s in 0..o.samples {
                    let problem = step(&net, &pool, fleet, requests, s, method, o.live);
                    let started = Instant::now();
                    let cutoff = Cutoff::new(started + dispatcher.budget(&problem));
                    let (outcome, phases_ms) = dispatcher
                        .dispatch_profiled(&problem, started, &cutoff)
                        .expect("valid instance");
                    let ms = started.elapsed().as_secs_f64() * 1e3;
                    cell.times_ms.push(ms);
                    cell.served.push(outcome.stats.requests_served);
                    cell.co2_g.push(outcome.stats.total_expected_co2_g);
                    timed_out += usize::from(outcome.stats.timed_out);
                    for (phase, t) in &phases_ms {
                        match phases.iter_mut().find(|(p, _)| p == phase) {
                            Some((_, ts)) => ts.push(*t),
                            None => phases.push((phase, vec![*t])),
                        }
                    }
                    if let Some(w) = csv.as_mut() {
                        let phases: Vec<String> = phases_ms
                            .iter()
                            .map(|(p, t)| format!("{p}={t:.1}"))
                            .collect();
                        writeln!(
                            w,
                            "{fleet},{requests},{},{s},{ms:.2},{},{:.1},{},{}",
                            name(method),
                            outcome.stats.requests_served,
                            outcome.stats.total_expected_co2_g,
                            outcome.stats.timed_out,
                            phases.join(" ")
                        )
                        .expect("write csv");
                    }
                    progress.inc(1);
                }
                if method == d::DispatchMethod::Greedy {
                    gr = cell.served.clone();
                    gr_co2 = cell.co2_g.clone();
                }
                let mut sorted = cell.times_ms.clone();
                sorted.sort_by(f64::total_cmp);
                let offered = (requests as u64 * o.samples) as f64;
                let rate = cell.served.iter().map(|&x| f64::from(x)).sum::<f64>() / offered;
                let gr_rate = gr.iter().map(|&x| f64::from(x)).sum::<f64>() / offered;
                let exact_notes = if method == d::DispatchMethod::Exact {
                    let below = cell.served.iter().zip(&gr).filter(|(e, g)| e < g).count();
                    let phases: Vec<String> = phases
                        .iter_mut()
                        .map(|(p, ts)| {
                            ts.sort_by(f64::total_cmp);
                            format!("{p} {:.0}", percentile(ts, 0.5))
                        })
                        .collect();
                    // Expected CO2 of the plans against GR's, on the steps both served alike.
                    let same: Vec<f64> = (0..cell.served.len())
                        .filter(|&k| cell.served[k] == gr[k] && gr_co2[k] > 0.0)
                        .map(|k| cell.co2_g[k] / gr_co2[k] - 1.0)
                        .collect();
                    let co2 = if same.is_empty() {
                        "–".to_owned()
                    } else {
                        format!(
                            "{:+.1} %",
                            100.0 * same.iter().sum::<f64>() / same.len() as f64
                        )
                    };
                    format!(
                        "  {below} of {}; CO2 vs GR {co2} ({} steps); {}",
                        o.samples,
                        same.len(),
                        phases.join(", ")
                    )
                } else {
                    String::new()
                };
                progress.suspend(|| {
                    println!(
                        "{fleet:>6} {requests:>5} {:>10} {:>9.1} {:>9.1} {:>8.3} {:>9} {:>8.0}{}{}",
                        name(method),
                        percentile(&sorted, 0.5),
                        percentile(&sorted, 0.99),
                        rate,
                        format!("{:+.3}", rate - gr_rate),
                        peak_rss_mb(),
                        exact_notes,
                        if timed_out > 0 {
                            format!("  ({timed_out} budget-limited)")
                        } else {
                            String::new()
                        }
                    )
                });
                results.push(cell);
            }
        }
    }
    progress.finish_and_clear();
    if let Some(path) = &o.svg {
        log_log_plot(path, &results).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        println!("plot: {}", path.display());
    }
}

/// p50 solve time against fleet size, both axes logarithmic: one line per method and
/// request count, so the slope is the exponent of the growth.
fn log_log_plot(path: &std::path::Path, cells: &[Cell]) -> Result<(), Box<dyn std::error::Error>> {
    use plotters::prelude::*;
    let p50 = |c: &Cell| {
        let mut t = c.times_ms.clone();
        t.sort_by(f64::total_cmp);
        percentile(&t, 0.5).max(0.01)
    };
    let (x_min, x_max) = cells.iter().fold((f64::MAX, 1.0f64), |(lo, hi), c| {
        (lo.min(c.fleet as f64), hi.max(c.fleet as f64))
    });
    let (y_min, y_max) = cells.iter().fold((f64::MAX, 0.0f64), |(lo, hi), c| {
        (lo.min(p50(c)), hi.max(p50(c)))
    });
    let root = SVGBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "dispatch solve time (p50) by fleet size",
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (x_min * 0.8..x_max * 1.25).log_scale(),
            (y_min * 0.5..y_max * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("vehicles")
        .y_desc("solve time p50 (ms)")
        .draw()?;
    let mut requests: Vec<usize> = cells.iter().map(|c| c.requests).collect();
    requests.sort_unstable();
    requests.dedup();
    for (m, method) in METHODS.iter().enumerate() {
        for (k, &r) in requests.iter().enumerate() {
            let color = Palette99::pick(m * requests.len() + k).to_rgba();
            let points: Vec<(f64, f64)> = cells
                .iter()
                .filter(|c| c.method == *method && c.requests == r)
                .map(|c| (c.fleet as f64, p50(c)))
                .collect();
            chart
                .draw_series(LineSeries::new(points, color.stroke_width(2)))?
                .label(format!("{} · {r} requests", name(*method)))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()?;
    root.present()?;
    Ok(())
}
