//! Episode state: the taxis, the passengers and everything one run counts, built fresh for
//! each run, with the reads and bookkeeping each step needs.
use crate::metrics::{FleetDuty, MechanicsMeasurements, ServedTrip, StepRecord};
use star_domain as d;
use star_features::ObservationParams;
use star_features::observation::{ObservationFrame, OpenRequest};
use star_roadnet::{EdgeIdx, LazyTravelTimes, RoadNetwork};
use star_traci::{SubscriptionResult, TraciClient, ids};
use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};
use std::sync::Arc;

use super::reward::RewardWeights;
use super::*;
pub(super) const FLEET_VARIABLES: [u8; 6] = [
    ids::VAR_ROAD_ID,
    ids::VAR_LANEPOSITION,
    ids::VAR_SPEED,
    ids::VAR_CO2EMISSION,
    ids::VAR_DISTANCE,
    ids::VAR_STOPSTATE,
];
/// SUMO's step length the loop runs at, seconds.
pub(super) const SUMO_STEP_S: f64 = 1.0;
/// A standstill off a stop up to this long is a red light, not a stuck vehicle.
pub(super) const STANDSTILL_GRACE_S: f64 = 60.0;
/// A queue at a red light makes SUMO report an edge's travel time as length / (almost 0);
/// capped at this multiple of free flow so one stalled edge does not cut the graph.
pub(super) const MAX_SLOWDOWN: f64 = 10.0;

#[derive(Debug)]
pub(super) struct Passenger {
    pub(super) request: d::Request,
    pub(super) reservation: String,
    /// SUMO's own estimate of the direct trip at request time (the delay's reference);
    /// the free-flow time where SUMO found no route.
    pub(super) direct_s: f64,
    pub(super) direct_free_flow_s: f64,
    /// Length of the free-flow fastest path, metres (0 where there is none).
    pub(super) direct_m: f64,
    pub(super) vehicle: Option<usize>,
    /// Pickup − request time as planned when the request was assigned.
    pub(super) planned_wait_s: Option<f64>,
    /// When it was assigned, and the pickup time planned then.
    pub(super) assigned_at_s: Option<f64>,
    pub(super) planned_pickup_s: Option<f64>,
    pub(super) pickup_s: Option<f64>,
    pub(super) finished: bool,
    /// Another passenger was on board with it for part of its ride.
    pub(super) pooled: bool,
}

/// Everything one episode accumulates; nothing carries over between runs. Cut by concern:
/// the network as the loop reads it, the fleet, the passengers, and what the run records.
pub(super) struct Episode<'a> {
    pub(super) inputs: &'a SimulationInputs,
    pub(super) cfg: &'a LoopConfig,
    pub(super) run: d::RunId,
    pub(super) network: NetworkView,
    pub(super) fleet: Fleet,
    pub(super) ledger: PassengerLedger,
    pub(super) recorder: Recorder,
    /// The last forecast the forecaster gave: ĥ_t when it fails.
    pub(super) last_forecast: Option<d::RegionVolumes>,
    /// The model version the policy answered with last (logged when it changes: a trainer's
    /// new checkpoint, hot-reloaded by the policy service).
    pub(super) policy_model_version: String,
    /// The policy's reach mask, to log each agent's allowed regions with the transition.
    pub(super) reach_masker: Option<star_features::ReachMasker>,
}

/// The network as the loop reads and normalises it: the routable edges in the order of the
/// batched reads, free-flow times, region lengths and the observation frame.
pub(super) struct NetworkView {
    pub(super) free_flow: LazyTravelTimes,
    pub(super) edge_ids: Vec<String>,
    pub(super) edge_idx: Vec<EdgeIdx>,
    /// Position of each routable edge in `edge_ids`.
    pub(super) edge_slot: HashMap<String, usize>,
    /// Road length of each region, km (h_t is per km).
    pub(super) region_km: Vec<f64>,
    pub(super) frame: ObservationFrame,
}

