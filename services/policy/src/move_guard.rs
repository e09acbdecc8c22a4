//! A safety net for learned policies outside the conditions they were trained in.
//!
//! **The rule:** a learned policy's move of an idle vehicle is driven only if the pickup of
//! some open request the rule counts is nearer, in free-flow travel time, to the move's target
//! edge than to the edge the vehicle stands on; otherwise the vehicle stays
//! ([`MoveGuardRule`]: `nearer` counts every open request, `unserved` only those no idle
//! vehicle reaches, where it stands, within the wait the request has left). A move that
//! brings a vehicle nearer no waiting passenger can pay only through demand that has not
//! appeared yet, and guessing that demand is what a learned policy gets wrong where it was
//! not trained (the shipped STAR on an evening with a thirtieth of its training demand drove
//! half the fleet's CO2 into moves and served half as many passengers as staying). A move
//! toward a passenger an idle vehicle already reaches pays nothing either: that vehicle is
//! sent. Where demand outruns the idle vehicles, as in the conditions STAR gains in, the
//! passengers nobody reaches are the ones a move can serve — or so `unserved` supposes; the
//! moving vehicle does not reach them in time either, which is why the `demand` rule
//! ([`crate::demand_guard`]) asks for demand to come instead.
use star_domain::MoveGuardRule;
use star_roadnet::{EdgeIdx, EdgeWeights, RoadNetwork};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};
use std::sync::Arc;

/// An open request as the guard sees it: its pickup, and how much of its maximum wait is left.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OpenPickup {
    pub edge: EdgeIdx,
    pub wait_left_s: f64,
}

/// The rule above over one network (free-flow times, the planner's junction waits included).
#[derive(Debug)]
pub struct MoveGuard {
    net: Arc<RoadNetwork>,
    weights: EdgeWeights,
    rule: MoveGuardRule,
    /// The arcs into each edge (from, junction time): the `unserved` rule searches backward
    /// from each pickup.
    arcs_into: Vec<Vec<(EdgeIdx, f32)>>,
}

impl MoveGuard {
    pub fn new(net: Arc<RoadNetwork>, rule: MoveGuardRule) -> Self {
        let weights = net.free_flow();
        let mut arcs_into = vec![Vec::new(); net.edges().len()];
        if rule == MoveGuardRule::Unserved {
            for from in (0..net.edges().len()).map(|i| EdgeIdx(i as u32)) {
                for arc in net.arcs(from) {
                    arcs_into[arc.to.index()].push((from, arc.junction_time_s));
                }
            }
        }
        Self {
            net,
            weights,
            rule,
            arcs_into,
        }
    }

    pub fn rule(&self) -> MoveGuardRule {
        self.rule
    }

    /// One call's judge: the open pickups the rule counts (given every open pickup and the
    /// edges of the call's idle vehicles), and the travel times from each edge asked about,
    /// computed once per call.
    pub fn judge<'a>(&'a self, open: &[OpenPickup], idle: &[EdgeIdx]) -> MoveJudge<'a> {
        let pickups = match self.rule {
            MoveGuardRule::Nearer => open.iter().map(|p| p.edge).collect(),
            // `demand` judges demand to come, which this guard does not see
            // ([`crate::demand_guard`]): it counts no waiting pickup, so nothing moves.
            MoveGuardRule::Demand => Vec::new(),
            MoveGuardRule::Unserved => {
                let mut is_idle = vec![false; self.net.edges().len()];
                for e in idle {
                    is_idle[e.index()] = true;
                }
                open.iter()
                    .filter(|p| p.wait_left_s > 0.0 && !self.reached_within(p, &is_idle))
                    .map(|p| p.edge)
                    .collect()
            }
        };
        MoveJudge {
            guard: self,
            pickups,
            times: HashMap::new(),
        }
    }

    /// Whether a vehicle standing on an edge marked in `is_idle` reaches `pickup` within its
    /// wait left: a search backward from the pickup, stopped at the first idle vehicle's
    /// edge or past the wait left. The times are those of [`star_roadnet::dijkstra_from`]
    /// (from the end of the vehicle's edge; its own edge is where it stands).
    fn reached_within(&self, pickup: &OpenPickup, is_idle: &[bool]) -> bool {
        let target = pickup.edge;
        if is_idle[target.index()] {
            return true;
        }
        let limit = pickup.wait_left_s as f32;
        let mut time = HashMap::<EdgeIdx, f32>::new();
        let mut heap = BinaryHeap::new();
        // Non-negative f32s order like their bit patterns.
        for &(from, t) in &self.arcs_into[target.index()] {
            if t < *time.get(&from).unwrap_or(&f32::INFINITY) {
                time.insert(from, t);
                heap.push(Reverse((t.to_bits(), from.0)));
            }
        }
        while let Some(Reverse((bits, u))) = heap.pop() {
            let (u, t) = (EdgeIdx(u), f32::from_bits(bits));
            if t > limit {
                return false;
            }
            if t > time[&u] {
                continue;
            }
            if is_idle[u.index()] {
                return true;
            }
            // Reaching the end of `from` costs the junction into `u` and `u` itself more.
            let through = t + self.weights.time_s(u);
            for &(from, j) in &self.arcs_into[u.index()] {
                let candidate = through + j;
                if from != target && candidate < *time.get(&from).unwrap_or(&f32::INFINITY) {
                    time.insert(from, candidate);
                    heap.push(Reverse((candidate.to_bits(), from.0)));
                }
            }
        }
        false
    }
}

