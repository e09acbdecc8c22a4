//! Shortest travel times on the edge graph, and the travel-time oracles the dispatcher queries.
//!
//! A label is "time from the end of the source edge to the start of edge v". Relaxing arc
//! (u → v) costs the traversal of u plus the junction, so the source row's own entry is the
//! shortest cycle back to the source (used when a target lies behind the start position).
use crate::emissions::Hbefa3Co2;
use crate::{Arc, Connection, Edge, EdgeIdx, QueryError, RoadNetwork};
use rayon::prelude::*;
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::sync::OnceLock;

/// Mean of `scale` × the signal wait over the routable connections leaving each edge.
pub(crate) fn mean_signal_wait_out(
    edges: &[Edge],
    connections: &[Connection],
    scale: f64,
) -> Vec<f64> {
    let mut sum = vec![(0.0, 0usize); edges.len()];
    for c in connections {
        if edges[c.from.index()].routable && edges[c.to.index()].routable {
            let s = &mut sum[c.from.index()];
            s.0 += c.signal_delay_s * scale;
            s.1 += 1;
        }
    }
    sum.into_iter()
        .map(|(total, n)| if n == 0 { 0.0 } else { total / n as f64 })
        .collect()
}

pub(crate) fn build_arcs(
    edges: &[Edge],
    connections: &[Connection],
    signal_delay_scale: f64,
) -> (Vec<u32>, Vec<Arc>) {
    let co2 = Hbefa3Co2::default();
    let mut per_edge: Vec<Vec<Arc>> = vec![Vec::new(); edges.len()];
    for c in connections {
        if !edges[c.from.index()].routable || !edges[c.to.index()].routable {
            continue;
        }
        let (length, speed) = c.via.unwrap_or((0.0, 1.0));
        let drive = if speed > 0.0 { length / speed } else { 0.0 };
        let time = drive + c.signal_delay_s * signal_delay_scale;
        let arcs = &mut per_edge[c.from.index()];
        // Lane-level connections collapse to one arc per edge pair: keep the fastest.
        match arcs.iter_mut().find(|a| a.to == c.to) {
            Some(a) if a.junction_time_s <= time as f32 => {}
            Some(a) => {
                a.junction_time_s = time as f32;
                a.junction_length_m = length as f32;
                a.junction_co2_g = co2.grams_for(length, drive) as f32;
            }
            None => arcs.push(Arc {
                to: c.to,
                junction_time_s: time as f32,
                junction_length_m: length as f32,
                junction_co2_g: co2.grams_for(length, drive) as f32,
            }),
        }
    }
    let mut first = Vec::with_capacity(edges.len() + 1);
    let mut flat = Vec::new();
    for arcs in per_edge {
        first.push(flat.len() as u32);
        flat.extend(arcs);
    }
    first.push(flat.len() as u32);
    (first, flat)
}

pub(crate) fn mark_main_component(edges: &mut [Edge], first_arc: &[u32], arcs: &[Arc]) {
    let mut graph = petgraph::graph::DiGraph::<(), ()>::with_capacity(edges.len(), arcs.len());
    let nodes: Vec<_> = (0..edges.len()).map(|_| graph.add_node(())).collect();
    for (u, window) in first_arc.windows(2).enumerate() {
        for arc in &arcs[window[0] as usize..window[1] as usize] {
            graph.add_edge(nodes[u], nodes[arc.to.index()], ());
        }
    }
    let components = petgraph::algo::kosaraju_scc(&graph);
    let main = components
        .iter()
        .filter(|c| c.iter().all(|n| edges[n.index()].routable))
        .max_by_key(|c| c.len())
        .cloned()
        .unwrap_or_default();
    for n in main {
        edges[n.index()].in_main_component = true;
    }
}

/// Per-edge traversal time and expected CO2 the router uses: free-flow, or live times.
#[derive(Debug, Clone)]
pub struct EdgeWeights {
    time_s: Vec<f32>,
    co2_g: Vec<f32>,
}