/// The fleet: each taxi's state, and what its idle mode keeps (where it cruises next, who
/// holds a space at which legal place).
pub(super) struct Fleet {
    pub(super) taxis: Vec<Taxi>,
    pub(super) taxi_index: HashMap<String, usize>,
    /// Where idle vehicles cruise next (`--idle cruise`, and `parking` when no place is free).
    pub(super) cruising: Option<super::cruising::Cruising>,
    /// The fleet's legal places and who holds a space where (`--idle parking` only).
    pub(super) parking: Option<super::parking::Parking>,
}

/// The passengers: every request from arrival to delivery or rejection, and the counts the
/// service rate is made of (its lifecycle methods are in `ledger`).
pub(super) struct PassengerLedger {
    pub(super) passengers: BTreeMap<String, Passenger>,
    /// Ids of the passengers not yet delivered or rejected: what every per-second and
    /// per-step scan walks (sorted, so the dispatcher sees requests in a stable order).
    pub(super) unfinished: BTreeSet<String>,
    /// Passengers picked up so far (served).
    pub(super) served_count: u64,
    pub(super) by_reservation: HashMap<String, String>,
    pub(super) received: u64,
    pub(super) rejected: u64,
    pub(super) served: Vec<(String, ServedTrip)>,
    pub(super) rejected_still_in_sumo: HashSet<String>,
    /// Bumped whenever the set of open requests changes (arrival, assignment, loss).
    pub(super) open_version: u64,
}

/// What the run records and reports: steps, transitions and events (through the outbox),
/// attention, timing, the mechanics and the failure counters.
#[derive(Default)]
pub(super) struct Recorder {
    pub(super) volumes: Vec<d::RegionVolumes>,
    /// (s_{t-1}, a_{t-1}): the previous step's state and actions, logged with r_t and s_t.
    pub(super) previous: Option<(d::GlobalState, Vec<d::AgentAction>)>,
    pub(super) sequence: u64,
    pub(super) events: Vec<d::Event>,
    pub(super) steps: Vec<StepRecord>,
    pub(super) attention: Vec<AttentionRecord>,
    pub(super) timing: LoopTiming,
    pub(super) dispatch_failures: u64,
    /// Dispatch calls the clock stopped (`SolverStats::timed_out`).
    pub(super) dispatch_timed_out: u64,
    pub(super) rebalance_fallbacks: u64,
    pub(super) forecast_fallbacks: u64,
    /// Store and bus writes not yet delivered.
    pub(super) outbox: super::outbox::Outbox,
    pub(super) mechanics: MechanicsMeasurements,
}

pub(super) fn routable_edges(net: &RoadNetwork) -> Vec<EdgeIdx> {
    (0..net.edges().len() as u32)
        .map(EdgeIdx)
        .filter(|e| net.edge(*e).in_main_component)
        .collect()
}

impl<'a> Episode<'a> {
    pub(super) fn new(inputs: &'a SimulationInputs, cfg: &'a LoopConfig, run: d::RunId) -> Self {
        let edge_idx = routable_edges(&inputs.net);
        let edge_ids: Vec<String> = edge_idx
            .iter()
            .map(|e| inputs.net.edge(*e).id.clone())
            .collect();
        let edge_slot = edge_ids
            .iter()
            .enumerate()
            .map(|(i, id)| (id.clone(), i))
            .collect();
        let region_km = inputs
            .regions
            .iter()
            .map(|r| {
                let m: f64 = inputs
                    .regions
                    .members(r)
                    .iter()
                    .map(|e| inputs.net.edge(*e).length_m)
                    .sum();
                (m / 1000.0).max(1e-3)
            })
            .collect();
        let taxis: Vec<Taxi> = inputs
            .fleet
            .iter()
            .map(|id| Taxi::new(id, cfg.begin_s))
            .collect();
        let taxi_index = inputs
            .fleet
            .iter()
            .enumerate()
            .map(|(i, id)| (id.clone(), i))
            .collect();
        let reach_masker = cfg.reach_mask.map(|mask| {
            star_features::ReachMasker::new(
                Arc::clone(&inputs.net),
                Arc::clone(&inputs.regions),
                mask,
            )
        });
        Self {
            reach_masker,
            fleet: Fleet {
                taxis,
                taxi_index,
                cruising: matches!(cfg.idle, d::IdleMode::Cruise | d::IdleMode::Parking).then(
                    || super::cruising::Cruising::new(&inputs.net, &inputs.regions, cfg.seed),
                ),
                parking: inputs
                    .parking
                    .as_ref()
                    .filter(|_| cfg.idle == d::IdleMode::Parking)
                    .map(|places| {
                        super::parking::Parking::new(&inputs.net, places, inputs.fleet.len())
                    }),
            },
            network: NetworkView {
                free_flow: LazyTravelTimes::new(Arc::clone(&inputs.net), inputs.net.free_flow()),
                edge_ids,
                edge_idx,
                edge_slot,
                region_km,
                frame: ObservationFrame::new(Arc::clone(&inputs.net)),
            },
            ledger: PassengerLedger {
                passengers: BTreeMap::new(),
                unfinished: BTreeSet::new(),
                served_count: 0,
                by_reservation: HashMap::new(),
                received: 0,
                rejected: 0,
                served: Vec::new(),
                rejected_still_in_sumo: HashSet::new(),
                open_version: 0,
            },
            recorder: Recorder::default(),
            inputs,
            cfg,
            run,
            last_forecast: None,
            policy_model_version: String::new(),
        }
    }

