//! Every wire message converts to its domain type and back unchanged, and bad fields are
//! rejected with an error naming the field path and the offending id.
use star_domain as d;
use star_proto::{IntoStatus, pb};
use std::time::Duration;

fn request(id: &str, t: f64) -> d::Request {
    d::Request {
        id: d::RequestId(id.into()),
        request_time_s: t,
        pickup: d::Position::new("e1", 3.5),
        dropoff: d::Position::new("e9", 10.0),
        passengers: 1,
    }
}

fn vehicle(id: &str) -> d::Vehicle {
    d::Vehicle {
        id: d::VehicleId(id.into()),
        position: d::Position::new("e4", 1.0),
        capacity: 3,
        onboard: vec![d::OnboardRequest {
            request: request(&format!("{id}-on"), 5.0),
            pickup_time_s: 20.0,
        }],
        assigned: vec![request(&format!("{id}-as"), 30.0)],
        planned_stops: vec![d::Stop {
            request: d::RequestId(format!("{id}-as")),
            kind: d::StopKind::Pickup,
            position: d::Position::new("e1", 3.5),
            planned_arrival_s: Some(95.0),
        }],
    }
}

fn problem() -> d::DispatchProblem {
    d::DispatchProblem {
        now_s: 90.0,
        vehicles: vec![vehicle("v1"), vehicle("v2")],
        requests: vec![request("r1", 80.0), request("r2", 85.0)],
        limits: d::ServiceLimits::relaxed(),
        time_budget: Some(Duration::from_millis(250)),
        method: d::DispatchMethod::Greedy,
        tie_break: d::TieBreak::TravelTime,
        edge_travel_times: vec![d::EdgeTravelTime {
            edge: d::EdgeId("e1".into()),
            travel_time_s: 12.5,
        }],
        travel_time_version: Some("step-7".into()),
    }
}

fn roundtrip<D, P>(value: D) -> D
where
    D: Clone + Into<P>,
    P: TryInto<D, Error = d::ValidationError>,
{
    let wire: P = value.into();
    wire.try_into().expect("a value we produced is valid")
}

#[test]
fn dispatch_request_roundtrips() {
    assert_eq!(roundtrip::<_, pb::DispatchRequest>(problem()), problem());
}

#[test]
fn dispatch_response_roundtrips() {
    let outcome = d::DispatchOutcome {
        plans: vec![d::VehiclePlan {
            vehicle: d::VehicleId("v1".into()),
            stops: vehicle("v1").planned_stops,
            expected_co2_g: 41.0,
        }],
        assignments: vec![
            d::RequestAssignment {
                request: d::RequestId("r1".into()),
                outcome: d::AssignmentOutcome::Assigned(d::VehicleId("v1".into())),
            },
            d::RequestAssignment {
                request: d::RequestId("r2".into()),
                outcome: d::AssignmentOutcome::Unassigned(d::UnassignedReason::NoFeasibleVehicle),
            },
        ],
        stats: d::SolverStats {
            method: d::DispatchMethod::Exact,
            solve_time_ms: 12.0,
            optimal: false,
            timed_out: true,
            optimality_gap: None,
            shareable_pairs: 40,
            trips_enumerated: 90,
            requests_served: 1,
            total_expected_co2_g: 41.0,
        },
    };
    assert_eq!(
        roundtrip::<_, pb::DispatchResponse>(outcome.clone()),
        outcome
    );
    let with_gap = d::DispatchOutcome {
        stats: d::SolverStats {
            optimality_gap: Some(0.02),
            ..outcome.stats.clone()
        },
        ..outcome
    };
    assert_eq!(
        roundtrip::<_, pb::DispatchResponse>(with_gap.clone()),
        with_gap
    );
}

#[test]
fn forecast_messages_roundtrip() {
    let volumes = |step| d::RegionVolumes {
        step,
        time_s: step as f64 * 90.0,
        volumes: vec![1.0, 0.0, 7.5],
    };
    let query = d::PredictQuery {
        run: d::RunId("run".into()),
        history: vec![volumes(1), volumes(2)],
        horizon_steps: Some(1),
    };
    assert_eq!(roundtrip::<_, pb::PredictRequest>(query.clone()), query);
    let forecast = d::Forecast {
        steps: vec![volumes(3)],
        model_version: "stgcn-4".into(),
        source: d::ForecastSource::HistoricalAverage,
        fallback_reason: Some("3 of 12 steps".into()),
    };
    assert_eq!(
        roundtrip::<_, pb::PredictResponse>(forecast.clone()),
        forecast
    );
    let observation = d::VolumeObservation {
        run: d::RunId("run".into()),
        observed: volumes(4),
    };
    assert_eq!(
        roundtrip::<_, pb::ObserveVolumesRequest>(observation.clone()),
        observation
    );
}

