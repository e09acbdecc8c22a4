//! `TryFrom<pb::X> for domain::X` (validating) and `From<domain::X> for pb::X`.
use crate::pb;
use crate::validate::{
    Result, each, enum_value, finite, limit_s, non_empty, non_negative, positive, required, seats,
    unique,
};
use star_domain as d;
use star_domain::ValidationError;
use std::time::Duration;

// ---------------------------------------------------------------- common

impl TryFrom<pb::Position> for d::Position {
    type Error = ValidationError;
    /// An edge position. A WGS84 `point` alone must have been map-matched onto the
    /// service's network first ([`crate::geo`], which refuses both at once in a request);
    /// beside an edge, as replies carry it, the point is informational.
    fn try_from(p: pb::Position) -> Result<Self> {
        if p.point.is_some() && p.edge_id.is_empty() {
            return Err(ValidationError::new(
                "point",
                "a WGS84 point is not accepted here: give edge_id and offset_m",
            ));
        }
        Ok(Self {
            edge: d::EdgeId(non_empty(p.edge_id, "edge_id")?),
            offset_m: non_negative(p.offset_m, "offset_m")?,
        })
    }
}

impl From<d::Position> for pb::Position {
    fn from(p: d::Position) -> Self {
        Self {
            edge_id: p.edge.0,
            offset_m: p.offset_m,
            point: None,
        }
    }
}

fn position(p: Option<pb::Position>, field: &str) -> Result<d::Position> {
    d::Position::try_from(required(p, field)?).map_err(|e| e.within(field))
}

impl TryFrom<pb::Request> for d::Request {
    type Error = ValidationError;
    fn try_from(r: pb::Request) -> Result<Self> {
        let id = d::RequestId(non_empty(r.id, "id")?);
        let subject = id.0.clone();
        let tag = |e: ValidationError| e.with_subject(subject.clone());
        Ok(Self {
            request_time_s: non_negative(r.request_time_s, "request_time_s").map_err(tag)?,
            pickup: position(r.pickup, "pickup").map_err(tag)?,
            dropoff: position(r.dropoff, "dropoff").map_err(tag)?,
            passengers: match r.passengers {
                None => 1,
                Some(n) => seats(
                    n,
                    d::Request::MAX_PASSENGERS,
                    "passengers",
                    " (leave unset for 1)",
                )
                .map_err(tag)?,
            },
            id,
        })
    }
}

impl From<d::Request> for pb::Request {
    fn from(r: d::Request) -> Self {
        Self {
            id: r.id.0,
            request_time_s: r.request_time_s,
            pickup: Some(r.pickup.into()),
            dropoff: Some(r.dropoff.into()),
            passengers: Some(r.passengers),
        }
    }
}

fn requests(items: Vec<pb::Request>, field: &str) -> Result<Vec<d::Request>> {
    each(items, field, |r| r.id.clone(), d::Request::try_from)
}

impl TryFrom<pb::ServiceLimits> for d::ServiceLimits {
    type Error = ValidationError;
    fn try_from(l: pb::ServiceLimits) -> Result<Self> {
        let defaults = d::ServiceLimits::default();
        let capacity = seats(
            l.capacity.unwrap_or(defaults.capacity),
            d::Vehicle::MAX_CAPACITY,
            "capacity",
            "",
        )?;
        Ok(Self {
            capacity,
            max_wait_s: l
                .max_wait_s
                .map(|w| limit_s(w, "max_wait_s", false))
                .transpose()?
                .unwrap_or(defaults.max_wait_s),
            max_detour_s: l
                .max_detour_s
                .map(|t| limit_s(t, "max_detour_s", false))
                .transpose()?
                .unwrap_or(defaults.max_detour_s),
        })
    }
}

impl From<d::ServiceLimits> for pb::ServiceLimits {
    fn from(l: d::ServiceLimits) -> Self {
        Self {
            capacity: Some(l.capacity),
            max_wait_s: Some(l.max_wait_s),
            max_detour_s: Some(l.max_detour_s),
        }
    }
}

