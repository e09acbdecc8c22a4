use crate::{EdgeId, RequestId, VehicleId};
use serde::{Deserialize, Serialize};

/// A point on the road network: an edge and the distance from its start, metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Position {
    pub edge: EdgeId,
    pub offset_m: f64,
}

impl Position {
    pub fn new(edge: impl Into<String>, offset_m: f64) -> Self {
        Self {
            edge: EdgeId(edge.into()),
            offset_m,
        }
    }
}

/// A ride request as the operator received it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Request {
    pub id: RequestId,
    pub request_time_s: f64,
    pub pickup: Position,
    pub dropoff: Position,
    /// Seats needed, 1 ..= [`Request::MAX_PASSENGERS`].
    pub passengers: u32,
}

impl Request {
    /// The most seats one request may ask for: a bus, not a number that overflows a sum.
    pub const MAX_PASSENGERS: u32 = 64;
}

/// A request already in a vehicle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OnboardRequest {
    pub request: Request,
    pub pickup_time_s: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum StopKind {
    Pickup,
    Dropoff,
}

/// One stop of a vehicle's plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stop {
    pub request: RequestId,
    pub kind: StopKind,
    pub position: Position,
    /// Planned arrival; `None` when not planned yet.
    pub planned_arrival_s: Option<f64>,
}

/// A fleet vehicle as the dispatcher sees it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    pub id: VehicleId,
    pub position: Position,
    pub capacity: u32,
    pub onboard: Vec<OnboardRequest>,
    /// Assigned earlier, not yet picked up: stays with this vehicle (Eq. 3).
    pub assigned: Vec<Request>,
    pub planned_stops: Vec<Stop>,
}

impl Vehicle {
    /// The most seats a vehicle may have (a bus).
    pub const MAX_CAPACITY: u32 = 64;

    /// Seats taken by passengers on board, summed without overflow whatever they claim.
    pub fn seats_taken(&self) -> u64 {
        self.onboard
            .iter()
            .map(|o| u64::from(o.request.passengers))
            .sum()
    }
}
