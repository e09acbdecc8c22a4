//! The local observation o_v, built the same way by the bridge (for the transitions it logs)
//! and by this service (when an operator sends raw fleet state): the vehicle's location
//! normalised to the network's bounding box, τ_v / N, its on-board count, then for each of
//! the k nearest open requests (straight-line distance to the pickup) its age / W and its
//! normalised pickup and drop-off, zero-padded.
use star_domain as d;
use star_roadnet::{Point, RoadNetwork};
use std::sync::Arc;

/// Features per request slot: age / W, pickup x, y, drop-off x, y.
pub const REQUEST_FEATURES: usize = 5;
/// Features before the request slots: x, y, τ_v / N, on-board count.
pub const VEHICLE_FEATURES: usize = 4;

/// Length of o_v for `nearest_requests` slots.
pub fn observation_dim(nearest_requests: usize) -> usize {
    VEHICLE_FEATURES + REQUEST_FEATURES * nearest_requests
}

/// The normalisation constants of o_v.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObservationParams {
    /// N: the idle time after which a vehicle is rebalanced, seconds.
    pub idle_threshold_s: f64,
    /// W: the maximum wait, seconds.
    pub max_wait_s: f64,
    /// k: request slots.
    pub nearest_requests: usize,
}

impl Default for ObservationParams {
    fn default() -> Self {
        let params = d::StarParameters::default();
        Self { idle_threshold_s: params.rebalance_idle_threshold_s, max_wait_s: params.limits.max_wait_s, nearest_requests: params.nearest_requests as usize }
    }
}

/// A network's frame for observations: the bounding box of its routable edges' midpoints.
#[derive(Debug, Clone)]
pub struct ObservationFrame {
    net: Arc<RoadNetwork>,
    lo: Point,
    hi: Point,
}

impl ObservationFrame {
    pub fn new(net: Arc<RoadNetwork>) -> Self {
        let mut lo = Point { x: f64::INFINITY, y: f64::INFINITY };
        let mut hi = Point { x: f64::NEG_INFINITY, y: f64::NEG_INFINITY };
        for edge in net.edges().iter().filter(|e| e.in_main_component) {
            let p = edge.midpoint();
            (lo.x, lo.y, hi.x, hi.y) = (lo.x.min(p.x), lo.y.min(p.y), hi.x.max(p.x), hi.y.max(p.y));
        }
        Self { net, lo, hi }
    }

    /// An edge's midpoint; the origin for an edge the network does not have.
    pub fn point_of(&self, p: &d::Position) -> Point {
        self.net.edge_idx(p.edge.as_str()).map_or(Point { x: 0.0, y: 0.0 }, |e| self.net.edge(e).midpoint())
    }

    pub fn normalised(&self, p: Point) -> (f32, f32) {
        let span = |a: f64, b: f64| if b > a { b - a } else { 1.0 };
        (((p.x - self.lo.x) / span(self.lo.x, self.hi.x)) as f32, ((p.y - self.lo.y) / span(self.lo.y, self.hi.y)) as f32)
    }

    pub fn observe(
        &self,
        params: &ObservationParams,
        now_s: f64,
        vehicle: &d::VehicleId,
        position: &d::Position,
        idle_time_s: f64,
        onboard: u32,
        open: &[&d::Request],
    ) -> d::Observation {
        let here = self.point_of(position);
        let (x, y) = self.normalised(here);
        let mut features = Vec::with_capacity(observation_dim(params.nearest_requests));
        features.extend([x, y, (idle_time_s / params.idle_threshold_s) as f32, onboard as f32]);
        let mut nearest: Vec<(f64, &d::Request)> = open
            .iter()
            .map(|r| {
                let p = self.point_of(&r.pickup);
                ((p.x - here.x).hypot(p.y - here.y), *r)
            })
            .collect();
        nearest.sort_by(|a, b| a.0.total_cmp(&b.0));
        for i in 0..params.nearest_requests {
            match nearest.get(i) {
                Some((_, r)) => {
                    let (px, py) = self.normalised(self.point_of(&r.pickup));
                    let (dx, dy) = self.normalised(self.point_of(&r.dropoff));
                    features.extend([((now_s - r.request_time_s) / params.max_wait_s) as f32, px, py, dx, dy]);
                }
                None => features.extend([0.0; REQUEST_FEATURES]),
            }
        }
        d::Observation { vehicle: vehicle.clone(), features }
    }
}
