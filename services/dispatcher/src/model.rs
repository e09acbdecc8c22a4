//! A dispatch problem resolved against the road network: positions as edge indices, every
//! request (new, assigned, on board) in one table, and the travel-time oracle to use.
use star_domain as d;
use star_roadnet::{EdgeIdx, RoadNetwork, TravelTimeOracle};

/// A position on the routable graph.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pt {
    pub edge: EdgeIdx,
    pub offset_m: f64,
}

/// Index into [`Instance::requests`].
pub type Rq = usize;

#[derive(Debug, Clone)]
pub struct Req {
    pub id: d::RequestId,
    pub pickup: Pt,
    pub dropoff: Pt,
    pub passengers: u32,
    pub request_time_s: f64,
    /// Direct (shortest) ride time pickup → drop-off.
    pub direct_s: f64,
    /// Pickup deadline: request time + W.
    pub latest_pickup_s: f64,
    /// Longest allowed ride: direct time + T.
    pub max_ride_s: f64,
    /// Set for passengers already on board.
    pub picked_up_at_s: Option<f64>,
}

#[derive(Debug, Clone)]
pub struct Veh {
    pub id: d::VehicleId,
    pub position: Pt,
    pub capacity: u32,
    pub onboard: Vec<Rq>,
    /// Assigned earlier, not yet picked up: they stay with this vehicle (Eq. 3).
    pub assigned: Vec<Rq>,
}

/// Travel times and CO2 between positions, from one oracle.
pub struct Travel<'a> {
    pub net: &'a RoadNetwork,
    pub oracle: &'a (dyn TravelTimeOracle + 'a),
}

impl std::fmt::Debug for Travel<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Travel")
    }
}

impl Travel<'_> {
    pub fn time(&self, a: Pt, b: Pt) -> Option<f64> {
        self.net
            .travel_time(self.oracle, (a.edge, a.offset_m), (b.edge, b.offset_m))
    }

    /// Expected CO2 (g) of driving the fastest path from `a` to `b`.
    pub fn co2(&self, a: Pt, b: Pt) -> Option<f64> {
        let w = self.oracle.weights();
        let la = self.net.edge(a.edge).length_m;
        let lb = self.net.edge(b.edge).length_m;
        if a.edge == b.edge && b.offset_m >= a.offset_m {
            return Some((b.offset_m - a.offset_m) / la * f64::from(w.co2_g(a.edge)));
        }
        let between = self.oracle.edge_to_edge_co2_g(a.edge, b.edge)?;
        Some(
            (la - a.offset_m).max(0.0) / la * f64::from(w.co2_g(a.edge))
                + f64::from(between)
                + b.offset_m.min(lb) / lb * f64::from(w.co2_g(b.edge)),
        )
    }
}

/// Everything a solver needs about one call.
#[derive(Debug, Clone)]
pub struct Instance {
    pub now_s: f64,
    pub limits: d::ServiceLimits,
    pub requests: Vec<Req>,
    pub vehicles: Vec<Veh>,
    /// New, unassigned requests (indices into `requests`), in input order.
    pub open: Vec<Rq>,
    pub tie_break: d::TieBreak,
}
