//! Shared fixtures: a real generated grid, random instances, and an independent checker of
//! the hard constraints (Eq. 3–8) against the travel-time oracle.
#![allow(dead_code)]
use star_domain as d;
use star_roadnet::{EdgeIdx, RoadNetwork, TravelTimeOracle, TravelTimeTable};
use star_scenarios::{GridSpec, Scenario};
use star_traci::sumo::SumoInstall;
use std::collections::{HashMap, HashSet};
use std::sync::{Arc, OnceLock};

pub struct Grid {
    pub net: Arc<RoadNetwork>,
    pub table: TravelTimeTable,
    _dir: tempfile::TempDir,
}

/// A 6 × 8 Manhattan-like grid built once per test binary with the real netgenerate.
pub fn grid() -> &'static Grid {
    static GRID: OnceLock<Grid> = OnceLock::new();
    GRID.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let sumo = SumoInstall::from_env().expect("SUMO_HOME (scripts/bootstrap.sh sumo)");
        let spec = GridSpec {
            avenues: 6,
            streets: 8,
            avenue_spacing_m: 200.0,
            street_spacing_m: 100.0,
            ..GridSpec::default()
        };
        let scenario = Scenario::default_grid(&sumo, &spec, dir.path()).unwrap();
        let net = Arc::new(scenario.network);
        let table = TravelTimeTable::build(&net, net.free_flow()).unwrap();
        Grid {
            net,
            table,
            _dir: dir,
        }
    })
}

pub fn position(net: &RoadNetwork, edge: u32, fraction: f64) -> d::Position {
    let e = net.edge(EdgeIdx(edge % net.edges().len() as u32));
    d::Position::new(e.id.clone(), e.length_m * fraction.clamp(0.0, 1.0))
}

fn locate(net: &RoadNetwork, p: &d::Position) -> (EdgeIdx, f64) {
    (net.edge_idx(p.edge.as_str()).unwrap(), p.offset_m)
}

pub fn time(g: &Grid, a: &d::Position, b: &d::Position) -> f64 {
    g.net
        .travel_time(&g.table, locate(&g.net, a), locate(&g.net, b))
        .expect("grid is strongly connected")
}

