//! The decision loop of Algorithm 1 on a running SUMO.
//!
//! SUMO advances one second at a time. Every second the bridge reads the fleet by
//! subscription (never polling background vehicles) and the open taxi reservations, so pickup
//! and drop-off times are measured to the second. Every Δt it:
//!
//! 1. rejects requests still unassigned after W (and removes their persons from SUMO);
//! 2. reads live edge travel times and per-edge vehicle counts in one round trip each, and
//!    aggregates the background counts (the fleet's own moving vehicles taken out) per
//!    region, per km of the region's road (h_t);
//! 3. calls `Dispatch` and applies every changed plan with `dispatchTaxi`;
//! 4. calls `Rebalance` for vehicles unmatched and idle longer than N, and sends each one to its
//!    target edge (`changeTarget` + a parking stop), or leaves it where it is when the policy
//!    keeps it in its region;
//! 5. computes the reward r_t (Eq. 14–16), logs (s_{t-1}, a_{t-1}, r_t, s_t) and h_t to the
//!    store, and publishes events.
//!
//! Between decision steps the dispatcher also runs every `dispatch_interval_s` (steps 1–3
//! only), so a request waits at most that long before it is first planned.
//!
//! **When a vehicle is offered to the policy.** Unmatched, with no stops, not on a
//! rebalancing trip, idle at least N since it last became idle and at least N since its last
//! rebalancing decision took effect (it reached the target, or it was told to stay), and only
//! if the open requests changed since that decision (one arrived, was assigned or was lost):
//! a vehicle that has just arrived is not sent on again unless something changed.
//!
//! All per-episode state lives in [`Episode`], built fresh for each run.
use crate::metrics::{MechanicsMeasurements, Measurements, Metrics, ServedTrip, StepRecord};
use crate::traci::{Reservation, SubscriptionResult, TraciClient, Value, ids};
use crate::{SumoInstall, TraciError};
use anyhow::Context as _;
use star_domain as d;
use star_events::EventBus;
use star_features::ObservationParams;
use star_features::observation::{ObservationFrame, OpenRequest};
use star_proto::pb;
use star_roadnet::{EdgeIdx, LazyTravelTimes, Regions, RoadNetwork};
use star_storage::{RunInfo, Store};
use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};
use star_runtime::{TracedChannel, traced};
use tracing::Instrument as _;
use tonic::transport::Channel;

/// How the fleet is dispatched and rebalanced.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FleetPolicy {
    /// The exact dispatcher, then `Rebalance` with this policy name (`none`, `ha`, `random`, …).
    Rebalance(String),
    /// The paper's GR baseline: the dispatcher's greedy mode, whose second phase sends idle
    /// vehicles to unserved requests; no separate rebalancing.
    Greedy,
}

impl FleetPolicy {
    pub fn parse(name: &str) -> Self {
        match name {
            "gr" => Self::Greedy,
            other => Self::Rebalance(other.to_owned()),
        }
    }

    pub fn name(&self) -> &str {
        match self {
            Self::Rebalance(name) => name,
            Self::Greedy => "gr",
        }
    }
}

#[derive(Debug, Clone)]
pub struct LoopConfig {
    pub params: d::StarParameters,
    pub policy: FleetPolicy,
    pub begin_s: f64,
    pub end_s: f64,
    pub seed: u64,
    /// Solver budget per `Dispatch` call.
    pub dispatch_budget: Duration,
    /// Send SUMO's live edge travel times with each `Dispatch` (else free-flow times).
    pub live_travel_times: bool,
    /// γ of r_idle = −Σ tanh(γ(τ_v − δ)), per second.
    pub idle_reward_gamma_per_s: f64,
    /// δ of r_idle, seconds: idling shorter than this is rewarded, longer penalised.
    pub idle_reward_delta_s: f64,
    /// Ask the policy to explain its decisions and record the STAR attention weights
    /// ([`RunReport::attention`]).
    pub explain: bool,
    /// Seconds between dispatches (a multiple of SUMO's 1 s step, at most Δt); rebalancing
    /// and logging stay at Δt.
    pub dispatch_interval_s: f64,
}

/// Dispatch every 30 s: a request waits 15 s on average before it is first planned, not Δt/2
/// = 45 s of its 180 s wait limit.
pub const DEFAULT_DISPATCH_INTERVAL_S: f64 = 30.0;

impl LoopConfig {
    pub fn new(policy: FleetPolicy, begin_s: f64, end_s: f64, seed: u64) -> Self {
        let params = d::StarParameters::default();
        let delta = params.rebalance_idle_threshold_s;
        Self {
            params,
            policy,
            begin_s,
            end_s,
            seed,
            dispatch_budget: Duration::from_millis(1_000),
            live_travel_times: true,
            idle_reward_gamma_per_s: 1.0 / 60.0,
            idle_reward_delta_s: delta,
            explain: false,
            dispatch_interval_s: DEFAULT_DISPATCH_INTERVAL_S,
        }
    }
}

/// The SUMO side of a run: the network and the files SUMO loads.
#[derive(Debug, Clone)]
pub struct SimulationInputs {
    pub net: Arc<RoadNetwork>,
    pub regions: Arc<Regions>,
    pub net_file: PathBuf,
    /// Fleet, background traffic and persons (requests), in that order.
    pub route_files: Vec<PathBuf>,
    pub fleet: Vec<String>,
    pub scenario_name: String,
}

/// The services a run talks to.
#[derive(Debug, Clone)]
pub struct ServiceClients {
    pub dispatcher: pb::dispatcher_client::DispatcherClient<TracedChannel>,
    pub policy: pb::rebalancing_policy_client::RebalancingPolicyClient<TracedChannel>,
    /// The congestion forecaster; without it the state's ĥ_t is the observed h_t.
    pub forecast: Option<pb::forecast_client::ForecastClient<TracedChannel>>,
}

impl ServiceClients {
    /// How long [`connect`](Self::connect) waits for services that are still starting.
    pub const CONNECT_PATIENCE: Duration = Duration::from_secs(60);

    /// Connects to both services, retrying while they start (as under `docker compose up`).
    pub async fn connect(dispatcher: &str, policy: &str) -> anyhow::Result<Self> {
        let dispatcher_channel = Self::channel(dispatcher, "dispatcher").await?;
        let policy_channel = Self::channel(policy, "policy service").await?;
        Ok(Self {
            dispatcher: pb::dispatcher_client::DispatcherClient::new(traced(dispatcher_channel))
                .max_decoding_message_size(64 << 20)
                .max_encoding_message_size(64 << 20),
            policy: pb::rebalancing_policy_client::RebalancingPolicyClient::new(traced(policy_channel)),
            forecast: None,
        })
    }

    /// Adds the forecaster at `url` (the bridge then sends it every h_t and asks for ĥ_t).
    pub async fn with_forecast(mut self, url: &str) -> anyhow::Result<Self> {
        self.forecast = Some(pb::forecast_client::ForecastClient::new(traced(
            Self::channel(url, "forecast service").await?,
        )));
        Ok(self)
    }