#[test]
fn rebalance_messages_roundtrip() {
    let query = d::RebalanceQuery {
        run: d::RunId("run".into()),
        now_s: 900.0,
        policy: Some("ha".into()),
        vehicles: vec![d::IdleVehicle {
            vehicle: d::VehicleId("v1".into()),
            position: d::Position::new("e4", 0.0),
            idle_time_s: 240.0,
            onboard_count: 0,
        }],
        open_requests: vec![request("r1", 880.0)],
        observations: vec![d::Observation {
            vehicle: d::VehicleId("v1".into()),
            features: vec![0.5, 1.0],
        }],
        forecast: Some(d::RegionVolumes {
            step: 10,
            time_s: 900.0,
            volumes: vec![3.0; 13],
        }),
        explain: true,
        seed: 7,
        recent_volumes: vec![d::RegionVolumes {
            step: 9,
            time_s: 810.0,
            volumes: vec![2.0; 13],
        }],
        observation_params: Some(d::ObservationParams {
            idle_threshold_s: 120.0,
            max_wait_s: 300.0,
            nearest_requests: 4,
        }),
    };
    assert_eq!(roundtrip::<_, pb::RebalanceRequest>(query.clone()), query);
    let plan = d::RebalancePlan {
        decisions: vec![d::RebalanceDecision {
            vehicle: d::VehicleId("v1".into()),
            target_region: 4,
            target_edge: d::EdgeId("e7".into()),
            q_values: vec![0.1, 0.9],
            attention_weight: Some(0.25),
        }],
        policy: "star".into(),
        model_version: "star-12".into(),
    };
    assert_eq!(roundtrip::<_, pb::RebalanceResponse>(plan.clone()), plan);
}

#[test]
fn every_event_roundtrips() {
    let payloads = vec![
        d::EventPayload::VehicleState {
            vehicle: d::VehicleId("v1".into()),
            position: d::Position::new("e1", 2.0),
            speed_mps: 8.0,
            onboard_count: 2,
            idle_time_s: 0.0,
            co2_g: 120.0,
            distance_m: 900.0,
            duty: d::FleetDuty::ToPickup,
            planned_stops: vec![d::Position::new("e2", 1.0), d::Position::new("e3", 0.0)],
        },
        d::EventPayload::RunStarted(d::RunStarted {
            network_file: "grid.net.xml".into(),
            policy: "star".into(),
            fleet_size: 10,
            seed: 7,
            idle_mode: "cruise".into(),
            begin_s: 28_800.0,
            end_s: 32_400.0,
            max_wait_s: 180.0,
            region_centroids: vec![(1.5, -2.0), (300.0, 40.25)],
        }),
        d::EventPayload::StepCompleted(d::StepRecord {
            step: 4,
            time_s: 29_160.0,
            requests_received: 30,
            requests_served: 20,
            requests_rejected: 3,
            open_requests: 7,
            idle_vehicles: 2,
            rebalanced: 1,
            fleet_co2_kg: 4.5,
            reward: -12.25,
            dispatch_ms: 31.5,
            distinct_edges: 9,
            max_vehicles_per_edge: 2,
            rebalancing_moves: 5,
            occupied_co2_kg: 2.0,
            to_pickup_co2_kg: 1.0,
            rebalancing_co2_kg: 0.5,
            idle_co2_kg: 1.0,
            fleet_distance_km: 12.5,
            idle_km: 3.0,
            mean_wait_s: Some(95.0),
            mean_delay_s: None,
            forecast: vec![0.5, 2.25],
            system_co2_per_request_kg: Some(0.25),
            co2_per_passenger_km_kg: None,
        }),
        d::EventPayload::RequestCreated(request("r1", 1.0)),
        d::EventPayload::RequestAssigned {
            request: d::RequestId("r1".into()),
            vehicle: d::VehicleId("v1".into()),
            planned_pickup_s: 60.0,
        },
        d::EventPayload::RequestPickedUp {
            request: d::RequestId("r1".into()),
            vehicle: d::VehicleId("v1".into()),
            wait_s: 59.0,
        },
        d::EventPayload::RequestDroppedOff {
            request: d::RequestId("r1".into()),
            vehicle: d::VehicleId("v1".into()),
            ride_time_s: 300.0,
            direct_time_s: 250.0,
        },
        d::EventPayload::RequestRejected {
            request: d::RequestId("r2".into()),
            reason: d::RejectionReason::WaitExceeded,
        },
        d::EventPayload::RegionVolumes(d::RegionVolumes {
            step: 3,
            time_s: 270.0,
            volumes: vec![1.0, 2.0],
        }),
        d::EventPayload::RebalanceDecided {
            policy: "ha".into(),
            model_version: "heuristic".into(),
            decisions: vec![(d::VehicleId("v1".into()), 3, d::EdgeId("e5".into()))],
        },
    ];
    for (sequence, payload) in payloads.into_iter().enumerate() {
        let event = d::Event {
            run: d::RunId("run".into()),
            sequence: sequence as u64,
            sim_time_s: 42.0,
            payload,
        };
        assert_eq!(roundtrip::<_, pb::Event>(event.clone()), event);
    }
}

