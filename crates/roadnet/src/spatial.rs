//! Nearest-edge lookup over lane geometry with an R-tree.
use crate::{Edge, EdgeIdx, Point};
use rstar::primitives::{GeomWithData, Line};
use rstar::{PointDistance, RTree};

/// One segment of an edge's shape, with the edge and the shape distance where it starts.
type Segment = GeomWithData<Line<[f64; 2]>, (EdgeIdx, f64)>;

#[derive(Debug)]
pub(crate) struct EdgeIndex {
    tree: RTree<Segment>,
}

impl EdgeIndex {
    /// Indexes main-component edges only: a vehicle placed anywhere else might not reach every region.
    pub fn build(edges: &[Edge]) -> Self {
        let mut segments = Vec::new();
        for (i, edge) in edges
            .iter()
            .enumerate()
            .filter(|(_, e)| e.in_main_component)
        {
            let mut along = 0.0;
            for w in edge.shape().windows(2) {
                let (a, b) = (w[0], w[1]);
                segments.push(Segment::new(
                    Line::new([a.x, a.y], [b.x, b.y]),
                    (EdgeIdx(i as u32), along),
                ));
                along += dist(a, b);
            }
        }
        Self {
            tree: RTree::bulk_load(segments),
        }
    }

    /// The nearest edge, the offset (in edge length, metres) of the closest point on it, and
    /// the straight-line distance to that point (metres).
    pub fn nearest(&self, edges: &[Edge], p: Point) -> Option<(EdgeIdx, f64, f64)> {
        let seg = self.tree.nearest_neighbor(&[p.x, p.y])?;
        Some(Self::on_segment(edges, seg, p))
    }

    /// Like [`Self::nearest`], preferring an edge that runs in the direction `heading_deg`
    /// (compass degrees, clockwise from north): among the segments within `radius_m` of the
    /// nearest one's distance, the nearest whose direction is within 90° of the heading (a
    /// two-way street's two edges lie on top of each other; the heading tells them apart).
    pub fn nearest_heading(
        &self,
        edges: &[Edge],
        p: Point,
        heading_deg: f64,
        radius_m: f64,
    ) -> Option<(EdgeIdx, f64, f64)> {
        let mut candidates = self.tree.nearest_neighbor_iter_with_distance_2(&[p.x, p.y]);
        let (nearest, nearest_d2) = candidates.next()?;
        let reach = nearest_d2.sqrt() + radius_m;
        let along_heading = |seg: &Segment| {
            let line = seg.geom();
            let (dx, dy) = (line.to[0] - line.from[0], line.to[1] - line.from[1]);
            let direction = dx.atan2(dy).to_degrees(); // network x east, y north
            let diff = (direction - heading_deg).rem_euclid(360.0);
            diff.min(360.0 - diff) <= 90.0
        };
        let best = std::iter::once((nearest, nearest_d2))
            .chain(candidates)
            .take_while(|(_, d2)| d2.sqrt() <= reach)
            .find(|(seg, _)| along_heading(seg))
            .map_or(nearest, |(seg, _)| seg);
        Some(Self::on_segment(edges, best, p))
    }

    fn on_segment(edges: &[Edge], seg: &Segment, p: Point) -> (EdgeIdx, f64, f64) {
        let (idx, along) = seg.data;
        let line = seg.geom();
        let (a, b) = (line.from, line.to);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((p.x - a[0]) * dx + (p.y - a[1]) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let edge = &edges[idx.index()];
        let shape_len = shape_length(edge.shape());
        let shape_offset = along + t * len2.sqrt();
        // Lane shapes and lengths differ slightly (junction cuts): scale to the edge length.
        let offset = if shape_len > 0.0 {
            shape_offset / shape_len * edge.length_m
        } else {
            0.0
        };
        let distance_m = seg.distance_2(&[p.x, p.y]).sqrt();
        (idx, offset.clamp(0.0, edge.length_m), distance_m)
    }
}

fn dist(a: Point, b: Point) -> f64 {
    (a.x - b.x).hypot(a.y - b.y)
}

pub(crate) fn shape_length(shape: &[Point]) -> f64 {
    shape.windows(2).map(|w| dist(w[0], w[1])).sum()
}

/// The point at `fraction` (0..=1) of the shape's length.
pub(crate) fn point_along(shape: &[Point], fraction: f64) -> Point {
    let target = shape_length(shape) * fraction.clamp(0.0, 1.0);
    let mut walked = 0.0;
    for w in shape.windows(2) {
        let d = dist(w[0], w[1]);
        if walked + d >= target && d > 0.0 {
            let t = (target - walked) / d;
            return Point {
                x: w[0].x + t * (w[1].x - w[0].x),
                y: w[0].y + t * (w[1].y - w[0].y),
            };
        }
        walked += d;
    }
    *shape.last().unwrap_or(&Point { x: 0.0, y: 0.0 })
}
