//! What the page draws, built from a run's events: one [`Frame`] per decision step (the
//! bridge's `StepCompleted`), whether the events come live from a bus or from a recording.
//! Positions are turned into the network's own x/y here, once, so the page only draws.
use serde::Serialize;
use star_domain::{
    Event, EventPayload, FleetDuty, Position, RequestId, RunStarted, StepRecord, VehicleId,
};
use star_roadnet::{Point, RoadNetwork};
use std::collections::BTreeMap;

/// A vehicle moving slower than this with no duty is standing, not cruising (m/s).
const MOVING_MPS: f64 = 0.5;

/// What a vehicle is doing, as the page colours it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum VehicleStatus {
    /// No request, no target, standing (parked, or idling at the curb).
    Parked,
    /// No request, no target, driving (cruising, or on its way to park).
    Cruising,
    Rebalancing,
    ToPickup,
    Occupied,
}

impl VehicleStatus {
    pub const ALL: [VehicleStatus; 5] = [
        Self::Parked,
        Self::Cruising,
        Self::Rebalancing,
        Self::ToPickup,
        Self::Occupied,
    ];

    fn of(duty: FleetDuty, speed_mps: f64) -> Self {
        match duty {
            FleetDuty::Occupied => Self::Occupied,
            FleetDuty::ToPickup => Self::ToPickup,
            FleetDuty::Rebalancing => Self::Rebalancing,
            FleetDuty::Idle if speed_mps > MOVING_MPS => Self::Cruising,
            FleetDuty::Idle => Self::Parked,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VehicleView {
    pub id: String,
    pub x: f32,
    pub y: f32,
    pub status: VehicleStatus,
    pub onboard: u32,
    /// Its planned stops in order, as x/y.
    pub stops: Vec<[f32; 2]>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RequestView {
    pub id: String,
    pub x: f32,
    pub y: f32,
    /// Seconds since the request was made.
    pub wait_s: f64,
    /// A vehicle is on its way.
    pub assigned: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MoveView {
    pub vehicle: String,
    pub from: [f32; 2],
    pub to: [f32; 2],
    pub region: u32,
}

/// The fleet and its requests at the end of one decision step.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Frame {
    /// 0, 1, … in the run's order (the slider's position).
    pub index: usize,
    pub time_s: f64,
    /// The step's row of `steps.csv`, with the CO2 by duty so far.
    pub record: StepRecord,
    pub vehicles: Vec<VehicleView>,
    /// Vehicles per status.
    pub status_counts: BTreeMap<VehicleStatus, usize>,
    /// Requests not yet picked up.
    pub requests: Vec<RequestView>,
    /// Rebalancing moves decided in this step.
    pub moves: Vec<MoveView>,
    /// Background vehicles per km per region (h_t).
    pub volumes: Vec<f64>,
    pub policy: String,
    pub model_version: String,
}

#[derive(Debug)]
struct VehicleLast {
    position: Position,
    speed_mps: f64,
    duty: FleetDuty,
    onboard: u32,
    stops: Vec<Position>,
}

#[derive(Debug)]
struct OpenRequest {
    pickup: Position,
    request_time_s: f64,
    assigned: bool,
}

/// Turns a run's events, in order, into frames.
#[derive(Debug)]
pub struct FrameBuilder<'n> {
    net: &'n RoadNetwork,
    vehicles: BTreeMap<VehicleId, VehicleLast>,
    requests: BTreeMap<RequestId, OpenRequest>,
    moves: Vec<MoveView>,
    volumes: Vec<f64>,
    policy: String,
    model_version: String,
    frames: usize,
    header: Option<RunStarted>,
}

impl<'n> FrameBuilder<'n> {
    pub fn new(net: &'n RoadNetwork) -> Self {
        Self {
            net,
            vehicles: BTreeMap::new(),
            requests: BTreeMap::new(),
            moves: Vec::new(),
            volumes: Vec::new(),
            policy: String::new(),
            model_version: String::new(),
            frames: 0,
            header: None,
        }
    }

    /// The run's `RunStarted`, once it has been seen.
    pub fn header(&self) -> Option<&RunStarted> {
        self.header.as_ref()
    }

    /// Takes one event; returns the frame it completes, if it ends a step.
    pub fn push(&mut self, event: &Event) -> Option<Frame> {
        match &event.payload {
            EventPayload::RunStarted(h) => {
                self.policy.clone_from(&h.policy);
                self.header = Some(h.clone());
            }
            EventPayload::VehicleState {
                vehicle,
                position,
                speed_mps,
                onboard_count,
                duty,
                planned_stops,
                ..
            } => {
                self.vehicles.insert(
                    vehicle.clone(),
                    VehicleLast {
                        position: position.clone(),
                        speed_mps: *speed_mps,
                        duty: *duty,
                        onboard: *onboard_count,
                        stops: planned_stops.clone(),
                    },
                );
            }
            EventPayload::RequestCreated(r) => {
                self.requests.insert(
                    r.id.clone(),
                    OpenRequest {
                        pickup: r.pickup.clone(),
                        request_time_s: r.request_time_s,
                        assigned: false,
                    },
                );
            }
            EventPayload::RequestAssigned { request, .. } => {
                if let Some(r) = self.requests.get_mut(request) {
                    r.assigned = true;
                }
            }
            EventPayload::RequestPickedUp { request, .. }
            | EventPayload::RequestRejected { request, .. } => {
                self.requests.remove(request);
            }
            EventPayload::RequestDroppedOff { .. } => {}
            EventPayload::RegionVolumes(v) => self.volumes.clone_from(&v.volumes),
            EventPayload::RebalanceDecided {
                policy,
                model_version,
                decisions,
            } => {
                self.policy.clone_from(policy);
                self.model_version.clone_from(model_version);
                for (vehicle, region, edge) in decisions {
                    let from = self
                        .vehicles
                        .get(vehicle)
                        .and_then(|v| self.xy(&v.position));
                    let to = self.xy(&Position {
                        edge: edge.clone(),
                        offset_m: f64::NAN,
                    });
                    if let (Some(from), Some(to)) = (from, to) {
                        self.moves.push(MoveView {
                            vehicle: vehicle.0.clone(),
                            from,
                            to,
                            region: *region,
                        });
                    }
                }
            }
            EventPayload::StepCompleted(record) => {
                return Some(self.frame(event.sim_time_s, record));
            }
        }
        None
    }

    fn frame(&mut self, now_s: f64, record: &StepRecord) -> Frame {
        let vehicles: Vec<VehicleView> = self
            .vehicles
            .iter()
            .filter_map(|(id, v)| {
                let [x, y] = self.xy(&v.position)?;
                Some(VehicleView {
                    id: id.0.clone(),
                    x,
                    y,
                    status: VehicleStatus::of(v.duty, v.speed_mps),
                    onboard: v.onboard,
                    stops: v.stops.iter().filter_map(|s| self.xy(s)).collect(),
                })
            })
            .collect();
        let mut status_counts: BTreeMap<VehicleStatus, usize> =
            VehicleStatus::ALL.iter().map(|s| (*s, 0)).collect();
        for v in &vehicles {
            *status_counts.entry(v.status).or_default() += 1;
        }
        let requests = self
            .requests
            .iter()
            .filter_map(|(id, r)| {
                let [x, y] = self.xy(&r.pickup)?;
                Some(RequestView {
                    id: id.0.clone(),
                    x,
                    y,
                    wait_s: (now_s - r.request_time_s).max(0.0),
                    assigned: r.assigned,
                })
            })
            .collect();
        let frame = Frame {
            index: self.frames,
            time_s: now_s,
            record: record.clone(),
            vehicles,
            status_counts,
            requests,
            moves: std::mem::take(&mut self.moves),
            volumes: self.volumes.clone(),
            policy: self.policy.clone(),
            model_version: self.model_version.clone(),
        };
        self.frames += 1;
        frame
    }

    /// A position as network x/y; an offset that is not a number means the edge's middle.
    fn xy(&self, p: &Position) -> Option<[f32; 2]> {
        let idx = self.net.edge_idx(&p.edge.0).ok()?;
        let edge = self.net.edge(idx);
        let offset = if p.offset_m.is_finite() {
            p.offset_m
        } else {
            edge.length_m / 2.0
        };
        let Point { x, y } = edge.point_at(offset);
        Some([x as f32, y as f32])
    }
}

/// The network as the page draws it: every edge the fleet may drive, with its region.
#[derive(Debug, Clone, Serialize)]
pub struct NetworkView {
    /// min x, min y, max x, max y of the drawn edges (network metres).
    pub bounds: [f32; 4],
    /// Each edge's shape, flattened x0, y0, x1, y1, … and rounded to 0.1 m.
    pub edges: Vec<Vec<f32>>,
    /// Each edge's region (index into the step's volumes), or -1 without regions.
    pub edge_regions: Vec<i32>,
    pub regions: usize,
}

impl NetworkView {
    /// The routable edges of `net`, with the region of each edge nearest to `centroids`
    /// (how the bridge assigns edges to regions).
    pub fn new(net: &RoadNetwork, centroids: &[(f64, f64)]) -> Self {
        let mut bounds = [
            f32::INFINITY,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NEG_INFINITY,
        ];
        let mut edges = Vec::new();
        let mut edge_regions = Vec::new();
        for edge in net
            .edges()
            .iter()
            .filter(|e| e.routable && !e.id.starts_with(':'))
        {
            let mut flat = Vec::with_capacity(edge.shape().len() * 2);
            for p in edge.shape() {
                let (x, y) = (round(p.x), round(p.y));
                bounds = [
                    bounds[0].min(x),
                    bounds[1].min(y),
                    bounds[2].max(x),
                    bounds[3].max(y),
                ];
                flat.extend([x, y]);
            }
            let m = edge.midpoint();
            let region = centroids
                .iter()
                .enumerate()
                .min_by(|(_, a), (_, b)| {
                    let da = (a.0 - m.x).powi(2) + (a.1 - m.y).powi(2);
                    let db = (b.0 - m.x).powi(2) + (b.1 - m.y).powi(2);
                    da.total_cmp(&db)
                })
                .map_or(-1, |(i, _)| i as i32);
            edges.push(flat);
            edge_regions.push(region);
        }
        if edges.is_empty() {
            bounds = [0.0, 0.0, 1.0, 1.0];
        }
        Self {
            bounds,
            edges,
            edge_regions,
            regions: centroids.len(),
        }
    }
}

fn round(v: f64) -> f32 {
    ((v * 10.0).round() / 10.0) as f32
}

/// Every frame of a run's events (a recording), and its header.
pub fn frames_of(net: &RoadNetwork, events: &[Event]) -> (Option<RunStarted>, Vec<Frame>) {
    let mut builder = FrameBuilder::new(net);
    let frames = events.iter().filter_map(|e| builder.push(e)).collect();
    (builder.header().cloned(), frames)
}

/// The network file a run's header names, if the header is there.
pub fn network_file(events: &[Event]) -> Option<String> {
    events.iter().find_map(|e| match &e.payload {
        EventPayload::RunStarted(h) => Some(h.network_file.clone()),
        _ => None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use star_domain::{Request, RunId, VehicleId};

    /// A one-way line a → b → c, each edge 100 m along the x axis.
    fn line() -> RoadNetwork {
        let xml = r#"<net>
  <location netOffset="0,0" convBoundary="0,0,300,0" origBoundary="0,0,300,0" projParameter="!"/>
  <edge id="a" from="n0" to="n1"><lane id="a_0" index="0" speed="10" length="100" shape="0,0 100,0"/></edge>
  <edge id="b" from="n1" to="n2"><lane id="b_0" index="0" speed="10" length="100" shape="100,0 200,0"/></edge>
  <edge id="c" from="n2" to="n3"><lane id="c_0" index="0" speed="10" length="100" shape="200,0 300,0"/></edge>
  <junction id="n0" type="dead_end" x="0" y="0"/>
  <junction id="n1" type="priority" x="100" y="0"/>
  <junction id="n2" type="priority" x="200" y="0"/>
  <junction id="n3" type="dead_end" x="300" y="0"/>
  <connection from="a" to="b" fromLane="0" toLane="0"/>
  <connection from="b" to="c" fromLane="0" toLane="0"/>
</net>"#;
        RoadNetwork::from_xml("line", xml, star_roadnet::VehicleClass::TAXI).unwrap()
    }

    fn event(sequence: u64, t: f64, payload: EventPayload) -> Event {
        Event {
            run: RunId("r".into()),
            sequence,
            sim_time_s: t,
            payload,
        }
    }

    fn vehicle(
        id: &str,
        edge: &str,
        offset_m: f64,
        speed_mps: f64,
        duty: FleetDuty,
    ) -> EventPayload {
        EventPayload::VehicleState {
            vehicle: VehicleId(id.into()),
            position: Position::new(edge, offset_m),
            speed_mps,
            onboard_count: u32::from(duty == FleetDuty::Occupied),
            idle_time_s: 0.0,
            co2_g: 0.0,
            distance_m: 0.0,
            duty,
            planned_stops: vec![Position::new("c", 50.0)],
        }
    }

    fn record(step: u64, served: u64) -> StepRecord {
        StepRecord {
            step,
            time_s: 90.0 * step as f64,
            requests_received: 2,
            requests_served: served,
            requests_rejected: 0,
            open_requests: 1,
            idle_vehicles: 1,
            rebalanced: 1,
            fleet_co2_kg: 1.0,
            reward: -1.0,
            dispatch_ms: 3.0,
            distinct_edges: 2,
            max_vehicles_per_edge: 1,
            rebalancing_moves: 1,
            occupied_co2_kg: 0.5,
            to_pickup_co2_kg: 0.2,
            rebalancing_co2_kg: 0.2,
            idle_co2_kg: 0.1,
            fleet_distance_km: 3.0,
            idle_km: 0.5,
            mean_wait_s: Some(60.0),
            mean_delay_s: None,
            forecast: vec![1.0, 2.0],
            system_co2_per_request_kg: Some(0.8),
            co2_per_passenger_km_kg: Some(0.3),
        }
    }

    fn request(id: &str, t: f64, edge: &str) -> EventPayload {
        EventPayload::RequestCreated(Request {
            id: RequestId(id.into()),
            request_time_s: t,
            pickup: Position::new(edge, 25.0),
            dropoff: Position::new("c", 10.0),
            passengers: 1,
        })
    }

    #[test]
    fn a_step_shows_each_vehicle_where_it_is_doing_what_it_does() {
        let net = line();
        let events = [
            event(
                1,
                0.0,
                EventPayload::RunStarted(RunStarted {
                    network_file: "line.net.xml".into(),
                    policy: "ha".into(),
                    fleet_size: 3,
                    seed: 1,
                    idle_mode: "cruise".into(),
                    begin_s: 0.0,
                    end_s: 180.0,
                    max_wait_s: 180.0,
                    region_centroids: vec![(50.0, 0.0), (250.0, 0.0)],
                }),
            ),
            event(2, 10.0, request("q1", 10.0, "a")),
            event(3, 20.0, request("q2", 20.0, "b")),
            event(
                4,
                30.0,
                EventPayload::RequestAssigned {
                    request: RequestId("q2".into()),
                    vehicle: VehicleId("v2".into()),
                    planned_pickup_s: 60.0,
                },
            ),
            event(5, 90.0, vehicle("v1", "a", 50.0, 0.0, FleetDuty::Idle)),
            event(6, 90.0, vehicle("v2", "b", 25.0, 8.0, FleetDuty::ToPickup)),
            event(7, 90.0, vehicle("v3", "c", 100.0, 6.0, FleetDuty::Idle)),
            event(8, 90.0, EventPayload::StepCompleted(record(1, 0))),
            event(
                9,
                150.0,
                EventPayload::RequestPickedUp {
                    request: RequestId("q2".into()),
                    vehicle: VehicleId("v2".into()),
                    wait_s: 130.0,
                },
            ),
            event(
                10,
                170.0,
                EventPayload::RebalanceDecided {
                    policy: "ha".into(),
                    model_version: "heuristic".into(),
                    decisions: vec![(VehicleId("v1".into()), 1, star_domain::EdgeId("c".into()))],
                },
            ),
            event(
                11,
                180.0,
                vehicle("v2", "c", 10.0, 8.0, FleetDuty::Occupied),
            ),
            event(12, 180.0, EventPayload::StepCompleted(record(2, 1))),
        ];
        let (header, frames) = frames_of(&net, &events);
        assert_eq!(header.unwrap().fleet_size, 3);
        assert_eq!(frames.len(), 2, "one frame per completed step");

        let first = &frames[0];
        assert_eq!((first.index, first.time_s, first.record.step), (0, 90.0, 1));
        let at = |f: &Frame, id: &str| f.vehicles.iter().find(|v| v.id == id).cloned().unwrap();
        let v1 = at(first, "v1");
        assert_eq!((v1.x, v1.y, v1.status), (50.0, 0.0, VehicleStatus::Parked));
        assert_eq!(v1.stops, vec![[250.0, 0.0]], "planned stops as x/y");
        assert_eq!(at(first, "v2").status, VehicleStatus::ToPickup);
        let v3 = at(first, "v3");
        assert_eq!(
            (v3.x, v3.status),
            (300.0, VehicleStatus::Cruising),
            "idle and moving"
        );
        assert_eq!(first.status_counts[&VehicleStatus::Parked], 1);
        assert_eq!(first.status_counts[&VehicleStatus::Occupied], 0);
        let waits: Vec<(&str, f64, bool)> = first
            .requests
            .iter()
            .map(|r| (r.id.as_str(), r.wait_s, r.assigned))
            .collect();
        assert_eq!(waits, vec![("q1", 80.0, false), ("q2", 70.0, true)]);
        assert_eq!(first.requests[0].x, 25.0);
        assert!(first.moves.is_empty());

        let second = &frames[1];
        assert_eq!(at(second, "v2").status, VehicleStatus::Occupied);
        assert_eq!(
            second
                .requests
                .iter()
                .map(|r| r.id.as_str())
                .collect::<Vec<_>>(),
            vec!["q1"],
            "a picked-up request is no longer waiting"
        );
        assert_eq!(second.moves.len(), 1);
        let m = &second.moves[0];
        assert_eq!(
            (m.from, m.to, m.region),
            ([50.0, 0.0], [250.0, 0.0], 1),
            "from where it stood to its target edge's middle"
        );
        assert_eq!(second.model_version, "heuristic");
        assert_eq!(second.record, record(2, 1));
    }

    #[test]
    fn the_drawn_network_puts_each_edge_in_the_region_of_its_nearest_centroid() {
        let view = NetworkView::new(&line(), &[(40.0, 0.0), (260.0, 0.0)]);
        assert_eq!(view.edges.len(), 3);
        assert_eq!(view.edges[1], vec![100.0, 0.0, 200.0, 0.0]);
        assert_eq!(view.bounds, [0.0, 0.0, 300.0, 0.0]);
        // a's middle (50) is nearest 40, c's (250) nearest 260; b's (150) is nearer 40.
        assert_eq!(view.edge_regions, vec![0, 0, 1]);
    }
}
