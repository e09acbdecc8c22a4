//! A safety net for learned policies outside the conditions they were trained in.
//!
//! **The rule:** a learned policy's move of an idle vehicle is driven only if the pickup of
//! some open request is nearer, in free-flow travel time, to the move's target edge than to
//! the edge the vehicle stands on; otherwise the vehicle stays. A move that brings a vehicle
//! nearer no waiting passenger can pay only through demand that has not appeared yet, and
//! guessing that demand is what a learned policy gets wrong where it was not trained (the
//! shipped STAR on an evening with a thirtieth of its training demand drove half the fleet's
//! CO2 into moves and served half as many passengers as staying). Where open requests are
//! plentiful, as in the conditions it was trained in, almost every move has one nearer.
use star_roadnet::{EdgeIdx, EdgeWeights, RoadNetwork};
use std::collections::HashMap;
use std::sync::Arc;

/// The rule above over one network (free-flow times, the planner's junction waits included).
#[derive(Debug)]
pub struct MoveGuard {
    net: Arc<RoadNetwork>,
    weights: EdgeWeights,
}

impl MoveGuard {
    pub fn new(net: Arc<RoadNetwork>) -> Self {
        let weights = net.free_flow();
        Self { net, weights }
    }

    /// One call's judge: the call's open pickups, and the travel times from each edge asked
    /// about, computed once per call.
    pub fn judge<'a>(&'a self, pickups: &'a [EdgeIdx]) -> MoveJudge<'a> {
        MoveJudge {
            guard: self,
            pickups,
            times: HashMap::new(),
        }
    }
}

/// [`MoveGuard`] for one decision step.
#[derive(Debug)]
pub struct MoveJudge<'a> {
    guard: &'a MoveGuard,
    pickups: &'a [EdgeIdx],
    /// Free-flow seconds from an edge to each pickup.
    times: HashMap<EdgeIdx, Vec<f32>>,
}

impl MoveJudge<'_> {
    /// Whether a move from `from` to `to` passes the rule: some open pickup is nearer `to`.
    pub fn pays(&mut self, from: EdgeIdx, to: EdgeIdx) -> bool {
        if from == to || self.pickups.is_empty() {
            return from == to;
        }
        let here = self.times_from(from);
        let there = self.times_from(to);
        here.iter().zip(&there).any(|(h, t)| t < h)
    }

    fn times_from(&mut self, edge: EdgeIdx) -> Vec<f32> {
        let (guard, pickups) = (self.guard, self.pickups);
        self.times
            .entry(edge)
            .or_insert_with(|| {
                let (time, _) = star_roadnet::dijkstra_from(&guard.net, &guard.weights, edge);
                // A pickup on the vehicle's own edge is where it stands (the search times
                // edges from this one's end, so its own would be a loop back to it).
                pickups
                    .iter()
                    .map(|p| match *p == edge {
                        true => 0.0,
                        false => time.get(p.index()).copied().unwrap_or(f32::INFINITY),
                    })
                    .collect()
            })
            .clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A one-way line a → b → c (each 100 m at 10 m/s): from a, c is two edges away; from b,
    /// one.
    fn line() -> Arc<RoadNetwork> {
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
        Arc::new(RoadNetwork::from_xml("line", xml, star_roadnet::VehicleClass::TAXI).unwrap())
    }

    #[test]
    fn a_move_pays_only_toward_a_waiting_pickup() {
        let net = line();
        let e = |id: &str| net.edge_idx(id).unwrap();
        let guard = MoveGuard::new(Arc::clone(&net));
        // The passenger waits on c: a → b brings the vehicle nearer.
        let toward = [e("c")];
        assert!(guard.judge(&toward).pays(e("a"), e("b")));
        // The passenger waits on a, where the vehicle is: any move is away.
        let here = [e("a")];
        assert!(!guard.judge(&here).pays(e("a"), e("b")));
        // Two passengers, one behind and one ahead: the one ahead makes the move pay.
        let both = [e("a"), e("c")];
        assert!(guard.judge(&both).pays(e("a"), e("b")));
        // Nobody waiting: only staying passes.
        assert!(!guard.judge(&[]).pays(e("a"), e("b")));
        assert!(guard.judge(&[]).pays(e("b"), e("b")));
    }
}
