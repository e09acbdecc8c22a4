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
use crate::model::{Instance, Rq, Travel, Veh};
use crate::schedule::{Kind, Plan, best_plan, evaluate_order, plan_ignoring_deadlines};
use good_lp::{
    Expression, ProblemVariables, Solution as _, SolverModel as _, Variable,
    WithInitialSolution as _, variable,
};
use rayon::prelude::*;
use star_domain::{DispatchMethod, StarParameters, TieBreak, UnassignedReason};
use std::collections::{BTreeMap, HashMap, HashSet};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// When a solve must stop: its budget's end, or the caller gone (the call's deadline passed,
/// the client hung up, the server is draining). Every phase checks it and returns the best
/// it has, so no solve outlives its call.
#[derive(Debug, Clone)]
pub struct Cutoff {
    deadline: Instant,
    cancelled: Arc<AtomicBool>,
}

impl Cutoff {
    pub fn new(deadline: Instant) -> Self {
        Self {
            deadline,
            cancelled: Arc::new(AtomicBool::new(false)),
        }
    }

    /// A guard that cancels this solve when dropped (with the call's future), unless the
    /// solve finished first.
    pub fn cancel_on_drop(&self) -> CancelOnDrop {
        CancelOnDrop(Arc::clone(&self.cancelled))
    }

    pub fn cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }

    pub fn passed(&self) -> bool {
        self.cancelled() || Instant::now() >= self.deadline
    }

    pub fn deadline(&self) -> Instant {
        self.deadline
    }
}

/// Cancels a [`Cutoff`] when dropped.
#[derive(Debug)]
pub struct CancelOnDrop(Arc<AtomicBool>);

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        self.0.store(true, Ordering::Relaxed);
    }
}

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
fn insertion(
    ctx: &Context<'_>,
    cutoff: &Cutoff,
    candidates: &[Vec<usize>],
    eligible: impl Fn(usize) -> bool,
    trips: &mut [Vec<Rq>],
    plans: &mut [Plan],
    feasible_somewhere: &mut [bool],
) {
    let mut order: Vec<usize> = (0..ctx.inst.open.len()).collect();
    order.sort_by(|a, b| {
        let ra = &ctx.inst.requests[ctx.inst.open[*a]];
        let rb = &ctx.inst.requests[ctx.inst.open[*b]];
        ra.request_time_s.total_cmp(&rb.request_time_s)
    });
    for i in order {
        if cutoff.passed() {
            break;
        }
        let r = ctx.inst.open[i];
        let best = candidates[i]
            .iter()
            .filter(|v| eligible(**v) && trips[**v].len() < ctx.vehicle(**v).capacity as usize)
            .filter_map(|&v| {
                let mut trip = trips[v].clone();
                trip.push(r);
                let plan = ctx.plan(v, &trip)?;
                Some((plan.cost(ctx.tie) - plans[v].cost(ctx.tie), v, trip, plan))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, v, trip, plan)) = best {
            feasible_somewhere[i] = true;
            trips[v] = trip;
            plans[v] = plan;
        }
    }
}

fn columns_from(ctx: &Context<'_>, trips: Vec<Vec<Rq>>, plans: Vec<Plan>) -> Vec<Column> {
    trips
        .into_iter()
        .zip(plans)
        .enumerate()
        .filter(|(_, (t, _))| !t.is_empty())
        .map(|(vehicle, (mut trip, plan))| {
            trip.sort_unstable();
            let _ = ctx;
            Column {
                vehicle,
                trip,
                plan,
            }
        })
        .collect()
}

fn greedy_columns(
    ctx: &Context<'_>,
    cutoff: &Cutoff,
    candidates: &[Vec<usize>],
    feasible: &mut [bool],
) -> Vec<Column> {
    let mut trips = vec![Vec::new(); ctx.inst.vehicles.len()];
    let mut plans = ctx.base.clone();
    insertion(
        ctx,
        cutoff,
        candidates,
        |_| true,
        &mut trips,
        &mut plans,
        feasible,
    );
    columns_from(ctx, trips, plans)
}