fn dispatch_error(mutate: impl FnOnce(&mut pb::DispatchRequest)) -> String {
    let mut wire: pb::DispatchRequest = problem().into();
    mutate(&mut wire);
    d::DispatchProblem::try_from(wire)
        .expect_err("must be rejected")
        .to_string()
}

#[test]
fn bad_dispatch_fields_are_named() {
    let cases: Vec<(Box<dyn FnOnce(&mut pb::DispatchRequest)>, &str)> = vec![
        (Box::new(|r| r.now_s = -1.0), "`now_s`"),
        (Box::new(|r| r.now_s = f64::NAN), "`now_s`"),
        (
            Box::new(|r| r.vehicles[1].id = String::new()),
            "`vehicles[1].id`",
        ),
        (
            Box::new(|r| r.vehicles[1].id = "v1".into()),
            "`vehicles[1].id` (id 'v1'): duplicate id",
        ),
        (
            Box::new(|r| r.vehicles[0].capacity = Some(0)),
            "`vehicles[0].capacity` (id 'v1')",
        ),
        (Box::new(|r| r.vehicles[0].capacity = Some(0)), "at least 1"),
        (
            Box::new(|r| r.vehicles[0].position = None),
            "`vehicles[0].position` (id 'v1'): is required",
        ),
        (
            Box::new(|r| r.vehicles[0].position.as_mut().unwrap().offset_m = -2.0),
            "`vehicles[0].position.offset_m`",
        ),
        (
            Box::new(|r| {
                r.vehicles[0].capacity = Some(1);
                r.vehicles[0].onboard[0]
                    .request
                    .as_mut()
                    .unwrap()
                    .passengers = Some(2);
            }),
            "`vehicles[0].onboard` (id 'v1'): 2 passengers on board exceed the capacity of 1",
        ),
        (
            Box::new(|r| r.requests[1].id = "r1".into()),
            "`requests[1].id` (id 'r1'): duplicate id",
        ),
        (
            Box::new(|r| r.requests[1].id = "v1-on".into()),
            "duplicate id",
        ),
        (
            Box::new(|r| r.requests[0].request_time_s = -5.0),
            "`requests[0].request_time_s` (id 'r1')",
        ),
        (
            Box::new(|r| r.requests[0].dropoff = None),
            "`requests[0].dropoff` (id 'r1'): is required",
        ),
        (
            Box::new(|r| r.requests[0].pickup.as_mut().unwrap().edge_id = String::new()),
            "`requests[0].pickup.edge_id`",
        ),
        (
            Box::new(|r| r.limits.as_mut().unwrap().capacity = Some(0)),
            "`limits.capacity`",
        ),
        (
            Box::new(|r| r.limits.as_mut().unwrap().max_wait_s = Some(-1.0)),
            "`limits.max_wait_s`",
        ),
        (
            Box::new(|r| r.method = 99),
            "`method`: unknown enum value 99",
        ),
        (
            Box::new(|r| r.edge_travel_times[0].travel_time_s = 0.0),
            "`edge_travel_times[0].travel_time_s` (id 'e1')",
        ),
    ];
    for (mutate, expected) in cases {
        let err = dispatch_error(mutate);
        assert!(err.contains(expected), "expected {expected:?} in {err:?}");
    }
}

