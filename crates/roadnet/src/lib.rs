//! SUMO road networks for fleet control.
//!
//! [`RoadNetwork::load`] reads a `.net.xml` or `.net.xml.gz`. The routable graph is the
//! *edge graph* of the lanes one vehicle class (default `taxi`) may use: a node per edge, an
//! arc per connection, costed with the connection's internal junction lane. Travel times are
//! "from the end of edge a to the start of edge b"; [`RoadNetwork::travel_time`] adds the
//! partial edges at both ends for positions.
//!
//! Invariants once loaded:
//! - every [`EdgeIdx`] indexes `edges()`; ids are unique;
//! - free-flow traversal times are finite and > 0;
//! - `in_main_component` edges form the largest strongly connected component of the routable
//!   graph, so any two of them reach each other; regions and nearest-edge lookups use only them.

mod emissions;
mod error;
mod fingerprint;
mod parse;
mod projection;
mod regions;
mod routing;
mod spatial;
mod vclass;

pub use emissions::{Hbefa3Class, Hbefa3Co2};
pub use error::{MatchError, NetworkError, QueryError, UnknownVehicleClass};
pub use projection::{LonLat, Projection};
pub use regions::{RegionId, Regions};
pub use routing::{
    EdgeWeights, LazyTravelTimes, Route, TravelTimeOracle, TravelTimeTable, dijkstra_from,
    nearest_by_time,
};
pub use vclass::{Permissions, VEHICLE_CLASSES, VehicleClass};

use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Index of an edge in [`RoadNetwork::edges`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct EdgeIdx(pub u32);

impl EdgeIdx {
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    pub x: f64,
    pub y: f64,
}

#[derive(Debug, Clone)]
pub struct Lane {
    pub id: String,
    pub index: u32,
    pub length_m: f64,
    pub speed_mps: f64,
    pub permissions: Permissions,
    pub shape: Vec<Point>,
}

#[derive(Debug, Clone)]
pub struct Edge {
    pub id: String,
    pub name: Option<String>,
    pub from_junction: String,
    pub to_junction: String,
    pub lanes: Vec<Lane>,
    /// Length of the edge (its lanes' length), metres.
    pub length_m: f64,
    /// Fastest speed limit among the lanes the routing class may use, m/s.
    pub speed_mps: f64,
    /// The routing class may drive on at least one lane.
    pub routable: bool,
    /// In the largest strongly connected component of the routable graph.
    pub in_main_component: bool,
}

impl Edge {
    /// The geometry of the edge: its first lane's shape.
    pub fn shape(&self) -> &[Point] {
        &self.lanes[0].shape
    }

    /// Free-flow time to traverse the whole edge, seconds.
    pub fn free_flow_time_s(&self) -> f64 {
        self.length_m / self.speed_mps
    }

    pub fn midpoint(&self) -> Point {
        spatial::point_along(self.shape(), 0.5)
    }

    /// The point `offset_m` along the edge (on its shape, scaled to the edge length;
    /// clamped to the edge).
    pub fn point_at(&self, offset_m: f64) -> Point {
        let fraction = if self.length_m > 0.0 {
            offset_m / self.length_m
        } else {
            0.0
        };
        spatial::point_along(self.shape(), fraction)
    }
}

/// Where a WGS84 point lies on the network ([`RoadNetwork::match_point`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatchedPoint {
    pub edge: EdgeIdx,
    /// Metres along the edge.
    pub offset_m: f64,
    /// Straight-line distance from the point to the edge, metres.
    pub distance_m: f64,
}

#[derive(Debug, Clone)]
pub struct Junction {
    pub id: String,
    pub position: Point,
}

/// A lane-level connection between two edges.
#[derive(Debug, Clone)]
pub struct Connection {
    pub from: EdgeIdx,
    pub to: EdgeIdx,
    pub from_lane: u32,
    pub to_lane: u32,
    /// Length and speed of the internal junction lane, when the connection has one.
    pub via: Option<(f64, f64)>,
    /// Expected wait at the traffic light controlling the connection (0 without one), from
    /// its default program: what makes planned times match a signalised city.
    pub signal_delay_s: f64,
}

/// An arc of the routable edge graph: from the end of one edge to the start of `to`.
#[derive(Debug, Clone, Copy)]
pub struct Arc {
    pub to: EdgeIdx,
    /// Free-flow time through the junction plus the expected signal wait, seconds.
    pub junction_time_s: f32,
    pub junction_length_m: f32,
    /// Expected CO2 through the junction, grams.
    pub junction_co2_g: f32,
}