/// The paper's GR baseline.
fn gr_columns(
    ctx: &Context<'_>,
    cutoff: &Cutoff,
    candidates: &[Vec<usize>],
    feasible: &mut [bool],
) -> Vec<Column> {
    let n = ctx.inst.vehicles.len();
    let busy = |v: usize| !ctx.base[v].stops.is_empty();
    let mut trips = vec![Vec::new(); n];
    let mut plans = ctx.base.clone();
    insertion(
        ctx, cutoff, candidates, busy, &mut trips, &mut plans, feasible,
    );
    // Idle vehicles ↔ unserved requests, minimum total pickup time, until nothing changes.
    let served: HashSet<Rq> = trips.iter().flatten().copied().collect();
    let mut unserved: Vec<usize> = (0..ctx.inst.open.len())
        .filter(|i| !served.contains(&ctx.inst.open[*i]))
        .collect();
    let mut idle: Vec<usize> = (0..n)
        .filter(|v| !busy(*v) && trips[*v].is_empty())
        .collect();
    const INFEASIBLE: i64 = i64::MAX / 1_000_000;
    loop {
        if idle.is_empty() || unserved.is_empty() || cutoff.passed() {
            break;
        }
        // Feasible pairs only; pickup time in milliseconds as the weight.
        let pairs: HashMap<(usize, usize), (i64, Plan)> = unserved
            .par_iter()
            .flat_map_iter(|&i| {
                let r = ctx.inst.open[i];
                idle.iter()
                    .filter(|v| candidates[i].contains(v))
                    .filter_map(move |&v| {
                        let plan = ctx.plan(v, &[r])?;
                        let pickup = plan
                            .stops
                            .iter()
                            .find(|s| s.req == r && s.kind == Kind::Pickup)?
                            .arrival_s;
                        Some(((i, v), (((pickup - ctx.inst.now_s) * 1000.0) as i64, plan)))
                    })
                    .collect::<Vec<_>>()
            })
            .collect();
        if pairs.is_empty() {
            break;
        }
        let (rows, cols, transpose) = if unserved.len() <= idle.len() {
            (&unserved, &idle, false)
        } else {
            (&idle, &unserved, true)
        };
        let weights = pathfinding::matrix::Matrix::from_fn(rows.len(), cols.len(), |(a, b)| {
            let key = if transpose {
                (cols[b], rows[a])
            } else {
                (rows[a], cols[b])
            };
            pairs.get(&key).map_or(INFEASIBLE, |(w, _)| *w)
        });
        let (_, assignment) = pathfinding::kuhn_munkres::kuhn_munkres_min(&weights);
        let mut matched = Vec::new();
        for (a, b) in assignment.into_iter().enumerate() {
            let key = if transpose {
                (cols[b], rows[a])
            } else {
                (rows[a], cols[b])
            };
            if let Some((_, plan)) = pairs.get(&key) {
                matched.push((key, plan.clone()));
            }
        }
        if matched.is_empty() {
            break;
        }
        for ((i, v), plan) in matched {
            feasible[i] = true;
            trips[v] = vec![ctx.inst.open[i]];
            plans[v] = plan;
            unserved.retain(|u| *u != i);
            idle.retain(|x| *x != v);
        }
    }
    columns_from(ctx, trips, plans)
}

/// The public reference heuristic.
fn reference_columns(
    ctx: &Context<'_>,
    cutoff: &Cutoff,
    candidates: &[Vec<usize>],
    feasible: &mut [bool],
) -> Vec<Column> {
    let n = ctx.inst.vehicles.len();
    let mut taken = vec![false; n];
    let mut columns = Vec::new();
    for (i, &r) in ctx.inst.open.iter().enumerate() {
        if cutoff.passed() {
            break;
        }
        let best = candidates[i]
            .iter()
            .filter(|v| !taken[**v])
            .filter_map(|&vi| {
                let v = ctx.vehicle(vi);
                let order: Vec<(Rq, Kind)> = v
                    .assigned
                    .iter()
                    .map(|a| (*a, Kind::Pickup))
                    .chain([(r, Kind::Pickup)])
                    .chain(
                        v.onboard
                            .iter()
                            .chain(&v.assigned)
                            .map(|d| (*d, Kind::Dropoff)),
                    )
                    .chain([(r, Kind::Dropoff)])
                    .collect();
                let plan = evaluate_order(&ctx.inst, ctx.travel, v, &order)?;
                let pickup = plan
                    .stops
                    .iter()
                    .find(|s| s.req == r && s.kind == Kind::Pickup)?
                    .arrival_s;
                Some((pickup, vi, plan))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, vi, plan)) = best {
            feasible[i] = true;
            taken[vi] = true;
            columns.push(Column {
                vehicle: vi,
                trip: vec![r],
                plan,
            });
        }
    }
    columns
}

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

