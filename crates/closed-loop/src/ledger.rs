//! The passenger ledger: requests arriving, rejected, assigned, picked up and delivered.
use crate::metrics::ServedTrip;
use star_domain as d;
use star_roadnet::{EdgeIdx, TravelTimeOracle};
use star_traci::TraciError;
use star_traci::{Reservation, TraciClient};
use std::collections::HashSet;

use super::*;

impl Episode<'_> {
    /// SUMO's own route estimate from `from` to `to` under the current traffic
    /// (`simulation.findRoute`, aggregated travel times), less the free-flow time of the
    /// parts of the first and last edges before the pickup and after the drop-off (SUMO
    /// routes whole edges). `None` when SUMO finds no route or refuses the query.
    pub(super) fn sumo_direct_time(
        &self,
        traci: &mut TraciClient,
        from: (EdgeIdx, f64),
        to: (EdgeIdx, f64),
    ) -> Option<f64> {
        let net = &self.inputs.net;
        let (first, last) = (net.edge(from.0), net.edge(to.0));
        let whole = match traci.find_route_time(
            &first.id,
            &last.id,
            star_scenarios::demand::TAXI_VTYPE,
        ) {
            Ok(t) => t?,
            Err(e) => {
                tracing::debug!(error = %e, from = %first.id, to = %last.id, "findRoute failed");
                return None;
            }
        };
        let before_pickup = from.1 / first.speed_mps.max(0.1);
        let after_dropoff = (last.length_m - to.1).max(0.0) / last.speed_mps.max(0.1);
        Some((whole - before_pickup - after_dropoff).max(0.0))
    }

    pub(super) fn reject(
        &mut self,
        traci: &mut TraciClient,
        now_s: f64,
        person: &str,
        reason: d::RejectionReason,
    ) -> Result<(), LoopError> {
        self.finish(person);
        self.ledger.rejected += 1;
        self.ledger.open_version += 1;
        match traci.remove_person(person) {
            Ok(()) => {}
            // Already gone (e.g. SUMO removed it itself): nothing left to remove.
            Err(TraciError::Sumo { message, .. }) => {
                tracing::debug!(person, %message, "person already removed")
            }
            Err(e) => return Err(e.into()),
        }
        self.emit(
            now_s,
            d::EventPayload::RequestRejected {
                request: d::RequestId(person.to_owned()),
                reason,
            },
        );
        Ok(())
    }

    /// Follows the reservations second by second: new requests, pickups and drop-offs.
    pub(super) fn track(
        &mut self,
        traci: &mut TraciClient,
        now_s: f64,
        reservations: Vec<Reservation>,
    ) -> Result<(), LoopError> {
        let limits = self.cfg.params.limits;
        let mut present = HashSet::with_capacity(reservations.len());
        for r in reservations {
            let Some(person) = r.persons.first().cloned() else {
                continue;
            };
            present.insert(person.clone());
            if !self.ledger.passengers.contains_key(&person) {
                self.ledger.received += 1;
                let pickup = self.position(&r.from_edge, r.depart_pos_m);
                let dropoff = self.position(&r.to_edge, r.arrival_pos_m.max(0.0));
                let passengers = r.persons.len() as u32;
                let request = d::Request {
                    id: d::RequestId(person.clone()),
                    request_time_s: r.depart_s.min(now_s),
                    pickup: pickup.as_ref().map_or_else(
                        || d::Position::new(r.from_edge.clone(), 0.0),
                        |p| p.0.clone(),
                    ),
                    dropoff: dropoff
                        .as_ref()
                        .map_or_else(|| d::Position::new(r.to_edge.clone(), 0.0), |p| p.0.clone()),
                    passengers,
                };
                let direct_s = match (&pickup, &dropoff) {
                    (Some((pp, pe)), Some((dp, de))) => self.inputs.net.travel_time(
                        &self.network.free_flow,
                        (*pe, pp.offset_m),
                        (*de, dp.offset_m),
                    ),
                    _ => None,
                };
                let direct_m = match (&pickup, &dropoff) {
                    (Some((pp, pe)), Some((dp, de))) => self.inputs.net.route_length_m(
                        self.network.free_flow.weights(),
                        (*pe, pp.offset_m),
                        (*de, dp.offset_m),
                    ),
                    _ => None,
                };
                let sumo_direct_s = match (&pickup, &dropoff, direct_s) {
                    (Some((pp, pe)), Some((dp, de)), Some(_)) => {
                        self.sumo_direct_time(traci, (*pe, pp.offset_m), (*de, dp.offset_m))
                    }
                    _ => None,
                };
                self.ledger
                    .by_reservation
                    .insert(r.id.clone(), person.clone());
                self.ledger.unfinished.insert(person.clone());
                self.ledger.passengers.insert(
                    person.clone(),
                    Passenger {
                        request: request.clone(),
                        reservation: r.id.clone(),
                        direct_s: sumo_direct_s.or(direct_s).unwrap_or(0.0),
                        direct_free_flow_s: direct_s.unwrap_or(0.0),
                        direct_m: direct_m.unwrap_or(0.0),
                        vehicle: None,
                        planned_wait_s: None,
                        assigned_at_s: None,
                        planned_pickup_s: None,
                        pickup_s: None,
                        finished: false,
                        pooled: false,
                    },
                );
                self.ledger.open_version += 1;
                self.emit(now_s, d::EventPayload::RequestCreated(request));
                if direct_s.is_none() || passengers > limits.capacity {
                    // Off the routable network, unreachable, or larger than a vehicle.
                    self.reject(traci, now_s, &person, d::RejectionReason::Infeasible)?;
                    continue;
                }
            }
            let p = &self.ledger.passengers[&person];
            if p.finished && p.pickup_s.is_none() {
                self.ledger.rejected_still_in_sumo.insert(person);
                continue;
            }
            if r.state & 8 != 0 && p.pickup_s.is_none() && !p.finished {
                self.picked_up(now_s, &person);
            }
        }
        // Reservations SUMO no longer lists have been delivered.
        let gone: Vec<String> = self
            .ledger
            .unfinished
            .iter()
            .filter(|id| !present.contains(*id))
            .cloned()
            .collect();
        for person in gone {
            if self.ledger.passengers[&person].pickup_s.is_none() {
                // Picked up and delivered within one second is impossible: the person left
                // SUMO some other way. Counted as rejected so nothing is lost silently.
                tracing::warn!(person, "reservation vanished before pickup");
                self.finish(&person);
                self.ledger.rejected += 1;
                self.emit(
                    now_s,
                    d::EventPayload::RequestRejected {
                        request: d::RequestId(person),
                        reason: d::RejectionReason::Infeasible,
                    },
                );
                continue;
            }
            self.dropped_off(now_s, &person);
        }
        Ok(())
    }

    pub(super) fn picked_up(&mut self, now_s: f64, person: &str) {
        self.ledger.served_count += 1;
        let p = self
            .ledger
            .passengers
            .get_mut(person)
            .expect("known passenger");
        p.pickup_s = Some(now_s);
        tracing::debug!(person, now_s, "picked up");
        let wait_s = now_s - p.request.request_time_s;
        if let (Some(assigned), Some(planned)) = (p.assigned_at_s, p.planned_pickup_s) {
            let (planned, actual) = (planned - assigned, now_s - assigned);
            if actual >= 30.0 && planned >= 30.0 {
                self.recorder
                    .mechanics
                    .planned_over_actual_pickup
                    .push(planned / actual);
            }
        }
        let Some(v) = p.vehicle else {
            tracing::warn!(person, "picked up by a vehicle the bridge did not assign");
            return;
        };
        let taxi = &mut self.fleet.taxis[v];
        taxi.pickups_this_step += 1;
        taxi.stops
            .retain(|s| !(s.request.as_str() == person && s.kind == d::StopKind::Pickup));
        let riding_along: Vec<String> = taxi
            .on_board()
            .filter(|r| r.as_str() != person)
            .map(|r| r.0.clone())
            .collect();
        let vehicle = taxi.id.clone();
        if !riding_along.is_empty() {
            for other in riding_along.iter().map(String::as_str).chain([person]) {
                if let Some(p) = self.ledger.passengers.get_mut(other) {
                    p.pooled = true;
                }
            }
        }
        self.emit(
            now_s,
            d::EventPayload::RequestPickedUp {
                request: d::RequestId(person.to_owned()),
                vehicle,
                wait_s,
            },
        );
    }

    pub(super) fn dropped_off(&mut self, now_s: f64, person: &str) {
        self.finish(person);
        let p = &self.ledger.passengers[person];
        let pickup_s = p.pickup_s.expect("picked up");
        tracing::debug!(person, now_s, "dropped off");
        let trip = ServedTrip {
            wait_s: pickup_s - p.request.request_time_s,
            planned_wait_s: p.planned_wait_s,
            ride_s: Some(now_s - pickup_s),
            direct_s: p.direct_s,
            direct_free_flow_s: p.direct_free_flow_s,
            direct_m: Some(p.direct_m),
        };
        self.ledger.served.push((person.to_owned(), trip));
        let Some(v) = p.vehicle else { return };
        let taxi = &mut self.fleet.taxis[v];
        taxi.stops.retain(|s| s.request.as_str() != person);
        if taxi.stops.is_empty() {
            taxi.idle_since_s = Some(now_s);
        }
        let vehicle = taxi.id.clone();
        self.emit(
            now_s,
            d::EventPayload::RequestDroppedOff {
                request: d::RequestId(person.to_owned()),
                vehicle,
                ride_time_s: trip.ride_s.unwrap_or(0.0),
                direct_time_s: trip.direct_s,
            },
        );
    }
}
