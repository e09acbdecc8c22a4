//! The best stop order for one vehicle and a set of requests, by depth-first search with
//! pruning: pickups and drop-offs interleave freely, on-board passengers' drop-offs included,
//! and every branch that breaks capacity, a pickup deadline or a ride-time limit is cut.
use crate::model::{Instance, Pt, Rq, Travel, Veh};
use star_domain::TieBreak;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    Pickup,
    Dropoff,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PlannedStop {
    pub req: Rq,
    pub kind: Kind,
    pub arrival_s: f64,
}

/// A feasible schedule for one vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub stops: Vec<PlannedStop>,
    pub co2_g: f64,
    /// Time from now until the last stop.
    pub duration_s: f64,
}

impl Plan {
    pub fn empty() -> Self {
        Self {
            stops: Vec::new(),
            co2_g: 0.0,
            duration_s: 0.0,
        }
    }

    /// What the solver minimises after served requests.
    pub fn cost(&self, tie: TieBreak) -> f64 {
        match tie {
            TieBreak::Co2 => self.co2_g,
            TieBreak::TravelTime => self.duration_s,
        }
    }
}

/// Search-node budget per plan: stops the rare pathological case (many stops, loose limits)
/// from running away; a cut-off search returns the best plan found, which is still feasible.
const MAX_NODES: usize = 200_000;

#[derive(Clone, Copy)]
struct Task {
    req: Rq,
    kind: Kind,
    done: bool,
}

struct Search<'a> {
    inst: &'a Instance,
    travel: &'a Travel<'a>,
    tie: TieBreak,
    capacity: u32,
    /// `None`: deadlines are ignored (used to re-plan commitments traffic already broke).
    strict: bool,
    tasks: Vec<Task>,
    pickup_time: Vec<(Rq, f64)>,
    path: Vec<PlannedStop>,
    best: Option<Plan>,
    best_cost: f64,
    nodes: usize,
}

impl Search<'_> {
    fn stop_position(&self, t: &Task) -> Pt {
        let r = &self.inst.requests[t.req];
        match t.kind {
            Kind::Pickup => r.pickup,
            Kind::Dropoff => r.dropoff,
        }
    }

    fn picked_at(&self, req: Rq) -> Option<f64> {
        self.pickup_time
            .iter()
            .rev()
            .find(|(r, _)| *r == req)
            .map(|(_, t)| *t)
    }

    /// Can every remaining stop still be reached in time (a necessary condition, by the
    /// triangle inequality of shortest paths)?
    fn still_possible(&self, pos: Pt, time: f64) -> bool {
        self.tasks.iter().filter(|t| !t.done).all(|t| {
            let Some(leg) = self.travel.time(pos, self.stop_position(t)) else {
                return false;
            };
            let arrival = time + leg;
            let r = &self.inst.requests[t.req];
            match t.kind {
                Kind::Pickup => arrival <= r.latest_pickup_s + 1e-6,
                Kind::Dropoff => match self.picked_at(t.req) {
                    Some(p) => arrival - p <= r.max_ride_s + 1e-6,
                    // Not yet picked up: its pickup task checks it.
                    None => true,
                },
            }
        })
    }

    fn dfs(&mut self, pos: Pt, time: f64, load: u32, co2: f64) {
        self.nodes += 1;
        let cost_so_far = match self.tie {
            TieBreak::Co2 => co2,
            TieBreak::TravelTime => time - self.inst.now_s,
        };
        if cost_so_far >= self.best_cost || self.nodes > MAX_NODES {
            return;
        }
        if self.tasks.iter().all(|t| t.done) {
            self.best_cost = cost_so_far;
            self.best = Some(Plan {
                stops: self.path.clone(),
                co2_g: co2,
                duration_s: time - self.inst.now_s,
            });
            return;
        }
        if self.strict && !self.still_possible(pos, time) {
            return;
        }
        for i in 0..self.tasks.len() {
            let task = self.tasks[i];
            if task.done {
                continue;
            }
            let r = &self.inst.requests[task.req];
            // Checked: a seat sum that overflows is over capacity, never a small number.
            let new_load = match task.kind {
                Kind::Pickup => match load.checked_add(r.passengers) {
                    Some(l) if l <= self.capacity => l,
                    _ => continue,
                },
                // A drop-off waits for its own pickup.
                Kind::Dropoff if self.picked_at(task.req).is_none() => continue,
                Kind::Dropoff => load.saturating_sub(r.passengers),
            };
            let target = self.stop_position(&task);
            let (Some(leg), Some(leg_co2)) =
                (self.travel.time(pos, target), self.travel.co2(pos, target))
            else {
                continue;
            };
            let arrival = time + leg;
            if self.strict {
                let ok = match task.kind {
                    Kind::Pickup => arrival <= r.latest_pickup_s + 1e-6,
                    Kind::Dropoff => {
                        arrival - self.picked_at(task.req).unwrap_or(arrival) <= r.max_ride_s + 1e-6
                    }
                };
                if !ok {
                    continue;
                }
            }
            self.tasks[i].done = true;
            if task.kind == Kind::Pickup {
                self.pickup_time.push((task.req, arrival));
            }
            self.path.push(PlannedStop {
                req: task.req,
                kind: task.kind,
                arrival_s: arrival,
            });
            self.dfs(target, arrival, new_load, co2 + leg_co2);
            self.path.pop();
            if task.kind == Kind::Pickup {
                self.pickup_time.pop();
            }
            self.tasks[i].done = false;
        }
    }
}