fn exact(
    ctx: Context<'_>,
    candidates: &[Vec<usize>],
    mut feasible: Vec<bool>,
    started: Instant,
    budget: Duration,
    config: &SolverConfig,
    cutoff: &Cutoff,
) -> Solution {
    let n_open = ctx.inst.open.len();
    let enumeration_deadline = started + budget.mul_f64(config.enumeration_share);
    let enumeration_over = || cutoff.passed() || Instant::now() > enumeration_deadline;
    let mut timed_out = false;

    // The incumbents: greedy insertion and GR; the ILP can only improve on the better one.
    let mut phases_ms = Vec::new();
    let phase = Instant::now();
    let mut scratch = vec![false; n_open];
    let greedy = greedy_columns(&ctx, cutoff, candidates, &mut feasible);
    let gr = gr_columns(&ctx, cutoff, candidates, &mut scratch);
    let incumbent = if better(score(&ctx, &gr), score(&ctx, &greedy)) {
        gr
    } else {
        greedy
    };

    phases_ms.push(("incumbents", ms(phase)));
    let phase = Instant::now();

    // Request–vehicle edges: single-request trips per vehicle.
    // Each vehicle keeps its nearest `requests_per_vehicle` requests (candidates are ranked
    // nearest first per request, so rank is a proxy for pickup time): pairs per vehicle stay
    // bounded however many requests are open.
    let mut per_vehicle: Vec<Vec<(usize, usize)>> = vec![Vec::new(); ctx.inst.vehicles.len()];
    for (i, vs) in candidates.iter().enumerate() {
        for (rank, &v) in vs.iter().enumerate() {
            per_vehicle[v].push((rank, i));
        }
    }
    for reqs in &mut per_vehicle {
        if reqs.len() > config.requests_per_vehicle {
            reqs.sort_unstable();
            reqs.truncate(config.requests_per_vehicle);
        }
    }
    let singles: Vec<Vec<(usize, Plan)>> = per_vehicle
        .par_iter()
        .enumerate()
        .map(|(v, reqs)| {
            if enumeration_over() {
                return Vec::new();
            }
            let mut list: Vec<(usize, Plan)> = reqs
                .iter()
                .filter_map(|&(_, i)| Some((i, ctx.plan(v, &[ctx.inst.open[i]])?)))
                .collect();
            // Cheapest to add first: trips are grown in this order, so a vehicle that reaches
            // its work limit has searched the trips made of its cheapest requests.
            list.sort_by(|(i, a), (j, b)| {
                ctx.extra_cost(v, a)
                    .total_cmp(&ctx.extra_cost(v, b))
                    .then(i.cmp(j))
            });
            list
        })
        .collect();
    for list in &singles {
        for (i, _) in list {
            feasible[*i] = true;
        }
    }

    // Request–request shareability, for pairs some vehicle could take both of: could an empty
    // vehicle starting at either pickup, now, serve both?
    let mut pair_keys: HashSet<(usize, usize)> = HashSet::new();
    for list in &singles {
        for (a, (i, _)) in list.iter().enumerate() {
            for (j, _) in &list[a + 1..] {
                pair_keys.insert(((*i).min(*j), (*i).max(*j)));
            }
        }
    }
    let pair_keys: Vec<(usize, usize)> = pair_keys.into_iter().collect();
    let shareable: HashSet<(usize, usize)> = pair_keys
        .par_iter()
        .filter(|(i, j)| {
            if enumeration_over() {
                return false;
            }
            let (ri, rj) = (ctx.inst.open[*i], ctx.inst.open[*j]);
            [ri, rj].iter().any(|&start| {
                let virtual_vehicle = Veh {
                    id: star_domain::VehicleId::from("virtual"),
                    position: ctx.inst.requests[start].pickup,
                    capacity: ctx.inst.limits.capacity,
                    onboard: Vec::new(),
                    assigned: Vec::new(),
                };
                best_plan(&ctx.inst, ctx.travel, &virtual_vehicle, &[ri, rj], ctx.tie).is_some()
            })
        })
        .copied()
        .collect();

    // Trips of size 2..=capacity per vehicle, each only when all its sub-trips are feasible,
    // smallest first, until `shared_trips_per_vehicle` stop orders have been searched. Each
    // vehicle counts its own work, so which trips it has does not depend on the threads.
    let enumerated: Vec<(Vec<Column>, bool)> = singles
        .par_iter()
        .enumerate()
        .map(|(v, list)| {
            let mut searched = 0u32;
            let mut capped = false;
            let mut columns: Vec<Column> = list
                .iter()
                .map(|(i, plan)| Column {
                    vehicle: v,
                    trip: vec![ctx.inst.open[*i]],
                    plan: plan.clone(),
                })
                .collect();
            let capacity = ctx.vehicle(v).capacity as usize;
            // Trips as increasing positions in `singles` (cheapest first), each set once.
            let singles: Vec<usize> = list.iter().map(|(i, _)| *i).collect();
            let mut level: Vec<Vec<usize>> = (0..singles.len()).map(|p| vec![p]).collect();
            let mut feasible_sets: HashSet<Vec<usize>> = level.iter().cloned().collect();
            'sizes: for _size in 2..=capacity {
                if enumeration_over() {
                    break;
                }
                let mut next = Vec::new();
                for set in &level {
                    let last = *set.last().expect("non-empty");
                    for p in last + 1..singles.len() {
                        let i = singles[p];
                        let mut candidate = set.clone();
                        candidate.push(p);
                        let subsets_ok = (0..candidate.len()).all(|skip| {
                            let sub: Vec<usize> = candidate
                                .iter()
                                .enumerate()
                                .filter(|(k, _)| *k != skip)
                                .map(|(_, x)| *x)
                                .collect();
                            sub.len() < 2 || feasible_sets.contains(&sub)
                        });
                        let pairs_ok = set.iter().all(|q| {
                            let j = singles[*q];
                            shareable.contains(&(j.min(i), j.max(i)))
                        });
                        if !subsets_ok || !pairs_ok {
                            continue;
                        }
                        if searched == config.shared_trips_per_vehicle {
                            capped = true;
                            break 'sizes;
                        }
                        searched += 1;
                        let trip: Vec<Rq> = candidate
                            .iter()
                            .map(|q| ctx.inst.open[singles[*q]])
                            .collect();
                        if let Some(plan) = ctx.plan(v, &trip) {
                            columns.push(Column {
                                vehicle: v,
                                trip,
                                plan,
                            });
                            next.push(candidate);
                        }
                    }
                }
                feasible_sets.extend(next.iter().cloned());
                if next.is_empty() {
                    break;
                }
                level = next;
            }
            // Bigger trips first, then cheaper: what the ILP most likely picks.
            columns.sort_by(|a, b| {
                b.trip.len().cmp(&a.trip.len()).then(
                    ctx.extra_cost(v, &a.plan)
                        .total_cmp(&ctx.extra_cost(v, &b.plan)),
                )
            });
            columns.truncate(config.trips_per_vehicle);
            (columns, capped)
        })
        .collect();
    if enumeration_over() {
        timed_out = true;
    }
    let mut work_capped = enumerated.iter().any(|(_, capped)| *capped);
    let mut columns: Vec<Column> = enumerated.into_iter().flat_map(|(c, _)| c).collect();
    let trips_enumerated = columns.len() as u64;
    phases_ms.push(("enumeration", ms(phase)));

    // The incumbent's columns must be in the model so that its solution is feasible there.
    let mut index: HashMap<(usize, Vec<Rq>), usize> = columns
        .iter()
        .enumerate()
        .map(|(k, c)| ((c.vehicle, c.trip.clone()), k))
        .collect();
    let mut incumbent_ids = Vec::new();
    for c in incumbent {
        let key = (c.vehicle, c.trip.clone());
        let k = *index.entry(key).or_insert_with(|| {
            columns.push(c.clone());
            columns.len() - 1
        });
        incumbent_ids.push(k);
    }
    let incumbent_score = score(
        &ctx,
        &incumbent_ids
            .iter()
            .map(|k| columns[*k].clone())
            .collect::<Vec<_>>(),
    );

    // Keep a reserve for reading the solution and building the reply; the solver's time
    // limit is what is left once its model is built.
    let reserve = Duration::from_millis(20) + budget.mul_f64(0.03);
    let solve_by = (started + budget)
        .checked_sub(reserve)
        .unwrap_or(started)
        .min(cutoff.deadline());
    let solved = if cutoff.passed() || Instant::now() >= solve_by {
        None
    } else {
        ilp(
            &ctx,
            &columns,
            &incumbent_ids,
            solve_by,
            config.ilp_max_nodes,
            &mut phases_ms,
        )
    };
    let phase = Instant::now();
    let (chosen, optimal, ilp_timed_out, gap) = match solved {
        Some(IlpResult {
            chosen,
            optimal,
            timed_out: hit_limit,
            node_capped,
        }) => {
            work_capped |= node_capped;
            let chosen_score = score(
                &ctx,
                &chosen
                    .iter()
                    .map(|k| columns[*k].clone())
                    .collect::<Vec<_>>(),
            );
            if better(incumbent_score, chosen_score) {
                (incumbent_ids, false, hit_limit, None)
            } else {
                (chosen, optimal, hit_limit, optimal.then_some(0.0))
            }
        }
        None => (incumbent_ids, false, true, None),
    };
    let mut solution = ctx.finish(columns, chosen, &feasible, &vec![true; n_open]);
    solution.optimal = optimal && !timed_out && !work_capped;
    solution.timed_out = timed_out || ilp_timed_out;
    solution.work_capped = work_capped;
    solution.gap = if solution.optimal { gap } else { None };
    solution.shareable_pairs = shareable.len() as u64;
    solution.trips_enumerated = trips_enumerated;
    phases_ms.push(("finish", ms(phase)));
    solution.phases_ms = phases_ms;
    solution
}