impl TryFrom<pb::Stop> for d::Stop {
    type Error = ValidationError;
    fn try_from(s: pb::Stop) -> Result<Self> {
        let kind = match enum_value::<pb::StopKind>(s.kind, "kind")? {
            pb::StopKind::Pickup => d::StopKind::Pickup,
            pb::StopKind::Dropoff => d::StopKind::Dropoff,
            pb::StopKind::Unspecified => {
                return Err(ValidationError::new("kind", "must be PICKUP or DROPOFF"));
            }
        };
        Ok(Self {
            request: d::RequestId(non_empty(s.request_id, "request_id")?),
            kind,
            position: position(s.position, "position")?,
            planned_arrival_s: s
                .planned_arrival_s
                .map(|t| non_negative(t, "planned_arrival_s"))
                .transpose()?,
        })
    }
}

impl From<d::Stop> for pb::Stop {
    fn from(s: d::Stop) -> Self {
        Self {
            request_id: s.request.0,
            kind: match s.kind {
                d::StopKind::Pickup => pb::StopKind::Pickup,
                d::StopKind::Dropoff => pb::StopKind::Dropoff,
            } as i32,
            position: Some(s.position.into()),
            planned_arrival_s: s.planned_arrival_s,
        }
    }
}

fn stops(items: Vec<pb::Stop>, field: &str) -> Result<Vec<d::Stop>> {
    each(items, field, |s| s.request_id.clone(), d::Stop::try_from)
}

impl TryFrom<pb::RegionVolumes> for d::RegionVolumes {
    type Error = ValidationError;
    fn try_from(v: pb::RegionVolumes) -> Result<Self> {
        let volumes = v
            .volumes
            .into_iter()
            .enumerate()
            .map(|(i, x)| non_negative(x, &format!("volumes[{i}]")))
            .collect::<Result<_>>()?;
        Ok(Self {
            step: v.step,
            time_s: non_negative(v.time_s, "time_s")?,
            volumes,
        })
    }
}

impl From<d::RegionVolumes> for pb::RegionVolumes {
    fn from(v: d::RegionVolumes) -> Self {
        Self {
            step: v.step,
            time_s: v.time_s,
            volumes: v.volumes,
        }
    }
}

// ---------------------------------------------------------------- dispatcher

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

// ---------------------------------------------------------------- forecast

impl TryFrom<pb::PredictRequest> for d::PredictQuery {
    type Error = ValidationError;
    fn try_from(r: pb::PredictRequest) -> Result<Self> {
        let history = each(
            r.history,
            "history",
            |_| String::new(),
            d::RegionVolumes::try_from,
        )?;
        if let Some(first) = history.first()
            && let Some((i, _)) = history
                .iter()
                .enumerate()
                .find(|(_, h)| h.volumes.len() != first.volumes.len())
        {
            return Err(ValidationError::new(
                format!("history[{i}].volumes"),
                format!(
                    "has a different region count than history[0] ({})",
                    first.volumes.len()
                ),
            ));
        }
        Ok(Self {
            run: d::RunId(non_empty(r.run_id, "run_id")?),
            history,
            horizon_steps: match r.horizon_steps {
                Some(0) => {
                    return Err(ValidationError::new(
                        "horizon_steps",
                        "must be at least 1 (leave unset for the model's horizon)",
                    ));
                }
                h => h,
            },
        })
    }
}

impl From<d::PredictQuery> for pb::PredictRequest {
    fn from(q: d::PredictQuery) -> Self {
        Self {
            run_id: q.run.0,
            history: q.history.into_iter().map(Into::into).collect(),
            horizon_steps: q.horizon_steps,
        }
    }
}

impl From<d::Forecast> for pb::PredictResponse {
    fn from(f: d::Forecast) -> Self {
        Self {
            forecast: f.steps.into_iter().map(Into::into).collect(),
            model_version: f.model_version,
            source: match f.source {
                d::ForecastSource::Model => pb::ForecastSource::Model,
                d::ForecastSource::HistoricalAverage => pb::ForecastSource::HistoricalAverage,
            } as i32,
            fallback_reason: f.fallback_reason,
        }
    }
}

impl TryFrom<pb::PredictResponse> for d::Forecast {
    type Error = ValidationError;
    fn try_from(r: pb::PredictResponse) -> Result<Self> {
        Ok(Self {
            steps: each(
                r.forecast,
                "forecast",
                |_| String::new(),
                d::RegionVolumes::try_from,
            )?,
            model_version: r.model_version,
            source: match enum_value::<pb::ForecastSource>(r.source, "source")? {
                pb::ForecastSource::Model => d::ForecastSource::Model,
                pb::ForecastSource::HistoricalAverage => d::ForecastSource::HistoricalAverage,
                pb::ForecastSource::Unspecified => {
                    return Err(ValidationError::new("source", "must be set"));
                }
            },
            fallback_reason: r.fallback_reason,
        })
    }
}