/// The cheapest feasible schedule serving `v`'s commitments plus `extra` new requests, or
/// `None` when none exists.
pub fn best_plan(
    inst: &Instance,
    travel: &Travel<'_>,
    v: &Veh,
    extra: &[Rq],
    tie: TieBreak,
) -> Option<Plan> {
    plan_with(inst, travel, v, extra, tie, true)
}

/// The cheapest schedule of the commitments alone, ignoring deadlines: the fallback when
/// traffic has already made a commitment late.
pub fn plan_ignoring_deadlines(inst: &Instance, travel: &Travel<'_>, v: &Veh) -> Option<Plan> {
    plan_with(inst, travel, v, &[], TieBreak::TravelTime, false)
}

fn plan_with(
    inst: &Instance,
    travel: &Travel<'_>,
    v: &Veh,
    extra: &[Rq],
    tie: TieBreak,
    strict: bool,
) -> Option<Plan> {
    let mut tasks = Vec::with_capacity(v.onboard.len() + 2 * (v.assigned.len() + extra.len()));
    let mut pickup_time = Vec::new();
    for &r in &v.onboard {
        tasks.push(Task {
            req: r,
            kind: Kind::Dropoff,
            done: false,
        });
        pickup_time.push((r, inst.requests[r].picked_up_at_s.unwrap_or(inst.now_s)));
    }
    for &r in v.assigned.iter().chain(extra) {
        tasks.push(Task {
            req: r,
            kind: Kind::Pickup,
            done: false,
        });
        tasks.push(Task {
            req: r,
            kind: Kind::Dropoff,
            done: false,
        });
    }
    let load = seats_on_board(inst, v);
    let mut search = Search {
        inst,
        travel,
        tie,
        capacity: v.capacity,
        strict,
        tasks,
        pickup_time,
        path: Vec::new(),
        best: None,
        best_cost: f64::INFINITY,
        nodes: 0,
    };
    search.dfs(v.position, inst.now_s, load, 0.0);
    search.best
}

/// Evaluates one fixed stop order (the reference heuristic's), `None` when it breaks a limit.
pub fn evaluate_order(
    inst: &Instance,
    travel: &Travel<'_>,
    v: &Veh,
    order: &[(Rq, Kind)],
) -> Option<Plan> {
    let mut picked: Vec<(Rq, f64)> = v
        .onboard
        .iter()
        .map(|r| (*r, inst.requests[*r].picked_up_at_s.unwrap_or(inst.now_s)))
        .collect();
    let mut load = seats_on_board(inst, v);
    let (mut pos, mut time, mut co2) = (v.position, inst.now_s, 0.0);
    let mut stops = Vec::with_capacity(order.len());
    for &(req, kind) in order {
        let r = &inst.requests[req];
        let target = match kind {
            Kind::Pickup => r.pickup,
            Kind::Dropoff => r.dropoff,
        };
        time += travel.time(pos, target)?;
        co2 += travel.co2(pos, target)?;
        match kind {
            Kind::Pickup => {
                load = load.checked_add(r.passengers)?;
                if load > v.capacity || time > r.latest_pickup_s + 1e-6 {
                    return None;
                }
                picked.push((req, time));
            }
            Kind::Dropoff => {
                let at = picked.iter().find(|(q, _)| *q == req)?.1;
                if time - at > r.max_ride_s + 1e-6 {
                    return None;
                }
                load = load.saturating_sub(r.passengers);
            }
        }
        stops.push(PlannedStop {
            req,
            kind,
            arrival_s: time,
        });
        pos = target;
    }
    Some(Plan {
        stops,
        co2_g: co2,
        duration_s: time - inst.now_s,
    })
}

/// Seats taken on board `v`, saturating: validation bounds each request's seats, and a sum
/// past u32 is over any capacity anyway.
fn seats_on_board(inst: &Instance, v: &Veh) -> u32 {
    v.onboard.iter().fold(0u32, |sum, r| {
        sum.saturating_add(inst.requests[*r].passengers)
    })
}
