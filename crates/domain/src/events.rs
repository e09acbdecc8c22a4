use crate::{EdgeId, Position, RegionVolumes, Request, RequestId, RunId, VehicleId};
use serde::{Deserialize, Serialize};

/// One event on the bus. `sequence` is strictly increasing per run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Event {
    pub run: RunId,
    pub sequence: u64,
    pub sim_time_s: f64,
    pub payload: EventPayload,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum RejectionReason {
    WaitExceeded,
    Infeasible,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum EventPayload {
    /// The run's conditions, its first event: what a consumer needs to draw and read it.
    RunStarted(RunStarted),
    VehicleState {
        vehicle: VehicleId,
        position: Position,
        speed_mps: f64,
        onboard_count: u32,
        idle_time_s: f64,
        co2_g: f64,
        distance_m: f64,
        /// What the vehicle is doing (what its CO2 is booked to).
        duty: FleetDuty,
        /// Its planned stops, in order.
        planned_stops: Vec<Position>,
    },
    RequestCreated(Request),
    RequestAssigned {
        request: RequestId,
        vehicle: VehicleId,
        planned_pickup_s: f64,
    },
    RequestPickedUp {
        request: RequestId,
        vehicle: VehicleId,
        wait_s: f64,
    },
    RequestDroppedOff {
        request: RequestId,
        vehicle: VehicleId,
        ride_time_s: f64,
        direct_time_s: f64,
    },
    RequestRejected {
        request: RequestId,
        reason: RejectionReason,
    },
    RegionVolumes(RegionVolumes),
    RebalanceDecided {
        policy: String,
        model_version: String,
        decisions: Vec<(VehicleId, u32, EdgeId)>,
    },
    /// A decision step ended: its row of the per-step series, the step's last event.
    StepCompleted(StepRecord),
}

/// What a fleet vehicle is doing while it emits: where the fleet's CO2 goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FleetDuty {
    /// At least one passenger on board.
    Occupied,
    /// Empty, driving to an assigned pickup.
    ToPickup,
    /// On a rebalancing trip (set by the policy, until it reaches its target edge).
    Rebalancing,
    /// No request and no rebalancing target: parked, cruising, or on the way to park.
    Idle,
}

/// The conditions of a run, as its first event states them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunStarted {
    /// The SUMO network file the run simulates, as the bridge opened it.
    pub network_file: String,
    pub policy: String,
    pub fleet_size: u32,
    pub seed: u64,
    /// The run's `IdleMode`, by name.
    pub idle_mode: String,
    pub begin_s: f64,
    pub end_s: f64,
    /// The wait limit W, seconds.
    pub max_wait_s: f64,
    /// The regions' centroids in the network's x/y: every edge belongs to the nearest.
    pub region_centroids: Vec<(f64, f64)>,
}

/// One decision step of the per-step time series (a row of `steps.csv`, plus the fleet's
/// CO2 so far by duty).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    pub step: u64,
    pub time_s: f64,
    pub requests_received: u64,
    pub requests_served: u64,
    pub requests_rejected: u64,
    pub open_requests: u64,
    pub idle_vehicles: u64,
    pub rebalanced: u64,
    pub fleet_co2_kg: f64,
    pub reward: f64,
    pub dispatch_ms: f64,
    /// Distinct edges holding a fleet vehicle.
    pub distinct_edges: u64,
    /// Most idle vehicles parked at or heading to one edge.
    pub max_vehicles_per_edge: u64,
    /// Rebalancing trips started so far.
    pub rebalancing_moves: u64,
    /// The fleet's CO2 so far by duty, kg (they sum to `fleet_co2_kg`).
    pub occupied_co2_kg: f64,
    pub to_pickup_co2_kg: f64,
    pub rebalancing_co2_kg: f64,
    pub idle_co2_kg: f64,
    /// The fleet's odometers so far, summed, km.
    pub fleet_distance_km: f64,
    /// Kilometres driven idle so far (cruising, or on the way to park), all vehicles.
    pub idle_km: f64,
    /// Mean wait of the passengers picked up so far, seconds (none before the first).
    pub mean_wait_s: Option<f64>,
    /// Mean travel delay (ride − direct trip) of the passengers delivered so far, seconds.
    pub mean_delay_s: Option<f64>,
    /// ĥ_t the policy was given this step, per region (h_t itself without a forecaster).
    pub forecast: Vec<f64>,
    /// System CO2 per request so far: the fleet's CO2 plus the requests rejected so far
    /// driven by conventional for-hire cars, over the requests received (the run's
    /// `system_co2_per_request_kg`, with the requests still open counted as neither).
    pub system_co2_per_request_kg: Option<f64>,
    /// Fleet CO2 per direct km of the passengers picked up so far, kg.
    pub co2_per_passenger_km_kg: Option<f64>,
}

impl StepRecord {
    pub const CSV_HEADER: &'static str = "step,time_s,requests_received,requests_served,requests_rejected,open_requests,idle_vehicles,rebalanced,fleet_co2_kg,reward,dispatch_ms,distinct_edges,max_vehicles_per_edge,rebalancing_moves";

    /// The `steps.csv` row (the CO2 by duty is not in it: the file's columns are fixed).
    pub fn csv_row(&self) -> String {
        format!(
            "{},{:.0},{},{},{},{},{},{},{:.4},{:.4},{:.1},{},{},{}",
            self.step,
            self.time_s,
            self.requests_received,
            self.requests_served,
            self.requests_rejected,
            self.open_requests,
            self.idle_vehicles,
            self.rebalanced,
            self.fleet_co2_kg,
            self.reward,
            self.dispatch_ms,
            self.distinct_edges,
            self.max_vehicles_per_edge,
            self.rebalancing_moves
        )
    }
}