/// [`MoveGuard`] for one decision step.
#[derive(Debug)]
pub struct MoveJudge<'a> {
    guard: &'a MoveGuard,
    /// The open pickups the rule counts.
    pickups: Vec<EdgeIdx>,
    /// Free-flow seconds from an edge to each counted pickup.
    times: HashMap<EdgeIdx, Vec<f32>>,
}

impl MoveJudge<'_> {
    pub fn rule(&self) -> MoveGuardRule {
        self.guard.rule
    }

    /// How many open pickups the rule counts in this step.
    pub fn counted(&self) -> usize {
        self.pickups.len()
    }

    /// Whether a move from `from` to `to` passes the rule: some counted pickup is nearer `to`.
    pub fn pays(&mut self, from: EdgeIdx, to: EdgeIdx) -> bool {
        if from == to || self.pickups.is_empty() {
            return from == to;
        }
        let here = self.times_from(from);
        let there = self.times_from(to);
        here.iter().zip(&there).any(|(h, t)| t < h)
    }

    fn times_from(&mut self, edge: EdgeIdx) -> Vec<f32> {
        let (guard, pickups) = (self.guard, &self.pickups);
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

    /// A one-way line a → b → c → d (each 100 m at 10 m/s, 10 s at free flow).
    fn line() -> Arc<RoadNetwork> {
        let xml = r#"<net>
  <location netOffset="0,0" convBoundary="0,0,400,0" origBoundary="0,0,400,0" projParameter="!"/>
  <edge id="a" from="n0" to="n1"><lane id="a_0" index="0" speed="10" length="100" shape="0,0 100,0"/></edge>
  <edge id="b" from="n1" to="n2"><lane id="b_0" index="0" speed="10" length="100" shape="100,0 200,0"/></edge>
  <edge id="c" from="n2" to="n3"><lane id="c_0" index="0" speed="10" length="100" shape="200,0 300,0"/></edge>
  <edge id="d" from="n3" to="n4"><lane id="d_0" index="0" speed="10" length="100" shape="300,0 400,0"/></edge>
  <junction id="n0" type="dead_end" x="0" y="0"/>
  <junction id="n1" type="priority" x="100" y="0"/>
  <junction id="n2" type="priority" x="200" y="0"/>
  <junction id="n3" type="priority" x="300" y="0"/>
  <junction id="n4" type="dead_end" x="400" y="0"/>
  <connection from="a" to="b" fromLane="0" toLane="0"/>
  <connection from="b" to="c" fromLane="0" toLane="0"/>
  <connection from="c" to="d" fromLane="0" toLane="0"/>
</net>"#;
        Arc::new(RoadNetwork::from_xml("line", xml, star_roadnet::VehicleClass::TAXI).unwrap())
    }

    fn waiting(edge: EdgeIdx, wait_left_s: f64) -> OpenPickup {
        OpenPickup { edge, wait_left_s }
    }

    #[test]
    fn a_move_pays_only_toward_a_waiting_pickup() {
        let net = line();
        let e = |id: &str| net.edge_idx(id).unwrap();
        let guard = MoveGuard::new(Arc::clone(&net), MoveGuardRule::Nearer);
        let idle = [e("a")];
        // The passenger waits on c: a → b brings the vehicle nearer.
        let toward = [waiting(e("c"), 300.0)];
        assert!(guard.judge(&toward, &idle).pays(e("a"), e("b")));
        // The passenger waits on a, where the vehicle is: any move is away.
        let here = [waiting(e("a"), 300.0)];
        assert!(!guard.judge(&here, &idle).pays(e("a"), e("b")));
        // Two passengers, one behind and one ahead: the one ahead makes the move pay.
        let both = [waiting(e("a"), 300.0), waiting(e("c"), 300.0)];
        assert!(guard.judge(&both, &idle).pays(e("a"), e("b")));
        // Nobody waiting: only staying passes.
        assert!(!guard.judge(&[], &idle).pays(e("a"), e("b")));
        assert!(guard.judge(&[], &idle).pays(e("b"), e("b")));
    }

    /// `unserved`: a move toward a passenger some idle vehicle already reaches in time pays
    /// nothing (that vehicle is sent); toward one nobody reaches, it pays.
    #[test]
    fn under_the_unserved_rule_a_move_pays_only_toward_a_passenger_nobody_reaches() {
        let net = line();
        let e = |id: &str| net.edge_idx(id).unwrap();
        let free = net.free_flow();
        let from_end = |from: &str, to: &str| {
            star_roadnet::dijkstra_from(&net, &free, e(from)).0[e(to).index()] as f64
        };
        // The passenger on d has 15 s of wait left: from a it is b and c away (at least
        // 20 s), from c only the junction.
        let (from_a, from_c) = (from_end("a", "d"), from_end("c", "d"));
        assert!(from_a >= 20.0 && from_c < 15.0, "{from_a} {from_c}");
        let unserved = MoveGuard::new(Arc::clone(&net), MoveGuardRule::Unserved);
        let nearer = MoveGuard::new(Arc::clone(&net), MoveGuardRule::Nearer);
        let passenger = [waiting(e("d"), 15.0)];
        // Alone on a, the vehicle does not reach her in time: its move toward her pays.
        let mut alone = unserved.judge(&passenger, &[e("a")]);
        assert_eq!(alone.counted(), 1);
        assert!(alone.pays(e("a"), e("b")));
        // Another idle vehicle on c reaches her: the same move pays nothing, though it is
        // nearer her (which is all `nearer` asks).
        let both = [e("a"), e("c")];
        let mut covered = unserved.judge(&passenger, &both);
        assert_eq!(covered.counted(), 0);
        assert!(!covered.pays(e("a"), e("b")));
        assert!(nearer.judge(&passenger, &both).pays(e("a"), e("b")));
        // With the whole wait left, the vehicle on a reaches her itself: it need not move.
        let patient = [waiting(e("d"), 300.0)];
        assert!(!unserved.judge(&patient, &[e("a")]).pays(e("a"), e("b")));
        // A vehicle standing on her edge reaches her at once.
        assert_eq!(
            unserved.judge(&[waiting(e("d"), 1.0)], &[e("d")]).counted(),
            0
        );
        // A passenger whose wait is used up cannot be served by any move.
        let late = [waiting(e("d"), 0.0)];
        assert!(!unserved.judge(&late, &[e("a")]).pays(e("a"), e("b")));
        // The backward search agrees with the forward one at the limit: a wait left just
        // above the time from a's end reaches her; just below does not.
        let at = |left: f64| {
            unserved
                .judge(&[waiting(e("d"), left)], &[e("a")])
                .counted()
        };
        assert_eq!(at(from_a + 0.01), 0);
        assert_eq!(at(from_a - 0.01), 1);
    }
}