    async fn channel(url: &str, what: &str) -> anyhow::Result<Channel> {
        let endpoint = tonic::transport::Endpoint::from_shared(url.to_owned())
            .with_context(|| format!("bad {what} address '{url}'"))?
            .connect_timeout(Duration::from_secs(5));
        let deadline = Instant::now() + Self::CONNECT_PATIENCE;
        loop {
            match endpoint.connect().await {
                Ok(channel) => return Ok(channel),
                Err(e) if Instant::now() < deadline => {
                    tracing::info!(url, error = %e, "waiting for the {what}");
                    tokio::time::sleep(Duration::from_millis(500)).await;
                }
                Err(e) => {
                    return Err(anyhow::anyhow!(
                        "cannot reach the {what} at {url} after {:?}: {e}",
                        Self::CONNECT_PATIENCE
                    ));
                }
            }
        }
    }
}

/// Where a run's records go.
#[derive(Debug, Clone)]
pub struct Sinks {
    pub store: Store,
    pub bus: Arc<dyn EventBus>,
}

/// Wall time spent in each part of the loop, seconds.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct LoopTiming {
    pub total_s: f64,
    pub sumo_step_s: f64,
    pub traci_reads_s: f64,
    pub dispatch_s: f64,
    pub forecast_s: f64,
    pub rebalance_s: f64,
    pub records_s: f64,
}

#[derive(Debug, Clone, serde::Serialize)]
pub struct RunReport {
    pub run: String,
    pub scenario: String,
    pub policy: String,
    pub seed: u64,
    pub begin_s: f64,
    pub end_s: f64,
    pub metrics: Metrics,
    pub timing: LoopTiming,
    pub dispatch_failures: u64,
    /// Rejected requests whose person SUMO still listed a second later (0 unless removal failed).
    pub rejected_still_in_sumo: u64,
    #[serde(skip)]
    pub steps: Vec<StepRecord>,
    /// Every served passenger's measured wait and ride, for checks against W and T.
    #[serde(skip)]
    pub trips: Vec<(String, ServedTrip)>,
    /// With `LoopConfig::explain` and a policy that has attention: one record per decision.
    #[serde(skip)]
    pub attention: Vec<AttentionRecord>,
}

/// One vehicle's STAR attention weight at a decision step, with what the paper relates it to
/// (its Fig. 5): the congestion of the vehicle's region and its distance to the nearest open
/// request.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AttentionRecord {
    pub step: u64,
    pub vehicle: String,
    /// α_v × the number of agents deciding: 1 is a uniform share.
    pub relative_weight: f64,
    pub agents: usize,
    /// ĥ of the vehicle's region over the mean ĥ.
    pub relative_congestion: f64,
    /// Straight-line distance to the nearest open request's pickup, metres (None: no request).
    pub nearest_request_m: Option<f64>,
}

const FLEET_VARIABLES: [u8; 6] = [
    ids::VAR_ROAD_ID,
    ids::VAR_LANEPOSITION,
    ids::VAR_SPEED,
    ids::VAR_CO2EMISSION,
    ids::VAR_DISTANCE,
    ids::VAR_STOPSTATE,
];
/// SUMO's step length the loop runs at, seconds.
const STEP_S: f64 = 1.0;
/// A standstill off a stop up to this long is a red light, not a stuck vehicle.
const STANDSTILL_GRACE_S: f64 = 60.0;
/// A queue at a red light makes SUMO report an edge's travel time as length / (almost 0);
/// capped at this multiple of free flow so one stalled edge does not cut the graph.
const MAX_SLOWDOWN: f64 = 10.0;

#[derive(Debug)]
struct Taxi {
    id: d::VehicleId,
    subscribed: bool,
    road: String,
    lane_pos_m: f64,
    speed_mps: f64,
    stop_state: i32,
    co2_g: f64,
    distance_m: f64,
    /// The remaining plan as last sent to SUMO.
    stops: Vec<d::Stop>,
    /// Since when the vehicle has had no request; `None` while serving.
    idle_since_s: Option<f64>,
    rebalancing_to: Option<String>,
    /// When the vehicle last reached a rebalancing target: it waits N there before the next
    /// rebalancing (else an idle vehicle would be sent on every step, forever).
    rebalanced_at_s: Option<f64>,
    /// Passengers picked up since the last decision step (its own reward, for DeepPool).
    pickups_this_step: u32,
    /// `Episode::open_version` when the policy last decided for this vehicle.
    decided_at_version: Option<u64>,
    /// Seconds stood still off a stop, in a row.
    standstill_s: f64,
    /// `co2_g` at the last decision step (the step's emissions are the difference).
    co2_at_last_step_g: f64,
}

impl Taxi {
    /// A fleet vehicle not yet in the simulation, idle from `begin_s`.
    fn new(id: &str, begin_s: f64) -> Self {
        Self {
            id: d::VehicleId(id.to_owned()),
            subscribed: false,
            road: String::new(),
            lane_pos_m: 0.0,
            speed_mps: 0.0,
            stop_state: 0,
            co2_g: 0.0,
            distance_m: 0.0,
            stops: Vec::new(),
            idle_since_s: Some(begin_s),
            rebalancing_to: None,
            rebalanced_at_s: None,
            pickups_this_step: 0,
            co2_at_last_step_g: 0.0,
            decided_at_version: None,
            standstill_s: 0.0,
        }
    }

    fn update(&mut self, r: &SubscriptionResult) {
        for (variable, value) in &r.values {
            match (*variable, value) {
                (ids::VAR_ROAD_ID, Value::String(s)) => self.road.clone_from(s),
                (ids::VAR_LANEPOSITION, v) => {
                    self.lane_pos_m = v.as_f64().unwrap_or(self.lane_pos_m)
                }
                (ids::VAR_SPEED, v) => self.speed_mps = v.as_f64().unwrap_or(0.0),
                // mg/s over one step.
                (ids::VAR_CO2EMISSION, v) => {
                    self.co2_g += v.as_f64().unwrap_or(0.0).max(0.0) * STEP_S / 1000.0
                }
                (ids::VAR_DISTANCE, v) => {
                    self.distance_m = v.as_f64().unwrap_or(self.distance_m).max(self.distance_m)
                }
                (ids::VAR_STOPSTATE, Value::Int(s)) => self.stop_state = *s,
                _ => {}
            }
        }
    }

    fn is_parked(&self) -> bool {
        self.stop_state & 1 == 1
    }

    fn idle_time_s(&self, now_s: f64) -> f64 {
        self.idle_since_s.map_or(0.0, |t| now_s - t)
    }

    /// Idle, not on its way anywhere, waiting at least N since it last became idle or its
    /// last rebalancing decision took effect, and the open requests changed since then.
    fn due_for_rebalancing(&self, now_s: f64, threshold_s: f64, open_version: u64) -> bool {
        let Some(idle_since) = self.idle_since_s else {
            return false;
        };
        if self.decided_at_version == Some(open_version) {
            return false;
        }
        let waiting_since = self
            .rebalanced_at_s
            .map_or(idle_since, |t| t.max(idle_since));
        self.stops.is_empty()
            && self.rebalancing_to.is_none()
            && now_s - waiting_since >= threshold_s
    }
}

#[derive(Debug)]
struct Passenger {
    request: d::Request,
    reservation: String,
    /// SUMO's own estimate of the direct trip at request time (the delay's reference);
    /// the free-flow time where SUMO found no route.
    direct_s: f64,
    direct_free_flow_s: f64,
    vehicle: Option<usize>,
    /// Pickup − request time as planned when the request was assigned.
    planned_wait_s: Option<f64>,
    /// When it was assigned, and the pickup time planned then.
    assigned_at_s: Option<f64>,
    planned_pickup_s: Option<f64>,
    pickup_s: Option<f64>,
    finished: bool,
}