impl TryFrom<pb::ObserveVolumesRequest> for d::VolumeObservation {
    type Error = ValidationError;
    fn try_from(r: pb::ObserveVolumesRequest) -> Result<Self> {
        Ok(Self {
            run: d::RunId(non_empty(r.run_id, "run_id")?),
            observed: d::RegionVolumes::try_from(required(r.observed, "observed")?)
                .map_err(|e| e.within("observed"))?,
        })
    }
}

impl From<d::VolumeObservation> for pb::ObserveVolumesRequest {
    fn from(o: d::VolumeObservation) -> Self {
        Self {
            run_id: o.run.0,
            observed: Some(o.observed.into()),
        }
    }
}

// ---------------------------------------------------------------- policy

impl TryFrom<pb::RebalanceRequest> for d::RebalanceQuery {
    type Error = ValidationError;
    fn try_from(r: pb::RebalanceRequest) -> Result<Self> {
        let vehicles = each(
            r.vehicles,
            "vehicles",
            |v| v.vehicle_id.clone(),
            |v| {
                Ok(d::IdleVehicle {
                    vehicle: d::VehicleId(non_empty(v.vehicle_id, "vehicle_id")?),
                    position: position(v.position, "position")?,
                    idle_time_s: non_negative(v.idle_time_s, "idle_time_s")?,
                    onboard_count: v.onboard_count,
                })
            },
        )?;
        unique(
            vehicles
                .iter()
                .enumerate()
                .map(|(i, v)| (v.vehicle.as_str(), format!("vehicles[{i}].vehicle_id"))),
        )?;
        let open_requests = requests(r.open_requests, "open_requests")?;
        unique(
            open_requests
                .iter()
                .enumerate()
                .map(|(i, q)| (q.id.as_str(), format!("open_requests[{i}].id"))),
        )?;
        let observations = each(
            r.observations,
            "observations",
            |o| o.vehicle_id.clone(),
            |o| {
                if let Some(i) = o.features.iter().position(|x| !x.is_finite()) {
                    return Err(ValidationError::new(
                        format!("features[{i}]"),
                        "must be finite",
                    ));
                }
                Ok(d::Observation {
                    vehicle: d::VehicleId(non_empty(o.vehicle_id, "vehicle_id")?),
                    features: o.features,
                })
            },
        )?;
        if !observations.is_empty() {
            if observations.len() != vehicles.len() {
                return Err(ValidationError::new(
                    "observations",
                    format!(
                        "has {} entries for {} vehicles",
                        observations.len(),
                        vehicles.len()
                    ),
                ));
            }
            if let Some(i) = observations
                .iter()
                .zip(&vehicles)
                .position(|(o, v)| o.vehicle != v.vehicle)
            {
                return Err(ValidationError::new(
                    format!("observations[{i}].vehicle_id"),
                    "does not match vehicles[i]",
                )
                .with_subject(observations[i].vehicle.0.clone()));
            }
        }
        Ok(Self {
            run: d::RunId(non_empty(r.run_id, "run_id")?),
            now_s: non_negative(r.now_s, "now_s")?,
            policy: r.policy.map(|p| non_empty(p, "policy")).transpose()?,
            vehicles,
            open_requests,
            observations,
            forecast: r
                .forecast
                .map(d::RegionVolumes::try_from)
                .transpose()
                .map_err(|e| e.within("forecast"))?,
            explain: r.explain,
            seed: r.seed,
            recent_volumes: each(
                r.recent_volumes,
                "recent_volumes",
                |_| String::new(),
                d::RegionVolumes::try_from,
            )?,
            observation_params: r
                .observation_params
                .map(d::ObservationParams::try_from)
                .transpose()
                .map_err(|e| e.within("observation_params"))?,
        })
    }
}

