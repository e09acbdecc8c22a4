//! The dispatcher service (`dispatcher.proto`): problems, vehicles and outcomes.
use super::*;

impl TryFrom<pb::DispatchRequest> for d::DispatchProblem {
    type Error = ValidationError;
    fn try_from(r: pb::DispatchRequest) -> Result<Self> {
        let limits = match r.limits {
            Some(l) => d::ServiceLimits::try_from(l).map_err(|e| e.within("limits"))?,
            None => d::ServiceLimits::default(),
        };
        let vehicles = each(
            r.vehicles,
            "vehicles",
            |v| v.id.clone(),
            |v| vehicle(v, &limits),
        )?;
        let requests = requests(r.requests, "requests")?;
        unique(
            vehicles
                .iter()
                .enumerate()
                .map(|(i, v)| (v.id.as_str(), format!("vehicles[{i}].id"))),
        )?;
        let known_requests = vehicles
            .iter()
            .enumerate()
            .flat_map(|(i, v)| {
                let onboard = v.onboard.iter().enumerate().map(move |(j, o)| {
                    (
                        o.request.id.as_str(),
                        format!("vehicles[{i}].onboard[{j}].request.id"),
                    )
                });
                let assigned =
                    v.assigned.iter().enumerate().map(move |(j, a)| {
                        (a.id.as_str(), format!("vehicles[{i}].assigned[{j}].id"))
                    });
                onboard.chain(assigned)
            })
            .chain(
                requests
                    .iter()
                    .enumerate()
                    .map(|(i, q)| (q.id.as_str(), format!("requests[{i}].id"))),
            );
        unique(known_requests)?;
        let edge_travel_times = each(
            r.edge_travel_times,
            "edge_travel_times",
            |e| e.edge_id.clone(),
            |e| {
                Ok(d::EdgeTravelTime {
                    edge: d::EdgeId(non_empty(e.edge_id, "edge_id")?),
                    travel_time_s: positive(e.travel_time_s, "travel_time_s")?,
                })
            },
        )?;
        Ok(Self {
            now_s: non_negative(r.now_s, "now_s")?,
            vehicles,
            requests,
            limits,
            time_budget: match r.time_budget_ms {
                None => None,
                Some(0) => {
                    return Err(ValidationError::new(
                        "time_budget_ms",
                        "must be at least 1 ms (leave unset for the server default)",
                    ));
                }
                Some(ms) => Some(Duration::from_millis(ms.into())),
            },
            method: match enum_value::<pb::DispatchMethod>(r.method, "method")? {
                pb::DispatchMethod::Unspecified | pb::DispatchMethod::Exact => {
                    d::DispatchMethod::Exact
                }
                pb::DispatchMethod::Greedy => d::DispatchMethod::Greedy,
                pb::DispatchMethod::Reference => d::DispatchMethod::Reference,
            },
            tie_break: match enum_value::<pb::DispatchTieBreak>(r.tie_break, "tie_break")? {
                pb::DispatchTieBreak::Unspecified | pb::DispatchTieBreak::Co2 => d::TieBreak::Co2,
                pb::DispatchTieBreak::TravelTime => d::TieBreak::TravelTime,
            },
            edge_travel_times,
            travel_time_version: r
                .travel_time_version
                .map(|v| non_empty(v, "travel_time_version"))
                .transpose()?,
        })
    }
}

