//! Applying decisions in SUMO: changed plans to `dispatchTaxi`, rebalancing targets to
//! `changeTarget` and a parking stop.
use star_domain as d;
use star_traci::TraciClient;
use star_traci::TraciError;
use std::collections::HashMap;

use super::LoopError;
use super::episode::*;
use crate::metrics::FleetDuty;
/// Sends every vehicle whose plan changed its new stop list.
pub(super) fn apply_plans(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    now_s: f64,
    vehicles: &[(usize, d::Vehicle)],
    outcome: d::DispatchOutcome,
) -> Result<(), LoopError> {
    let by_id: HashMap<&str, usize> = vehicles
        .iter()
        .map(|(v, veh)| (veh.id.as_str(), *v))
        .collect();
    for plan in outcome.plans {
        let Some(&v) = by_id.get(plan.vehicle.as_str()) else {
            return Err(LoopError::UnknownVehicle(plan.vehicle.0));
        };
        if Episode::same_plan(&ep.fleet.taxis[v].stops, &plan.stops) || plan.stops.is_empty() {
            continue;
        }
        let sequence = ep.reservation_sequence(&plan.stops);
        tracing::debug!(
            vehicle = %plan.vehicle,
            now_s,
            stops = ?plan.stops.iter().map(|s| (s.request.as_str(), s.kind, s.planned_arrival_s.map(|t| t.round()))).collect::<Vec<_>>(),
            "applying plan"
        );
        let refs: Vec<&str> = sequence.iter().map(String::as_str).collect();
        match traci.dispatch_taxi(ep.fleet.taxis[v].id.as_str(), &refs) {
            Ok(()) => {}
            Err(TraciError::Sumo { message, .. }) => {
                // SUMO refuses a plan it cannot follow any more (e.g. a stop it is already
                // past); the vehicle keeps its old plan and the new requests stay open.
                tracing::warn!(vehicle = %plan.vehicle, %message, "SUMO refused the plan");
                continue;
            }
            Err(e) => return Err(e.into()),
        }
        for stop in &plan.stops {
            let Some(p) = ep.ledger.passengers.get_mut(stop.request.as_str()) else {
                continue;
            };
            if p.vehicle.is_none() && stop.kind == d::StopKind::Pickup {
                p.vehicle = Some(v);
                let planned_pickup_s = stop.planned_arrival_s.unwrap_or(now_s);
                p.planned_wait_s = Some(planned_pickup_s - p.request.request_time_s);
                p.assigned_at_s = Some(now_s);
                p.planned_pickup_s = Some(planned_pickup_s);
                ep.ledger.open_version += 1;
                let (request, vehicle) = (p.request.id.clone(), plan.vehicle.clone());
                ep.emit(
                    now_s,
                    d::EventPayload::RequestAssigned {
                        request,
                        vehicle,
                        planned_pickup_s,
                    },
                );
            }
        }
        if let Some(parking) = ep.fleet.parking.as_mut() {
            parking.release(v);
        }
        let taxi = &mut ep.fleet.taxis[v];
        taxi.stops = plan.stops;
        taxi.idle_since_s = None;
        taxi.rebalancing_to = None;
        taxi.rebalanced_at_s = None;
        taxi.decided_at_version = None;
    }
    Ok(())
}

/// Rebalancing: route to `edge` and park there until dispatched (`dispatchTaxi` replaces the
/// stop); under `cruise` stop there a second and cruise on; under `parking` go to the free
/// place nearest `edge` instead (to `edge` itself when none is free within reach: the
/// vehicle looks again where it stops).
pub(super) fn send_to(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    v: usize,
    edge: &str,
) -> Result<(), LoopError> {
    let stop_s = ep.cfg.idle.target_stop_s();
    let net = std::sync::Arc::clone(&ep.inputs.net);
    let mut target = edge.to_owned();
    if let (Some(parking), Ok(idx)) = (ep.fleet.parking.as_mut(), net.edge_idx(edge)) {
        if let Some(place) = parking.hold_nearest(&net, v, idx) {
            target.clone_from(&net.edge(place).id);
        }
    }
    if drive_to(ep, traci, v, &target, stop_s)? {
        ep.fleet.taxis[v].rebalancing_to = Some(target);
        ep.recorder.mechanics.rebalancing_moves += 1;
    } else if let Some(parking) = ep.fleet.parking.as_mut() {
        parking.release(v);
    }
    Ok(())
}

