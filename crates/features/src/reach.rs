//! Action masking for learned policies: the regions a vehicle reaches in time.
use star_roadnet::{EdgeIdx, RegionId, Regions, RoadNetwork};
use std::collections::HashMap;
use std::sync::Arc;

/// Action masking for learned policies: a vehicle may stay in its region or go to a region
/// whose nearest target edge it reaches within `reach_s` at free flow (the planner's
/// junction waits included). A region farther than that cannot pay: the requests it holds
/// now have been served or given up by the time the vehicle would arrive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachMask {
    pub reach_s: f64,
    /// A vehicle whose chosen region is masked stays, instead of taking its best allowed
    /// region (a veto on the policy's own choice rather than a constraint on it).
    pub masked_stays: bool,
}

impl ReachMask {
    /// The mask's time must be a positive number of seconds (named as its flag).
    pub fn validate(&self) -> Result<(), ReachMaskError> {
        if self.reach_s.is_finite() && self.reach_s > 0.0 {
            Ok(())
        } else {
            Err(ReachMaskError(self.reach_s))
        }
    }
}

/// A reach mask's time that is not a positive number of seconds.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("--reach-mask: need a positive number of seconds, got {0}")]
pub struct ReachMaskError(pub f64);

/// A [`ReachMask`] over one network and its regions: which regions each vehicle may be sent
/// to. The policy that applies it and the simulator that logs it for the learner share it,
/// so training bootstraps from exactly the actions the policy could take.
#[derive(Debug, Clone)]
pub struct ReachMasker {
    net: Arc<RoadNetwork>,
    regions: Arc<Regions>,
    mask: ReachMask,
    weights: star_roadnet::EdgeWeights,
}

impl ReachMasker {
    pub fn new(net: Arc<RoadNetwork>, regions: Arc<Regions>, mask: ReachMask) -> Self {
        let weights = net.free_flow();
        Self {
            net,
            regions,
            mask,
            weights,
        }
    }

    pub fn mask(&self) -> ReachMask {
        self.mask
    }

    /// Per vehicle at `here`, 1 for each region it may be sent to (`[vehicles × K]`,
    /// row-major): its own region, and those whose nearest target edge it reaches in time.
    pub fn allowed(&self, here: &[(EdgeIdx, RegionId)]) -> Vec<f32> {
        let k = self.regions.count();
        let mut allowed = vec![0.0f32; here.len() * k];
        let mut by_edge: HashMap<EdgeIdx, Vec<f32>> = HashMap::new();
        for (i, (edge, own)) in here.iter().enumerate() {
            let row = by_edge.entry(*edge).or_insert_with(|| {
                let (time, _) = star_roadnet::dijkstra_from(&self.net, &self.weights, *edge);
                self.regions
                    .iter()
                    .map(|r| {
                        let nearest = self
                            .regions
                            .targets(r)
                            .iter()
                            .map(|t| if t == edge { 0.0 } else { time[t.index()] })
                            .fold(f32::INFINITY, f32::min);
                        f32::from(u8::from(f64::from(nearest) <= self.mask.reach_s))
                    })
                    .collect()
            });
            allowed[i * k..(i + 1) * k].copy_from_slice(row);
            allowed[i * k + own.0 as usize] = 1.0;
        }
        allowed
    }

    /// [`Self::allowed`] as each vehicle's allowed region ids (how transitions log it).
    pub fn allowed_ids(&self, here: &[(EdgeIdx, RegionId)]) -> Vec<Vec<u32>> {
        let k = self.regions.count();
        self.allowed(here)
            .chunks(k.max(1))
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|(_, a)| **a > 0.5)
                    .map(|(r, _)| r as u32)
                    .collect()
            })
            .collect()
    }
}
