//! K regions by k-means (the paper's spatial partition, K = 13): over edge midpoints, or —
//! where demand is known — over the pickup points of the demand, so that regions follow
//! where requests appear instead of where streets are.
//!
//! Each region has up to [`Regions::TARGETS_PER_REGION`] target edges where rebalanced
//! vehicles wait: its busiest pickup edges when demand is known, else the edges nearest its
//! centroid; only edges long enough to stop on ([`Regions::MIN_TARGET_EDGE_M`]) qualify.
//! [`Regions::pick_target`] hands them out nearest-free-first with a cap per edge.
use crate::{EdgeIdx, Point, QueryError, RoadNetwork};
use linfa::DatasetBase;
use linfa::traits::Fit;
use linfa_clustering::KMeans;
use ndarray::Array2;
use std::collections::HashMap;

/// Index of a region, 0..K.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RegionId(pub u32);

/// A partition of the main-component edges into K non-empty regions.
#[derive(Debug, Clone, PartialEq)]
pub struct Regions {
    /// Region of each edge; `None` for edges outside the main component.
    of_edge: Vec<Option<RegionId>>,
    centroids: Vec<Point>,
    members: Vec<Vec<EdgeIdx>>,
    /// The member edge nearest each centroid: where a rebalanced vehicle is sent.
    representatives: Vec<EdgeIdx>,
    /// Where rebalanced vehicles wait in each region, best first.
    targets: Vec<Vec<EdgeIdx>>,
    /// Share of the known pickups in each region (`None`: no demand given).
    demand_share: Option<Vec<f64>>,
}

fn main_edges(net: &RoadNetwork) -> Vec<EdgeIdx> {
    (0..net.edges().len() as u32)
        .map(EdgeIdx)
        .filter(|e| net.edge(*e).in_main_component)
        .collect()
}

fn kmeans_centroids(points: &[Point], k: usize, seed: u64) -> Result<Vec<Point>, QueryError> {
    let mut data = Array2::<f64>::zeros((points.len(), 2));
    for (row, p) in points.iter().enumerate() {
        data[[row, 0]] = p.x;
        data[[row, 1]] = p.y;
    }
    let dataset = DatasetBase::from(data);
    let rng = <rand_xoshiro::Xoshiro256Plus as rand_core::SeedableRng>::seed_from_u64(seed);
    let model = KMeans::params_with_rng(k, rng)
        .n_runs(4)
        .max_n_iterations(300)
        .tolerance(1e-6)
        .fit(&dataset)
        .map_err(|e| QueryError::Regions(format!("k-means failed: {e}")))?;
    Ok(model
        .centroids()
        .rows()
        .into_iter()
        .map(|c| Point { x: c[0], y: c[1] })
        .collect())
}

impl Regions {
    pub const DEFAULT_COUNT: usize = 13;
    /// Target edges kept per region.
    pub const TARGETS_PER_REGION: usize = 8;
    /// Shorter edges are not targets: a taxi cannot stop on them (SUMO removes it).
    pub const MIN_TARGET_EDGE_M: f64 = 20.0;
    /// Vehicles one target edge takes before the next one is used.
    pub const VEHICLES_PER_TARGET_EDGE: usize = 2;

    /// K-means over main-component edge midpoints. Deterministic for a given network, `k`
    /// and `seed`.
    pub fn kmeans(net: &RoadNetwork, k: usize, seed: u64) -> Result<Self, QueryError> {
        let edges = main_edges(net);
        if k == 0 || k > edges.len() {
            return Err(QueryError::Regions(format!(
                "cannot make {k} regions from {} main-component edges",
                edges.len()
            )));
        }
        let points: Vec<Point> = edges.iter().map(|e| net.edge(*e).midpoint()).collect();
        let centroids = kmeans_centroids(&points, k, seed)?;
        Self::from_centroids(net, &edges, centroids)
    }

