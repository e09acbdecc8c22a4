//! Where one Rebalance's time goes on Lower Manhattan when every position comes by GPS, as
//! an operator backend sends it: `none` against the shipped STAR checkpoint, in one process,
//! phase by phase (map-matching, conversion, observations, the decision, target edges, the
//! reply), so STAR's extra cost over `none` can be read off as the phases only it runs.
//!
//! `cargo bench -p star-policy --features torch --bench rebalance_gps [-- CALLS]`
//! (network from `$STAR_DATA_DIR/lower-manhattan`, default `../shared/data`; checkpoint
//! `models/star-lower-manhattan-weekday`).
use rand::{Rng as _, SeedableRng as _};
use star_domain as d;
use star_policy::Rebalancer;
use star_policy::learned::LearnedPolicies;
use star_proto::pb;
use star_roadnet::{Regions, RoadNetwork};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

fn data_dir() -> PathBuf {
    std::env::var_os("STAR_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data"))
}

/// p50 and p99 in milliseconds.
fn percentiles(mut samples: Vec<Duration>) -> (f64, f64) {
    samples.sort();
    let at =
        |q: f64| samples[((samples.len() - 1) as f64 * q).round() as usize].as_secs_f64() * 1e3;
    (at(0.5), at(0.99))
}

/// A Rebalance as an operator sends it: 100 idle vehicles and 20 open requests at random
/// points of the network's streets, each as a WGS84 point.
fn gps_request(net: &RoadNetwork, regions: usize, policy: &str) -> pb::RebalanceRequest {
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    let edges: Vec<star_roadnet::EdgeIdx> = (0..net.edges().len() as u32)
        .map(star_roadnet::EdgeIdx)
        .filter(|&e| net.edge(e).in_main_component)
        .collect();
    let mut point = || {
        let e = edges[rng.random_range(0..edges.len())];
        let ll = net
            .lon_lat_at(e, rng.random_range(0.0..1.0) * net.edge(e).length_m)
            .expect("Lower Manhattan is geo-referenced");
        pb::Position {
            point: Some(star_proto::geo::point((ll.lat, ll.lon))),
            ..Default::default()
        }
    };
    pb::RebalanceRequest {
        run_id: "bench".into(),
        now_s: 29_000.0,
        policy: Some(policy.into()),
        vehicles: (0..100)
            .map(|i| pb::IdleVehicle {
                vehicle_id: format!("v{i}"),
                position: Some(point()),
                idle_time_s: 240.0,
                onboard_count: 0,
            })
            .collect(),
        open_requests: (0..20)
            .map(|i| pb::Request {
                id: format!("r{i}"),
                request_time_s: 28_950.0,
                pickup: Some(point()),
                dropoff: Some(point()),
                passengers: Some(1),
            })
            .collect(),
        recent_volumes: vec![pb::RegionVolumes {
            step: 1,
            time_s: 28_900.0,
            volumes: (0..regions).map(|r| (r % 5) as f64).collect(),
        }],
        ..Default::default()
    }
}

fn main() {
    let calls: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(500);
    tch::set_num_threads(1);
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let net_file = data_dir().join("lower-manhattan/osm.net.xml.gz");
    let net = Arc::new(
        RoadNetwork::load(&net_file)
            .unwrap_or_else(|e| panic!("{}: {e} (set STAR_DATA_DIR)", net_file.display())),
    );
    let stem = root.join("models/star-lower-manhattan-weekday");
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(stem.with_extension("json")).unwrap())
            .unwrap();
    let k = meta["config"]["regions"].as_u64().expect("config.regions") as usize;
    let params = star_features::ObservationParams::default();
    // Timing only: any partition with the checkpoint's K (the service checks the real one).
    let regions = Arc::new(Regions::kmeans(&net, k, 0).unwrap());
    let learned = Arc::new(LearnedPolicies::new(k, params.nearest_requests));
    learned.load(&stem).unwrap();
    let rebalancer = Rebalancer::new(Arc::clone(&net), Arc::clone(&regions))
        .with_learned(Arc::clone(&learned))
        .with_observation_params(params);
    println!(
        "Lower Manhattan ({} edges, K = {k}), 100 idle vehicles + 20 open requests by GPS, {calls} calls per row",
        net.edges().len()
    );
    for policy in ["none", "star"] {
        let request = gps_request(&net, k, policy);
        let mut phases: Vec<(&str, Vec<Duration>)> = [
            "map-matching",
            "to domain",
            "observations",
            "decision (forward + argmax)",
            "whole rebalance()",
            "reply (+ WGS84 targets)",
            "total",
        ]
        .into_iter()
        .map(|name| (name, Vec::with_capacity(calls)))
        .collect();
        for _ in 0..calls {
            let start = Instant::now();
            let mut r = request.clone();
            let t = Instant::now();
            star_proto::geo::match_rebalance_points(&mut r, &mut |lat, lon, heading| {
                Ok(net.match_to_edge(lat, lon, heading, 50.0)?)
            })
            .unwrap();
            phases[0].1.push(t.elapsed());
            let t = Instant::now();
            let query = d::RebalanceQuery::try_from(r).unwrap();
            phases[1].1.push(t.elapsed());
            if policy == "star" {
                let t = Instant::now();
                let observations = rebalancer.observations(&query).unwrap();
                phases[2].1.push(t.elapsed());
                let features: Vec<&[f32]> =
                    observations.iter().map(|o| o.features.as_slice()).collect();
                let t = Instant::now();
                let forecast = &query.recent_volumes[0].volumes;
                let decision = learned
                    .decide("star", &features, forecast, None, false, 1)
                    .unwrap()
                    .unwrap();
                phases[3].1.push(t.elapsed());
                assert_eq!(decision.actions.len(), 100);
            }
            let t = Instant::now();
            let plan = rebalancer.rebalance(&query).unwrap();
            phases[4].1.push(t.elapsed());
            let t = Instant::now();
            let mut reply = pb::RebalanceResponse::from(plan);
            star_proto::geo::locate_rebalance_reply(&mut reply, &|edge, offset| {
                net.lat_lon_on_edge(edge, offset)
                    .map(star_proto::geo::point)
            });
            phases[5].1.push(t.elapsed());
            // The phases measured alone above are inside rebalance() too: total is one
            // call's path (matching, conversion, rebalance, reply), not their sum.
            let observed = phases[2].1.last().copied().unwrap_or_default()
                + phases[3].1.last().copied().unwrap_or_default();
            phases[6].1.push(start.elapsed() - observed);
        }
        for (name, samples) in phases {
            if samples.is_empty() {
                continue;
            }
            let (p50, p99) = percentiles(samples);
            println!("{policy:<5} {name:<30} p50 {p50:>7.3} ms  p99 {p99:>7.3} ms");
        }
    }
}
