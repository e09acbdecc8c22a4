//! `oracle`: a yardstick for rebalancing, not a policy an operator could run. It is told
//! every ride request of the run before it is made (the run's demand file), and at each
//! decision step moves an idle vehicle to the pickup of each request of the next
//! [`HORIZON_STEPS`] steps that no idle vehicle could reach within W once it is made — and
//! only those. Its result answers "how much can rebalancing buy here at all": if even
//! perfect knowledge of where the next requests appear cannot lower CO2 per passenger
//! below doing nothing, no learned policy can, and the cause is the world (supply, distances,
//! what a move costs), not the learning.
//!
//! It is greedy (requests in the order they will be made, each served by the nearest free
//! vehicle), so it is a strong rebalancer rather than a proven bound.
//!
//! `oracle-eco` asks of each move what the CO2-per-passenger metric asks: does it bring a
//! passenger who would otherwise go unserved, for less CO2 than the average passenger? It
//! also counts the vehicles that are serving now but will be free at their last stop in
//! time to reach the request within W ([`FreeingVehicle`]: a parked fleet serves those
//! requests without any move), and it moves only when the move's CO2 plus the trip's
//! (free flow, unpooled) is within the run's CO2 per passenger so far ([`Co2Budget`]).
use star_roadnet::{EdgeIdx, TravelTimeOracle};

/// Requests this many decision steps ahead are looked at.
pub const HORIZON_STEPS: f64 = 2.0;
/// Free-flow times are optimistic in traffic: a vehicle counts as reaching a pickup within
/// W only if its free-flow time is within this share of W.
pub const REACH_SHARE_OF_WAIT: f64 = 0.8;

/// A request of the run's demand, known to the oracle before it is made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpcomingRequest {
    pub depart_s: f64,
    pub pickup: EdgeIdx,
    pub dropoff: EdgeIdx,
}

/// A vehicle serving now whose plan ends at `at` at about `free_at_s` (its last stop's
/// planned arrival): it covers a request it can reach within W from there, without a move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeingVehicle {
    pub at: EdgeIdx,
    pub free_at_s: f64,
}

/// The most an extra passenger may cost, grams of CO2: the move to the pickup plus the trip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Co2Budget {
    pub max_marginal_g: f64,
}

/// What `oracle-eco` adds to the plain oracle's view: the vehicles freeing up, and the budget.
#[derive(Debug, Clone, Copy)]
pub struct Pricing<'a> {
    pub freeing: &'a [FreeingVehicle],
    pub budget: Co2Budget,
}

/// Free-flow seconds from `from` to `to` (0 on the same edge); `None` when unreachable.
fn time_s(travel: &impl TravelTimeOracle, from: EdgeIdx, to: EdgeIdx) -> Option<f64> {
    if from == to {
        Some(0.0)
    } else {
        travel.edge_to_edge_s(from, to).map(f64::from)
    }
}

/// An idle vehicle (no stops): where it is, and whether it is due for rebalancing (only
/// those may be moved; the others still cover requests near them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdleVehicle {
    pub vehicle: usize,
    pub at: EdgeIdx,
    pub movable: bool,
}

