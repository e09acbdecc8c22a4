//! The rule-based policies (`none`, `random`, `ha`) and the volumes `ha` ranks regions by.
use super::*;

impl Rebalancer {
    /// Mean volume per region over the recent steps, or the forecast when no history is given.
    pub(super) fn average_volumes(&self, query: &d::RebalanceQuery) -> Option<Vec<f64>> {
        if query.recent_volumes.is_empty() {
            return query.forecast.as_ref().map(|f| f.volumes.clone());
        }
        let n = query.recent_volumes.len() as f64;
        let mut sum = vec![0.0; self.regions.count()];
        for h in &query.recent_volumes {
            for (s, v) in sum.iter_mut().zip(&h.volumes) {
                *s += v;
            }
        }
        Some(sum.into_iter().map(|s| s / n).collect())
    }

    /// HA's region per vehicle. Candidates are the regions where requests appear (all, when
    /// the regions know no demand). A vehicle in a candidate region no more congested than
    /// the candidates' median stays; the others go to the least congested candidates, each
    /// region taking as many vehicles as its target edges hold
    /// ([`Regions::VEHICLES_PER_TARGET_EDGE`] each) before the next one is used, nearer
    /// regions first among equals.
    pub(super) fn historical_average_targets(
        &self,
        average: &[f64],
        here: &[(EdgeIdx, RegionId)],
    ) -> Vec<RegionId> {
        let mut candidates: Vec<RegionId> = self
            .regions
            .iter()
            .filter(|r| self.regions.has_demand(*r))
            .collect();
        if candidates.is_empty() {
            candidates = self.regions.iter().collect();
        }
        let mut by_volume: Vec<f64> = candidates.iter().map(|r| average[r.0 as usize]).collect();
        by_volume.sort_by(f64::total_cmp);
        let median = by_volume[by_volume.len() / 2];
        let mut room: Vec<usize> = self
            .regions
            .iter()
            .map(|r| self.regions.targets(r).len() * Regions::VEHICLES_PER_TARGET_EDGE)
            .collect();
        here.iter()
            .map(|(edge, own)| {
                if candidates.contains(own) && average[own.0 as usize] <= median {
                    return *own;
                }
                let origin = self.net.edge(*edge).midpoint();
                let distance = |r: RegionId| {
                    let c = self.regions.centroid(r);
                    (c.x - origin.x).hypot(c.y - origin.y)
                };
                let best = candidates
                    .iter()
                    .copied()
                    .filter(|r| room[r.0 as usize] > 0)
                    .min_by(|a, b| {
                        average[a.0 as usize]
                            .total_cmp(&average[b.0 as usize])
                            .then(distance(*a).total_cmp(&distance(*b)))
                    })
                    .unwrap_or(*own);
                if best != *own {
                    room[best.0 as usize] = room[best.0 as usize].saturating_sub(1);
                }
                best
            })
            .collect()
    }
}