impl EdgeWeights {
    pub fn free_flow(net: &RoadNetwork) -> Self {
        let co2 = Hbefa3Co2::default();
        let edges = net.edges();
        let time_s: Vec<f32> = edges
            .iter()
            .map(|e| {
                if e.routable {
                    e.free_flow_time_s() as f32
                } else {
                    f32::INFINITY
                }
            })
            .collect();
        let co2_g = edges
            .iter()
            .map(|e| {
                if e.routable {
                    co2.grams_for(e.length_m, e.free_flow_time_s()) as f32
                } else {
                    0.0
                }
            })
            .collect();
        Self { time_s, co2_g }
    }

    /// Free-flow weights with live travel times for some edges (e.g. SUMO's current ones).
    ///
    /// SUMO's current travel time of an edge is its length over the mean speed of the
    /// vehicles on it, so a queue at the light that ends the edge is already in it; the
    /// junction arcs add the expected wait at that light too. Where a live time exceeds free
    /// flow, that expected wait is taken out of it (never below free flow), so a signal is
    /// not counted twice.
    pub fn with_live_times(net: &RoadNetwork, live: &[(EdgeIdx, f64)]) -> Result<Self, QueryError> {
        let co2 = Hbefa3Co2::default();
        let mut w = Self::free_flow(net);
        for &(edge, time) in live {
            let e = net.edge(edge);
            if !e.routable {
                continue;
            }
            if !(time.is_finite() && time > 0.0) {
                return Err(QueryError::Regions(format!(
                    "travel time of edge '{}' must be > 0, got {time}",
                    e.id
                )));
            }
            let free = e.free_flow_time_s();
            let time = if time > free {
                (time - net.signal_wait_out_s(edge)).max(free)
            } else {
                time
            };
            w.time_s[edge.index()] = time as f32;
            w.co2_g[edge.index()] = co2.grams_for(e.length_m, time) as f32;
        }
        Ok(w)
    }

    pub fn time_s(&self, edge: EdgeIdx) -> f32 {
        self.time_s[edge.index()]
    }

    pub fn co2_g(&self, edge: EdgeIdx) -> f32 {
        self.co2_g[edge.index()]
    }
}

/// Shortest times (and the CO2 along those paths) from the end of `source` to the start of
/// every edge. Unreachable edges get `f32::INFINITY`.
pub fn dijkstra_from(
    net: &RoadNetwork,
    weights: &EdgeWeights,
    source: EdgeIdx,
) -> (Vec<f32>, Vec<f32>) {
    let n = net.edges().len();
    let mut time = vec![f32::INFINITY; n];
    let mut co2 = vec![0.0f32; n];
    let mut settled = vec![false; n];
    // Non-negative f32s order like their bit patterns, so the heap holds plain integers.
    let mut heap = BinaryHeap::with_capacity(64);
    for arc in net.arcs(source) {
        let t = arc.junction_time_s;
        if t < time[arc.to.index()] {
            time[arc.to.index()] = t;
            co2[arc.to.index()] = arc.junction_co2_g;
            heap.push(Reverse((t.to_bits(), arc.to.0)));
        }
    }
    while let Some(Reverse((bits, u))) = heap.pop() {
        let u = EdgeIdx(u);
        if settled[u.index()] || f32::from_bits(bits) > time[u.index()] {
            continue;
        }
        settled[u.index()] = true;
        let leave = time[u.index()] + weights.time_s(u);
        let leave_co2 = co2[u.index()] + weights.co2_g(u);
        for arc in net.arcs(u) {
            let v = arc.to.index();
            let t = leave + arc.junction_time_s;
            if t < time[v] {
                time[v] = t;
                co2[v] = leave_co2 + arc.junction_co2_g;
                heap.push(Reverse((t.to_bits(), arc.to.0)));
            }
        }
    }
    (time, co2)
}

