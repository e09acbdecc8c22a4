//! The dispatcher's hard constraints, optimality on small instances, baselines, validation
//! and the gRPC service, on a real netgenerate grid.
mod common;

use common::{brute_force_served, check, grid, instance};
use proptest::prelude::*;
use star_dispatcher::{Dispatcher, DispatcherService, SERVICE_NAME, SolverConfig};
use star_domain as d;
use star_proto::pb;
use std::sync::Arc;
use std::time::Duration;

fn dispatcher() -> Dispatcher {
    Dispatcher::new(
        Arc::clone(&grid().net),
        SolverConfig::default(),
        Duration::from_secs(2),
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Every method's every schedule satisfies Eq. 3–8 when re-checked independently, and the
    /// exact method serves at least as many as GR and the reference heuristic.
    #[test]
    fn schedules_always_satisfy_the_limits(seed in 0u64..10_000, vehicles in 1usize..10, requests in 0usize..14) {
        let g = grid();
        let dispatcher = dispatcher();
        let mut served = Vec::new();
        for method in [d::DispatchMethod::Exact, d::DispatchMethod::Greedy, d::DispatchMethod::Reference] {
            let problem = instance(g, seed, vehicles, requests, method);
            let outcome = dispatcher.dispatch(&problem).unwrap();
            served.push(check(g, &problem, &outcome));
        }
        prop_assert!(served[0] >= served[1], "exact {} < GR {}", served[0], served[1]);
        prop_assert!(served[0] >= served[2], "exact {} < reference {}", served[0], served[2]);
    }

    /// On instances small enough to enumerate, the ILP serves the brute-force optimum.
    #[test]
    fn exact_matches_brute_force(seed in 0u64..10_000, vehicles in 1usize..4, requests in 1usize..5) {
        let g = grid();
        let problem = instance(g, seed, vehicles, requests, d::DispatchMethod::Exact);
        let outcome = dispatcher().dispatch(&problem).unwrap();
        let served = check(g, &problem, &outcome);
        prop_assert_eq!(served, brute_force_served(g, &problem));
        prop_assert!(outcome.stats.optimal);
    }
}

#[test]
fn commitments_stay_with_their_vehicle_across_steps() {
    let g = grid();
    let dispatcher = dispatcher();
    let mut problem = instance(g, 7, 4, 8, d::DispatchMethod::Exact);
    let first = dispatcher.dispatch(&problem).unwrap();
    check(g, &problem, &first);
    // The next call at the same instant: the assigned requests are now commitments (had the
    // vehicles stood still for a while instead, the commitments would be late; see below).
    for (v, plan) in problem.vehicles.iter_mut().zip(&first.plans) {
        for stop in plan.stops.iter().filter(|s| s.kind == d::StopKind::Pickup) {
            if let Some(r) = problem.requests.iter().find(|r| r.id == stop.request) {
                v.assigned.push(r.clone());
            }
        }
    }
    let assigned: std::collections::HashSet<_> = problem
        .vehicles
        .iter()
        .flat_map(|v| v.assigned.iter().map(|a| a.id.clone()))
        .collect();
    assert!(!assigned.is_empty(), "the first step served someone");
    problem.requests.retain(|r| !assigned.contains(&r.id));
    let second = dispatcher.dispatch(&problem).unwrap();
    check(g, &problem, &second);
}

#[test]
fn a_late_commitment_is_kept_and_served_as_early_as_possible() {
    let g = grid();
    let mut problem = instance(g, 3, 1, 0, d::DispatchMethod::Exact);
    // Assigned 170 s ago with W = 180 s, pickup far away: the wait limit cannot be met any more.
    let far = common::position(&g.net, (g.net.edges().len() / 2) as u32, 0.5);
    let late = d::Request {
        id: d::RequestId("late".into()),
        request_time_s: problem.now_s - 170.0,
        pickup: far.clone(),
        dropoff: common::position(&g.net, 3, 0.5),
        passengers: 1,
    };
    problem.vehicles[0].onboard.clear();
    problem.vehicles[0].assigned.push(late);
    let outcome = dispatcher().dispatch(&problem).unwrap();
    let stops = &outcome.plans[0].stops;
    assert_eq!(stops.len(), 2, "the commitment stays: {stops:?}");
    assert_eq!(stops[0].kind, d::StopKind::Pickup);
}

#[test]
fn empty_fleet_or_no_requests_is_a_fast_no_op() {
    let g = grid();
    let dispatcher = dispatcher();
    let mut problem = instance(g, 1, 0, 5, d::DispatchMethod::Exact);
    let outcome = dispatcher.dispatch(&problem).unwrap();
    assert!(outcome.plans.is_empty());
    assert!(
        outcome.assignments.iter().all(|a| a.outcome
            == d::AssignmentOutcome::Unassigned(d::UnassignedReason::NoFeasibleVehicle))
    );
    problem = instance(g, 1, 5, 0, d::DispatchMethod::Exact);
    let outcome = dispatcher.dispatch(&problem).unwrap();
    assert_eq!(outcome.stats.requests_served, 0);
    assert!(outcome.stats.solve_time_ms < 1_000.0);
    check(g, &problem, &outcome);
}

#[test]
fn a_tiny_budget_still_returns_feasible_schedules() {
    let g = grid();
    let mut problem = instance(g, 11, 30, 40, d::DispatchMethod::Exact);
    problem.time_budget = Some(Duration::from_millis(1));
    let outcome = dispatcher().dispatch(&problem).unwrap();
    check(g, &problem, &outcome);
    assert!(outcome.stats.timed_out, "{:?}", outcome.stats);
    assert!(!outcome.stats.optimal);
}

/// The plans and assignments of an outcome: what the fleet does with it.
fn decisions(outcome: &d::DispatchOutcome) -> (Vec<d::VehiclePlan>, Vec<d::RequestAssignment>) {
    (outcome.plans.clone(), outcome.assignments.clone())
}

#[test]
fn the_same_problem_gets_the_same_answer_whatever_the_time_budget() {
    let g = grid();
    // Pairs of empty taxis on the same spot: their columns tie exactly, so an answer that
    // depended on the order the model was built in would show here.
    let mut problem = instance(g, 21, 16, 36, d::DispatchMethod::Exact);
    for k in (1..problem.vehicles.len()).step_by(2) {
        problem.vehicles[k].position = problem.vehicles[k - 1].position.clone();
        problem.vehicles[k].onboard.clear();
        problem.vehicles[k - 1].onboard.clear();
    }
    // Work limits low enough that they, not the clock, end the enumeration.
    let capped = SolverConfig {
        shared_trips_per_vehicle: 15,
        ..SolverConfig::default()
    };
    let mut answers = Vec::new();
    for budget_s in [3, 30, 3, 30] {
        let dispatcher =
            Dispatcher::new(Arc::clone(&g.net), capped.clone(), Duration::from_secs(1));
        problem.time_budget = Some(Duration::from_secs(budget_s));
        let outcome = dispatcher.dispatch(&problem).unwrap();
        check(g, &problem, &outcome);
        assert!(!outcome.stats.timed_out, "{:?}", outcome.stats);
        assert!(
            !outcome.stats.optimal,
            "a capped enumeration proves nothing"
        );
        answers.push((decisions(&outcome), outcome.stats.trips_enumerated));
    }
    assert!(answers.windows(2).all(|w| w[0] == w[1]));
    // Without the cap the same solve is proven optimal: the cap, not the clock, was what
    // stopped the capped ones.
    problem.time_budget = Some(Duration::from_secs(30));
    let uncapped = dispatcher().dispatch(&problem).unwrap();
    check(g, &problem, &uncapped);
    assert!(uncapped.stats.optimal, "{:?}", uncapped.stats);
    assert!(uncapped.stats.trips_enumerated >= answers[0].1);
}

#[test]
fn a_cancelled_call_stops_its_solve_and_a_passed_cutoff_ends_every_phase() {
    let g = grid();
    let dispatcher = dispatcher();
    let problem = instance(g, 5, 10, 400, d::DispatchMethod::Exact);
    // The caller went away before the solve: nothing is solved.
    let cutoff = star_dispatcher::Cutoff::new(std::time::Instant::now() + Duration::from_secs(60));
    drop(cutoff.cancel_on_drop());
    let err = dispatcher
        .dispatch_until(&problem, std::time::Instant::now(), &cutoff)
        .unwrap_err();
    assert!(
        matches!(err, star_dispatcher::DispatchError::Cancelled),
        "{err}"
    );
    assert_eq!(tonic::Status::from(err).code(), tonic::Code::Cancelled);
    // The budget is gone on arrival (a large instance, every method): each phase stops at
    // once and still answers with schedules that keep every commitment and limit.
    for method in [
        d::DispatchMethod::Exact,
        d::DispatchMethod::Greedy,
        d::DispatchMethod::Reference,
    ] {
        let mut problem = instance(g, 6, 10, 400, method);
        problem.time_budget = Some(Duration::from_millis(1));
        let started = std::time::Instant::now();
        let cutoff = star_dispatcher::Cutoff::new(started);
        let outcome = dispatcher
            .dispatch_until(&problem, started, &cutoff)
            .unwrap();
        check(g, &problem, &outcome);
        assert!(outcome.stats.timed_out, "{method:?}: {:?}", outcome.stats);
        assert!(!outcome.stats.optimal);
    }
}

#[tokio::test]
async fn a_call_over_a_limit_is_resource_exhausted_naming_it() {
    let g = grid();
    let limits = star_runtime::CallLimits {
        max_vehicles: 3,
        ..star_runtime::CallLimits::default()
    };
    let service = DispatcherService::new(Arc::new(dispatcher())).with_limits(limits);
    let server = star_runtime::spawn_test_server(
        tonic::service::Routes::new(service.into_server()),
        &[SERVICE_NAME],
        star_runtime::ServerSettings::default(),
    )
    .await
    .unwrap();
    let mut client = pb::dispatcher_client::DispatcherClient::new(server.channel().await.unwrap());
    let problem = instance(g, 42, 5, 6, d::DispatchMethod::Exact);
    let status = client
        .dispatch(pb::DispatchRequest::from(problem.clone()))
        .await
        .unwrap_err();
    assert_eq!(status.code(), tonic::Code::ResourceExhausted);
    assert!(
        status
            .message()
            .contains("vehicles: 5 exceed this server's limit of 3 per call (--max-vehicles)"),
        "{}",
        status.message()
    );
    // A body over the message limit is refused before it is decoded.
    let small = star_runtime::CallLimits {
        max_message_bytes: 1_000,
        ..star_runtime::CallLimits::default()
    };
    let service = DispatcherService::new(Arc::new(dispatcher())).with_limits(small);
    let server = star_runtime::spawn_test_server(
        tonic::service::Routes::new(service.into_server()),
        &[SERVICE_NAME],
        star_runtime::ServerSettings::default(),
    )
    .await
    .unwrap();
    let mut client = pb::dispatcher_client::DispatcherClient::new(server.channel().await.unwrap());
    let big = instance(g, 42, 5, 60, d::DispatchMethod::Exact);
    let status = client
        .dispatch(pb::DispatchRequest::from(big))
        .await
        .unwrap_err();
    assert_eq!(status.code(), tonic::Code::ResourceExhausted, "{status:?}");
    assert!(
        status.message().contains("--max-message-bytes"),
        "{}",
        status.message()
    );
}

#[test]
fn live_travel_times_slow_the_plans_down() {
    let g = grid();
    let dispatcher = dispatcher();
    let problem = instance(g, 5, 3, 0, d::DispatchMethod::Exact);
    let free = dispatcher.dispatch(&problem).unwrap();
    let mut jammed = problem.clone();
    jammed.edge_travel_times = g
        .net
        .edges()
        .iter()
        .map(|e| d::EdgeTravelTime {
            edge: d::EdgeId(e.id.clone()),
            travel_time_s: e.free_flow_time_s() * 3.0,
        })
        .collect();
    jammed.travel_time_version = Some("jam".into());
    let slow = dispatcher.dispatch(&jammed).unwrap();
    let last = |o: &d::DispatchOutcome| {
        o.plans
            .iter()
            .flat_map(|p| p.stops.last())
            .map(|s| s.planned_arrival_s.unwrap())
            .fold(0.0, f64::max)
    };
    if last(&free) > problem.now_s {
        assert!(
            last(&slow) > last(&free),
            "jammed {} vs free {}",
            last(&slow),
            last(&free)
        );
    }
    // Same version label: the cached snapshot is reused and gives the same answer.
    assert_eq!(dispatcher.dispatch(&jammed).unwrap().plans, slow.plans);
}

fn invalid(problem: &d::DispatchProblem) -> String {
    let status = tonic::Status::from(dispatcher().dispatch(problem).unwrap_err());
    assert_eq!(status.code(), tonic::Code::InvalidArgument, "{status:?}");
    status.message().to_owned()
}

#[test]
fn network_checks_name_the_field_and_id() {
    let g = grid();
    let base = instance(g, 2, 2, 2, d::DispatchMethod::Exact);

    let mut p = base.clone();
    p.requests[1].pickup.edge = d::EdgeId("no-such-edge".into());
    let msg = invalid(&p);
    assert!(
        msg.contains("`requests[1].pickup.edge_id` (id 'r1'): unknown edge 'no-such-edge'"),
        "{msg}"
    );

    let mut p = base.clone();
    p.vehicles[0].position.offset_m = 1e6;
    let msg = invalid(&p);
    assert!(
        msg.contains("`vehicles[0].position.edge_id` (id 'v0')") && msg.contains("outside edge"),
        "{msg}"
    );

    let mut p = base.clone();
    p.requests[0].request_time_s = p.now_s + 5.0;
    assert!(invalid(&p).contains("`requests[0].request_time_s` (id 'r0'): is after now_s"));

    let mut p = base.clone();
    p.edge_travel_times = vec![d::EdgeTravelTime {
        edge: d::EdgeId("ghost".into()),
        travel_time_s: 3.0,
    }];
    assert!(invalid(&p).contains("`edge_travel_times[0].edge_id`"));
}

#[test]
fn an_unreachable_dropoff_is_invalid_on_a_real_network() {
    let Some(net) = lower_manhattan() else { return };
    let island = net
        .edges()
        .iter()
        .find(|e| e.routable && !e.in_main_component)
        .expect("an edge outside the main component");
    let good = net.edges().iter().find(|e| e.in_main_component).unwrap();
    let problem = d::DispatchProblem {
        now_s: 10.0,
        vehicles: vec![],
        requests: vec![d::Request {
            id: d::RequestId("r".into()),
            request_time_s: 0.0,
            pickup: d::Position::new(good.id.clone(), 0.0),
            dropoff: d::Position::new(island.id.clone(), 0.0),
            passengers: 1,
        }],
        limits: d::ServiceLimits::default(),
        time_budget: None,
        method: d::DispatchMethod::Exact,
        tie_break: d::TieBreak::Co2,
        edge_travel_times: vec![],
        travel_time_version: None,
    };
    let status: tonic::Status =
        Dispatcher::new(net, SolverConfig::default(), Duration::from_secs(1))
            .dispatch(&problem)
            .unwrap_err()
            .into();
    assert_eq!(status.code(), tonic::Code::InvalidArgument);
    assert!(
        status
            .message()
            .contains("`requests[0].dropoff.edge_id` (id 'r')"),
        "{}",
        status.message()
    );
}

#[tokio::test]
async fn grpc_dispatches_a_small_fleet_end_to_end() {
    let g = grid();
    let service = DispatcherService::new(Arc::new(dispatcher()));
    let server = star_runtime::spawn_test_server(
        tonic::service::Routes::new(service.into_server()),
        &[SERVICE_NAME],
        star_runtime::ServerSettings::default(),
    )
    .await
    .unwrap();
    let channel = server.channel().await.unwrap();
    let mut health = tonic_health_client(channel.clone());
    assert_eq!(
        health
            .check(tonic_health::pb::HealthCheckRequest {
                service: SERVICE_NAME.into()
            })
            .await
            .unwrap()
            .into_inner()
            .status,
        tonic_health::pb::health_check_response::ServingStatus::Serving as i32
    );
    let mut client = pb::dispatcher_client::DispatcherClient::new(channel);
    let problem = instance(g, 42, 5, 6, d::DispatchMethod::Exact);
    let reply = client
        .dispatch(pb::DispatchRequest::from(problem.clone()))
        .await
        .unwrap()
        .into_inner();
    let outcome = d::DispatchOutcome::try_from(reply).unwrap();
    assert!(
        check(g, &problem, &outcome) > 0,
        "someone is served: {:?}",
        outcome.stats
    );

    let mut bad: pb::DispatchRequest = problem.into();
    bad.vehicles[0].capacity = Some(0);
    let status = client.dispatch(bad).await.unwrap_err();
    assert_eq!(status.code(), tonic::Code::InvalidArgument);
    assert!(
        status.message().contains("vehicles[0].capacity"),
        "{}",
        status.message()
    );
    server.stop().await.unwrap();
}

fn tonic_health_client(
    channel: tonic::transport::Channel,
) -> tonic_health::pb::health_client::HealthClient<tonic::transport::Channel> {
    tonic_health::pb::health_client::HealthClient::new(channel)
}

/// GR's second phase is a linear assignment of idle vehicles to unserved requests that
/// minimises the total time to pickup, not "each request to its nearest vehicle": on an
/// instance where the two differ, GR must pick the pairing found by hand (both pairings
/// enumerated with the independent oracle).
#[test]
fn gr_pairs_idle_vehicles_and_requests_by_minimum_total_time() {
    let g = grid();
    let n = g.net.edges().len() as u32;
    let now = 1_000.0;
    // Search the grid deterministically for two vehicles and two requests where the
    // nearest-first choice and the minimum-total pairing disagree, all within W.
    let found = (0..n)
        .flat_map(|a| (0..n).map(move |b| (a, b)))
        .find_map(|(a, b)| {
            let (va, vb) = (
                common::position(&g.net, a, 0.5),
                common::position(&g.net, a * 7 + 3, 0.5),
            );
            let (ra, rb) = (
                common::position(&g.net, b, 0.5),
                common::position(&g.net, b * 5 + 11, 0.5),
            );
            let t = |v: &d::Position, r: &d::Position| common::time(g, v, r);
            let straight = t(&va, &ra) + t(&vb, &rb);
            let crossed = t(&va, &rb) + t(&vb, &ra);
            let all = [t(&va, &ra), t(&vb, &rb), t(&va, &rb), t(&vb, &ra)];
            // Nearest-first: the globally closest pair first, then the rest.
            let min = all.iter().copied().fold(f64::INFINITY, f64::min);
            let nearest_first_straight = min == all[0] || min == all[1];
            let optimal_straight = straight < crossed;
            (all.iter().all(|x| *x < 150.0)
                && (straight - crossed).abs() > 5.0
                && nearest_first_straight != optimal_straight
                && va.edge != vb.edge
                && ra.edge != rb.edge)
                .then_some((va, vb, ra, rb, optimal_straight))
        });
    let (va, vb, ra, rb, optimal_straight) = found.expect("the grid has such an instance");
    let vehicle = |id: &str, position: d::Position| d::Vehicle {
        id: d::VehicleId(id.into()),
        position,
        capacity: 1,
        onboard: Vec::new(),
        assigned: Vec::new(),
        planned_stops: Vec::new(),
    };
    let request = |id: &str, pickup: d::Position| d::Request {
        id: d::RequestId(id.into()),
        request_time_s: now,
        dropoff: common::position(&g.net, 1, 0.9),
        pickup,
        passengers: 1,
    };
    let problem = d::DispatchProblem {
        now_s: now,
        vehicles: vec![vehicle("va", va), vehicle("vb", vb)],
        requests: vec![request("ra", ra), request("rb", rb)],
        limits: d::ServiceLimits {
            max_detour_s: 10_000.0,
            ..d::ServiceLimits::default()
        },
        time_budget: Some(Duration::from_secs(5)),
        method: d::DispatchMethod::Greedy,
        tie_break: d::TieBreak::TravelTime,
        edge_travel_times: Vec::new(),
        travel_time_version: None,
    };
    let outcome = dispatcher().dispatch(&problem).unwrap();
    check(g, &problem, &outcome);
    let served_by = |vehicle: &str| {
        outcome
            .plans
            .iter()
            .find(|p| p.vehicle.as_str() == vehicle)
            .and_then(|p| p.stops.first())
            .map(|s| s.request.as_str().to_owned())
    };
    let expected = if optimal_straight {
        ("ra", "rb")
    } else {
        ("rb", "ra")
    };
    assert_eq!(served_by("va").as_deref(), Some(expected.0));
    assert_eq!(served_by("vb").as_deref(), Some(expected.1));
}

/// Dispatch with its vehicle and request given by GPS on Lower Manhattan: the points are
/// map-matched (the plan serves the request from the edges they lie on), every stop of the
/// reply carries its WGS84 point, and a point in the harbour is INVALID_ARGUMENT naming the
/// field and the distance.
#[tokio::test]
async fn grpc_dispatch_takes_and_gives_wgs84_points_on_a_geo_referenced_network() {
    let Some(net) = lower_manhattan() else { return };
    let long: Vec<&star_roadnet::Edge> = net
        .edges()
        .iter()
        .filter(|e| e.in_main_component && e.length_m > 80.0)
        .collect();
    let point = |i: usize| {
        let (lat, lon) = net.lat_lon_on_edge(&long[i].id, None).unwrap();
        Some(pb::Position {
            point: Some(pb::GeoPoint {
                lat,
                lon,
                heading_deg: None,
            }),
            ..pb::Position::default()
        })
    };
    // A vehicle where its passenger waits, going to another street.
    let request = pb::DispatchRequest {
        now_s: 10.0,
        vehicles: vec![pb::Vehicle {
            id: "taxi".into(),
            position: point(10),
            ..pb::Vehicle::default()
        }],
        requests: vec![pb::Request {
            id: "r".into(),
            request_time_s: 5.0,
            pickup: point(10),
            dropoff: point(11),
            passengers: Some(1),
        }],
        ..pb::DispatchRequest::default()
    };
    let service = DispatcherService::new(Arc::new(Dispatcher::new(
        Arc::clone(&net),
        SolverConfig::default(),
        Duration::from_secs(2),
    )));
    let server = star_runtime::spawn_test_server(
        tonic::service::Routes::new(service.into_server()),
        &[SERVICE_NAME],
        star_runtime::ServerSettings::default(),
    )
    .await
    .unwrap();
    let mut client = pb::dispatcher_client::DispatcherClient::new(server.channel().await.unwrap());
    let reply = client.dispatch(request.clone()).await.unwrap().into_inner();
    let stops: Vec<&pb::Stop> = reply.plans.iter().flat_map(|p| &p.stops).collect();
    assert!(!stops.is_empty(), "the request is planned: {reply:?}");
    for stop in &stops {
        let p = stop.position.as_ref().unwrap();
        let expected = if stop.kind == pb::StopKind::Pickup as i32 {
            &long[10].id
        } else {
            &long[11].id
        };
        assert_eq!(
            &p.edge_id, expected,
            "matched onto the edge the point lies on"
        );
        let (lat, lon) = net.lat_lon_on_edge(&p.edge_id, Some(p.offset_m)).unwrap();
        let g = p.point.as_ref().expect("each stop with its WGS84 point");
        assert!((g.lat - lat).abs() < 1e-9 && (g.lon - lon).abs() < 1e-9);
    }
    let mut lost = request;
    lost.vehicles[0].position = Some(pb::Position {
        point: Some(pb::GeoPoint {
            lat: 40.6900,
            lon: -74.0450,
            heading_deg: None,
        }),
        ..pb::Position::default()
    });
    let status = client.dispatch(lost).await.unwrap_err();
    assert_eq!(status.code(), tonic::Code::InvalidArgument);
    assert!(
        status.message().contains("vehicles[0].position.point")
            && status
                .message()
                .contains("m from the nearest drivable edge"),
        "{}",
        status.message()
    );
    server.stop().await.unwrap();
}

/// The Lower Manhattan network of the shared data (`$STAR_DATA_DIR`); `None` (the test
/// skips) when it is absent, a failure when STAR_REQUIRE_DATA is set.
fn lower_manhattan() -> Option<Arc<star_roadnet::RoadNetwork>> {
    let path = std::env::var_os("STAR_DATA_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| {
            std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data")
        })
        .join("lower-manhattan/osm.net.xml.gz");
    if !path.exists() {
        assert!(
            std::env::var_os("STAR_REQUIRE_DATA").is_none(),
            "missing {}",
            path.display()
        );
        eprintln!("skipping: {} not found", path.display());
        return None;
    }
    Some(Arc::new(star_roadnet::RoadNetwork::load(&path).unwrap()))
}
