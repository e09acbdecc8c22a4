//! Load time of the Lower Manhattan network and the cost of 1,000,000 random edge-to-edge
//! travel-time queries, for both oracles:
//! - `TravelTimeTable`: all-pairs, one Dijkstra per edge in parallel, then O(1) reads;
//! - `LazyTravelTimes`: per-source Dijkstra rows computed on first use and cached.
//!
//! Run: `cargo bench -p star-roadnet --bench travel_times` (network from
//! `$STAR_DATA_DIR/lower-manhattan/osm.net.xml.gz`, default `../shared/data`).
//! Prints figures and ratios; criterion then times the query loops.
use criterion::{Criterion, criterion_group};
use rand::{Rng, SeedableRng};
use star_roadnet::{EdgeIdx, LazyTravelTimes, RoadNetwork, TravelTimeOracle, TravelTimeTable};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

const QUERIES: usize = 1_000_000;

fn network_path() -> PathBuf {
    std::env::var_os("STAR_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"))
        .join("lower-manhattan/osm.net.xml.gz")
}

fn random_pairs(net: &RoadNetwork, n: usize, seed: u64) -> Vec<(EdgeIdx, EdgeIdx)> {
    let main: Vec<EdgeIdx> = (0..net.edges().len() as u32)
        .map(EdgeIdx)
        .filter(|e| net.edge(*e).in_main_component)
        .collect();
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            (
                main[rng.random_range(0..main.len())],
                main[rng.random_range(0..main.len())],
            )
        })
        .collect()
}

fn sum_queries(oracle: &impl TravelTimeOracle, pairs: &[(EdgeIdx, EdgeIdx)]) -> f64 {
    pairs
        .iter()
        .map(|(a, b)| f64::from(oracle.edge_to_edge_s(*a, *b).unwrap_or(0.0)))
        .sum()
}

fn figures(c: &mut Criterion) {
    let path = network_path();
    let started = Instant::now();
    let net = std::sync::Arc::new(RoadNetwork::load(&path).unwrap_or_else(|e| panic!("{e}")));
    let load = started.elapsed();
    println!("network: {}", net.summary());
    println!("load: {:.3} s", load.as_secs_f64());
    let pairs = random_pairs(&net, QUERIES, 1);

    let started = Instant::now();
    let table = TravelTimeTable::build(&net, net.free_flow()).unwrap();
    let build = started.elapsed();
    let started = Instant::now();
    black_box(sum_queries(&table, &pairs));
    let table_queries = started.elapsed();
    println!(
        "all-pairs table: build {:.3} s ({} threads), {QUERIES} queries {:.3} s = {:.1} ns/query; amortised incl. build {:.3} µs/query",
        build.as_secs_f64(),
        rayon::current_num_threads(),
        table_queries.as_secs_f64(),
        table_queries.as_nanos() as f64 / QUERIES as f64,
        (build + table_queries).as_micros() as f64 / QUERIES as f64,
    );

    let lazy = LazyTravelTimes::new(std::sync::Arc::clone(&net), net.free_flow());
    let started = Instant::now();
    black_box(sum_queries(&lazy, &pairs));
    let cold = started.elapsed();
    let started = Instant::now();
    black_box(sum_queries(&lazy, &pairs));
    let warm = started.elapsed();
    println!(
        "lazy rows: cold {QUERIES} queries {:.3} s = {:.3} µs/query amortised ({} rows computed, one thread); warm {:.1} ns/query",
        cold.as_secs_f64(),
        cold.as_micros() as f64 / QUERIES as f64,
        lazy.rows_computed(),
        warm.as_nanos() as f64 / QUERIES as f64,
    );

    // A dispatch step's pattern: 1,000 vehicle positions and 300 requests (600 stops).
    let step_sources: Vec<EdgeIdx> = random_pairs(&net, 1_600, 2)
        .into_iter()
        .map(|p| p.0)
        .collect();
    let step_queries = random_pairs(&net, QUERIES, 3);
    let lazy = LazyTravelTimes::new(std::sync::Arc::clone(&net), net.free_flow());
    let started = Instant::now();
    lazy.prepare(&step_sources);
    let prepare = started.elapsed();
    let started = Instant::now();
    let step_pairs: Vec<(EdgeIdx, EdgeIdx)> = step_queries
        .iter()
        .enumerate()
        .map(|(i, (_, b))| (step_sources[i % step_sources.len()], *b))
        .collect();
    black_box(sum_queries(&lazy, &step_pairs));
    let reads = started.elapsed();
    println!(
        "dispatch step (1,600 sources, fresh live times): prepare {:.3} s in parallel, then {QUERIES} reads {:.1} ns/query; ratio table-read/lazy-read {:.2}",
        prepare.as_secs_f64(),
        reads.as_nanos() as f64 / QUERIES as f64,
        table_queries.as_secs_f64() / reads.as_secs_f64(),
    );

    let sample: Vec<(EdgeIdx, EdgeIdx)> = pairs[..10_000].to_vec();
    c.bench_function("table: 10k queries", |b| {
        b.iter(|| sum_queries(&table, black_box(&sample)))
    });
    c.bench_function("lazy (warm): 10k queries", |b| {
        b.iter(|| sum_queries(&lazy, black_box(&sample)))
    });
}

criterion_group!(benches, figures);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
}