    /// The passengers still waiting or riding.
    pub(super) fn active(&self) -> impl Iterator<Item = &Passenger> {
        self.ledger
            .unfinished
            .iter()
            .map(|id| &self.ledger.passengers[id])
    }

    pub(super) fn finish(&mut self, person: &str) {
        if let Some(p) = self.ledger.passengers.get_mut(person) {
            p.finished = true;
        }
        self.ledger.unfinished.remove(person);
    }

    pub(super) fn emit(&mut self, now_s: f64, payload: d::EventPayload) {
        self.recorder.sequence += 1;
        self.recorder.events.push(d::Event {
            run: self.run.clone(),
            sequence: self.recorder.sequence,
            sim_time_s: now_s,
            payload,
        });
    }

    /// A position on the network's routable part, or `None` when it is not on it.
    pub(super) fn position(&self, edge: &str, offset_m: f64) -> Option<(d::Position, EdgeIdx)> {
        let idx = self.inputs.net.edge_idx(edge).ok()?;
        let e = self.inputs.net.edge(idx);
        e.in_main_component
            .then(|| (d::Position::new(edge, offset_m.clamp(0.0, e.length_m)), idx))
    }

    /// Where a taxi is, as the dispatcher needs it: on a junction, the next edge of its route.
    pub(super) fn taxi_position(
        &self,
        traci: &mut TraciClient,
        v: usize,
    ) -> Result<Option<d::Position>, LoopError> {
        let taxi = &self.fleet.taxis[v];
        if !taxi.subscribed {
            return Ok(None);
        }
        if taxi.road.starts_with(':') {
            let (route, index) = traci.route(taxi.id.as_str())?;
            let next = route.get(index + 1).or(route.get(index));
            return Ok(next.and_then(|e| self.position(e, 0.0)).map(|p| p.0));
        }
        Ok(self.position(&taxi.road, taxi.lane_pos_m).map(|p| p.0))
    }

    /// h_t: background vehicles per km of road in each region. SUMO's per-edge counts
    /// include the fleet's moving vehicles (parked ones are off the road); they are taken
    /// out, so moving the fleet never makes its destination look congested.
    pub(super) fn region_volumes(&self, step: u64, now_s: f64, counts: &[f64]) -> d::RegionVolumes {
        let moving_fleet = self
            .fleet
            .taxis
            .iter()
            .filter(|t| t.subscribed && !t.is_parked())
            .filter_map(|t| self.network.edge_slot.get(&t.road).copied());
        let background = background_counts(counts, moving_fleet);
        let mut volumes = vec![0.0; self.inputs.regions.count()];
        for (e, n) in self.network.edge_idx.iter().zip(&background) {
            if let Some(r) = self.inputs.regions.of_edge(*e) {
                volumes[r.0 as usize] += n;
            }
        }
        for (v, km) in volumes.iter_mut().zip(&self.network.region_km) {
            *v /= km;
        }
        d::RegionVolumes {
            step,
            time_s: now_s,
            volumes,
        }
    }