impl TryFrom<pb::ObservationParams> for d::ObservationParams {
    type Error = ValidationError;
    fn try_from(p: pb::ObservationParams) -> Result<Self> {
        let k = p.nearest_requests as usize;
        if !(1..=d::ObservationParams::MAX_NEAREST_REQUESTS).contains(&k) {
            return Err(ValidationError::new(
                "nearest_requests",
                format!(
                    "must be 1..={}, got {k}",
                    d::ObservationParams::MAX_NEAREST_REQUESTS
                ),
            ));
        }
        Ok(Self {
            idle_threshold_s: limit_s(p.idle_threshold_s, "idle_threshold_s", true)?,
            max_wait_s: limit_s(p.max_wait_s, "max_wait_s", true)?,
            nearest_requests: k,
        })
    }
}

impl From<d::ObservationParams> for pb::ObservationParams {
    fn from(p: d::ObservationParams) -> Self {
        Self {
            idle_threshold_s: p.idle_threshold_s,
            max_wait_s: p.max_wait_s,
            nearest_requests: p.nearest_requests as u32,
        }
    }
}

impl From<d::RebalanceQuery> for pb::RebalanceRequest {
    fn from(q: d::RebalanceQuery) -> Self {
        Self {
            run_id: q.run.0,
            now_s: q.now_s,
            policy: q.policy,
            vehicles: q
                .vehicles
                .into_iter()
                .map(|v| pb::IdleVehicle {
                    vehicle_id: v.vehicle.0,
                    position: Some(v.position.into()),
                    idle_time_s: v.idle_time_s,
                    onboard_count: v.onboard_count,
                })
                .collect(),
            open_requests: q.open_requests.into_iter().map(Into::into).collect(),
            observations: q
                .observations
                .into_iter()
                .map(|o| pb::Observation {
                    vehicle_id: o.vehicle.0,
                    features: o.features,
                })
                .collect(),
            forecast: q.forecast.map(Into::into),
            explain: q.explain,
            seed: q.seed,
            recent_volumes: q.recent_volumes.into_iter().map(Into::into).collect(),
            observation_params: q.observation_params.map(Into::into),
        }
    }
}

impl From<d::RebalancePlan> for pb::RebalanceResponse {
    fn from(p: d::RebalancePlan) -> Self {
        Self {
            decisions: p
                .decisions
                .into_iter()
                .map(|d| pb::RebalanceDecision {
                    vehicle_id: d.vehicle.0,
                    target_region: d.target_region,
                    target_edge_id: d.target_edge.0,
                    q_values: d.q_values,
                    attention_weight: d.attention_weight,
                    target_point: None,
                })
                .collect(),
            policy: p.policy,
            model_version: p.model_version,
        }
    }
}

impl TryFrom<pb::RebalanceResponse> for d::RebalancePlan {
    type Error = ValidationError;
    fn try_from(r: pb::RebalanceResponse) -> Result<Self> {
        Ok(Self {
            decisions: each(
                r.decisions,
                "decisions",
                |d| d.vehicle_id.clone(),
                |x| {
                    Ok(d::RebalanceDecision {
                        vehicle: d::VehicleId(non_empty(x.vehicle_id, "vehicle_id")?),
                        target_region: x.target_region,
                        target_edge: d::EdgeId(non_empty(x.target_edge_id, "target_edge_id")?),
                        q_values: x.q_values,
                        // The mixer's weights are strictly positive, so 0 means "not reported".
                        attention_weight: x.attention_weight,
                    })
                },
            )?,
            policy: r.policy,
            model_version: r.model_version,
        })
    }
}

// ---------------------------------------------------------------- events

impl From<d::FleetDuty> for pb::VehicleDuty {
    fn from(duty: d::FleetDuty) -> Self {
        match duty {
            d::FleetDuty::Idle => Self::Idle,
            d::FleetDuty::Rebalancing => Self::Rebalancing,
            d::FleetDuty::ToPickup => Self::ToPickup,
            d::FleetDuty::Occupied => Self::Occupied,
        }
    }
}

