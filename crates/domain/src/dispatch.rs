use crate::{EdgeId, Request, RequestId, ServiceLimits, Stop, Vehicle, VehicleId};
use serde::{Deserialize, Serialize};
use std::time::Duration;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum DispatchMethod {
    /// Shareability graph, trip enumeration and an ILP (Alonso-Mora et al. 2017).
    #[default]
    Exact,
    /// The paper's GR baseline.
    Greedy,
    /// The public reference heuristic.
    Reference,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum TieBreak {
    #[default]
    Co2,
    TravelTime,
}

/// Live travel time of one edge.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EdgeTravelTime {
    pub edge: EdgeId,
    pub travel_time_s: f64,
}

/// One call of the dispatcher: the fleet, the open requests and how to solve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DispatchProblem {
    pub now_s: f64,
    pub vehicles: Vec<Vehicle>,
    pub requests: Vec<Request>,
    pub limits: ServiceLimits,
    /// `None`: the server default.
    pub time_budget: Option<Duration>,
    pub method: DispatchMethod,
    pub tie_break: TieBreak,
    pub edge_travel_times: Vec<EdgeTravelTime>,
    /// `None`: do not cache the travel-time table built from `edge_travel_times`.
    pub travel_time_version: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehiclePlan {
    pub vehicle: VehicleId,
    pub stops: Vec<Stop>,
    pub expected_co2_g: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum UnassignedReason {
    NoFeasibleVehicle,
    NotSelected,
    BudgetExhausted,
}

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub enum AssignmentOutcome {
    Assigned(VehicleId),
    Unassigned(UnassignedReason),
}

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RequestAssignment {
    pub request: RequestId,
    pub outcome: AssignmentOutcome,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolverStats {
    pub method: DispatchMethod,
    pub solve_time_ms: f64,
    pub optimal: bool,
    pub timed_out: bool,
    /// `None` when unknown.
    pub optimality_gap: Option<f64>,
    pub shareable_pairs: u64,
    pub trips_enumerated: u64,
    pub requests_served: u32,
    pub total_expected_co2_g: f64,
}

/// The dispatcher's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DispatchOutcome {
    pub plans: Vec<VehiclePlan>,
    pub assignments: Vec<RequestAssignment>,
    pub stats: SolverStats,
}