/// Everything one episode accumulates; nothing carries over between runs.
struct Episode<'a> {
    inputs: &'a SimulationInputs,
    cfg: &'a LoopConfig,
    run: d::RunId,
    free_flow: LazyTravelTimes,
    taxis: Vec<Taxi>,
    taxi_index: HashMap<String, usize>,
    passengers: BTreeMap<String, Passenger>,
    /// Ids of the passengers not yet delivered or rejected: what every per-second and
    /// per-step scan walks (sorted, so the dispatcher sees requests in a stable order).
    unfinished: BTreeSet<String>,
    /// Passengers picked up so far (served).
    served_count: u64,
    by_reservation: HashMap<String, String>,
    received: u64,
    rejected: u64,
    served: Vec<(String, ServedTrip)>,
    volumes: Vec<d::RegionVolumes>,
    previous: Option<(d::GlobalState, Vec<d::AgentAction>)>,
    sequence: u64,
    events: Vec<d::Event>,
    steps: Vec<StepRecord>,
    attention: Vec<AttentionRecord>,
    timing: LoopTiming,
    dispatch_failures: u64,
    rejected_still_in_sumo: HashSet<String>,
    edge_ids: Vec<String>,
    edge_idx: Vec<EdgeIdx>,
    /// Position of each routable edge in `edge_ids`.
    edge_slot: HashMap<String, usize>,
    /// Road length of each region, km (h_t is per km).
    region_km: Vec<f64>,
    frame: ObservationFrame,
    /// Bumped whenever the set of open requests changes (arrival, assignment, loss).
    open_version: u64,
    mechanics: MechanicsMeasurements,
}

fn routable_edges(net: &RoadNetwork) -> Vec<EdgeIdx> {
    (0..net.edges().len() as u32)
        .map(EdgeIdx)
        .filter(|e| net.edge(*e).in_main_component)
        .collect()
}

impl<'a> Episode<'a> {
    fn new(inputs: &'a SimulationInputs, cfg: &'a LoopConfig, run: d::RunId) -> Self {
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
        Self {
            inputs,
            cfg,
            run,
            free_flow: LazyTravelTimes::new(Arc::clone(&inputs.net), inputs.net.free_flow()),
            taxis,
            taxi_index,
            passengers: BTreeMap::new(),
            unfinished: BTreeSet::new(),
            served_count: 0,
            by_reservation: HashMap::new(),
            received: 0,
            rejected: 0,
            served: Vec::new(),
            volumes: Vec::new(),
            previous: None,
            sequence: 0,
            events: Vec::new(),
            steps: Vec::new(),
            attention: Vec::new(),
            timing: LoopTiming::default(),
            dispatch_failures: 0,
            rejected_still_in_sumo: HashSet::new(),
            edge_ids,
            edge_idx,
            edge_slot,
            region_km,
            frame: ObservationFrame::new(Arc::clone(&inputs.net)),
            open_version: 0,
            mechanics: MechanicsMeasurements::default(),
        }
    }

    /// The passengers still waiting or riding.
    fn active(&self) -> impl Iterator<Item = &Passenger> {
        self.unfinished.iter().map(|id| &self.passengers[id])
    }

    fn finish(&mut self, person: &str) {
        if let Some(p) = self.passengers.get_mut(person) {
            p.finished = true;
        }
        self.unfinished.remove(person);
    }

    fn emit(&mut self, now_s: f64, payload: d::EventPayload) {
        self.sequence += 1;
        self.events.push(d::Event {
            run: self.run.clone(),
            sequence: self.sequence,
            sim_time_s: now_s,
            payload,
        });
    }

    /// A position on the network's routable part, or `None` when it is not on it.
    fn position(&self, edge: &str, offset_m: f64) -> Option<(d::Position, EdgeIdx)> {
        let idx = self.inputs.net.edge_idx(edge).ok()?;
        let e = self.inputs.net.edge(idx);
        e.in_main_component
            .then(|| (d::Position::new(edge, offset_m.clamp(0.0, e.length_m)), idx))
    }

