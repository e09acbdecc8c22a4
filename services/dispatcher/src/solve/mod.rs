//! The three dispatch methods over one [`Instance`]:
//! - **exact** (Alonso-Mora et al. 2017): request–vehicle and request–request shareability,
//!   trips enumerated up to the capacity (a trip is tried only if all its sub-trips are
//!   feasible), the best stop order per vehicle–trip pair, and an ILP over (vehicle, trip)
//!   columns, started from the best heuristic solution and bounded by the time budget;
//! - **greedy** (the paper's GR): insertion into vehicles already serving someone, then idle
//!   vehicles matched to unserved requests by minimum-time linear assignment, repeated;
//! - **reference**: the public reference code's rule, at most one new request per vehicle per
//!   step and only "all pickups, then all drop-offs".
//!
//! Every returned plan comes from [`best_plan`]/[`evaluate_order`], which only build
//! schedules that satisfy capacity, pickup deadlines and ride-time limits.

mod cutoff;
mod exact;
mod heuristics;
mod ilp;

pub use cutoff::{CancelOnDrop, Cutoff};
use exact::exact;
use heuristics::{gr_columns, reference_columns};

use crate::model::{Instance, Rq, Travel, Veh};
use crate::schedule::{Kind, Plan, best_plan, evaluate_order, plan_ignoring_deadlines};
use rayon::prelude::*;
use star_domain::{DispatchMethod, StarParameters, TieBreak, UnassignedReason};
use std::collections::{BTreeMap, HashMap, HashSet};
use std::time::{Duration, Instant};

/// Tuning of the exact method.
#[derive(Debug, Clone)]
pub struct SolverConfig {
    /// Nearest (by pickup time) vehicles considered per request.
    pub vehicles_per_request: usize,
    /// Columns kept per vehicle for the ILP, best first.
    pub trips_per_vehicle: usize,
    /// Share of the budget trip enumeration may use before the ILP gets the rest.
    pub enumeration_share: f64,
    /// Nearest (by pickup time) open requests a vehicle's trips are built from: bounds the
    /// pairs per vehicle (and so memory) whatever the number of open requests.
    pub requests_per_vehicle: usize,
    /// Shared trips (two or more new requests) whose stop order is searched per vehicle
    /// before its enumeration stops. The enumeration's budget counted in work, not time, so
    /// that the same problem gets the same answer however loaded the machine is; the clock
    /// (`enumeration_share` of the budget) only backs it up.
    pub shared_trips_per_vehicle: u32,
    /// Branch-and-bound nodes HiGHS may explore: the ILP's budget counted in work, for the
    /// same reason; the time budget only backs it up.
    pub ilp_max_nodes: u32,
}

impl Default for SolverConfig {
    fn default() -> Self {
        Self {
            vehicles_per_request: 30,
            trips_per_vehicle: 60,
            enumeration_share: 0.5,
            requests_per_vehicle: 40,
            shared_trips_per_vehicle: StarParameters::DEFAULT_DISPATCH_SHARED_TRIPS_PER_VEHICLE,
            ilp_max_nodes: StarParameters::DEFAULT_DISPATCH_ILP_MAX_NODES,
        }
    }
}

/// The solver's answer, in instance indices.
#[derive(Debug, Clone)]
pub struct Solution {
    /// One plan per vehicle (its commitments at least).
    pub plans: Vec<Plan>,
    /// Vehicle serving each open request (same order as `Instance::open`).
    pub served_by: Vec<Option<usize>>,
    pub unassigned_reason: Vec<UnassignedReason>,
    pub optimal: bool,
    /// The clock stopped a phase: the answer may differ on a faster or less loaded machine.
    pub timed_out: bool,
    /// A work limit (`shared_trips_per_vehicle`, `ilp_max_nodes`) stopped a phase: the
    /// answer is not proven best but is the same on any machine.
    pub work_capped: bool,
    pub gap: Option<f64>,
    pub shareable_pairs: u64,
    pub trips_enumerated: u64,
    /// Commitments whose deadlines traffic had already broken: planned as early as possible.
    pub late_commitments: Vec<Rq>,
    /// Wall time of each phase, ms, in order (candidates, incumbents, enumeration, ilp_build,
    /// ilp_solve, finish): where a budget went.
    pub phases_ms: Vec<(&'static str, f64)>,
}

impl Solution {
    pub fn served(&self) -> usize {
        self.served_by.iter().flatten().count()
    }
}

/// A vehicle's schedule with a set of new requests.
#[derive(Debug, Clone)]
struct Column {
    vehicle: usize,
    trip: Vec<Rq>,
    plan: Plan,
}

struct Context<'a> {
    inst: Instance,
    travel: &'a Travel<'a>,
    tie: TieBreak,
    base: Vec<Plan>,
    late: Vec<Rq>,
}