/// The edge nearest `source` by time that `accept` takes, with the time from the end of
/// `source` to its start: `source` itself first (at 0), then in order of time, up to
/// `max_s`. A search that settles only what lies within `max_s`, for questions asked often
/// (where is the nearest free parking place?) that a full [`dijkstra_from`] would answer
/// for the whole network.
pub fn nearest_by_time(
    net: &RoadNetwork,
    weights: &EdgeWeights,
    source: EdgeIdx,
    max_s: f32,
    mut accept: impl FnMut(EdgeIdx) -> bool,
) -> Option<(EdgeIdx, f32)> {
    if accept(source) {
        return Some((source, 0.0));
    }
    let mut time: std::collections::HashMap<u32, f32> = std::collections::HashMap::new();
    let mut settled = std::collections::HashSet::new();
    let mut heap = BinaryHeap::new();
    for arc in net.arcs(source) {
        let t = arc.junction_time_s;
        if t <= max_s && time.get(&arc.to.0).is_none_or(|&old| t < old) {
            time.insert(arc.to.0, t);
            heap.push(Reverse((t.to_bits(), arc.to.0)));
        }
    }
    while let Some(Reverse((bits, u))) = heap.pop() {
        let t_u = f32::from_bits(bits);
        if !settled.insert(u) || t_u > time[&u] {
            continue;
        }
        let u = EdgeIdx(u);
        if u != source && accept(u) {
            return Some((u, t_u));
        }
        let leave = t_u + weights.time_s(u);
        for arc in net.arcs(u) {
            let t = leave + arc.junction_time_s;
            if t <= max_s && time.get(&arc.to.0).is_none_or(|&old| t < old) {
                time.insert(arc.to.0, t);
                heap.push(Reverse((t.to_bits(), arc.to.0)));
            }
        }
    }
    None
}

/// A concrete shortest path between two edges.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// From the source edge to the target edge, both included.
    pub edges: Vec<EdgeIdx>,
    /// From the end of the source to the start of the target, seconds.
    pub time_s: f64,
    pub co2_g: f64,
}

impl RoadNetwork {
    /// The fastest path from the end of `from` to the start of `to`; `None` when unreachable.
    pub fn route(&self, weights: &EdgeWeights, from: EdgeIdx, to: EdgeIdx) -> Option<Route> {
        let n = self.edges().len();
        let mut time = vec![f32::INFINITY; n];
        let mut co2 = vec![0.0f32; n];
        let mut pred = vec![u32::MAX; n];
        let mut heap = BinaryHeap::new();
        for arc in self.arcs(from) {
            if arc.junction_time_s < time[arc.to.index()] {
                time[arc.to.index()] = arc.junction_time_s;
                co2[arc.to.index()] = arc.junction_co2_g;
                pred[arc.to.index()] = from.0;
                heap.push(Reverse((arc.junction_time_s.to_bits(), arc.to.0)));
            }
        }
        while let Some(Reverse((bits, u))) = heap.pop() {
            if f32::from_bits(bits) > time[u as usize] {
                continue;
            }
            if u == to.0 {
                break;
            }
            let u = EdgeIdx(u);
            let leave = time[u.index()] + weights.time_s(u);
            for arc in self.arcs(u) {
                let v = arc.to.index();
                let t = leave + arc.junction_time_s;
                if t < time[v] {
                    time[v] = t;
                    co2[v] = co2[u.index()] + weights.co2_g(u) + arc.junction_co2_g;
                    pred[v] = u.0;
                    heap.push(Reverse((t.to_bits(), arc.to.0)));
                }
            }
        }
        if !time[to.index()].is_finite() {
            return None;
        }
        let mut edges = vec![to];
        let mut cur = pred[to.index()];
        // The walk ends at `from`; when from == to the first predecessor already is `from`.
        while edges.len() <= n {
            edges.push(EdgeIdx(cur));
            if cur == from.0 {
                break;
            }
            cur = pred[cur as usize];
        }
        edges.reverse();
        Some(Route {
            edges,
            time_s: f64::from(time[to.index()]),
            co2_g: f64::from(co2[to.index()]),
        })
    }
}

/// Edge-to-edge travel times and CO2 for the dispatcher. Implementations agree exactly with
/// [`dijkstra_from`] under the same weights.
pub trait TravelTimeOracle: Sync {
    fn weights(&self) -> &EdgeWeights;
    /// From the end of `from` to the start of `to`; `None` when unreachable.
    fn edge_to_edge_s(&self, from: EdgeIdx, to: EdgeIdx) -> Option<f32>;
    /// CO2 along that fastest path, grams.
    fn edge_to_edge_co2_g(&self, from: EdgeIdx, to: EdgeIdx) -> Option<f32>;
}

fn finite(t: f32) -> Option<f32> {
    t.is_finite().then_some(t)
}

/// All-pairs table: one Dijkstra per edge, run in parallel; a query is one array read.
#[derive(Debug)]
pub struct TravelTimeTable {
    n: usize,
    weights: EdgeWeights,
    time_s: Vec<f32>,
    co2_g: Vec<f32>,
}