/// Re-checks every plan from scratch: capacity, pickup before drop-off, wait ≤ W,
/// ride ≤ direct + T, commitments kept by their vehicle, each request served at most once,
/// and the assignment list consistent with the plans. Returns the number of new requests served.
pub fn check(g: &Grid, problem: &d::DispatchProblem, outcome: &d::DispatchOutcome) -> usize {
    const EPS: f64 = 1e-3;
    let limits = problem.limits;
    let new: HashMap<&d::RequestId, &d::Request> =
        problem.requests.iter().map(|r| (&r.id, r)).collect();
    let mut served_new: HashMap<d::RequestId, d::VehicleId> = HashMap::new();
    assert_eq!(
        outcome.plans.len(),
        problem.vehicles.len(),
        "one plan per vehicle"
    );
    for (v, plan) in problem.vehicles.iter().zip(&outcome.plans) {
        assert_eq!(v.id, plan.vehicle);
        let mut load: u32 = v.onboard.iter().map(|o| o.request.passengers).sum();
        let mut picked: HashMap<d::RequestId, f64> = v
            .onboard
            .iter()
            .map(|o| (o.request.id.clone(), o.pickup_time_s))
            .collect();
        let mut dropped: HashSet<d::RequestId> = HashSet::new();
        let known: HashMap<&d::RequestId, &d::Request> = v
            .onboard
            .iter()
            .map(|o| (&o.request.id, &o.request))
            .chain(v.assigned.iter().map(|a| (&a.id, a)))
            .chain(new.iter().map(|(k, r)| (*k, *r)))
            .collect();
        let (mut pos, mut t) = (v.position.clone(), problem.now_s);
        for stop in &plan.stops {
            let r = known
                .get(&stop.request)
                .unwrap_or_else(|| panic!("{}: unknown request {}", v.id, stop.request));
            t += time(g, &pos, &stop.position);
            let planned = stop.planned_arrival_s.expect("planned arrival");
            assert!(
                (planned - t).abs() < 0.05,
                "{}: planned {planned} vs recomputed {t}",
                v.id
            );
            match stop.kind {
                d::StopKind::Pickup => {
                    assert_eq!(stop.position, r.pickup);
                    assert!(!picked.contains_key(&r.id), "{} picked twice", r.id);
                    assert!(
                        t - r.request_time_s <= limits.max_wait_s + EPS,
                        "{}: wait {} > W",
                        r.id,
                        t - r.request_time_s
                    );
                    load += r.passengers;
                    assert!(load <= v.capacity, "{}: load {load} > capacity", v.id);
                    picked.insert(r.id.clone(), t);
                    if new.contains_key(&r.id) {
                        assert!(
                            served_new.insert(r.id.clone(), v.id.clone()).is_none(),
                            "{} served twice",
                            r.id
                        );
                    }
                }
                d::StopKind::Dropoff => {
                    assert_eq!(stop.position, r.dropoff);
                    let at = *picked
                        .get(&r.id)
                        .unwrap_or_else(|| panic!("{} dropped before pickup", r.id));
                    let direct = time(g, &r.pickup, &r.dropoff);
                    assert!(
                        t - at <= direct + limits.max_detour_s + EPS,
                        "{}: ride {} > direct {direct} + T",
                        r.id,
                        t - at
                    );
                    load -= r.passengers;
                    dropped.insert(r.id.clone());
                }
            }
            pos = stop.position.clone();
        }
        for o in &v.onboard {
            assert!(
                dropped.contains(&o.request.id),
                "{}: on-board {} not dropped",
                v.id,
                o.request.id
            );
        }
        for a in &v.assigned {
            assert!(
                picked.contains_key(&a.id) && dropped.contains(&a.id),
                "{}: commitment {} dropped",
                v.id,
                a.id
            );
        }
        for id in picked.keys() {
            assert!(
                dropped.contains(id),
                "{}: {id} picked but never dropped",
                v.id
            );
        }
    }
    assert_eq!(outcome.assignments.len(), problem.requests.len());
    for a in &outcome.assignments {
        match &a.outcome {
            d::AssignmentOutcome::Assigned(v) => {
                assert_eq!(served_new.get(&a.request), Some(v), "{}", a.request)
            }
            d::AssignmentOutcome::Unassigned(_) => {
                assert!(!served_new.contains_key(&a.request), "{}", a.request)
            }
        }
    }
    assert_eq!(outcome.stats.requests_served as usize, served_new.len());
    served_new.len()
}

