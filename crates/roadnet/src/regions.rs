//! K regions by k-means over edge midpoints (the paper's spatial partition, K = 13).
use crate::{EdgeIdx, Point, QueryError, RoadNetwork};
use linfa::DatasetBase;
use linfa::traits::{Fit, Predict};
use linfa_clustering::KMeans;
use ndarray::Array2;

/// Index of a region, 0..K.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RegionId(pub u32);

/// A partition of the main-component edges into K non-empty regions.
#[derive(Debug, Clone)]
pub struct Regions {
    /// Region of each edge; `None` for edges outside the main component.
    of_edge: Vec<Option<RegionId>>,
    centroids: Vec<Point>,
    members: Vec<Vec<EdgeIdx>>,
    /// The member edge nearest each centroid: where a rebalanced vehicle is sent.
    representatives: Vec<EdgeIdx>,
}

impl Regions {
    pub const DEFAULT_COUNT: usize = 13;

    /// Deterministic for a given network, `k` and `seed`.
    pub fn kmeans(net: &RoadNetwork, k: usize, seed: u64) -> Result<Self, QueryError> {
        let edges: Vec<EdgeIdx> = (0..net.edges().len() as u32)
            .map(EdgeIdx)
            .filter(|e| net.edge(*e).in_main_component)
            .collect();
        if k == 0 || k > edges.len() {
            return Err(QueryError::Regions(format!(
                "cannot make {k} regions from {} main-component edges",
                edges.len()
            )));
        }
        let mut points = Array2::<f64>::zeros((edges.len(), 2));
        for (row, e) in edges.iter().enumerate() {
            let m = net.edge(*e).midpoint();
            points[[row, 0]] = m.x;
            points[[row, 1]] = m.y;
        }
        let dataset = DatasetBase::from(points);
        let rng = <rand_xoshiro::Xoshiro256Plus as rand_core::SeedableRng>::seed_from_u64(seed);
        let model = KMeans::params_with_rng(k, rng)
            .n_runs(4)
            .max_n_iterations(300)
            .tolerance(1e-6)
            .fit(&dataset)
            .map_err(|e| QueryError::Regions(format!("k-means failed: {e}")))?;
        let labels = model.predict(&dataset);
        let mut of_edge = vec![None; net.edges().len()];
        let mut members = vec![Vec::new(); k];
        for (e, label) in edges.iter().zip(labels.iter()) {
            of_edge[e.index()] = Some(RegionId(*label as u32));
            members[*label].push(*e);
        }
        if let Some(empty) = members.iter().position(Vec::is_empty) {
            return Err(QueryError::Regions(format!(
                "k-means left region {empty} empty; use fewer regions"
            )));
        }
        let centroids: Vec<Point> = model
            .centroids()
            .rows()
            .into_iter()
            .map(|c| Point { x: c[0], y: c[1] })
            .collect();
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
        Ok(Self {
            of_edge,
            centroids,
            members,
            representatives,
        })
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
