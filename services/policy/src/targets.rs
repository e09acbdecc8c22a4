//! Target edges of one call: a region's nearest edge with room, a few vehicles per edge.
use super::*;

impl Rebalancer {
    /// Hands out target edges for one call: vehicles already standing on a target count
    /// towards its cap.
    pub(super) fn spreader(&self, here: &[(EdgeIdx, RegionId)]) -> TargetSpreader<'_> {
        let mut load = HashMap::new();
        for (edge, _) in here {
            *load.entry(*edge).or_default() += 1;
        }
        TargetSpreader {
            net: &self.net,
            regions: &self.regions,
            load,
        }
    }
}

/// Target edges of one `Rebalance` call, nearest-free-first with
/// [`Regions::VEHICLES_PER_TARGET_EDGE`] vehicles per edge.
pub(super) struct TargetSpreader<'a> {
    net: &'a RoadNetwork,
    regions: &'a Regions,
    load: HashMap<EdgeIdx, usize>,
}

impl TargetSpreader<'_> {
    /// The edge a vehicle on `edge` (in region `own`) is sent to for region `target`: its own
    /// edge when it stays in its region, else the nearest target edge with room (when every
    /// one is full, the least loaded).
    pub(super) fn edge(&mut self, target: RegionId, own: RegionId, edge: EdgeIdx) -> EdgeIdx {
        if target == own {
            return edge;
        }
        let from = self.net.edge(edge).midpoint();
        let chosen = self
            .regions
            .pick_target(
                self.net,
                target,
                from,
                &self.load,
                Regions::VEHICLES_PER_TARGET_EDGE,
            )
            .unwrap_or_else(|| {
                *self
                    .regions
                    .targets(target)
                    .iter()
                    .min_by_key(|e| self.load.get(e).copied().unwrap_or(0))
                    .expect("every region has a target")
            });
        *self.load.entry(chosen).or_default() += 1;
        if let Some(n) = self.load.get_mut(&edge) {
            *n = n.saturating_sub(1);
        }
        chosen
    }
}