impl<'a> Context<'a> {
    /// Plans each vehicle's commitments; where traffic already broke a deadline, that
    /// commitment's limit is relaxed to the earliest time it can still be met.
    /// Not cut off: commitments are planned whatever the budget (a vehicle's plan is
    /// bounded by the stops limit, and a quicker order could break a deadline it can keep).
    fn new(mut inst: Instance, travel: &'a Travel<'a>) -> Self {
        let tie = inst.tie_break;
        let mut base = Vec::with_capacity(inst.vehicles.len());
        let mut late = Vec::new();
        for vi in 0..inst.vehicles.len() {
            if let Some(plan) = best_plan(&inst, travel, &inst.vehicles[vi], &[], tie) {
                base.push(plan);
                continue;
            }
            let fallback = plan_ignoring_deadlines(&inst, travel, &inst.vehicles[vi])
                .expect("stops on the strongly connected network are mutually reachable");
            let mut picked: HashMap<Rq, f64> = HashMap::new();
            for s in &fallback.stops {
                let r = &mut inst.requests[s.req];
                match s.kind {
                    Kind::Pickup => {
                        picked.insert(s.req, s.arrival_s);
                        if s.arrival_s > r.latest_pickup_s {
                            r.latest_pickup_s = s.arrival_s;
                            late.push(s.req);
                        }
                    }
                    Kind::Dropoff => {
                        let at = picked
                            .get(&s.req)
                            .copied()
                            .or(r.picked_up_at_s)
                            .unwrap_or(inst.now_s);
                        if s.arrival_s - at > r.max_ride_s {
                            r.max_ride_s = s.arrival_s - at;
                            late.push(s.req);
                        }
                    }
                }
            }
            let plan = best_plan(&inst, travel, &inst.vehicles[vi], &[], tie).unwrap_or(fallback);
            base.push(plan);
        }
        Self {
            inst,
            travel,
            tie,
            base,
            late,
        }
    }

    fn vehicle(&self, v: usize) -> &Veh {
        &self.inst.vehicles[v]
    }

    fn plan(&self, v: usize, trip: &[Rq]) -> Option<Plan> {
        best_plan(&self.inst, self.travel, self.vehicle(v), trip, self.tie)
    }

    fn extra_cost(&self, v: usize, plan: &Plan) -> f64 {
        (plan.cost(self.tie) - self.base[v].cost(self.tie)).max(0.0)
    }

    /// Vehicles that can reach each open request's pickup in time, nearest first (none for
    /// the requests still unexamined at the cutoff).
    fn reachable_vehicles(&self, limit: usize, cutoff: &Cutoff) -> Vec<Vec<usize>> {
        self.inst
            .open
            .par_iter()
            .map(|&r| {
                if cutoff.passed() {
                    return Vec::new();
                }
                let req = &self.inst.requests[r];
                let slack = req.latest_pickup_s - self.inst.now_s;
                let mut near: Vec<(f64, usize)> = self
                    .inst
                    .vehicles
                    .iter()
                    .enumerate()
                    .filter_map(|(vi, v)| {
                        let t = self.travel.time(v.position, req.pickup)?;
                        (t <= slack + 1e-6 && v.capacity >= req.passengers).then_some((t, vi))
                    })
                    .collect();
                near.sort_by(|a, b| a.0.total_cmp(&b.0));
                near.truncate(limit);
                near.into_iter().map(|(_, v)| v).collect()
            })
            .collect()
    }