impl From<d::Event> for pb::Event {
    fn from(e: d::Event) -> Self {
        use pb::event::Payload as P;
        let payload = match e.payload {
            d::EventPayload::VehicleState {
                vehicle,
                position,
                speed_mps,
                onboard_count,
                idle_time_s,
                co2_g,
                distance_m,
                duty,
                planned_stops,
            } => P::VehicleState(pb::VehicleState {
                vehicle_id: vehicle.0,
                position: Some(position.into()),
                speed_mps,
                onboard_count,
                idle_time_s,
                co2_g,
                distance_m,
                duty: pb::VehicleDuty::from(duty) as i32,
                planned_stops: planned_stops.into_iter().map(Into::into).collect(),
            }),
            d::EventPayload::RunStarted(h) => P::RunStarted(pb::RunStarted {
                network_file: h.network_file,
                policy: h.policy,
                fleet_size: h.fleet_size,
                seed: h.seed,
                idle_mode: h.idle_mode,
                begin_s: h.begin_s,
                end_s: h.end_s,
                max_wait_s: h.max_wait_s,
                region_centroid_x: h.region_centroids.iter().map(|c| c.0).collect(),
                region_centroid_y: h.region_centroids.iter().map(|c| c.1).collect(),
            }),
            d::EventPayload::StepCompleted(r) => P::StepCompleted(pb::StepCompleted {
                step: r.step,
                time_s: r.time_s,
                requests_received: r.requests_received,
                requests_served: r.requests_served,
                requests_rejected: r.requests_rejected,
                open_requests: r.open_requests,
                idle_vehicles: r.idle_vehicles,
                rebalanced: r.rebalanced,
                fleet_co2_kg: r.fleet_co2_kg,
                reward: r.reward,
                dispatch_ms: r.dispatch_ms,
                distinct_edges: r.distinct_edges,
                max_vehicles_per_edge: r.max_vehicles_per_edge,
                rebalancing_moves: r.rebalancing_moves,
                occupied_co2_kg: r.occupied_co2_kg,
                to_pickup_co2_kg: r.to_pickup_co2_kg,
                rebalancing_co2_kg: r.rebalancing_co2_kg,
                idle_co2_kg: r.idle_co2_kg,
                fleet_distance_km: r.fleet_distance_km,
                idle_km: r.idle_km,
                mean_wait_s: r.mean_wait_s,
                mean_delay_s: r.mean_delay_s,
                forecast: r.forecast,
                system_co2_per_request_kg: r.system_co2_per_request_kg,
                co2_per_passenger_km_kg: r.co2_per_passenger_km_kg,
            }),
            d::EventPayload::RequestCreated(r) => P::RequestCreated(pb::RequestCreated {
                request: Some(r.into()),
            }),
            d::EventPayload::RequestAssigned {
                request,
                vehicle,
                planned_pickup_s,
            } => P::RequestAssigned(pb::RequestAssigned {
                request_id: request.0,
                vehicle_id: vehicle.0,
                planned_pickup_s,
            }),
            d::EventPayload::RequestPickedUp {
                request,
                vehicle,
                wait_s,
            } => P::RequestPickedUp(pb::RequestPickedUp {
                request_id: request.0,
                vehicle_id: vehicle.0,
                wait_s,
            }),
            d::EventPayload::RequestDroppedOff {
                request,
                vehicle,
                ride_time_s,
                direct_time_s,
            } => P::RequestDroppedOff(pb::RequestDroppedOff {
                request_id: request.0,
                vehicle_id: vehicle.0,
                ride_time_s,
                direct_time_s,
            }),
            d::EventPayload::RequestRejected { request, reason } => {
                P::RequestRejected(pb::RequestRejected {
                    request_id: request.0,
                    reason: match reason {
                        d::RejectionReason::WaitExceeded => pb::RejectionReason::WaitExceeded,
                        d::RejectionReason::Infeasible => pb::RejectionReason::Infeasible,
                    } as i32,
                })
            }
            d::EventPayload::RegionVolumes(v) => P::RegionVolumes(v.into()),
            d::EventPayload::RebalanceDecided {
                policy,
                model_version,
                decisions,
            } => P::RebalanceDecided(pb::RebalanceDecided {
                policy,
                model_version,
                decisions: decisions
                    .into_iter()
                    .map(|(v, region, edge)| pb::RebalanceDecisionRecord {
                        vehicle_id: v.0,
                        target_region: region,
                        target_edge_id: edge.0,
                    })
                    .collect(),
            }),
        };
        Self {
            run_id: e.run.0,
            sequence: e.sequence,
            sim_time_s: e.sim_time_s,
            payload: Some(payload),
        }
    }
}