/// The moves (vehicle, pickup edge) for the requests made in (now, now + horizon]:
/// `upcoming` sorted by departure. A request that an idle vehicle reaches within W from
/// where it stands takes that vehicle (the nearest); one that none does takes the nearest
/// movable vehicle that can be at its pickup by the end of its wait, sent there now; a
/// request no vehicle can reach in time moves nobody. With `pricing` (`oracle-eco`), a
/// request is covered by a vehicle reaching it within the whole of W rather than 0.8 W, one
/// that a freeing vehicle reaches within W of its departure moves nobody either (that vehicle
/// is then taken), nor does one whose move and trip would cost more than the budget.
pub fn moves(
    now_s: f64,
    horizon_s: f64,
    max_wait_s: f64,
    upcoming: &[UpcomingRequest],
    idle: &[IdleVehicle],
    travel: &impl TravelTimeOracle,
    pricing: Option<Pricing<'_>>,
) -> Vec<(usize, EdgeIdx)> {
    let reach_s = REACH_SHARE_OF_WAIT * max_wait_s;
    // Priced, a move that was not needed is the waste to avoid: a request counts as served
    // without one if a vehicle can be there within the whole of W, as the dispatcher allows.
    let cover_s = if pricing.is_some() {
        max_wait_s
    } else {
        reach_s
    };
    let first = upcoming.partition_point(|r| r.depart_s <= now_s);
    let mut taken = vec![false; idle.len()];
    let mut freeing_taken = vec![false; pricing.map_or(0, |p| p.freeing.len())];
    let mut out = Vec::new();
    let nearest =
        |taken: &[bool], pickup: EdgeIdx, within_s: f64, movable_only: bool, max_move_g: f64| {
            idle.iter()
                .enumerate()
                .filter(|(i, v)| !taken[*i] && (v.movable || !movable_only))
                .filter(|(_, v)| {
                    max_move_g.is_infinite()
                        || travel
                            .edge_to_edge_co2_g(v.at, pickup)
                            .is_some_and(|g| f64::from(g) <= max_move_g)
                })
                .filter_map(|(i, v)| {
                    let t = time_s(travel, v.at, pickup)?;
                    (t <= within_s).then_some((i, t))
                })
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(i, _)| i)
        };
    for r in upcoming[first..]
        .iter()
        .take_while(|r| r.depart_s <= now_s + horizon_s)
    {
        if let Some(i) = nearest(&taken, r.pickup, cover_s, false, f64::INFINITY) {
            taken[i] = true;
            continue;
        }
        let max_move_g = match pricing {
            None => f64::INFINITY,
            Some(p) => {
                let covered = p
                    .freeing
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| !freeing_taken[*i])
                    .find(|(_, f)| {
                        time_s(travel, f.at, r.pickup)
                            .is_some_and(|t| f.free_at_s.max(now_s) + t <= r.depart_s + cover_s)
                    });
                if let Some((i, _)) = covered {
                    freeing_taken[i] = true;
                    continue;
                }
                let Some(trip_g) = travel.edge_to_edge_co2_g(r.pickup, r.dropoff) else {
                    continue;
                };
                p.budget.max_marginal_g - f64::from(trip_g)
            }
        };
        if max_move_g < 0.0 {
            continue;
        }
        let lead_s = r.depart_s - now_s;
        if let Some(i) = nearest(&taken, r.pickup, lead_s + reach_s, true, max_move_g) {
            taken[i] = true;
            out.push((idle[i].vehicle, r.pickup));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use star_roadnet::EdgeWeights;

    /// Edges on a line, 60 s apart.
    struct Line;
    impl TravelTimeOracle for Line {
        fn weights(&self) -> &EdgeWeights {
            unreachable!("not used by the oracle")
        }
        fn edge_to_edge_s(&self, from: EdgeIdx, to: EdgeIdx) -> Option<f32> {
            Some(60.0 * (from.0 as f32 - to.0 as f32).abs())
        }
        /// 100 g per edge.
        fn edge_to_edge_co2_g(&self, from: EdgeIdx, to: EdgeIdx) -> Option<f32> {
            Some(100.0 * (from.0 as f32 - to.0 as f32).abs())
        }
    }

    /// A request for a 2-edge trip (200 g).
    fn request(depart_s: f64, pickup: u32) -> UpcomingRequest {
        UpcomingRequest {
            depart_s,
            pickup: EdgeIdx(pickup),
            dropoff: EdgeIdx(pickup + 2),
        }
    }

    fn priced(freeing: &[FreeingVehicle], max_marginal_g: f64) -> Pricing<'_> {
        Pricing {
            freeing,
            budget: Co2Budget { max_marginal_g },
        }
    }

    fn vehicle(vehicle: usize, at: u32, movable: bool) -> IdleVehicle {
        IdleVehicle {
            vehicle,
            at: EdgeIdx(at),
            movable,
        }
    }

    #[test]
    fn only_requests_no_idle_vehicle_reaches_in_time_move_a_vehicle() {
        // W = 300 s: reach within 240 s, i.e. 4 edges.
        let upcoming = [request(10.0, 3), request(60.0, 20), request(400.0, 40)];
        let idle = [
            vehicle(0, 0, true),
            vehicle(1, 15, true),
            vehicle(2, 30, true),
        ];
        let moves = moves(0.0, 180.0, 300.0, &upcoming, &idle, &Line, None);
        // Edge 3 is covered by vehicle 0 standing still; edge 20 is 300 s from vehicle 1,
        // more than 240 s but within 60 + 240 s, so it goes now; the request at 400 s is
        // beyond the horizon.
        assert_eq!(moves, vec![(1, EdgeIdx(20))]);
    }

    #[test]
    fn a_vehicle_serves_one_request_and_only_due_vehicles_move() {
        let upcoming = [request(10.0, 2), request(20.0, 2), request(30.0, 9)];
        // Vehicle 0 covers the first request but may not move; vehicle 1 is due.
        let idle = [vehicle(0, 1, false), vehicle(1, 6, true)];
        let moves = moves(0.0, 180.0, 300.0, &upcoming, &idle, &Line, None);
        // Second request at edge 2: vehicle 0 is taken, vehicle 1 (4 edges, 240 s) covers
        // it where it stands; the third then has nobody left.
        assert!(moves.is_empty(), "{moves:?}");
    }

    #[test]
    fn requests_already_made_and_unreachable_ones_move_nobody() {
        let upcoming = [request(-5.0, 50), request(0.0, 50), request(20.0, 90)];
        let idle = [vehicle(0, 0, true)];
        // The first two are made already (the dispatcher has them); edge 90 is 5,400 s away.
        assert!(moves(0.0, 180.0, 300.0, &upcoming, &idle, &Line, None).is_empty());
    }

    #[test]
    fn with_a_co2_budget_only_moves_whose_passenger_costs_less_than_it_go() {
        // W = 300 s, requests at 120 s. Edge 10 is 6 edges from vehicle 0 (600 g move +
        // 200 g trip); edge 26 is 6 edges from vehicle 1 but its trip is 5 edges long (600 g
        // + 500 g). Both are beyond W where the vehicles stand, and within 120 + 240 s for a
        // vehicle sent now.
        let long_trip = UpcomingRequest {
            dropoff: EdgeIdx(31),
            ..request(120.0, 26)
        };
        let upcoming = [request(120.0, 10), long_trip];
        let idle = [vehicle(0, 4, true), vehicle(1, 20, true)];
        let unbudgeted = moves(0.0, 180.0, 300.0, &upcoming, &idle, &Line, None);
        assert_eq!(unbudgeted, vec![(0, EdgeIdx(10)), (1, EdgeIdx(26))]);
        let budget = Some(priced(&[], 850.0));
        let budgeted = moves(0.0, 180.0, 300.0, &upcoming, &idle, &Line, budget);
        assert_eq!(budgeted, vec![(0, EdgeIdx(10))]);
        // A budget below the trip alone moves nobody.
        let tight = Some(priced(&[], 150.0));
        assert!(moves(0.0, 180.0, 300.0, &upcoming, &idle, &Line, tight).is_empty());
    }

    #[test]
    fn with_a_budget_requests_served_anyway_move_nobody() {
        // Edge 10 at 60 s, vehicle 0 at 5: 300 s, beyond 0.8 W but within W. Unpriced it
        // is sent; priced, it counts as serving the request where it stands.
        let upcoming = [request(60.0, 10)];
        let near = [vehicle(0, 5, true)];
        let unpriced = moves(0.0, 180.0, 300.0, &upcoming, &near, &Line, None);
        assert_eq!(unpriced, vec![(0, EdgeIdx(10))]);
        let budget = Some(priced(&[], 1e6));
        assert!(moves(0.0, 180.0, 300.0, &upcoming, &near, &Line, budget).is_empty());
        // Edge 10 at 120 s, vehicle 0 at 4 (360 s, more than W) would be sent. A vehicle
        // dropping off at edge 12 at 100 s reaches it by 220 s, within 120 + 300 s: no move.
        // One dropping off there at 330 s arrives at 450 s, too late: the move goes.
        let upcoming = [request(120.0, 10)];
        let far = [vehicle(0, 4, true)];
        let soon = [FreeingVehicle {
            at: EdgeIdx(12),
            free_at_s: 100.0,
        }];
        let budget = Some(priced(&soon, 1e6));
        assert!(moves(0.0, 180.0, 300.0, &upcoming, &far, &Line, budget).is_empty());
        let late = [FreeingVehicle {
            at: EdgeIdx(12),
            free_at_s: 330.0,
        }];
        let budget = Some(priced(&late, 1e6));
        let moved = moves(0.0, 180.0, 300.0, &upcoming, &far, &Line, budget);
        assert_eq!(moved, vec![(0, EdgeIdx(10))]);
    }
}