    /// K-means over the pickup points of known demand (each edge then joins its nearest
    /// centroid), with that demand's shares and busiest edges as targets. Deterministic for
    /// the same pickups, `k` and `seed`.
    pub fn from_demand(
        net: &RoadNetwork,
        pickups: &[EdgeIdx],
        k: usize,
        seed: u64,
    ) -> Result<Self, QueryError> {
        let edges = main_edges(net);
        let points: Vec<Point> = pickups
            .iter()
            .filter(|e| net.edge(**e).in_main_component)
            .map(|e| net.edge(*e).midpoint())
            .collect();
        if k == 0 || k > points.len() || k > edges.len() {
            return Err(QueryError::Regions(format!(
                "cannot make {k} regions from {} pickups on {} main-component edges",
                points.len(),
                edges.len()
            )));
        }
        let centroids = kmeans_centroids(&points, k, seed)?;
        Ok(Self::from_centroids(net, &edges, centroids)?.with_demand(net, pickups))
    }

    /// Regions around given centroids (network coordinates), every main-component edge in the
    /// nearest: the partition a checkpoint was trained on, rebuilt on any demand. Errors when
    /// none are given or one is left without edges.
    pub fn around(net: &RoadNetwork, centroids: &[Point]) -> Result<Self, QueryError> {
        if centroids.is_empty() {
            return Err(QueryError::Regions("no region centroids given".into()));
        }
        Self::from_centroids(net, &main_edges(net), centroids.to_vec())
    }

    /// Every edge joins the nearest centroid (the assignment k-means itself makes).
    fn from_centroids(
        net: &RoadNetwork,
        edges: &[EdgeIdx],
        centroids: Vec<Point>,
    ) -> Result<Self, QueryError> {
        let k = centroids.len();
        let mut of_edge = vec![None; net.edges().len()];
        let mut members = vec![Vec::new(); k];
        for e in edges {
            let m = net.edge(*e).midpoint();
            let label = (0..k)
                .min_by(|a, b| distance2(m, centroids[*a]).total_cmp(&distance2(m, centroids[*b])))
                .expect("k > 0");
            of_edge[e.index()] = Some(RegionId(label as u32));
            members[label].push(*e);
        }
        if let Some(empty) = members.iter().position(Vec::is_empty) {
            return Err(QueryError::Regions(format!(
                "k-means left region {empty} empty; use fewer regions"
            )));
        }
        let representatives = members
            .iter()
            .zip(&centroids)
            .map(|(m, c)| {
                *m.iter()
                    .min_by(|a, b| {
                        let da = distance2(net.edge(**a).midpoint(), *c);
                        let db = distance2(net.edge(**b).midpoint(), *c);
                        da.total_cmp(&db)
                    })
                    .expect("regions are non-empty")
            })
            .collect();
        let mut regions = Self {
            of_edge,
            centroids,
            members,
            representatives,
            targets: Vec::new(),
            demand_share: None,
        };
        regions.targets = regions
            .iter()
            .map(|r| regions.ranked_targets(net, r, &HashMap::new()))
            .collect();
        Ok(regions)
    }

    /// Records where demand is: each region's share of `pickups` (edges off the main
    /// component are ignored) and its busiest pickup edges as its targets.
    pub fn with_demand(mut self, net: &RoadNetwork, pickups: &[EdgeIdx]) -> Self {
        let mut per_edge: HashMap<EdgeIdx, usize> = HashMap::new();
        let mut per_region = vec![0usize; self.count()];
        for e in pickups {
            if let Some(r) = self.of_edge(*e) {
                *per_edge.entry(*e).or_default() += 1;
                per_region[r.0 as usize] += 1;
            }
        }
        let total = per_region.iter().sum::<usize>();
        if total == 0 {
            return self;
        }
        self.demand_share = Some(
            per_region
                .iter()
                .map(|n| *n as f64 / total as f64)
                .collect(),
        );
        self.targets = self
            .iter()
            .map(|r| self.ranked_targets(net, r, &per_edge))
            .collect();
        self
    }