impl TryFrom<pb::Event> for d::Event {
    type Error = ValidationError;
    fn try_from(e: pb::Event) -> Result<Self> {
        use pb::event::Payload as P;
        let id = |s: String, field: &str| non_empty(s, field);
        let payload = match required(e.payload, "payload")? {
            P::VehicleState(v) => d::EventPayload::VehicleState {
                vehicle: d::VehicleId(id(v.vehicle_id, "vehicle_state.vehicle_id")?),
                position: position(v.position, "vehicle_state.position")?,
                speed_mps: non_negative(v.speed_mps, "vehicle_state.speed_mps")?,
                onboard_count: v.onboard_count,
                idle_time_s: non_negative(v.idle_time_s, "vehicle_state.idle_time_s")?,
                co2_g: non_negative(v.co2_g, "vehicle_state.co2_g")?,
                distance_m: non_negative(v.distance_m, "vehicle_state.distance_m")?,
                duty: match enum_value::<pb::VehicleDuty>(v.duty, "vehicle_state.duty")? {
                    pb::VehicleDuty::Unspecified | pb::VehicleDuty::Idle => d::FleetDuty::Idle,
                    pb::VehicleDuty::Rebalancing => d::FleetDuty::Rebalancing,
                    pb::VehicleDuty::ToPickup => d::FleetDuty::ToPickup,
                    pb::VehicleDuty::Occupied => d::FleetDuty::Occupied,
                },
                planned_stops: v
                    .planned_stops
                    .into_iter()
                    .enumerate()
                    .map(|(i, p)| position(Some(p), &format!("vehicle_state.planned_stops[{i}]")))
                    .collect::<Result<_>>()?,
            },
            P::RunStarted(h) => {
                if h.region_centroid_x.len() != h.region_centroid_y.len() {
                    return Err(ValidationError::new(
                        "run_started.region_centroid_y",
                        format!(
                            "must have one value per region_centroid_x ({}), got {}",
                            h.region_centroid_x.len(),
                            h.region_centroid_y.len()
                        ),
                    ));
                }
                let mut region_centroids = Vec::with_capacity(h.region_centroid_x.len());
                for (i, (x, y)) in h.region_centroid_x.iter().zip(&h.region_centroid_y).enumerate() {
                    region_centroids.push((
                        finite(*x, &format!("run_started.region_centroid_x[{i}]"))?,
                        finite(*y, &format!("run_started.region_centroid_y[{i}]"))?,
                    ));
                }
                d::EventPayload::RunStarted(d::RunStarted {
                    network_file: h.network_file,
                    policy: h.policy,
                    fleet_size: h.fleet_size,
                    seed: h.seed,
                    idle_mode: h.idle_mode,
                    begin_s: non_negative(h.begin_s, "run_started.begin_s")?,
                    end_s: non_negative(h.end_s, "run_started.end_s")?,
                    max_wait_s: non_negative(h.max_wait_s, "run_started.max_wait_s")?,
                    region_centroids,
                })
            }
            P::StepCompleted(r) => {
                let kg = |v: f64, f: &str| non_negative(v, &format!("step_completed.{f}"));
                d::EventPayload::StepCompleted(d::StepRecord {
                    step: r.step,
                    time_s: kg(r.time_s, "time_s")?,
                    requests_received: r.requests_received,
                    requests_served: r.requests_served,
                    requests_rejected: r.requests_rejected,
                    open_requests: r.open_requests,
                    idle_vehicles: r.idle_vehicles,
                    rebalanced: r.rebalanced,
                    fleet_co2_kg: kg(r.fleet_co2_kg, "fleet_co2_kg")?,
                    reward: finite(r.reward, "step_completed.reward")?,
                    dispatch_ms: kg(r.dispatch_ms, "dispatch_ms")?,
                    distinct_edges: r.distinct_edges,
                    max_vehicles_per_edge: r.max_vehicles_per_edge,
                    rebalancing_moves: r.rebalancing_moves,
                    occupied_co2_kg: kg(r.occupied_co2_kg, "occupied_co2_kg")?,
                    to_pickup_co2_kg: kg(r.to_pickup_co2_kg, "to_pickup_co2_kg")?,
                    rebalancing_co2_kg: kg(r.rebalancing_co2_kg, "rebalancing_co2_kg")?,
                    idle_co2_kg: kg(r.idle_co2_kg, "idle_co2_kg")?,
                    fleet_distance_km: kg(r.fleet_distance_km, "fleet_distance_km")?,
                    idle_km: kg(r.idle_km, "idle_km")?,
                    mean_wait_s: r.mean_wait_s.map(|v| kg(v, "mean_wait_s")).transpose()?,
                    // A delay may be negative: a ride faster than SUMO's estimate.
                    mean_delay_s: r
                        .mean_delay_s
                        .map(|v| finite(v, "step_completed.mean_delay_s"))
                        .transpose()?,
                    forecast: r
                        .forecast
                        .into_iter()
                        .enumerate()
                        .map(|(i, v)| kg(v, &format!("forecast[{i}]")))
                        .collect::<Result<_>>()?,
                    system_co2_per_request_kg: r
                        .system_co2_per_request_kg
                        .map(|v| kg(v, "system_co2_per_request_kg"))
                        .transpose()?,
                    co2_per_passenger_km_kg: r
                        .co2_per_passenger_km_kg
                        .map(|v| kg(v, "co2_per_passenger_km_kg"))
                        .transpose()?,
                })
            }
            P::RequestCreated(r) => d::EventPayload::RequestCreated(
                d::Request::try_from(required(r.request, "request_created.request")?)
                    .map_err(|e| e.within("request_created.request"))?,
            ),
            P::RequestAssigned(a) => d::EventPayload::RequestAssigned {
                request: d::RequestId(id(a.request_id, "request_assigned.request_id")?),
                vehicle: d::VehicleId(id(a.vehicle_id, "request_assigned.vehicle_id")?),
                planned_pickup_s: non_negative(
                    a.planned_pickup_s,
                    "request_assigned.planned_pickup_s",
                )?,
            },
            P::RequestPickedUp(p) => d::EventPayload::RequestPickedUp {
                request: d::RequestId(id(p.request_id, "request_picked_up.request_id")?),
                vehicle: d::VehicleId(id(p.vehicle_id, "request_picked_up.vehicle_id")?),
                wait_s: non_negative(p.wait_s, "request_picked_up.wait_s")?,
            },
            P::RequestDroppedOff(p) => d::EventPayload::RequestDroppedOff {
                request: d::RequestId(id(p.request_id, "request_dropped_off.request_id")?),
                vehicle: d::VehicleId(id(p.vehicle_id, "request_dropped_off.vehicle_id")?),
                ride_time_s: non_negative(p.ride_time_s, "request_dropped_off.ride_time_s")?,
                direct_time_s: non_negative(p.direct_time_s, "request_dropped_off.direct_time_s")?,
            },
            P::RequestRejected(r) => d::EventPayload::RequestRejected {
                request: d::RequestId(id(r.request_id, "request_rejected.request_id")?),
                reason: match enum_value::<pb::RejectionReason>(
                    r.reason,
                    "request_rejected.reason",
                )? {
                    pb::RejectionReason::WaitExceeded => d::RejectionReason::WaitExceeded,
                    pb::RejectionReason::Infeasible => d::RejectionReason::Infeasible,
                    pb::RejectionReason::Unspecified => {
                        return Err(ValidationError::new(
                            "request_rejected.reason",
                            "must be set",
                        ));
                    }
                },
            },
            P::RegionVolumes(v) => d::EventPayload::RegionVolumes(
                d::RegionVolumes::try_from(v).map_err(|e| e.within("region_volumes"))?,
            ),
            P::RebalanceDecided(r) => d::EventPayload::RebalanceDecided {
                policy: r.policy,
                model_version: r.model_version,
                decisions: each(
                    r.decisions,
                    "rebalance_decided.decisions",
                    |d| d.vehicle_id.clone(),
                    |x| {
                        Ok((
                            d::VehicleId(id(x.vehicle_id, "vehicle_id")?),
                            x.target_region,
                            d::EdgeId(id(x.target_edge_id, "target_edge_id")?),
                        ))
                    },
                )?,
            },
        };
        Ok(Self {
            run: d::RunId(non_empty(e.run_id, "run_id")?),
            sequence: e.sequence,
            sim_time_s: non_negative(e.sim_time_s, "sim_time_s")?,
            payload,
        })
    }
}
