//! The local observation o_v, built the same way by the bridge (for the transitions it logs)
//! and by the policy service (when an operator sends raw fleet state): the vehicle's location
//! normalised to the network's bounding box, τ_v / N, its on-board count, then for each of
//! the k nearest open requests (straight-line distance to the pickup) its age / W and its
//! normalised pickup and drop-off, zero-padded.
use star_domain as d;
use star_domain::ObservationParams;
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

/// An open request as observations need it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OpenRequest {
    pub request_time_s: f64,
    pub pickup: Point,
    pub dropoff: Point,
}

/// A network's frame for observations: the bounding box of its routable edges' midpoints.
#[derive(Debug, Clone)]
pub struct ObservationFrame {
    net: Arc<RoadNetwork>,
    /// Every edge's midpoint by edge index: a decision locates each vehicle and each open
    /// request, and walking an edge's shape for each was a third of a learned decision.
    midpoints: Vec<Point>,
    lo: Point,
    hi: Point,
}

impl ObservationFrame {
    pub fn new(net: Arc<RoadNetwork>) -> Self {
        let mut lo = Point {
            x: f64::INFINITY,
            y: f64::INFINITY,
        };
        let mut hi = Point {
            x: f64::NEG_INFINITY,
            y: f64::NEG_INFINITY,
        };
        let midpoints: Vec<Point> = net.edges().iter().map(|e| e.midpoint()).collect();
        for (edge, p) in net.edges().iter().zip(&midpoints) {
            if edge.in_main_component {
                (lo.x, lo.y, hi.x, hi.y) =
                    (lo.x.min(p.x), lo.y.min(p.y), hi.x.max(p.x), hi.y.max(p.y));
            }
        }
        Self {
            net,
            midpoints,
            lo,
            hi,
        }
    }

    /// An edge's midpoint; the origin for an edge the network does not have.
    pub fn point_of(&self, p: &d::Position) -> Point {
        self.net
            .edge_idx(p.edge.as_str())
            .map_or(Point { x: 0.0, y: 0.0 }, |e| self.midpoints[e.index()])
    }

    pub fn normalised(&self, p: Point) -> (f32, f32) {
        let span = |a: f64, b: f64| if b > a { b - a } else { 1.0 };
        (
            ((p.x - self.lo.x) / span(self.lo.x, self.hi.x)) as f32,
            ((p.y - self.lo.y) / span(self.lo.y, self.hi.y)) as f32,
        )
    }

    /// Each region's centroid in this frame (what TD3's target points are mapped to).
    pub fn region_points(&self, regions: &star_roadnet::Regions) -> Vec<[f32; 2]> {
        regions
            .iter()
            .map(|r| {
                let (x, y) = self.normalised(regions.centroid(r));
                [x, y]
            })
            .collect()
    }

    /// The open requests' pickup and drop-off points, once per decision step rather than once
    /// per vehicle.
    pub fn prepare(&self, open: &[&d::Request]) -> Vec<OpenRequest> {
        open.iter()
            .map(|r| OpenRequest {
                request_time_s: r.request_time_s,
                pickup: self.point_of(&r.pickup),
                dropoff: self.point_of(&r.dropoff),
            })
            .collect()
    }