    fn finish(
        self,
        columns: Vec<Column>,
        chosen: Vec<usize>,
        feasible_somewhere: &[bool],
        considered: &[bool],
    ) -> Solution {
        let mut plans = self.base.clone();
        let mut served_by = vec![None; self.inst.open.len()];
        let position: HashMap<Rq, usize> = self
            .inst
            .open
            .iter()
            .enumerate()
            .map(|(i, r)| (*r, i))
            .collect();
        for c in chosen {
            let col = &columns[c];
            plans[col.vehicle] = col.plan.clone();
            for r in &col.trip {
                served_by[position[r]] = Some(col.vehicle);
            }
        }
        let unassigned_reason = (0..self.inst.open.len())
            .map(|i| {
                if !considered[i] {
                    UnassignedReason::BudgetExhausted
                } else if feasible_somewhere[i] {
                    UnassignedReason::NotSelected
                } else {
                    UnassignedReason::NoFeasibleVehicle
                }
            })
            .collect();
        Solution {
            plans,
            served_by,
            unassigned_reason,
            optimal: false,
            timed_out: false,
            work_capped: false,
            gap: None,
            shareable_pairs: 0,
            trips_enumerated: 0,
            late_commitments: self.late,
            phases_ms: Vec::new(),
        }
    }
}

/// Greedy insertion: requests in order of request time, each into the candidate vehicle whose
/// cost rises least. `eligible` limits the vehicles (GR's first phase uses busy ones only).

/// (served, cost) of a set of columns: the lexicographic objective.
fn score(ctx: &Context<'_>, columns: &[Column]) -> (usize, f64) {
    (
        columns.iter().map(|c| c.trip.len()).sum(),
        columns
            .iter()
            .map(|c| ctx.extra_cost(c.vehicle, &c.plan))
            .sum(),
    )
}

fn better(a: (usize, f64), b: (usize, f64)) -> bool {
    a.0 > b.0 || (a.0 == b.0 && a.1 < b.1 - 1e-9)
}

/// Solves `inst` with `method` within `budget`, counted from `started` (the call's arrival,
/// so validation and table lookups are inside the budget), and stops early at `cutoff`
/// (whose deadline is at most the budget's end).
pub fn solve(
    inst: Instance,
    travel: &Travel<'_>,
    method: DispatchMethod,
    started: Instant,
    budget: Duration,
    config: &SolverConfig,
    cutoff: &Cutoff,
) -> Solution {
    let ctx = Context::new(inst, travel);
    let n_open = ctx.inst.open.len();
    if n_open == 0 || ctx.inst.vehicles.is_empty() {
        return ctx.finish(
            Vec::new(),
            Vec::new(),
            &vec![false; n_open],
            &vec![true; n_open],
        );
    }
    let phase = Instant::now();
    let candidates = ctx.reachable_vehicles(config.vehicles_per_request, cutoff);
    let candidates_ms = ms(phase);
    let mut feasible = vec![false; n_open];
    let considered = vec![true; n_open];
    let mut solution = match method {
        DispatchMethod::Greedy => {
            let columns = gr_columns(&ctx, cutoff, &candidates, &mut feasible);
            let chosen = (0..columns.len()).collect();
            ctx.finish(columns, chosen, &feasible, &considered)
        }
        DispatchMethod::Reference => {
            let columns = reference_columns(&ctx, cutoff, &candidates, &mut feasible);
            let chosen = (0..columns.len()).collect();
            ctx.finish(columns, chosen, &feasible, &considered)
        }
        DispatchMethod::Exact => exact(ctx, &candidates, feasible, started, budget, config, cutoff),
    };
    solution.phases_ms.insert(0, ("candidates", candidates_ms));
    solution.timed_out |= cutoff.passed();
    solution
}

fn ms(since: Instant) -> f64 {
    since.elapsed().as_secs_f64() * 1e3
}