#[test]
fn seat_counts_and_magnitudes_that_would_overflow_are_refused() {
    const HUGE: u32 = 1 << 31;
    let cases: Vec<(Box<dyn FnOnce(&mut pb::DispatchRequest)>, &str)> = vec![
        // Two on-board requests of 2^31 seats each: their u32 sum wraps to 0.
        (
            Box::new(|r| {
                let on = r.vehicles[0].onboard[0].clone();
                r.vehicles[0].onboard.push(pb::OnboardRequest {
                    request: Some(pb::Request {
                        id: "second".into(),
                        ..on.request.clone().unwrap()
                    }),
                    ..on
                });
                for o in &mut r.vehicles[0].onboard {
                    o.request.as_mut().unwrap().passengers = Some(HUGE);
                }
            }),
            "passengers` (id 'v1-on'): must be at most 64, got 2147483648",
        ),
        // Two open requests of 2^31 seats: they could be pooled into one vehicle.
        (
            Box::new(|r| {
                r.requests[0].passengers = Some(HUGE);
                r.requests[1].passengers = Some(HUGE);
            }),
            "`requests[0].passengers` (id 'r1'): must be at most 64",
        ),
        (
            Box::new(|r| r.vehicles[0].capacity = Some(u32::MAX)),
            "`vehicles[0].capacity` (id 'v1'): must be at most 64",
        ),
        (
            Box::new(|r| r.vehicles[0].assigned[0].passengers = Some(4)),
            "`vehicles[0].assigned[0].passengers` (id 'v1-as'): 4 passengers exceed the capacity of 3",
        ),
        (
            Box::new(|r| r.limits.as_mut().unwrap().max_wait_s = Some(1e308)),
            "`limits.max_wait_s`: must be a number of seconds in [0, 86400]",
        ),
        (
            Box::new(|r| r.limits.as_mut().unwrap().max_detour_s = Some(f64::INFINITY)),
            "`limits.max_detour_s`",
        ),
        (
            Box::new(|r| r.now_s = 1e308),
            "`now_s`: must be a finite number in [0, 1e9]",
        ),
        (
            Box::new(|r| r.requests[0].request_time_s = 1e300),
            "`requests[0].request_time_s` (id 'r1')",
        ),
        (
            Box::new(|r| r.edge_travel_times[0].travel_time_s = 1e308),
            "`edge_travel_times[0].travel_time_s` (id 'e1')",
        ),
    ];
    for (mutate, expected) in cases {
        let err = dispatch_error(mutate);
        assert!(err.contains(expected), "expected {expected:?} in {err:?}");
    }
}

#[test]
fn defaults_apply_to_unset_limits_and_capacity() {
    let mut wire: pb::DispatchRequest = problem().into();
    wire.limits = None;
    wire.vehicles[0].capacity = None;
    wire.time_budget_ms = None;
    wire.travel_time_version = None;
    wire.requests[0].passengers = None;
    wire.vehicles[0].planned_stops[0].planned_arrival_s = None;
    let p = d::DispatchProblem::try_from(wire).unwrap();
    assert_eq!(p.limits, d::ServiceLimits::default());
    assert_eq!(p.vehicles[0].capacity, d::ServiceLimits::DEFAULT_CAPACITY);
    assert_eq!(p.time_budget, None);
    assert_eq!(p.travel_time_version, None);
    assert_eq!(p.requests[0].passengers, 1);
    assert_eq!(p.vehicles[0].planned_stops[0].planned_arrival_s, None);
}

/// "Absent" is only ever an unset `optional` field: the scalars that used to stand for it
/// (0, "", NaN) are values, checked like any other.
#[test]
fn absent_is_unset_and_zero_is_a_value() {
    let zero_budget = dispatch_error(|w| w.time_budget_ms = Some(0));
    assert!(zero_budget.contains("`time_budget_ms`"), "{zero_budget}");
    let empty_version = dispatch_error(|w| w.travel_time_version = Some(String::new()));
    assert!(
        empty_version.contains("`travel_time_version`"),
        "{empty_version}"
    );
    let no_seats = dispatch_error(|w| w.requests[0].passengers = Some(0));
    assert!(no_seats.contains("passengers` (id 'r1')"), "{no_seats}");
    let mut arrival_zero: pb::DispatchRequest = problem().into();
    arrival_zero.vehicles[0].planned_stops[0].planned_arrival_s = Some(0.0);
    let p = d::DispatchProblem::try_from(arrival_zero).unwrap();
    assert_eq!(
        p.vehicles[0].planned_stops[0].planned_arrival_s,
        Some(0.0),
        "a stop planned at t = 0 is planned"
    );

    let zero_horizon = d::PredictQuery::try_from(pb::PredictRequest {
        run_id: "r".into(),
        history: vec![],
        horizon_steps: Some(0),
    })
    .unwrap_err();
    assert!(
        zero_horizon.to_string().contains("`horizon_steps`"),
        "{zero_horizon}"
    );

    let mut rebalance: pb::RebalanceRequest = d::RebalanceQuery {
        run: d::RunId("r".into()),
        now_s: 0.0,
        policy: None,
        vehicles: vec![],
        open_requests: vec![],
        observations: vec![],
        forecast: None,
        explain: false,
        seed: 0,
        recent_volumes: vec![],
        observation_params: None,
    }
    .into();
    assert_eq!(
        rebalance.policy, None,
        "no policy named: the server's default"
    );
    rebalance.policy = Some(" ".into());
    let empty_policy = d::RebalanceQuery::try_from(rebalance).unwrap_err();
    assert!(
        empty_policy.to_string().contains("`policy`"),
        "{empty_policy}"
    );
}