    #[allow(clippy::too_many_arguments)]
    pub fn observe(
        &self,
        params: &ObservationParams,
        now_s: f64,
        vehicle: &d::VehicleId,
        position: &d::Position,
        idle_time_s: f64,
        onboard: u32,
        open: &[OpenRequest],
    ) -> d::Observation {
        let here = self.point_of(position);
        let (x, y) = self.normalised(here);
        let mut features = Vec::with_capacity(observation_dim(params.nearest_requests));
        features.extend([
            x,
            y,
            (idle_time_s / params.idle_threshold_s) as f32,
            onboard as f32,
        ]);
        // Nearest first, ties in request order: the first k of a stable sort, without sorting all.
        let mut nearest: Vec<(f64, usize, &OpenRequest)> = open
            .iter()
            .enumerate()
            .map(|(i, r)| ((r.pickup.x - here.x).hypot(r.pickup.y - here.y), i, r))
            .collect();
        let order = |a: &(f64, usize, &OpenRequest), b: &(f64, usize, &OpenRequest)| {
            a.0.total_cmp(&b.0).then(a.1.cmp(&b.1))
        };
        let k = params.nearest_requests.min(nearest.len());
        if k > 0 && k < nearest.len() {
            nearest.select_nth_unstable_by(k - 1, order);
        }
        nearest[..k].sort_by(order);
        for i in 0..params.nearest_requests {
            match nearest.get(i).filter(|_| i < k) {
                Some((_, _, r)) => {
                    let (px, py) = self.normalised(r.pickup);
                    let (dx, dy) = self.normalised(r.dropoff);
                    features.extend([
                        ((now_s - r.request_time_s) / params.max_wait_s) as f32,
                        px,
                        py,
                        dx,
                        dy,
                    ]);
                }
                None => features.extend([0.0; REQUEST_FEATURES]),
            }
        }
        d::Observation {
            vehicle: vehicle.clone(),
            features,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn net() -> Arc<RoadNetwork> {
        // Two edges of a line: a (0,0)→(100,0) and b (100,0)→(200,0), both ways.
        let xml = r#"<net>
  <edge id="a" from="j0" to="j1"><lane id="a_0" index="0" speed="10" length="100" shape="0,0 100,0"/></edge>
  <edge id="b" from="j1" to="j2"><lane id="b_0" index="0" speed="10" length="100" shape="100,0 200,0"/></edge>
  <edge id="-b" from="j2" to="j1"><lane id="-b_0" index="0" speed="10" length="100" shape="200,0 100,0"/></edge>
  <edge id="-a" from="j1" to="j0"><lane id="-a_0" index="0" speed="10" length="100" shape="100,0 0,0"/></edge>
  <junction id="j0" type="priority" x="0" y="0"/><junction id="j1" type="priority" x="100" y="0"/><junction id="j2" type="priority" x="200" y="0"/>
  <connection from="a" to="b" fromLane="0" toLane="0"/><connection from="b" to="-b" fromLane="0" toLane="0"/>
  <connection from="-b" to="-a" fromLane="0" toLane="0"/><connection from="-a" to="a" fromLane="0" toLane="0"/>
</net>"#;
        Arc::new(RoadNetwork::from_xml("line", xml, star_roadnet::VehicleClass::TAXI).unwrap())
    }

    fn request(id: &str, t: f64, pickup: &str, dropoff: &str) -> d::Request {
        d::Request {
            id: d::RequestId(id.into()),
            request_time_s: t,
            pickup: d::Position::new(pickup, 1.0),
            dropoff: d::Position::new(dropoff, 1.0),
            passengers: 1,
        }
    }

    #[test]
    fn observation_lists_the_nearest_requests_first_and_pads_the_rest() {
        let frame = ObservationFrame::new(net());
        let params = ObservationParams {
            idle_threshold_s: 100.0,
            max_wait_s: 200.0,
            nearest_requests: 3,
        };
        let open = [
            request("far", 0.0, "b", "a"),
            request("near", 50.0, "a", "b"),
        ];
        let prepared = frame.prepare(&open.iter().collect::<Vec<_>>());
        let o = frame.observe(
            &params,
            100.0,
            &d::VehicleId("v".into()),
            &d::Position::new("a", 1.0),
            50.0,
            2,
            &prepared,
        );
        assert_eq!(o.features.len(), observation_dim(3));
        // Midpoints: a at x = 50, b at x = 150; the bounding box spans 50..150.
        assert_eq!(&o.features[..4], &[0.0, 0.0, 0.5, 2.0]);
        assert_eq!(
            &o.features[4..9],
            &[0.25, 0.0, 0.0, 1.0, 0.0],
            "the request at the vehicle's edge comes first"
        );
        assert_eq!(&o.features[9..14], &[0.5, 1.0, 0.0, 0.0, 0.0]);
        assert_eq!(
            &o.features[14..],
            &[0.0; 5],
            "a missing third request is zeros"
        );
    }
}