/// A random instance: vehicles spread over the grid, some with a passenger on board, and
/// requests made during the last 150 s.
pub fn instance(
    g: &Grid,
    seed: u64,
    vehicles: usize,
    requests: usize,
    method: d::DispatchMethod,
) -> d::DispatchProblem {
    use rand::{Rng, SeedableRng};
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let n = g.net.edges().len() as u32;
    let now = 1_000.0;
    let vehicles = (0..vehicles)
        .map(|i| {
            let position = position(&g.net, rng.random_range(0..n), rng.random_range(0.0..1.0));
            let onboard = if rng.random_bool(0.3) {
                vec![d::OnboardRequest {
                    request: d::Request {
                        id: d::RequestId(format!("on{i}")),
                        request_time_s: now - 60.0,
                        pickup: position.clone(),
                        dropoff: self::position(
                            &g.net,
                            rng.random_range(0..n),
                            rng.random_range(0.0..1.0),
                        ),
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
                assigned: Vec::new(),
                planned_stops: Vec::new(),
            }
        })
        .collect();
    let requests = (0..requests)
        .map(|i| d::Request {
            id: d::RequestId(format!("r{i}")),
            request_time_s: now - rng.random_range(0.0..150.0),
            pickup: position(&g.net, rng.random_range(0..n), rng.random_range(0.0..1.0)),
            dropoff: position(&g.net, rng.random_range(0..n), rng.random_range(0.0..1.0)),
            passengers: 1,
        })
        .collect();
    d::DispatchProblem {
        now_s: now,
        vehicles,
        requests,
        limits: d::ServiceLimits::default(),
        time_budget: Some(std::time::Duration::from_secs(5)),
        method,
        tie_break: d::TieBreak::Co2,
        edge_travel_times: Vec::new(),
        travel_time_version: None,
    }
}

/// The most new requests any assignment can serve, by brute force over every assignment of
/// requests to vehicles (at most `capacity` new ones per vehicle) and every stop order.
pub fn brute_force_served(g: &Grid, problem: &d::DispatchProblem) -> usize {
    let r = problem.requests.len();
    let v = problem.vehicles.len();
    let mut best = 0;
    let total = (v + 1).pow(r as u32);
    for code in 0..total {
        let mut c = code;
        let mut sets = vec![Vec::new(); v];
        let mut served = 0;
        for req in &problem.requests {
            let choice = c % (v + 1);
            c /= v + 1;
            if choice < v {
                sets[choice].push(req);
                served += 1;
            }
        }
        if served <= best {
            continue;
        }
        let ok = sets.iter().enumerate().all(|(vi, set)| {
            set.len() <= problem.vehicles[vi].capacity as usize
                && any_feasible_order(g, problem, &problem.vehicles[vi], set)
        });
        if ok {
            best = served;
        }
    }
    best
}

fn any_feasible_order(
    g: &Grid,
    problem: &d::DispatchProblem,
    v: &d::Vehicle,
    set: &[&d::Request],
) -> bool {
    // Stops: on-board drop-offs, then (pickup, drop-off) of each new request.
    #[derive(Clone)]
    struct S<'a> {
        r: &'a d::Request,
        pickup: bool,
    }
    let mut stops: Vec<S> = v
        .onboard
        .iter()
        .map(|o| S {
            r: &o.request,
            pickup: false,
        })
        .collect();
    for r in set {
        stops.push(S { r, pickup: true });
        stops.push(S { r, pickup: false });
    }
    let onboard: HashMap<&d::RequestId, f64> = v
        .onboard
        .iter()
        .map(|o| (&o.request.id, o.pickup_time_s))
        .collect();
    fn rec(
        g: &Grid,
        problem: &d::DispatchProblem,
        v: &d::Vehicle,
        stops: &[S],
        used: &mut Vec<bool>,
        picked: &mut HashMap<d::RequestId, f64>,
        pos: d::Position,
        t: f64,
        load: u32,
    ) -> bool {
        if used.iter().all(|u| *u) {
            return true;
        }
        for i in 0..stops.len() {
            if used[i] {
                continue;
            }
            let s = &stops[i];
            let target = if s.pickup {
                s.r.pickup.clone()
            } else {
                s.r.dropoff.clone()
            };
            let arrival = t + time(g, &pos, &target);
            let limits = problem.limits;
            if s.pickup {
                if load + 1 > v.capacity || arrival - s.r.request_time_s > limits.max_wait_s + 1e-6
                {
                    continue;
                }
                used[i] = true;
                picked.insert(s.r.id.clone(), arrival);
                let ok = rec(
                    g,
                    problem,
                    v,
                    stops,
                    used,
                    picked,
                    target,
                    arrival,
                    load + 1,
                );
                picked.remove(&s.r.id);
                used[i] = false;
                if ok {
                    return true;
                }
            } else {
                let Some(at) = picked.get(&s.r.id).copied() else {
                    continue;
                };
                if arrival - at > time(g, &s.r.pickup, &s.r.dropoff) + limits.max_detour_s + 1e-6 {
                    continue;
                }
                used[i] = true;
                let ok = rec(
                    g,
                    problem,
                    v,
                    stops,
                    used,
                    picked,
                    target,
                    arrival,
                    load - 1,
                );
                used[i] = false;
                if ok {
                    return true;
                }
            }
        }
        false
    }
    let mut picked: HashMap<d::RequestId, f64> =
        onboard.iter().map(|(k, t)| ((*k).clone(), *t)).collect();
    let mut used = vec![false; stops.len()];
    rec(
        g,
        problem,
        v,
        &stops,
        &mut used,
        &mut picked,
        v.position.clone(),
        problem.now_s,
        v.onboard.len() as u32,
    )
}

pub fn oracle_time(g: &Grid, a: EdgeIdx, b: EdgeIdx) -> Option<f32> {
    g.table.edge_to_edge_s(a, b)
}