#[test]
fn bad_forecast_and_rebalance_fields_are_named() {
    let err = d::PredictQuery::try_from(pb::PredictRequest::default())
        .unwrap_err()
        .to_string();
    assert!(err.contains("`run_id`"), "{err}");
    let history = vec![
        pb::RegionVolumes {
            step: 1,
            time_s: 0.0,
            volumes: vec![1.0, 2.0],
        },
        pb::RegionVolumes {
            step: 2,
            time_s: 90.0,
            volumes: vec![1.0],
        },
    ];
    let err = d::PredictQuery::try_from(pb::PredictRequest {
        run_id: "r".into(),
        history,
        horizon_steps: None,
    })
    .unwrap_err();
    assert!(err.to_string().contains("`history[1].volumes`"), "{err}");
    let bad_volume = pb::ObserveVolumesRequest {
        run_id: "r".into(),
        observed: Some(pb::RegionVolumes {
            step: 1,
            time_s: 0.0,
            volumes: vec![1.0, -3.0],
        }),
    };
    let err = d::VolumeObservation::try_from(bad_volume)
        .unwrap_err()
        .to_string();
    assert!(err.contains("`observed.volumes[1]`"), "{err}");

    let vehicle = |id: &str, idle: f64| pb::IdleVehicle {
        vehicle_id: id.into(),
        position: Some(pb::Position {
            edge_id: "e".into(),
            offset_m: 0.0,
            point: None,
        }),
        idle_time_s: idle,
        onboard_count: 0,
    };
    let rebalance = |vehicles| pb::RebalanceRequest {
        run_id: "r".into(),
        vehicles,
        ..Default::default()
    };
    let err = d::RebalanceQuery::try_from(rebalance(vec![vehicle("a", 1.0), vehicle("a", 1.0)]))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("`vehicles[1].vehicle_id` (id 'a'): duplicate id"),
        "{err}"
    );
    let err = d::RebalanceQuery::try_from(rebalance(vec![vehicle("a", -1.0)]))
        .unwrap_err()
        .to_string();
    assert!(err.contains("`vehicles[0].idle_time_s` (id 'a')"), "{err}");
    for (params, field) in [
        (
            pb::ObservationParams {
                idle_threshold_s: 90.0,
                max_wait_s: 180.0,
                nearest_requests: 0,
            },
            "nearest_requests",
        ),
        (
            pb::ObservationParams {
                idle_threshold_s: 90.0,
                max_wait_s: 180.0,
                nearest_requests: 65,
            },
            "nearest_requests",
        ),
        (
            pb::ObservationParams {
                idle_threshold_s: 90.0,
                max_wait_s: 0.0,
                nearest_requests: 3,
            },
            "max_wait_s",
        ),
        (
            pb::ObservationParams {
                idle_threshold_s: f64::NAN,
                max_wait_s: 180.0,
                nearest_requests: 3,
            },
            "idle_threshold_s",
        ),
    ] {
        let err = d::RebalanceQuery::try_from(pb::RebalanceRequest {
            observation_params: Some(params),
            ..rebalance(vec![vehicle("a", 1.0)])
        })
        .unwrap_err()
        .to_string();
        assert!(
            err.contains(&format!("`observation_params.{field}`")),
            "{err}"
        );
    }
}

#[test]
fn validation_errors_become_invalid_argument() {
    let err = d::PredictQuery::try_from(pb::PredictRequest::default()).unwrap_err();
    let status = err.into_status();
    assert_eq!(status.code(), tonic::Code::InvalidArgument);
    assert!(status.message().contains("run_id"));
}

#[test]
fn a_run_started_event_with_unpaired_region_centroids_is_refused_naming_the_field() {
    let wire = pb::Event {
        run_id: "run".into(),
        sequence: 1,
        sim_time_s: 0.0,
        payload: Some(pb::event::Payload::RunStarted(pb::RunStarted {
            region_centroid_x: vec![1.0, 2.0],
            region_centroid_y: vec![1.0],
            ..Default::default()
        })),
    };
    let err = d::Event::try_from(wire).expect_err("must be refused").to_string();
    assert!(err.contains("run_started.region_centroid_y"), "{err}");
}