/// `--idle cruise` and `--idle parking`: sends every idle vehicle that stands where it may
/// not stay on: under `cruise` to its next leg; under `parking`, unless it stands at the
/// place it holds a space at, to the nearest place with a free space, or (none free within
/// reach) one cruising leg on.
pub(super) fn move_idle(ep: &mut Episode<'_>, traci: &mut TraciClient) -> Result<(), LoopError> {
    let Some(mut cruising) = ep.fleet.cruising.take() else {
        return Ok(());
    };
    let result = move_idle_with(ep, traci, &mut cruising);
    ep.fleet.cruising = Some(cruising);
    result
}

fn move_idle_with(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    cruising: &mut super::cruising::Cruising,
) -> Result<(), LoopError> {
    let net = std::sync::Arc::clone(&ep.inputs.net);
    for v in 0..ep.fleet.taxis.len() {
        let taxi = &ep.fleet.taxis[v];
        if !taxi.subscribed {
            if let Some(parking) = ep.fleet.parking.as_mut() {
                parking.release(v); // left the simulation
            }
            continue;
        }
        if !taxi.is_parked() {
            continue;
        }
        // Sent to a target while driving to a leg's stop (or a place), a vehicle stops
        // there and SUMO's idle algorithm parks it for good: send it on to its target.
        if let Some(target) = taxi.rebalancing_to.clone().filter(|t| *t != taxi.road) {
            drive_to(ep, traci, v, &target, ep.cfg.idle.target_stop_s())?;
            continue;
        }
        if taxi.duty() != FleetDuty::Idle {
            continue;
        }
        let Ok(from) = net.edge_idx(&taxi.road) else {
            continue; // on a junction: next second
        };
        if let Some(parking) = ep.fleet.parking.as_mut() {
            if parking.held_edge(v) == Some(from) {
                continue; // at its place
            }
            if let Some(place) = parking.hold_nearest(&net, v, from) {
                if place == from {
                    continue; // a free space where it stands: it holds it now
                }
                let to = net.edge(place).id.clone();
                if !drive_to(ep, traci, v, &to, ep.cfg.idle.target_stop_s())? {
                    if let Some(parking) = ep.fleet.parking.as_mut() {
                        parking.release(v);
                    }
                }
                continue;
            }
        }
        if let Some(to) = cruising.next_leg(&ep.inputs.regions, from) {
            let to = net.edge(to).id.clone();
            // A leg ends with a second's stop, where the vehicle looks again.
            drive_to(ep, traci, v, &to, 1.0)?;
        }
    }
    Ok(())
}

/// Routes vehicle `v` to `edge` with a parking stop of `stop_s` there. The stop is set before
/// the idling stop is resumed, so SUMO's idle algorithm does not park the vehicle again where
/// it stands. False when SUMO refused (logged) or the edge is not on the network.
fn drive_to(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    v: usize,
    edge: &str,
    stop_s: f64,
) -> Result<bool, LoopError> {
    let net = &ep.inputs.net;
    let Ok(idx) = net.edge_idx(edge) else {
        tracing::warn!(edge, "rebalancing target is not on the network");
        return Ok(false);
    };
    let e = net.edge(idx);
    let lane_ok = e
        .lanes
        .first()
        .is_some_and(|l| l.permissions.allows(net.routing_class()));
    let taxi_id = ep.fleet.taxis[v].id.clone();
    let result = (|| -> Result<(), TraciError> {
        traci.change_target(taxi_id.as_str(), edge)?;
        if lane_ok {
            traci.set_parking_stop(taxi_id.as_str(), edge, (e.length_m * 0.5).max(0.1), stop_s)?;
        }
        if ep.fleet.taxis[v].is_parked() {
            traci.resume(taxi_id.as_str())?;
        }
        Ok(())
    })();
    match result {
        Ok(()) => Ok(true),
        Err(TraciError::Sumo { message, .. }) => {
            tracing::warn!(vehicle = %taxi_id, edge, %message, "could not send the vehicle");
            Ok(false)
        }
        Err(e) => Err(e.into()),
    }
}