fn vehicle(v: pb::Vehicle, limits: &d::ServiceLimits) -> Result<d::Vehicle> {
    let capacity = seats(
        v.capacity.unwrap_or(limits.capacity),
        d::Vehicle::MAX_CAPACITY,
        "capacity",
        "",
    )?;
    let onboard = each(
        v.onboard,
        "onboard",
        |o| o.request.as_ref().map(|r| r.id.clone()).unwrap_or_default(),
        |o| {
            Ok(d::OnboardRequest {
                request: d::Request::try_from(required(o.request, "request")?)
                    .map_err(|e| e.within("request"))?,
                pickup_time_s: non_negative(o.pickup_time_s, "pickup_time_s")?,
            })
        },
    )?;
    let vehicle = d::Vehicle {
        id: d::VehicleId(non_empty(v.id, "id")?),
        position: position(v.position, "position")?,
        capacity,
        onboard,
        assigned: requests(v.assigned, "assigned")?,
        planned_stops: stops(v.planned_stops, "planned_stops")?,
    };
    if let Some((j, a)) = vehicle
        .assigned
        .iter()
        .enumerate()
        .find(|(_, a)| a.passengers > capacity)
    {
        return Err(ValidationError::new(
            format!("assigned[{j}].passengers"),
            format!(
                "{} passengers exceed the capacity of {capacity}",
                a.passengers
            ),
        )
        .with_subject(a.id.0.clone()));
    }
    if vehicle.seats_taken() > u64::from(capacity) {
        return Err(ValidationError::new(
            "onboard",
            format!(
                "{} passengers on board exceed the capacity of {capacity}",
                vehicle.seats_taken()
            ),
        ));
    }
    Ok(vehicle)
}

impl From<d::Vehicle> for pb::Vehicle {
    fn from(v: d::Vehicle) -> Self {
        Self {
            id: v.id.0,
            position: Some(v.position.into()),
            capacity: Some(v.capacity),
            onboard: v
                .onboard
                .into_iter()
                .map(|o| pb::OnboardRequest {
                    request: Some(o.request.into()),
                    pickup_time_s: o.pickup_time_s,
                })
                .collect(),
            assigned: v.assigned.into_iter().map(Into::into).collect(),
            planned_stops: v.planned_stops.into_iter().map(Into::into).collect(),
        }
    }
}

impl From<d::DispatchMethod> for pb::DispatchMethod {
    fn from(m: d::DispatchMethod) -> Self {
        match m {
            d::DispatchMethod::Exact => Self::Exact,
            d::DispatchMethod::Greedy => Self::Greedy,
            d::DispatchMethod::Reference => Self::Reference,
        }
    }
}

impl From<d::DispatchProblem> for pb::DispatchRequest {
    fn from(p: d::DispatchProblem) -> Self {
        Self {
            now_s: p.now_s,
            vehicles: p.vehicles.into_iter().map(Into::into).collect(),
            requests: p.requests.into_iter().map(Into::into).collect(),
            limits: Some(p.limits.into()),
            time_budget_ms: p
                .time_budget
                .map(|b| u32::try_from(b.as_millis()).unwrap_or(u32::MAX).max(1)),
            method: pb::DispatchMethod::from(p.method) as i32,
            tie_break: match p.tie_break {
                d::TieBreak::Co2 => pb::DispatchTieBreak::Co2,
                d::TieBreak::TravelTime => pb::DispatchTieBreak::TravelTime,
            } as i32,
            edge_travel_times: p
                .edge_travel_times
                .into_iter()
                .map(|e| pb::EdgeTravelTime {
                    edge_id: e.edge.0,
                    travel_time_s: e.travel_time_s,
                })
                .collect(),
            travel_time_version: p.travel_time_version,
        }
    }
}