/// A loaded SUMO network and its routable graph.
#[derive(Debug)]
pub struct RoadNetwork {
    source: PathBuf,
    routing_class: VehicleClass,
    edges: Vec<Edge>,
    by_id: HashMap<String, EdgeIdx>,
    junctions: Vec<Junction>,
    connections: Vec<Connection>,
    /// CSR adjacency: arcs of edge e are `arcs[first_arc[e]..first_arc[e + 1]]`.
    first_arc: Vec<u32>,
    arcs: Vec<Arc>,
    projection: Option<Projection>,
    spatial: spatial::EdgeIndex,
    /// Mean expected signal wait over the connections leaving each edge (after scaling).
    signal_wait_out_s: Vec<f64>,
    signal_delay_scale: f64,
}

impl RoadNetwork {
    /// Loads a network for taxis, the fleet's vehicle class.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, NetworkError> {
        Self::load_for(path, VehicleClass::TAXI)
    }

    /// Loads a network, routing for `class`.
    pub fn load_for(path: impl AsRef<Path>, class: VehicleClass) -> Result<Self, NetworkError> {
        let path = path.as_ref();
        let raw = parse::parse_file(path, class)?;
        Self::from_parsed(path.to_owned(), class, raw)
    }

    /// Parses a network from memory; `name` labels errors.
    pub fn from_xml(name: &str, xml: &str, class: VehicleClass) -> Result<Self, NetworkError> {
        let raw = parse::parse_str(Path::new(name), xml, class)?;
        Self::from_parsed(PathBuf::from(name), class, raw)
    }

    fn from_parsed(
        source: PathBuf,
        routing_class: VehicleClass,
        raw: parse::ParsedNetwork,
    ) -> Result<Self, NetworkError> {
        let parse::ParsedNetwork {
            mut edges,
            junctions,
            connections,
            projection,
        } = raw;
        if !edges.iter().any(|e| e.routable) {
            return Err(NetworkError::Network {
                file: source,
                message: format!(
                    "no edge may be used by vehicle class '{}'",
                    routing_class.name()
                ),
            });
        }
        let by_id = edges
            .iter()
            .enumerate()
            .map(|(i, e)| (e.id.clone(), EdgeIdx(i as u32)))
            .collect();
        let (first_arc, arcs) = routing::build_arcs(&edges, &connections, 1.0);
        routing::mark_main_component(&mut edges, &first_arc, &arcs);
        let spatial = spatial::EdgeIndex::build(&edges);
        let signal_wait_out_s = routing::mean_signal_wait_out(&edges, &connections, 1.0);
        Ok(Self {
            source,
            routing_class,
            edges,
            by_id,
            junctions,
            connections,
            first_arc,
            arcs,
            projection,
            spatial,
            signal_wait_out_s,
            signal_delay_scale: 1.0,
        })
    }

    /// The same network with every expected signal wait multiplied by `scale` (≥ 0): the
    /// calibration of planned to simulated times where the lights are actuated and serve a
    /// waiting vehicle sooner than their static program says. Connectivity is unchanged.
    pub fn with_signal_delay_scale(mut self, scale: f64) -> Self {
        let scale = if scale.is_finite() {
            scale.max(0.0)
        } else {
            1.0
        };
        let (first_arc, arcs) = routing::build_arcs(&self.edges, &self.connections, scale);
        self.first_arc = first_arc;
        self.arcs = arcs;
        self.signal_wait_out_s =
            routing::mean_signal_wait_out(&self.edges, &self.connections, scale);
        self.signal_delay_scale = scale;
        self
    }

    pub fn signal_delay_scale(&self) -> f64 {
        self.signal_delay_scale
    }

    /// Mean expected signal wait of the connections leaving `edge`, seconds.
    pub fn signal_wait_out_s(&self, edge: EdgeIdx) -> f64 {
        self.signal_wait_out_s[edge.index()]
    }

    pub fn source(&self) -> &Path {
        &self.source
    }

    pub fn routing_class(&self) -> VehicleClass {
        self.routing_class
    }

    /// Names this network's routable part: `sha256:` and 16 hex digits over the main
    /// component's edge ids and lengths (to the decimetre), in id order. Two loads of the
    /// same file agree; another network (or the same one re-converted with other lanes)
    /// does not. A checkpoint records it so it is never served on another network.
    pub fn fingerprint(&self) -> String {
        self.main_component_hash(false)
    }

    /// [`Self::fingerprint`] with every main-component lane's speed limit too (to the cm/s):
    /// what a travel-time calibration depends on. The same streets with other speed limits
    /// (a street-friction network) are the same network to a checkpoint, whose actions are
    /// its regions, but not to the planner's fitted signal waits.
    pub fn timing_fingerprint(&self) -> String {
        self.main_component_hash(true)
    }

    fn main_component_hash(&self, lane_speeds: bool) -> String {
        let mut main: Vec<&Edge> = self.edges.iter().filter(|e| e.in_main_component).collect();
        main.sort_by(|a, b| a.id.cmp(&b.id));
        let mut hash = fingerprint::Hasher::new();
        for edge in main {
            hash.text(&edge.id);
            hash.number((edge.length_m * 10.0).round() as i64);
            if lane_speeds {
                for lane in &edge.lanes {
                    hash.number((lane.speed_mps * 100.0).round() as i64);
                }
            }
        }
        hash.finish()
    }

    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }

    pub fn edge(&self, idx: EdgeIdx) -> &Edge {
        &self.edges[idx.index()]
    }

    pub fn junctions(&self) -> &[Junction] {
        &self.junctions
    }

    pub fn connections(&self) -> &[Connection] {
        &self.connections
    }

    pub fn edge_idx(&self, id: &str) -> Result<EdgeIdx, QueryError> {
        self.by_id
            .get(id)
            .copied()
            .ok_or_else(|| QueryError::UnknownEdge(id.to_owned()))
    }

    /// The edge, checked to be drivable by the routing class and within its length.
    pub fn locate(&self, edge_id: &str, offset_m: f64) -> Result<EdgeIdx, QueryError> {
        let idx = self.edge_idx(edge_id)?;
        let edge = self.edge(idx);
        if !edge.routable {
            return Err(QueryError::NotRoutable(edge_id.to_owned()));
        }
        // SUMO positions may exceed the length by rounding of the lane geometry.
        if !(0.0..=edge.length_m + 0.1).contains(&offset_m) {
            return Err(QueryError::OffsetOutOfRange {
                edge: edge_id.to_owned(),
                offset: offset_m,
                length: edge.length_m,
            });
        }
        Ok(idx)
    }

    /// Arcs leaving `edge` in the routable graph.
    pub fn arcs(&self, edge: EdgeIdx) -> &[Arc] {
        let i = edge.index();
        &self.arcs[self.first_arc[i] as usize..self.first_arc[i + 1] as usize]
    }

    /// Number of arcs in the routable graph.
    pub fn arc_count(&self) -> usize {
        self.arcs.len()
    }

    pub fn projection(&self) -> Option<&Projection> {
        self.projection.as_ref()
    }

    /// Network coordinates → WGS84 longitude/latitude.
    pub fn to_lon_lat(&self, p: Point) -> Result<LonLat, QueryError> {
        self.projection
            .as_ref()
            .ok_or(QueryError::NoProjection)?
            .to_lon_lat(p)
    }

    /// WGS84 longitude/latitude → network coordinates.
    pub fn from_lon_lat(&self, ll: LonLat) -> Result<Point, QueryError> {
        self.projection
            .as_ref()
            .ok_or(QueryError::NoProjection)?
            .from_lon_lat(ll)
    }

    /// The main-component edge nearest to `p`, and the offset along it of the closest point.
    pub fn nearest_edge(&self, p: Point) -> Option<(EdgeIdx, f64)> {
        self.spatial
            .nearest(&self.edges, p)
            .map(|(edge, offset, _)| (edge, offset))
    }

    /// [`nearest_edge`](Self::nearest_edge) and the distance from `p` to it, metres.
    pub fn nearest_edge_with_distance(&self, p: Point) -> Option<(EdgeIdx, f64, f64)> {
        self.spatial.nearest(&self.edges, p)
    }

    /// A WGS84 point (with the vehicle's compass heading when known) on this network: the
    /// nearest main-component edge — running in the heading's direction when one does
    /// within [`Self::HEADING_RADIUS_M`] of the nearest — the offset along it and the
    /// distance to it, metres.
    pub fn match_point(
        &self,
        point: LonLat,
        heading_deg: Option<f64>,
    ) -> Result<MatchedPoint, QueryError> {
        let p = self.from_lon_lat(point)?;
        let found = match heading_deg {
            Some(h) => self
                .spatial
                .nearest_heading(&self.edges, p, h, Self::HEADING_RADIUS_M),
            None => self.spatial.nearest(&self.edges, p),
        };
        let (edge, offset_m, distance_m) = found.ok_or(QueryError::NoEdges)?;
        Ok(MatchedPoint {
            edge,
            offset_m,
            distance_m,
        })
    }

    /// How much farther than the nearest edge an edge in the heading's direction may be and
    /// still be chosen by [`Self::match_point`]: a street's width.
    pub const HEADING_RADIUS_M: f64 = 15.0;

    /// [`Self::match_point`] for the wire: (edge id, offset) of the WGS84 point (`lat`,
    /// `lon`, compass `heading_deg`), or a sentence for the caller when the network is not
    /// geo-referenced or the point lies more than `max_distance_m` from every drivable edge.
    pub fn match_to_edge(
        &self,
        lat: f64,
        lon: f64,
        heading_deg: Option<f64>,
        max_distance_m: f64,
    ) -> Result<(String, f64), MatchError> {
        let matched = self
            .match_point(LonLat { lon, lat }, heading_deg)
            .map_err(|e| match e {
                QueryError::NoProjection => MatchError::NotGeoReferenced,
                e => MatchError::Query(e),
            })?;
        let edge = self.edge(matched.edge);
        if matched.distance_m > max_distance_m {
            return Err(MatchError::TooFar {
                distance_m: matched.distance_m,
                edge: edge.id.clone(),
                max_distance_m,
            });
        }
        Ok((edge.id.clone(), matched.offset_m))
    }

    /// The WGS84 (lat, lon) `offset_m` along the edge `edge_id` (its midpoint for `None`);
    /// `None` for an unknown edge or a network without a geo-reference.
    pub fn lat_lon_on_edge(&self, edge_id: &str, offset_m: Option<f64>) -> Option<(f64, f64)> {
        // Replies locate every stop: on a network without a geo-reference (the built-in
        // grid, every `star sim` step) that must cost nothing.
        self.projection.as_ref()?;
        let edge = self.edge_idx(edge_id).ok()?;
        let offset = offset_m.unwrap_or(self.edge(edge).length_m / 2.0);
        let ll = self.lon_lat_at(edge, offset).ok()?;
        Some((ll.lat, ll.lon))
    }

    /// The WGS84 point `offset_m` along `edge` (on its shape, scaled to the edge length).
    pub fn lon_lat_at(&self, edge: EdgeIdx, offset_m: f64) -> Result<LonLat, QueryError> {
        self.to_lon_lat(self.edge(edge).point_at(offset_m))
    }

    /// Free-flow weights of every edge.
    pub fn free_flow(&self) -> EdgeWeights {
        EdgeWeights::free_flow(self)
    }

    /// Travel time between two positions under `oracle`, seconds; `None` when unreachable.
    pub fn travel_time(
        &self,
        oracle: &(impl TravelTimeOracle + ?Sized),
        from: (EdgeIdx, f64),
        to: (EdgeIdx, f64),
    ) -> Option<f64> {
        let weights = oracle.weights();
        let (a, xa) = from;
        let (b, xb) = to;
        let la = self.edge(a).length_m;
        let lb = self.edge(b).length_m;
        let ta = f64::from(weights.time_s(a));
        let tb = f64::from(weights.time_s(b));
        if a == b && xb >= xa {
            return Some((xb - xa) / la * ta);
        }
        let between = oracle.edge_to_edge_s(a, b)?;
        Some((la - xa).max(0.0) / la * ta + f64::from(between) + xb.min(lb) / lb * tb)
    }

    /// Length of the fastest path between two positions under `weights`, metres; `None`
    /// when unreachable. One Dijkstra: for per-trip figures, not for the dispatcher's loops.
    pub fn route_length_m(
        &self,
        weights: &EdgeWeights,
        from: (EdgeIdx, f64),
        to: (EdgeIdx, f64),
    ) -> Option<f64> {
        let (a, xa) = from;
        let (b, xb) = to;
        let (la, lb) = (self.edge(a).length_m, self.edge(b).length_m);
        if a == b && xb >= xa {
            return Some(xb - xa);
        }
        let route = self.route(weights, a, b)?;
        let between: f64 = route.edges[1..route.edges.len() - 1]
            .iter()
            .map(|&e| self.edge(e).length_m)
            .sum();
        Some((la - xa).max(0.0) + between + xb.clamp(0.0, lb))
    }

    /// Summary figures for logs and the CLI.
    pub fn summary(&self) -> NetworkSummary {
        let routable = self.edges.iter().filter(|e| e.routable).count();
        let main = self.edges.iter().filter(|e| e.in_main_component).count();
        let length_km = self
            .edges
            .iter()
            .filter(|e| e.routable)
            .map(|e| e.length_m)
            .sum::<f64>()
            / 1000.0;
        NetworkSummary {
            edges: self.edges.len(),
            routable_edges: routable,
            main_component_edges: main,
            junctions: self.junctions.len(),
            connections: self.connections.len(),
            arcs: self.arcs.len(),
            routable_length_km: length_km,
            has_projection: self.projection.is_some(),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct NetworkSummary {
    pub edges: usize,
    pub routable_edges: usize,
    pub main_component_edges: usize,
    pub junctions: usize,
    pub connections: usize,
    pub arcs: usize,
    pub routable_length_km: f64,
    pub has_projection: bool,
}

impl std::fmt::Display for NetworkSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} edges ({} routable, {} in the main component, {:.1} km), {} junctions, {} connections, {} routing arcs, projection: {}",
            self.edges,
            self.routable_edges,
            self.main_component_edges,
            self.routable_length_km,
            self.junctions,
            self.connections,
            self.arcs,
            if self.has_projection { "yes" } else { "none" }
        )
    }
}
