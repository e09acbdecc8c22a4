//! `--idle cruise`: an idle vehicle keeps driving around its own region. SUMO's own
//! `randomCircling` walks off the network at its dead ends (on the Lower Manhattan extract it
//! lost half a fleet within the first hour), so the bridge drives the walk: an idle vehicle
//! that stands is sent to an edge drawn uniformly from its region's routable main-component
//! edges, stops there for a second, and is sent on.
use rand::SeedableRng as _;
use rand::seq::IndexedRandom as _;
use rand_chacha::ChaCha8Rng;
use star_roadnet::{EdgeIdx, Regions, RoadNetwork};

/// Shortest edge a cruising leg may end on: a vehicle must be able to stop on it.
const MIN_EDGE_M: f64 = 10.0;

pub(super) struct Cruising {
    /// Each region's edges a leg may end on.
    by_region: Vec<Vec<EdgeIdx>>,
    rng: ChaCha8Rng,
}

impl Cruising {
    pub(super) fn new(net: &RoadNetwork, regions: &Regions, seed: u64) -> Self {
        let class = net.routing_class();
        let by_region = regions
            .iter()
            .map(|r| {
                regions
                    .members(r)
                    .iter()
                    .copied()
                    .filter(|&e| {
                        let edge = net.edge(e);
                        edge.routable
                            && edge.in_main_component
                            && edge.length_m >= MIN_EDGE_M
                            && edge
                                .lanes
                                .first()
                                .is_some_and(|l| l.permissions.allows(class))
                    })
                    .collect()
            })
            .collect();
        Self {
            by_region,
            // Its own stream: the same seed cruises the same way whatever else draws numbers.
            rng: ChaCha8Rng::seed_from_u64(seed ^ 0x00c0_ffee),
        }
    }

    /// The next leg's end for a vehicle on `from`: another edge of `from`'s region (None off
    /// every region: the fleet only ever stands on main-component edges).
    pub(super) fn next_leg(&mut self, regions: &Regions, from: EdgeIdx) -> Option<EdgeIdx> {
        let region = regions.of_edge(from)?;
        let candidates = &self.by_region[region.0 as usize];
        for _ in 0..8 {
            let &edge = candidates.choose(&mut self.rng)?;
            if edge != from {
                return Some(edge);
            }
        }
        None
    }
}
