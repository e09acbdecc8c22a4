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
    VehicleState {
        vehicle: VehicleId,
        position: Position,
        speed_mps: f64,
        onboard_count: u32,
        idle_time_s: f64,
        co2_g: f64,
        distance_m: f64,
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
}