impl From<d::DispatchOutcome> for pb::DispatchResponse {
    fn from(o: d::DispatchOutcome) -> Self {
        let s = o.stats;
        Self {
            plans: o
                .plans
                .into_iter()
                .map(|p| pb::VehiclePlan {
                    vehicle_id: p.vehicle.0,
                    stops: p.stops.into_iter().map(Into::into).collect(),
                    expected_co2_g: p.expected_co2_g,
                })
                .collect(),
            assignments: o
                .assignments
                .into_iter()
                .map(|a| pb::RequestAssignment {
                    request_id: a.request.0,
                    outcome: Some(match a.outcome {
                        d::AssignmentOutcome::Assigned(v) => {
                            pb::request_assignment::Outcome::VehicleId(v.0)
                        }
                        d::AssignmentOutcome::Unassigned(r) => {
                            pb::request_assignment::Outcome::Unassigned(match r {
                                d::UnassignedReason::NoFeasibleVehicle => {
                                    pb::UnassignedReason::NoFeasibleVehicle
                                }
                                d::UnassignedReason::NotSelected => {
                                    pb::UnassignedReason::NotSelected
                                }
                                d::UnassignedReason::BudgetExhausted => {
                                    pb::UnassignedReason::BudgetExhausted
                                }
                            }
                                as i32)
                        }
                    }),
                })
                .collect(),
            stats: Some(pb::SolverStats {
                method: pb::DispatchMethod::from(s.method) as i32,
                solve_time_ms: s.solve_time_ms,
                optimal: s.optimal,
                timed_out: s.timed_out,
                optimality_gap: s.optimality_gap,
                shareable_pairs: s.shareable_pairs,
                trips_enumerated: s.trips_enumerated,
                requests_served: s.requests_served,
                total_expected_co2_g: s.total_expected_co2_g,
            }),
        }
    }
}

impl TryFrom<pb::DispatchResponse> for d::DispatchOutcome {
    type Error = ValidationError;
    fn try_from(r: pb::DispatchResponse) -> Result<Self> {
        let plans = each(
            r.plans,
            "plans",
            |p| p.vehicle_id.clone(),
            |p| {
                Ok(d::VehiclePlan {
                    vehicle: d::VehicleId(non_empty(p.vehicle_id, "vehicle_id")?),
                    stops: stops(p.stops, "stops")?,
                    expected_co2_g: non_negative(p.expected_co2_g, "expected_co2_g")?,
                })
            },
        )?;
        let assignments = each(
            r.assignments,
            "assignments",
            |a| a.request_id.clone(),
            |a| {
                let outcome = match required(a.outcome, "outcome")? {
                    pb::request_assignment::Outcome::VehicleId(v) => {
                        d::AssignmentOutcome::Assigned(d::VehicleId(non_empty(v, "vehicle_id")?))
                    }
                    pb::request_assignment::Outcome::Unassigned(r) => {
                        d::AssignmentOutcome::Unassigned(
                            match enum_value::<pb::UnassignedReason>(r, "unassigned")? {
                                pb::UnassignedReason::NoFeasibleVehicle => {
                                    d::UnassignedReason::NoFeasibleVehicle
                                }
                                pb::UnassignedReason::NotSelected => {
                                    d::UnassignedReason::NotSelected
                                }
                                pb::UnassignedReason::BudgetExhausted => {
                                    d::UnassignedReason::BudgetExhausted
                                }
                                pb::UnassignedReason::Unspecified => {
                                    return Err(ValidationError::new(
                                        "unassigned",
                                        "reason must be set",
                                    ));
                                }
                            },
                        )
                    }
                };
                Ok(d::RequestAssignment {
                    request: d::RequestId(non_empty(a.request_id, "request_id")?),
                    outcome,
                })
            },
        )?;
        let s = required(r.stats, "stats")?;
        Ok(Self {
            plans,
            assignments,
            stats: d::SolverStats {
                method: match enum_value::<pb::DispatchMethod>(s.method, "stats.method")? {
                    pb::DispatchMethod::Unspecified | pb::DispatchMethod::Exact => {
                        d::DispatchMethod::Exact
                    }
                    pb::DispatchMethod::Greedy => d::DispatchMethod::Greedy,
                    pb::DispatchMethod::Reference => d::DispatchMethod::Reference,
                },
                solve_time_ms: non_negative(s.solve_time_ms, "stats.solve_time_ms")?,
                optimal: s.optimal,
                timed_out: s.timed_out,
                optimality_gap: s.optimality_gap.filter(|g| !g.is_nan()),
                shareable_pairs: s.shareable_pairs,
                trips_enumerated: s.trips_enumerated,
                requests_served: s.requests_served,
                total_expected_co2_g: non_negative(
                    s.total_expected_co2_g,
                    "stats.total_expected_co2_g",
                )?,
            },
        })
    }
}