    /// SUMO's own route estimate from `from` to `to` under the current traffic
    /// (`simulation.findRoute`, aggregated travel times), less the free-flow time of the
    /// parts of the first and last edges before the pickup and after the drop-off (SUMO
    /// routes whole edges). `None` when SUMO finds no route or refuses the query.
    fn sumo_direct_time(
        &self,
        traci: &mut TraciClient,
        from: (EdgeIdx, f64),
        to: (EdgeIdx, f64),
    ) -> Option<f64> {
        let net = &self.inputs.net;
        let (first, last) = (net.edge(from.0), net.edge(to.0));
        let whole = match traci.find_route_time(&first.id, &last.id, crate::demand::TAXI_VTYPE) {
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

    fn reject(
        &mut self,
        traci: &mut TraciClient,
        now_s: f64,
        person: &str,
        reason: d::RejectionReason,
    ) -> anyhow::Result<()> {
        self.finish(person);
        self.rejected += 1;
        self.open_version += 1;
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
    fn track(
        &mut self,
        traci: &mut TraciClient,
        now_s: f64,
        reservations: Vec<Reservation>,
    ) -> anyhow::Result<()> {
        let limits = self.cfg.params.limits;
        let mut present = HashSet::with_capacity(reservations.len());
        for r in reservations {
            let Some(person) = r.persons.first().cloned() else {
                continue;
            };
            present.insert(person.clone());
            if !self.passengers.contains_key(&person) {
                self.received += 1;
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
                        &self.free_flow,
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
                self.by_reservation.insert(r.id.clone(), person.clone());
                self.unfinished.insert(person.clone());
                self.passengers.insert(
                    person.clone(),
                    Passenger {
                        request: request.clone(),
                        reservation: r.id.clone(),
                        direct_s: sumo_direct_s.or(direct_s).unwrap_or(0.0),
                        direct_free_flow_s: direct_s.unwrap_or(0.0),
                        vehicle: None,
                        planned_wait_s: None,
                        assigned_at_s: None,
                        planned_pickup_s: None,
                        pickup_s: None,
                        finished: false,
                    },
                );
                self.open_version += 1;
                self.emit(now_s, d::EventPayload::RequestCreated(request));
                if direct_s.is_none() || passengers > limits.capacity {
                    // Off the routable network, unreachable, or larger than a vehicle.
                    self.reject(traci, now_s, &person, d::RejectionReason::Infeasible)?;
                    continue;
                }
            }
            let p = &self.passengers[&person];
            if p.finished && p.pickup_s.is_none() {
                self.rejected_still_in_sumo.insert(person);
                continue;
            }
            if r.state & 8 != 0 && p.pickup_s.is_none() && !p.finished {
                self.picked_up(now_s, &person);
            }
        }
        // Reservations SUMO no longer lists have been delivered.
        let gone: Vec<String> = self
            .unfinished
            .iter()
            .filter(|id| !present.contains(*id))
            .cloned()
            .collect();
        for person in gone {
            if self.passengers[&person].pickup_s.is_none() {
                // Picked up and delivered within one second is impossible: the person left
                // SUMO some other way. Counted as rejected so nothing is lost silently.
                tracing::warn!(person, "reservation vanished before pickup");
                self.finish(&person);
                self.rejected += 1;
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

    fn picked_up(&mut self, now_s: f64, person: &str) {
        self.served_count += 1;
        let p = self.passengers.get_mut(person).expect("known passenger");
        p.pickup_s = Some(now_s);
        tracing::debug!(person, now_s, "picked up");
        let wait_s = now_s - p.request.request_time_s;
        if let (Some(assigned), Some(planned)) = (p.assigned_at_s, p.planned_pickup_s) {
            let (planned, actual) = (planned - assigned, now_s - assigned);
            if actual >= 30.0 && planned >= 30.0 {
                self.mechanics.planned_over_actual_pickup.push(planned / actual);
            }
        }
        let Some(v) = p.vehicle else {
            tracing::warn!(person, "picked up by a vehicle the bridge did not assign");
            return;
        };
        let taxi = &mut self.taxis[v];
        taxi.pickups_this_step += 1;
        taxi.stops
            .retain(|s| !(s.request.as_str() == person && s.kind == d::StopKind::Pickup));
        let vehicle = taxi.id.clone();
        self.emit(
            now_s,
            d::EventPayload::RequestPickedUp {
                request: d::RequestId(person.to_owned()),
                vehicle,
                wait_s,
            },
        );
    }

    fn dropped_off(&mut self, now_s: f64, person: &str) {
        self.finish(person);
        let p = &self.passengers[person];
        let pickup_s = p.pickup_s.expect("picked up");
        tracing::debug!(person, now_s, "dropped off");
        let trip = ServedTrip {
            wait_s: pickup_s - p.request.request_time_s,
            planned_wait_s: p.planned_wait_s,
            ride_s: Some(now_s - pickup_s),
            direct_s: p.direct_s,
            direct_free_flow_s: p.direct_free_flow_s,
        };
        self.served.push((person.to_owned(), trip));
        let Some(v) = p.vehicle else { return };
        let taxi = &mut self.taxis[v];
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

    /// Where a taxi is, as the dispatcher needs it: on a junction, the next edge of its route.
    fn taxi_position(
        &self,
        traci: &mut TraciClient,
        v: usize,
    ) -> anyhow::Result<Option<d::Position>> {
        let taxi = &self.taxis[v];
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
    fn region_volumes(&self, step: u64, now_s: f64, counts: &[f64]) -> d::RegionVolumes {
        let moving_fleet = self
            .taxis
            .iter()
            .filter(|t| t.subscribed && !t.is_parked())
            .filter_map(|t| self.edge_slot.get(&t.road).copied());
        let background = background_counts(counts, moving_fleet);
        let mut volumes = vec![0.0; self.inputs.regions.count()];
        for (e, n) in self.edge_idx.iter().zip(&background) {
            if let Some(r) = self.inputs.regions.of_edge(*e) {
                volumes[r.0 as usize] += n;
            }
        }
        for (v, km) in volumes.iter_mut().zip(&self.region_km) {
            *v /= km;
        }
        d::RegionVolumes {
            step,
            time_s: now_s,
            volumes,
        }
    }

    /// o_v as the policy service defines it ([`star_features::observation`]).
    fn observation(
        &self,
        now_s: f64,
        v: usize,
        position: &d::Position,
        open: &[OpenRequest],
    ) -> d::Observation {
        let params = &self.cfg.params;
        let taxi = &self.taxis[v];
        let onboard = self
            .active()
            .filter(|p| p.vehicle == Some(v) && p.pickup_s.is_some())
            .count() as u32;
        let observation_params = ObservationParams::from(params);
        self.frame.observe(
            &observation_params,
            now_s,
            &taxi.id,
            position,
            taxi.idle_time_s(now_s),
            onboard,
            open,
        )
    }

    fn dispatcher_vehicle(&self, v: usize, position: d::Position) -> d::Vehicle {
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
        let taxi = &self.taxis[v];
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
    fn reservation_sequence(&self, stops: &[d::Stop]) -> Vec<String> {
        let ids: Vec<String> = stops
            .iter()
            .filter_map(|s| {
                self.passengers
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

    fn same_plan(a: &[d::Stop], b: &[d::Stop]) -> bool {
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(x, y)| x.request == y.request && x.kind == y.kind)
    }

    /// r_t from the step's per-vehicle parts (their idle terms sum to r_idle) and the fleet's
    /// CO2 of the step (`co2_kg`, priced by w3).
    fn reward(&self, vehicle_rewards: &[d::VehicleReward], co2_kg: f64) -> d::Reward {
        let idle: f64 = vehicle_rewards.iter().map(|r| r.idle).sum();
        let served = self.served_count as f64;
        let service_rate = if self.received == 0 {
            0.0
        } else {
            served / self.received as f64
        };
        let (w1, w2) = (
            self.cfg.params.idle_reward_weight,
            self.cfg.params.service_rate_reward_weight,
        );
        d::Reward {
            total: w1 * idle + w2 * service_rate
                - self.cfg.params.co2_reward_weight_per_kg * co2_kg,
            idle,
            service_rate,
        }
    }

    /// Each vehicle's own reward for the step ending now (see [`d::VehicleReward`]; w3 prices
    /// its own CO2 of the step) and the fleet's CO2 of the step, kg; the per-step counters
    /// restart for the next one.
    fn vehicle_rewards(&mut self, now_s: f64) -> (Vec<d::VehicleReward>, f64) {
        let w3 = self.cfg.params.co2_reward_weight_per_kg;
        let mut fleet_co2_kg = 0.0;
        let (w1, w2) = (
            self.cfg.params.idle_reward_weight,
            self.cfg.params.service_rate_reward_weight,
        );
        let (gamma, delta) = (
            self.cfg.idle_reward_gamma_per_s,
            self.cfg.idle_reward_delta_s,
        );
        let mut rewards = Vec::new();
        for taxi in &mut self.taxis {
            let idle = match taxi.idle_since_s {
                Some(_) if taxi.subscribed => -(gamma * (taxi.idle_time_s(now_s) - delta)).tanh(),
                _ => 0.0,
            };
            let pickups = std::mem::take(&mut taxi.pickups_this_step);
            let co2_kg =
                (taxi.co2_g - std::mem::replace(&mut taxi.co2_at_last_step_g, taxi.co2_g)) / 1000.0;
            fleet_co2_kg += co2_kg;
            let total = w1 * idle + w2 * f64::from(pickups) - w3 * co2_kg;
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

/// Runs one episode on SUMO and returns its metrics. `progress` (if any) is advanced in
/// simulated seconds.
pub async fn run_episode(
    sumo: &SumoInstall,
    inputs: &SimulationInputs,
    cfg: &LoopConfig,
    clients: &mut ServiceClients,
    sinks: &Sinks,
    run: d::RunId,
    progress: Option<&indicatif::ProgressBar>,
) -> anyhow::Result<RunReport> {
    anyhow::ensure!(cfg.end_s > cfg.begin_s, "the run must end after it begins");
    anyhow::ensure!(
        cfg.params.step_s >= 1.0,
        "the decision step must be at least one second"
    );
    let started = Instant::now();
    sinks
        .store
        .create_run(&RunInfo {
            run: run.clone(),
            scenario: inputs.scenario_name.clone(),
            policy: cfg.policy.name().to_owned(),
            seed: cfg.seed,
            parameters: serde_json::to_value(&cfg.params)?,
        })
        .await?;
    let mut args = vec![
        "--net-file".to_owned(),
        inputs.net_file.display().to_string(),
        "--route-files".to_owned(),
        inputs
            .route_files
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(","),
        "--begin".to_owned(),
        format!("{}", cfg.begin_s),
        "--end".to_owned(),
        format!("{}", cfg.end_s),
        "--step-length".to_owned(),
        format!("{STEP_S}"),
        "--seed".to_owned(),
        (cfg.seed % (i32::MAX as u64)).to_string(),
    ];
    args.extend(
        [
            "--device.taxi.dispatch-algorithm",
            "traci",
            "--device.taxi.idle-algorithm",
            "stop",
            "--ignore-route-errors",
            "true",
            "--no-warnings",
            "true",
            "--duration-log.disable",
            "true",
        ]
        .map(str::to_owned),
    );
    let mut traci = TraciClient::launch(sumo, &args)?;
    let mut episode = Episode::new(inputs, cfg, run.clone());
    let mut pending: HashSet<String> = inputs.fleet.iter().cloned().collect();
    let step_s = cfg.params.step_s.round() as u64;
    anyhow::ensure!(
        cfg.dispatch_interval_s >= 1.0 && cfg.dispatch_interval_s <= cfg.params.step_s,
        "the dispatch interval must be between 1 s and the decision step ({} s), got {}",
        cfg.params.step_s,
        cfg.dispatch_interval_s
    );
    let dispatch_every = cfg.dispatch_interval_s.round() as u64;
    let total = (cfg.end_s - cfg.begin_s).floor() as u64;
    let mut step_index = 0u64;
    for second in 1..=total {
        let now_s = cfg.begin_s + second as f64 * STEP_S;
        let t = Instant::now();
        let results = traci.step(now_s)?;
        episode.timing.sumo_step_s += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let mut reported = vec![false; episode.taxis.len()];
        for r in &results {
            if let Some(&v) = episode.taxi_index.get(&r.object) {
                let taxi = &mut episode.taxis[v];
                let (distance_m, co2_g) = (taxi.distance_m, taxi.co2_g);
                taxi.update(r);
                reported[v] = true;
                if taxi.rebalancing_to.is_some() {
                    episode.mechanics.rebalancing_distance_m += taxi.distance_m - distance_m;
                    episode.mechanics.rebalancing_co2_g += taxi.co2_g - co2_g;
                }
                if !taxi.is_parked() && taxi.speed_mps < 0.1 {
                    taxi.standstill_s += STEP_S;
                    if taxi.standstill_s > STANDSTILL_GRACE_S {
                        episode.mechanics.stuck_vehicle_s += STEP_S;
                    }
                } else {
                    taxi.standstill_s = 0.0;
                }
            }
        }
        for id in traci.teleporting()? {
            if episode.taxi_index.contains_key(&id) {
                tracing::warn!(vehicle = %id, now_s, "fleet vehicle teleported");
                episode.mechanics.teleports += 1;
            }
        }
        // SUMO stops reporting a vehicle that left the simulation (arrived or teleported out).
        for (taxi, seen) in episode.taxis.iter_mut().zip(reported) {
            if taxi.subscribed && !seen {
                tracing::warn!(vehicle = %taxi.id, now_s, "fleet vehicle left the simulation");
                taxi.subscribed = false;
            }
        }
        if !pending.is_empty() {
            for id in traci.departed()? {
                if pending.remove(&id) {
                    let first = traci.subscribe_vehicle(&id, &FLEET_VARIABLES)?;
                    let v = episode.taxi_index[&id];
                    episode.taxis[v].update(&first);
                    episode.taxis[v].subscribed = true;
                }
            }
        }
        for taxi in &mut episode.taxis {
            if taxi
                .rebalancing_to
                .as_deref()
                .is_some_and(|e| e == taxi.road)
                && taxi.is_parked()
            {
                taxi.rebalancing_to = None;
                taxi.rebalanced_at_s = Some(now_s);
            }
        }
        let reservations = traci.taxi_reservations(false)?;
        episode.track(&mut traci, now_s, reservations)?;
        episode.timing.traci_reads_s += t.elapsed().as_secs_f64();
        if second % step_s != 0 && second % dispatch_every == 0 {
            let t = Instant::now();
            let live = episode.live_travel_times(&mut traci)?;
            let positions = episode.fleet_positions(&mut traci)?;
            episode.timing.traci_reads_s += t.elapsed().as_secs_f64();
            let version = format!("{}-t{second}", episode.run);
            // One trace per phase: its Dispatch call carries this span's context.
            let span = tracing::info_span!("dispatch_phase", run = %episode.run, time_s = now_s);
            dispatch_phase(&mut episode, &mut traci, clients, now_s, &positions, live, version)
                .instrument(span)
                .await?;
        }
        if second % step_s == 0 {
            step_index += 1;
            // One trace per decision step: bridge → Dispatch, bridge → Rebalance → Predict.
            let span = tracing::info_span!("decision_step", run = %episode.run, step = step_index, time_s = now_s);
            decision_step(&mut episode, &mut traci, clients, sinks, step_index, now_s)
                .instrument(span)
                .await?;
            if let Some(bar) = progress {
                let served = episode.served_count;
                let rate = if episode.received == 0 {
                    0.0
                } else {
                    served as f64 / episode.received as f64
                };
                bar.set_message(format!("served {served}/{} ({rate:.3})", episode.received));
            }
        }
        if let Some(bar) = progress {
            bar.set_position(second);
        }
    }
    // Passengers on board when the run ends were served (picked up within W), not delivered.
    let mut served: Vec<(String, ServedTrip)> = std::mem::take(&mut episode.served);
    for (id, p) in &episode.passengers {
        if let (Some(pickup_s), false) = (p.pickup_s, p.finished) {
            let wait_s = pickup_s - p.request.request_time_s;
            served.push((
                id.clone(),
                ServedTrip {
                    wait_s,
                    planned_wait_s: p.planned_wait_s,
                    ride_s: None,
                    direct_s: p.direct_s,
                    direct_free_flow_s: p.direct_free_flow_s,
                },
            ));
        }
    }
    let measurements = Measurements {
        requests_received: episode.received,
        requests_rejected: episode.rejected,
        served: served.iter().map(|(_, t)| *t).collect(),
        fleet_co2_g: episode.taxis.iter().map(|t| t.co2_g).sum(),
        fleet_distance_m: episode.taxis.iter().map(|t| t.distance_m).collect(),
        mechanics: std::mem::take(&mut episode.mechanics),
        max_wait_s: cfg.params.limits.max_wait_s,
    };
    let _ = traci.close();
    episode.timing.total_s = started.elapsed().as_secs_f64();
    Ok(RunReport {
        run: run.0,
        scenario: inputs.scenario_name.clone(),
        policy: cfg.policy.name().to_owned(),
        seed: cfg.seed,
        begin_s: cfg.begin_s,
        end_s: cfg.end_s,
        metrics: Metrics::compute(&measurements),
        timing: episode.timing.clone(),
        dispatch_failures: episode.dispatch_failures,
        rejected_still_in_sumo: episode.rejected_still_in_sumo.len() as u64,
        steps: std::mem::take(&mut episode.steps),
        attention: std::mem::take(&mut episode.attention),
        trips: served,
    })
}

/// SUMO's per-edge vehicle counts without the fleet's own moving vehicles (one entry of
/// `fleet_slots` per vehicle, naming the edge it is on).
fn background_counts(counts: &[f64], fleet_slots: impl Iterator<Item = usize>) -> Vec<f64> {
    let mut background = counts.to_vec();
    for slot in fleet_slots {
        if let Some(n) = background.get_mut(slot) {
            *n = (*n - 1.0).max(0.0);
        }
    }
    background
}

impl Episode<'_> {
    /// One edge variable of every routable edge, in one round trip.
    fn edge_values(&self, traci: &mut TraciClient, variable: u8) -> anyhow::Result<Vec<f64>> {
        let edge_refs: Vec<&str> = self.edge_ids.iter().map(String::as_str).collect();
        Ok(traci.get_many_f64(ids::CMD_GET_EDGE_VARIABLE, variable, &edge_refs)?)
    }

    /// SUMO's live edge times (clamped to [free flow, 10× free flow]); empty when the run
    /// plans with free-flow times.
    fn live_travel_times(
        &self,
        traci: &mut TraciClient,
    ) -> anyhow::Result<Vec<d::EdgeTravelTime>> {
        if !self.cfg.live_travel_times {
            return Ok(Vec::new());
        }
        let times = self.edge_values(traci, ids::VAR_CURRENT_TRAVELTIME)?;
        Ok(self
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

    fn fleet_positions(&self, traci: &mut TraciClient) -> anyhow::Result<Vec<Option<d::Position>>> {
        let mut positions = Vec::with_capacity(self.taxis.len());
        for v in 0..self.taxis.len() {
            positions.push(self.taxi_position(traci, v)?);
        }
        Ok(positions)
    }

    /// `edge` if fewer than [`Regions::VEHICLES_PER_TARGET_EDGE`] idle vehicles (other than
    /// `v`) are parked at or heading to it, else the nearest free target of its region.
    fn free_target(&self, v: usize, edge: &str) -> Option<String> {
        let net = &self.inputs.net;
        let mut load: HashMap<EdgeIdx, usize> = HashMap::new();
        for (i, t) in self.taxis.iter().enumerate() {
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
        let from = self.frame.point_of(&d::Position::new(self.taxis[v].road.clone(), 0.0));
        self.inputs
            .regions
            .pick_target(net, region, from, &load, cap)
            .map(|e| net.edge(e).id.clone())
    }

    /// Distinct edges holding a fleet vehicle, and the most idle vehicles parked at or
    /// heading to one edge.
    fn occupancy(&self) -> (usize, usize) {
        let located = self.taxis.iter().filter(|t| t.subscribed);
        let distinct: HashSet<&str> = located.clone().map(|t| t.road.as_str()).collect();
        let mut idle_at: HashMap<&str, usize> = HashMap::new();
        for t in located.filter(|t| t.stops.is_empty()) {
            let edge = t.rebalancing_to.as_deref().unwrap_or(t.road.as_str());
            *idle_at.entry(edge).or_default() += 1;
        }
        (distinct.len(), idle_at.values().copied().max().unwrap_or(0))
    }

    /// Straight-line distance from `request`'s pickup to the nearest located fleet vehicle.
    fn nearest_vehicle_m(&self, request: &d::Request, positions: &[Option<d::Position>]) -> Option<f64> {
        let pickup = self.frame.point_of(&request.pickup);
        positions
            .iter()
            .flatten()
            .map(|p| {
                let q = self.frame.point_of(p);
                (q.x - pickup.x).hypot(q.y - pickup.y)
            })
            .min_by(f64::total_cmp)
    }
}

/// Steps 1 and 3 of the loop: requests unassigned after W are lost, then `Dispatch` and its
/// plans applied. Returns the solver's time, ms.
async fn dispatch_phase(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    clients: &mut ServiceClients,
    now_s: f64,
    positions: &[Option<d::Position>],
    live: Vec<d::EdgeTravelTime>,
    travel_time_version: String,
) -> anyhow::Result<f64> {
    let cfg = ep.cfg;
    let limits = cfg.params.limits;
    // 1. Requests nobody picked up within W, and that no vehicle is on its way to, are lost.
    let expired: Vec<String> = ep
        .active()
        .filter(|p| p.vehicle.is_none() && now_s - p.request.request_time_s > limits.max_wait_s)
        .map(|p| p.request.id.0.clone())
        .collect();
    for person in expired {
        if let Some(m) = ep.nearest_vehicle_m(&ep.passengers[&person].request, positions) {
            ep.mechanics.unserved_nearest_vehicle_m.push(m);
        }
        ep.reject(traci, now_s, &person, d::RejectionReason::WaitExceeded)?;
    }
    // 3. Dispatch.
    let t = Instant::now();
    let open: Vec<d::Request> = ep
        .active()
        .filter(|p| p.vehicle.is_none())
        .map(|p| p.request.clone())
        .collect();
    let vehicles: Vec<(usize, d::Vehicle)> = positions
        .iter()
        .enumerate()
        .filter_map(|(v, p)| p.clone().map(|p| (v, ep.dispatcher_vehicle(v, p))))
        .collect();
    let method = match cfg.policy {
        FleetPolicy::Greedy => d::DispatchMethod::Greedy,
        FleetPolicy::Rebalance(_) => d::DispatchMethod::Exact,
    };
    let problem = d::DispatchProblem {
        now_s,
        vehicles: vehicles.iter().map(|(_, v)| v.clone()).collect(),
        requests: open.clone(),
        limits,
        time_budget: Some(cfg.dispatch_budget),
        method,
        tie_break: d::TieBreak::Co2,
        edge_travel_times: live,
        travel_time_version: cfg.live_travel_times.then_some(travel_time_version),
    };
    let mut dispatch_ms = 0.0;
    if !open.is_empty()
        || vehicles
            .iter()
            .any(|(_, v)| !v.assigned.is_empty() || !v.onboard.is_empty())
    {
        let mut request = tonic::Request::new(pb::DispatchRequest::from(problem));
        request.set_timeout(cfg.dispatch_budget + Duration::from_secs(5));
        match clients.dispatcher.dispatch(request).await {
            Ok(response) => {
                let outcome = d::DispatchOutcome::try_from(response.into_inner()).map_err(|e| {
                    anyhow::anyhow!("the dispatcher answered an invalid response: {e}")
                })?;
                dispatch_ms = outcome.stats.solve_time_ms;
                apply_plans(ep, traci, now_s, &vehicles, outcome)?;
            }
            // A bad request is the bridge's bug: stop rather than run on with wrong state.
            Err(status) if status.code() == tonic::Code::InvalidArgument => {
                anyhow::bail!("the dispatcher rejected the dispatch at {now_s} s: {}", status.message())
            }
            Err(status) => {
                ep.dispatch_failures += 1;
                tracing::warn!(now_s, code = ?status.code(), message = status.message(), "dispatch failed; plans unchanged this step");
            }
        }
    }
    ep.timing.dispatch_s += t.elapsed().as_secs_f64();
    Ok(dispatch_ms)
}

async fn decision_step(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    clients: &mut ServiceClients,
    sinks: &Sinks,
    step: u64,
    now_s: f64,
) -> anyhow::Result<()> {
    let cfg = ep.cfg;
    // 2. Live edge times and vehicle counts, one round trip each.
    let t = Instant::now();
    let counts = ep.edge_values(traci, ids::LAST_STEP_VEHICLE_NUMBER)?;
    let live = ep.live_travel_times(traci)?;
    let h_t = ep.region_volumes(step, now_s, &counts);
    let positions = ep.fleet_positions(traci)?;
    ep.timing.traci_reads_s += t.elapsed().as_secs_f64();
    // 1 and 3: expiry and dispatch.
    let dispatch_ms = dispatch_phase(
        ep,
        traci,
        clients,
        now_s,
        &positions,
        live,
        format!("{}-{step}", ep.run),
    )
    .await?;

    // ĥ_t: the forecaster sees h_t, then predicts the next step from its window.
    let t = Instant::now();
    let forecast = match clients.forecast.as_mut() {
        Some(client) => {
            let observation = d::VolumeObservation {
                run: ep.run.clone(),
                observed: h_t.clone(),
            };
            client
                .observe_volumes(pb::ObserveVolumesRequest::from(observation))
                .await
                .map_err(|s| {
                    anyhow::anyhow!(
                        "ObserveVolumes failed at step {step}: {} ({:?})",
                        s.message(),
                        s.code()
                    )
                })?;
            let query = d::PredictQuery {
                run: ep.run.clone(),
                history: Vec::new(),
                horizon_steps: Some(1),
            };
            let response = client
                .predict(pb::PredictRequest::from(query))
                .await
                .map_err(|s| {
                    anyhow::anyhow!(
                        "Predict failed at step {step}: {} ({:?})",
                        s.message(),
                        s.code()
                    )
                })?
                .into_inner();
            let f = d::Forecast::try_from(response)
                .map_err(|e| anyhow::anyhow!("the forecaster answered an invalid forecast: {e}"))?;
            f.steps.into_iter().next()
        }
        None => None,
    };
    ep.timing.forecast_s += t.elapsed().as_secs_f64();

    // 4. Rebalance vehicles unmatched and idle longer than N.
    let t = Instant::now();
    let still_open: Vec<d::Request> = ep
        .active()
        .filter(|p| p.vehicle.is_none())
        .map(|p| p.request.clone())
        .collect();
    let open_refs: Vec<&d::Request> = still_open.iter().collect();
    let idle: Vec<usize> = (0..ep.taxis.len())
        .filter(|v| {
            let taxi = &ep.taxis[*v];
            positions[*v].is_some()
                && taxi.due_for_rebalancing(
                    now_s,
                    cfg.params.rebalance_idle_threshold_s,
                    ep.open_version,
                )
        })
        .collect();
    let observations: Vec<d::Observation> = {
        let open = ep.frame.prepare(&open_refs);
        idle.iter()
            .map(|v| ep.observation(now_s, *v, positions[*v].as_ref().expect("located"), &open))
            .collect()
    };
    let history_from = ep
        .volumes
        .len()
        .saturating_sub(cfg.params.history_steps as usize);
    let mut recent: Vec<d::RegionVolumes> = ep.volumes[history_from..].to_vec();
    recent.push(h_t.clone());
    if recent.len() > cfg.params.history_steps as usize {
        recent.remove(0);
    }
    let mut actions = Vec::new();
    if let (FleetPolicy::Rebalance(policy), false) = (&cfg.policy, idle.is_empty()) {
        let query = d::RebalanceQuery {
            run: ep.run.clone(),
            now_s,
            policy: Some(policy.clone()),
            vehicles: idle
                .iter()
                .map(|v| d::IdleVehicle {
                    vehicle: ep.taxis[*v].id.clone(),
                    position: positions[*v].clone().expect("located"),
                    idle_time_s: ep.taxis[*v].idle_time_s(now_s),
                    onboard_count: 0,
                })
                .collect(),
            open_requests: still_open.clone(),
            observations: observations.clone(),
            forecast: forecast.clone(),
            explain: cfg.explain,
            seed: cfg.seed.wrapping_mul(1_000_003).wrapping_add(step),
            recent_volumes: recent.clone(),
            observation_params: Some(ObservationParams::from(&cfg.params)),
        };
        let plan = clients
            .policy
            .rebalance(pb::RebalanceRequest::from(query))
            .await
            .map_err(|s| {
                anyhow::anyhow!(
                    "Rebalance failed at step {step}: {} ({:?})",
                    s.message(),
                    s.code()
                )
            })?
            .into_inner();
        let plan = d::RebalancePlan::try_from(plan)
            .map_err(|e| anyhow::anyhow!("the policy answered an invalid plan: {e}"))?;
        let mut decided = Vec::new();
        let state_forecast = forecast.as_ref().map_or(&h_t.volumes, |f| &f.volumes);
        let mean_forecast = state_forecast.iter().sum::<f64>() / state_forecast.len().max(1) as f64;
        for decision in &plan.decisions {
            if let (Some(alpha), Some(&v)) = (
                decision.attention_weight,
                ep.taxi_index.get(decision.vehicle.as_str()),
            ) && let Some(position) = positions[v].as_ref()
            {
                let here = ep.frame.point_of(position);
                let region = ep
                    .inputs
                    .net
                    .edge_idx(position.edge.as_str())
                    .ok()
                    .and_then(|e| ep.inputs.regions.of_edge(e));
                let congestion = region.map_or(f64::NAN, |r| {
                    state_forecast[r.0 as usize] / (mean_forecast + 1e-9)
                });
                let nearest = still_open
                    .iter()
                    .map(|r| {
                        let p = ep.frame.point_of(&r.pickup);
                        (p.x - here.x).hypot(p.y - here.y)
                    })
                    .min_by(f64::total_cmp);
                ep.attention.push(AttentionRecord {
                    step,
                    vehicle: decision.vehicle.as_str().to_owned(),
                    relative_weight: f64::from(alpha) * plan.decisions.len() as f64,
                    agents: plan.decisions.len(),
                    relative_congestion: congestion,
                    nearest_request_m: nearest,
                });
            }
            let Some(&v) = ep.taxi_index.get(decision.vehicle.as_str()) else {
                continue;
            };
            actions.push(d::AgentAction {
                vehicle: decision.vehicle.clone(),
                region: decision.target_region,
            });
            decided.push((
                decision.vehicle.clone(),
                decision.target_region,
                decision.target_edge.clone(),
            ));
            ep.taxis[v].decided_at_version = Some(ep.open_version);
            if positions[v]
                .as_ref()
                .is_some_and(|p| p.edge == decision.target_edge)
            {
                // Staying: the decision has taken effect.
                ep.taxis[v].rebalanced_at_s = Some(now_s);
                continue;
            }
            // The policy spreads one call's vehicles; vehicles sent earlier count here too,
            // so no target edge holds more than the cap (else the next free target of the
            // region, else the vehicle stays).
            let Some(target) = ep.free_target(v, decision.target_edge.as_str()) else {
                ep.taxis[v].rebalanced_at_s = Some(now_s);
                continue;
            };
            send_to(ep, traci, v, &target)?;
        }
        ep.emit(
            now_s,
            d::EventPayload::RebalanceDecided {
                policy: plan.policy,
                model_version: plan.model_version,
                decisions: decided,
            },
        );
    }
    ep.timing.rebalance_s += t.elapsed().as_secs_f64();

    // 5. Reward, transition, records.
    let t = Instant::now();
    let (vehicle_rewards, step_co2_kg) = ep.vehicle_rewards(now_s);
    let reward = ep.reward(&vehicle_rewards, step_co2_kg);
    let state = d::GlobalState {
        forecast: forecast.map_or_else(|| h_t.volumes.clone(), |f| f.volumes),
        observations,
    };
    if let Some((previous_state, previous_actions)) = ep.previous.take() {
        sinks
            .store
            .log_transition(&d::Transition {
                run: ep.run.clone(),
                step,
                state: previous_state,
                actions: previous_actions,
                reward,
                vehicle_rewards,
                next_state: state.clone(),
            })
            .await?;
    }
    ep.previous = Some((state, actions.clone()));
    sinks.store.log_region_volumes(&ep.run, &h_t).await?;
    ep.emit(now_s, d::EventPayload::RegionVolumes(h_t.clone()));
    for v in 0..ep.taxis.len() {
        if let Some(position) = positions[v].clone() {
            let onboard_count = ep
                .active()
                .filter(|p| p.vehicle == Some(v) && p.pickup_s.is_some())
                .count() as u32;
            let taxi = &ep.taxis[v];
            let payload = d::EventPayload::VehicleState {
                vehicle: taxi.id.clone(),
                position,
                speed_mps: taxi.speed_mps,
                onboard_count,
                idle_time_s: taxi.idle_time_s(now_s),
                co2_g: taxi.co2_g,
                distance_m: taxi.distance_m,
            };
            ep.emit(now_s, payload);
        }
    }
    for event in std::mem::take(&mut ep.events) {
        sinks.bus.publish(&event).await?;
    }
    ep.volumes.push(h_t);
    let (distinct_edges, max_vehicles_per_edge) = ep.occupancy();
    ep.mechanics.distinct_edges_per_step.push(distinct_edges);
    ep.mechanics.max_vehicles_per_target_edge =
        ep.mechanics.max_vehicles_per_target_edge.max(max_vehicles_per_edge);
    let served = ep.served_count;
    let record = StepRecord {
        step,
        time_s: now_s,
        requests_received: ep.received,
        requests_served: served,
        requests_rejected: ep.rejected,
        open_requests: ep.active().filter(|p| p.vehicle.is_none()).count(),
        idle_vehicles: ep
            .taxis
            .iter()
            .filter(|t| t.subscribed && t.stops.is_empty())
            .count(),
        rebalanced: actions.len(),
        fleet_co2_kg: ep.taxis.iter().map(|t| t.co2_g).sum::<f64>() / 1000.0,
        reward: reward.total,
        dispatch_ms,
        distinct_edges,
        max_vehicles_per_edge,
        rebalancing_moves: ep.mechanics.rebalancing_moves,
    };
    ep.steps.push(record);
    ep.timing.records_s += t.elapsed().as_secs_f64();
    Ok(())
}

/// Sends every vehicle whose plan changed its new stop list.
fn apply_plans(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    now_s: f64,
    vehicles: &[(usize, d::Vehicle)],
    outcome: d::DispatchOutcome,
) -> anyhow::Result<()> {
    let by_id: HashMap<&str, usize> = vehicles
        .iter()
        .map(|(v, veh)| (veh.id.as_str(), *v))
        .collect();
    for plan in outcome.plans {
        let Some(&v) = by_id.get(plan.vehicle.as_str()) else {
            anyhow::bail!(
                "the dispatcher planned for unknown vehicle '{}'",
                plan.vehicle
            );
        };
        if Episode::same_plan(&ep.taxis[v].stops, &plan.stops) || plan.stops.is_empty() {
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
        match traci.dispatch_taxi(ep.taxis[v].id.as_str(), &refs) {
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
            let Some(p) = ep.passengers.get_mut(stop.request.as_str()) else {
                continue;
            };
            if p.vehicle.is_none() && stop.kind == d::StopKind::Pickup {
                p.vehicle = Some(v);
                let planned_pickup_s = stop.planned_arrival_s.unwrap_or(now_s);
                p.planned_wait_s = Some(planned_pickup_s - p.request.request_time_s);
                p.assigned_at_s = Some(now_s);
                p.planned_pickup_s = Some(planned_pickup_s);
                ep.open_version += 1;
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
        let taxi = &mut ep.taxis[v];
        taxi.stops = plan.stops;
        taxi.idle_since_s = None;
        taxi.rebalancing_to = None;
        taxi.rebalanced_at_s = None;
        taxi.decided_at_version = None;
    }
    Ok(())
}

/// Rebalancing: route to `edge` and park there until dispatched (`dispatchTaxi` replaces the
/// stop). The stop is set before the idling stop is resumed, so SUMO's idle algorithm does not
/// park the vehicle again where it stands.
fn send_to(
    ep: &mut Episode<'_>,
    traci: &mut TraciClient,
    v: usize,
    edge: &str,
) -> anyhow::Result<()> {
    let net = &ep.inputs.net;
    let Ok(idx) = net.edge_idx(edge) else {
        tracing::warn!(edge, "rebalancing target is not on the network");
        return Ok(());
    };
    let e = net.edge(idx);
    let lane_ok = e
        .lanes
        .first()
        .is_some_and(|l| l.permissions.allows(net.routing_class()));
    let taxi_id = ep.taxis[v].id.clone();
    let result = (|| -> Result<(), TraciError> {
        traci.change_target(taxi_id.as_str(), edge)?;
        if lane_ok {
            traci.set_parking_stop(
                taxi_id.as_str(),
                edge,
                (e.length_m * 0.5).max(0.1),
                86_400.0,
            )?;
        }
        if ep.taxis[v].is_parked() {
            traci.resume(taxi_id.as_str())?;
        }
        Ok(())
    })();
    match result {
        Ok(()) => {
            ep.taxis[v].rebalancing_to = Some(edge.to_owned());
            ep.mechanics.rebalancing_moves += 1;
        }
        Err(TraciError::Sumo { message, .. }) => {
            tracing::warn!(vehicle = %taxi_id, edge, %message, "could not rebalance")
        }
        Err(e) => return Err(e.into()),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn idle_taxi(idle_since_s: f64) -> Taxi {
        let mut t = Taxi::new("taxi0", idle_since_s);
        t.subscribed = true;
        t
    }

    #[test]
    fn a_vehicle_is_offered_after_n_idle_and_not_again_until_something_changes() {
        let n = 180.0;
        let t = idle_taxi(0.0);
        assert!(!t.due_for_rebalancing(179.0, n, 0), "idle less than N");
        assert!(t.due_for_rebalancing(180.0, n, 0));

        // Told to stay (or arrived) at 200 s with the open requests at version 7.
        let mut t = idle_taxi(0.0);
        t.decided_at_version = Some(7);
        t.rebalanced_at_s = Some(200.0);
        assert!(!t.due_for_rebalancing(379.0, n, 8), "N must pass after the decision took effect");
        assert!(!t.due_for_rebalancing(1_000.0, n, 7), "nothing changed since the decision");
        assert!(t.due_for_rebalancing(380.0, n, 8), "N passed and the open requests changed");

        let mut t = idle_taxi(0.0);
        t.rebalancing_to = Some("E1".into());
        assert!(!t.due_for_rebalancing(1_000.0, n, 1), "on its way");
        let mut t = idle_taxi(0.0);
        t.idle_since_s = None;
        assert!(!t.due_for_rebalancing(1_000.0, n, 1), "serving");
    }

    #[test]
    fn the_fleets_own_vehicles_are_not_background_traffic() {
        let counts = [3.0, 1.0, 0.0, 5.0];
        // Two taxis on edge 0, one on edge 1, one on edge 2 (SUMO counted none: never negative).
        assert_eq!(
            background_counts(&counts, [0, 0, 1, 2].into_iter()),
            vec![1.0, 0.0, 0.0, 5.0]
        );
        assert_eq!(background_counts(&counts, std::iter::empty()), counts.to_vec());
    }
}