/// HiGHS presolve rules switched off: probing (bit 15) and enumeration (bit 16), the two
/// that ignore the time limit on large models (`presolve_rule_off` is a bit mask).
const PRESOLVE_RULES_OFF: i32 = (1 << 15) | (1 << 16);

/// What [`ilp`] found.
struct IlpResult {
    chosen: Vec<usize>,
    /// Optimality proven.
    optimal: bool,
    /// The time limit stopped the solver.
    timed_out: bool,
    /// The node limit stopped the solver.
    node_capped: bool,
}

/// Maximises served requests, then minimises the added cost, over (vehicle, trip) columns:
/// at most one column per vehicle, each request at most once. The solver gets the time
/// left before `solve_by` once the model is built (building it for thousands of columns
/// takes a share of the budget too) and at most `max_nodes` branch-and-bound nodes.
///
/// The model is built in column, vehicle and request order, never a hash map's: HiGHS's
/// path, and so which of two equally good answers it returns, depends on the row order.
fn ilp(
    ctx: &Context<'_>,
    columns: &[Column],
    start: &[usize],
    solve_by: Instant,
    max_nodes: u32,
    phases_ms: &mut Vec<(&'static str, f64)>,
) -> Option<IlpResult> {
    if columns.is_empty() {
        return Some(IlpResult {
            chosen: Vec::new(),
            optimal: true,
            timed_out: false,
            node_capped: false,
        });
    }
    let phase = Instant::now();
    // One more served request must outweigh any possible cost saving.
    let mut worst_per_vehicle: BTreeMap<usize, f64> = BTreeMap::new();
    for c in columns {
        let e = worst_per_vehicle.entry(c.vehicle).or_insert(0.0);
        *e = e.max(ctx.extra_cost(c.vehicle, &c.plan));
    }
    let served_weight = worst_per_vehicle.values().sum::<f64>() + 1.0;
    let mut vars = ProblemVariables::new();
    let x: Vec<Variable> = columns
        .iter()
        .map(|_| vars.add(variable().binary()))
        .collect();
    let objective: Expression = columns
        .iter()
        .zip(&x)
        .map(|(c, v)| {
            (served_weight * c.trip.len() as f64 - ctx.extra_cost(c.vehicle, &c.plan)) * *v
        })
        .sum();
    let start_set: HashSet<usize> = start.iter().copied().collect();
    let initial: Vec<(Variable, f64)> = x
        .iter()
        .enumerate()
        .map(|(k, v)| (*v, if start_set.contains(&k) { 1.0 } else { 0.0 }))
        .collect();
    let mut model = vars
        .maximise(objective)
        .using(good_lp::solvers::highs::highs)
        .set_threads(1)
        .with_initial_solution(initial);
    // STAR_HIGHS_LOG=1 prints the solver's own log (where a solve's time goes).
    model.set_verbose(std::env::var_os("STAR_HIGHS_LOG").is_some());
    let mut by_vehicle: BTreeMap<usize, Expression> = BTreeMap::new();
    let mut by_request: BTreeMap<Rq, Expression> = BTreeMap::new();
    for (c, v) in columns.iter().zip(&x) {
        *by_vehicle.entry(c.vehicle).or_default() += *v;
        for r in &c.trip {
            *by_request.entry(*r).or_default() += *v;
        }
    }
    for (_, e) in by_vehicle {
        model = model.with(e.leq(1));
    }
    for (_, e) in by_request {
        model = model.with(e.leq(1));
    }
    let time_left = solve_by.saturating_duration_since(Instant::now());
    phases_ms.push(("ilp_build", ms(phase)));
    if time_left < Duration::from_millis(5) {
        return None;
    }
    let phase = Instant::now();
    // HiGHS does not look at its time limit during presolve, and its probing and enumeration
    // rules took 0.8 s of a 1 s budget on 1,000 vehicles × 200 requests (18,700 columns),
    // after which the limit stopped the search with nothing found beyond the incumbent: the
    // call took 1.3–1.5 s. Without those two rules the solve ends at its limit (p50 1.05 s).
    let solved = model
        .set_option("presolve_rule_off", PRESOLVE_RULES_OFF)
        .set_option(
            "mip_max_nodes",
            i32::try_from(max_nodes).unwrap_or(i32::MAX),
        )
        .set_time_limit(time_left.as_secs_f64())
        .solve();
    phases_ms.push(("ilp_solve", ms(phase)));
    let solution = match solved {
        Ok(s) => s,
        Err(e) => {
            tracing::warn!(error = %e, "ILP gave no solution; keeping the heuristic incumbent");
            return None;
        }
    };
    let status = solution.status();
    let chosen = x
        .iter()
        .enumerate()
        .filter(|(_, v)| solution.value(**v) > 0.5)
        .map(|(k, _)| k)
        .collect();
    use good_lp::solvers::SolutionStatus;
    let optimal = matches!(status, SolutionStatus::Optimal);
    // good_lp reports HiGHS's node limit as a time limit too; the clock tells them apart.
    let hit_limit = matches!(status, SolutionStatus::TimeLimit);
    let clock_ran_out = Instant::now() + CLOCK_MARGIN >= solve_by;
    Some(IlpResult {
        chosen,
        optimal,
        timed_out: hit_limit && clock_ran_out,
        node_capped: hit_limit && !clock_ran_out,
    })
}

/// A solver stopped this close to its time limit is taken to have been stopped by it.
const CLOCK_MARGIN: Duration = Duration::from_millis(2);