    /// o_v as the policy service defines it ([`star_features::observation`]).
    pub(super) fn observation(
        &self,
        now_s: f64,
        v: usize,
        position: &d::Position,
        open: &[OpenRequest],
    ) -> d::Observation {
        let params = &self.cfg.params;
        let taxi = &self.fleet.taxis[v];
        let onboard = self
            .active()
            .filter(|p| p.vehicle == Some(v) && p.pickup_s.is_some())
            .count() as u32;
        let observation_params = ObservationParams::from(params);
        self.network.frame.observe(
            &observation_params,
            now_s,
            &taxi.id,
            position,
            taxi.idle_time_s(now_s),
            onboard,
            open,
        )
    }

    pub(super) fn dispatcher_vehicle(&self, v: usize, position: d::Position) -> d::Vehicle {
        let mut onboard = Vec::new();
        let mut assigned = Vec::new();
        for p in self.active().filter(|p| p.vehicle == Some(v)) {
            match p.pickup_s {
                Some(t) => onboard.push(d::OnboardRequest {
                    request: p.request.clone(),
                    pickup_time_s: t,
                }),
                None => assigned.push(p.request.clone()),
            }
        }
        let taxi = &self.fleet.taxis[v];
        d::Vehicle {
            id: taxi.id.clone(),
            position,
            capacity: self.cfg.params.limits.capacity,
            onboard,
            assigned,
            planned_stops: taxi.stops.clone(),
        }
    }

    /// The reservation list `dispatchTaxi` takes for a plan: one entry per stop (a request on
    /// board only has its drop-off left); a lone request is named once.
    pub(super) fn reservation_sequence(&self, stops: &[d::Stop]) -> Vec<String> {
        let ids: Vec<String> = stops
            .iter()
            .filter_map(|s| {
                self.ledger
                    .passengers
                    .get(s.request.as_str())
                    .map(|p| p.reservation.clone())
            })
            .collect();
        if ids.len() == 2 && ids[0] == ids[1] {
            vec![ids[0].clone()]
        } else {
            ids
        }
    }

    pub(super) fn same_plan(a: &[d::Stop], b: &[d::Stop]) -> bool {
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(x, y)| x.request == y.request && x.kind == y.kind)
    }

    /// r_t from the step's per-vehicle parts (their idle terms sum to r_idle) and the fleet's
    /// CO2 of the step (`co2_kg`, priced by w3).
    pub(super) fn reward(&self, vehicle_rewards: &[d::VehicleReward], co2_kg: f64) -> d::Reward {
        RewardWeights::of(self.cfg).team(
            vehicle_rewards,
            self.ledger.served_count,
            self.ledger.received,
            co2_kg,
        )
    }

    /// Each vehicle's own reward for the step ending now (see [`d::VehicleReward`]; w3 prices
    /// its own CO2 of the step net of κ per pickup) and the fleet's CO2 of the step, kg; the per-step counters
    /// restart for the next one.
    pub(super) fn vehicle_rewards(&mut self, now_s: f64) -> (Vec<d::VehicleReward>, f64) {
        let weights = RewardWeights::of(self.cfg);
        let mut fleet_co2_kg = 0.0;
        let mut rewards = Vec::new();
        for taxi in &mut self.fleet.taxis {
            let idling = taxi.idle_since_s.is_some() && taxi.subscribed;
            let idle = weights.idle_term(idling.then(|| taxi.idle_time_s(now_s)));
            let pickups = std::mem::take(&mut taxi.pickups_this_step);
            let co2_kg =
                (taxi.co2_g - std::mem::replace(&mut taxi.co2_at_last_step_g, taxi.co2_g)) / 1000.0;
            fleet_co2_kg += co2_kg;
            let total = weights.vehicle(idle, pickups, co2_kg);
            // Every vehicle with an idle term is kept: r_t's idle part is their sum.
            if idle != 0.0 || pickups > 0 || total != 0.0 {
                rewards.push(d::VehicleReward {
                    vehicle: taxi.id.clone(),
                    total,
                    idle,
                    pickups,
                });
            }
        }
        (rewards, fleet_co2_kg)
    }
}

