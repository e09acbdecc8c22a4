//! The event stream (`events.proto`): vehicle duties and simulation events.
use super::*;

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
                for (i, (x, y)) in h
                    .region_centroid_x
                    .iter()
                    .zip(&h.region_centroid_y)
                    .enumerate()
                {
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