    /// Member edges a taxi can stop on, by pickups (most first), then by distance to the
    /// centroid; at most [`Self::TARGETS_PER_REGION`].
    fn ranked_targets(
        &self,
        net: &RoadNetwork,
        region: RegionId,
        pickups: &HashMap<EdgeIdx, usize>,
    ) -> Vec<EdgeIdx> {
        let c = self.centroid(region);
        let class = net.routing_class();
        let mut candidates: Vec<EdgeIdx> = self
            .members(region)
            .iter()
            .copied()
            .filter(|e| {
                let edge = net.edge(*e);
                edge.length_m >= Self::MIN_TARGET_EDGE_M
                    && edge.lanes.iter().any(|l| l.permissions.allows(class))
            })
            .collect();
        if candidates.is_empty() {
            return vec![self.representative_edge(region)];
        }
        candidates.sort_by(|a, b| {
            let (na, nb) = (
                pickups.get(a).copied().unwrap_or(0),
                pickups.get(b).copied().unwrap_or(0),
            );
            nb.cmp(&na).then(
                distance2(net.edge(*a).midpoint(), c)
                    .total_cmp(&distance2(net.edge(*b).midpoint(), c)),
            )
        });
        candidates.truncate(Self::TARGETS_PER_REGION);
        candidates
    }

    /// Where rebalanced vehicles wait in `region`, best first (never empty).
    pub fn targets(&self, region: RegionId) -> &[EdgeIdx] {
        &self.targets[region.0 as usize]
    }

    /// Each region's share of the known pickups, when demand was given.
    pub fn demand_share(&self, region: RegionId) -> Option<f64> {
        self.demand_share.as_ref().map(|s| s[region.0 as usize])
    }

    /// Whether requests appear in `region` (always true when no demand was given).
    pub fn has_demand(&self, region: RegionId) -> bool {
        self.demand_share(region).is_none_or(|s| s > 0.0)
    }

    /// The target of `region` nearest to `from` that holds fewer than `cap` vehicles in
    /// `load` (vehicles parked at or heading to each edge); `None` when all are full.
    pub fn pick_target(
        &self,
        net: &RoadNetwork,
        region: RegionId,
        from: Point,
        load: &HashMap<EdgeIdx, usize>,
        cap: usize,
    ) -> Option<EdgeIdx> {
        self.targets(region)
            .iter()
            .copied()
            .filter(|e| load.get(e).copied().unwrap_or(0) < cap)
            .min_by(|a, b| {
                distance2(net.edge(*a).midpoint(), from)
                    .total_cmp(&distance2(net.edge(*b).midpoint(), from))
            })
    }

    /// Names the partition over `net` (which must be the network it was built on): each
    /// main-component edge's region and each region's target edges, by edge id. Regions
    /// derived from other demand, seed or K differ; a checkpoint records it, since its
    /// actions are these regions.
    pub fn fingerprint(&self, net: &RoadNetwork) -> String {
        let mut assigned: Vec<(&str, u32)> = self
            .of_edge
            .iter()
            .enumerate()
            .filter_map(|(e, r)| r.map(|r| (net.edge(EdgeIdx(e as u32)).id.as_str(), r.0)))
            .collect();
        assigned.sort_unstable();
        let mut hash = crate::fingerprint::Hasher::new();
        hash.number(self.count() as i64);
        for (edge, region) in assigned {
            hash.text(edge);
            hash.number(i64::from(region));
        }
        for targets in &self.targets {
            hash.number(targets.len() as i64);
            for t in targets {
                hash.text(&net.edge(*t).id);
            }
        }
        hash.finish()
    }

    pub fn count(&self) -> usize {
        self.centroids.len()
    }

    pub fn of_edge(&self, edge: EdgeIdx) -> Option<RegionId> {
        self.of_edge[edge.index()]
    }

    pub fn centroid(&self, region: RegionId) -> Point {
        self.centroids[region.0 as usize]
    }

    pub fn members(&self, region: RegionId) -> &[EdgeIdx] {
        &self.members[region.0 as usize]
    }

    pub fn representative_edge(&self, region: RegionId) -> EdgeIdx {
        self.representatives[region.0 as usize]
    }

    pub fn iter(&self) -> impl Iterator<Item = RegionId> {
        (0..self.count() as u32).map(RegionId)
    }
}

fn distance2(a: Point, b: Point) -> f64 {
    (a.x - b.x).powi(2) + (a.y - b.y).powi(2)
}