/// SUMO's per-edge vehicle counts without the fleet's own moving vehicles (one entry of
/// `fleet_slots` per vehicle, naming the edge it is on).
pub(super) fn background_counts(
    counts: &[f64],
    fleet_slots: impl Iterator<Item = usize>,
) -> Vec<f64> {
    let mut background = counts.to_vec();
    for slot in fleet_slots {
        if let Some(n) = background.get_mut(slot) {
            *n = (*n - 1.0).max(0.0);
        }
    }
    background
}

impl Episode<'_> {
    /// The fleet's CO2 so far, grams.
    pub(super) fn fleet_co2_g(&self) -> f64 {
        self.fleet.taxis.iter().map(|t| t.co2_g).sum()
    }

    /// Applies SUMO's reading of taxi `v`, booking what it drove and emitted since the last
    /// reading to the duty it was on.
    pub(super) fn read_taxi(&mut self, v: usize, r: &SubscriptionResult) {
        let taxi = &mut self.fleet.taxis[v];
        let (distance_m, co2_g, duty) = (taxi.distance_m, taxi.co2_g, taxi.duty());
        taxi.update(r);
        self.recorder.mechanics.add_co2(duty, taxi.co2_g - co2_g);
        self.recorder
            .mechanics
            .add_distance(duty, taxi.distance_m - distance_m);
    }

    /// Books one second of vehicle `v` standing with no request: the standing time, and
    /// under `curb-idling` the CO2 of its running engine (SUMO books none for a parked
    /// vehicle), to the vehicle and to the idle duty.
    pub(super) fn book_idle_standing(&mut self, v: usize) {
        let taxi = &mut self.fleet.taxis[v];
        if taxi.duty() != FleetDuty::Idle || !taxi.is_parked() {
            return;
        }
        self.recorder.mechanics.idle_standing_s += SUMO_STEP_S;
        let co2_g = self.cfg.idle.standing_co2_g_per_s() * SUMO_STEP_S;
        taxi.co2_g += co2_g;
        self.recorder.mechanics.add_co2(FleetDuty::Idle, co2_g);
    }

    /// One edge variable of every routable edge, in one round trip.
    pub(super) fn edge_values(
        &self,
        traci: &mut TraciClient,
        variable: u8,
    ) -> Result<Vec<f64>, LoopError> {
        let edge_refs: Vec<&str> = self.network.edge_ids.iter().map(String::as_str).collect();
        Ok(traci.get_many_f64(ids::CMD_GET_EDGE_VARIABLE, variable, &edge_refs)?)
    }

    /// SUMO's live edge times (clamped to [free flow, 10× free flow]); empty when the run
    /// plans with free-flow times.
    pub(super) fn live_travel_times(
        &self,
        traci: &mut TraciClient,
    ) -> Result<Vec<d::EdgeTravelTime>, LoopError> {
        if !self.cfg.live_travel_times {
            return Ok(Vec::new());
        }
        let times = self.edge_values(traci, ids::VAR_CURRENT_TRAVELTIME)?;
        Ok(self
            .network
            .edge_idx
            .iter()
            .zip(times)
            .map(|(e, time)| {
                let free = self.inputs.net.edge(*e).free_flow_time_s();
                let time = if time.is_finite() {
                    time.clamp(free, free * MAX_SLOWDOWN)
                } else {
                    free * MAX_SLOWDOWN
                };
                d::EdgeTravelTime {
                    edge: d::EdgeId(self.inputs.net.edge(*e).id.clone()),
                    travel_time_s: time,
                }
            })
            .collect())
    }

    pub(super) fn fleet_positions(
        &self,
        traci: &mut TraciClient,
    ) -> Result<Vec<Option<d::Position>>, LoopError> {
        let mut positions = Vec::with_capacity(self.fleet.taxis.len());
        for v in 0..self.fleet.taxis.len() {
            positions.push(self.taxi_position(traci, v)?);
        }
        Ok(positions)
    }

    /// `edge` if fewer than [`Regions::VEHICLES_PER_TARGET_EDGE`] idle vehicles (other than
    /// `v`) are parked at or heading to it, else the nearest free target of its region.
    pub(super) fn free_target(&self, v: usize, edge: &str) -> Option<String> {
        let net = &self.inputs.net;
        let mut load: HashMap<EdgeIdx, usize> = HashMap::new();
        for (i, t) in self.fleet.taxis.iter().enumerate() {
            if i == v || !t.subscribed || !t.stops.is_empty() {
                continue;
            }
            let at = t.rebalancing_to.as_deref().unwrap_or(t.road.as_str());
            if let Ok(e) = net.edge_idx(at) {
                *load.entry(e).or_default() += 1;
            }
        }
        let cap = star_roadnet::Regions::VEHICLES_PER_TARGET_EDGE;
        let idx = net.edge_idx(edge).ok()?;
        if load.get(&idx).copied().unwrap_or(0) < cap {
            return Some(edge.to_owned());
        }
        let region = self.inputs.regions.of_edge(idx)?;
        let from = self
            .network
            .frame
            .point_of(&d::Position::new(self.fleet.taxis[v].road.clone(), 0.0));
        self.inputs
            .regions
            .pick_target(net, region, from, &load, cap)
            .map(|e| net.edge(e).id.clone())
    }

    /// The fleet's own vehicles (moving or parked) per km of road in each region: the part of
    /// the state h_t leaves out.
    pub(super) fn fleet_per_km(&self) -> Vec<f64> {
        let mut counts = vec![0.0; self.inputs.regions.count()];
        for taxi in self.fleet.taxis.iter().filter(|t| t.subscribed) {
            let region = self
                .inputs
                .net
                .edge_idx(&taxi.road)
                .ok()
                .and_then(|e| self.inputs.regions.of_edge(e));
            if let Some(r) = region {
                counts[r.0 as usize] += 1.0;
            }
        }
        counts
            .iter()
            .zip(&self.network.region_km)
            .map(|(n, km)| n / km)
            .collect()
    }

    /// Distinct edges holding a fleet vehicle, and the most idle vehicles parked at or
    /// heading to one edge.
    pub(super) fn occupancy(&self) -> (usize, usize) {
        let located = self.fleet.taxis.iter().filter(|t| t.subscribed);
        let distinct: HashSet<&str> = located.clone().map(|t| t.road.as_str()).collect();
        let mut idle_at: HashMap<&str, usize> = HashMap::new();
        for t in located.filter(|t| t.stops.is_empty()) {
            let edge = t.rebalancing_to.as_deref().unwrap_or(t.road.as_str());
            *idle_at.entry(edge).or_default() += 1;
        }
        (distinct.len(), idle_at.values().copied().max().unwrap_or(0))
    }

    /// Straight-line distance from `request`'s pickup to the nearest located fleet vehicle.
    pub(super) fn nearest_vehicle_m(
        &self,
        request: &d::Request,
        positions: &[Option<d::Position>],
    ) -> Option<f64> {
        let pickup = self.network.frame.point_of(&request.pickup);
        positions
            .iter()
            .flatten()
            .map(|p| {
                let q = self.network.frame.point_of(p);
                (q.x - pickup.x).hypot(q.y - pickup.y)
            })
            .min_by(f64::total_cmp)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fleets_own_vehicles_are_not_background_traffic() {
        let counts = [3.0, 1.0, 0.0, 5.0];
        // Two taxis on edge 0, one on edge 1, one on edge 2 (SUMO counted none: never negative).
        assert_eq!(
            background_counts(&counts, [0, 0, 1, 2].into_iter()),
            vec![1.0, 0.0, 0.0, 5.0]
        );
        assert_eq!(
            background_counts(&counts, std::iter::empty()),
            counts.to_vec()
        );
    }
}