impl TravelTimeTable {
    /// Memory the table may take unless told otherwise: Lower Manhattan (5,299 edges) needs 225 MB.
    pub const DEFAULT_MAX_BYTES: usize = 2 << 30;

    pub fn build(net: &RoadNetwork, weights: EdgeWeights) -> Result<Self, QueryError> {
        Self::build_with_limit(net, weights, Self::DEFAULT_MAX_BYTES)
    }

    pub fn build_with_limit(
        net: &RoadNetwork,
        weights: EdgeWeights,
        max_bytes: usize,
    ) -> Result<Self, QueryError> {
        let n = net.edges().len();
        let bytes = n * n * 2 * std::mem::size_of::<f32>();
        if bytes > max_bytes {
            return Err(QueryError::TableTooLarge {
                edges: n,
                bytes,
                limit: max_bytes,
            });
        }
        let mut time_s = vec![f32::INFINITY; n * n];
        let mut co2_g = vec![0.0f32; n * n];
        time_s
            .par_chunks_mut(n)
            .zip(co2_g.par_chunks_mut(n))
            .enumerate()
            .for_each(|(src, (trow, crow))| {
                if net.edges()[src].routable {
                    let (t, c) = dijkstra_from(net, &weights, EdgeIdx(src as u32));
                    trow.copy_from_slice(&t);
                    crow.copy_from_slice(&c);
                }
            });
        Ok(Self {
            n,
            weights,
            time_s,
            co2_g,
        })
    }
}

impl TravelTimeOracle for TravelTimeTable {
    fn weights(&self) -> &EdgeWeights {
        &self.weights
    }

    fn edge_to_edge_s(&self, from: EdgeIdx, to: EdgeIdx) -> Option<f32> {
        finite(self.time_s[from.index() * self.n + to.index()])
    }

    fn edge_to_edge_co2_g(&self, from: EdgeIdx, to: EdgeIdx) -> Option<f32> {
        self.edge_to_edge_s(from, to)
            .map(|_| self.co2_g[from.index() * self.n + to.index()])
    }
}

struct Row {
    time_s: Box<[f32]>,
    co2_g: Box<[f32]>,
}

/// Rows computed on first use and kept: memory grows only with the sources actually queried,
/// so it scales to networks where an all-pairs table does not fit. Lock-free reads.
pub struct LazyTravelTimes {
    net: std::sync::Arc<RoadNetwork>,
    weights: EdgeWeights,
    rows: Vec<OnceLock<Row>>,
}

impl std::fmt::Debug for LazyTravelTimes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LazyTravelTimes")
            .field("rows_computed", &self.rows_computed())
            .finish()
    }
}

impl LazyTravelTimes {
    pub fn new(net: std::sync::Arc<RoadNetwork>, weights: EdgeWeights) -> Self {
        let rows = (0..net.edges().len()).map(|_| OnceLock::new()).collect();
        Self { net, weights, rows }
    }

    fn row(&self, source: EdgeIdx) -> &Row {
        self.rows[source.index()].get_or_init(|| {
            let (t, c) = dijkstra_from(&self.net, &self.weights, source);
            Row {
                time_s: t.into_boxed_slice(),
                co2_g: c.into_boxed_slice(),
            }
        })
    }

    /// Computes the rows of `sources` in parallel, so later queries are reads.
    pub fn prepare(&self, sources: &[EdgeIdx]) {
        sources.par_iter().for_each(|s| {
            self.row(*s);
        });
    }

    pub fn rows_computed(&self) -> usize {
        self.rows.iter().filter(|r| r.get().is_some()).count()
    }
}

impl TravelTimeOracle for LazyTravelTimes {
    fn weights(&self) -> &EdgeWeights {
        &self.weights
    }

    fn edge_to_edge_s(&self, from: EdgeIdx, to: EdgeIdx) -> Option<f32> {
        finite(self.row(from).time_s[to.index()])
    }

    fn edge_to_edge_co2_g(&self, from: EdgeIdx, to: EdgeIdx) -> Option<f32> {
        let row = self.row(from);
        finite(row.time_s[to.index()]).map(|_| row.co2_g[to.index()])
    }
}
