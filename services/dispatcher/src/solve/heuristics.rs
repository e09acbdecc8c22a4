//! The heuristic methods: greedy insertion, GR and the reference rule, each as columns.
use super::*;

/// Greedy insertion: requests in order of request time, each into the candidate vehicle whose
/// cost rises least. `eligible` limits the vehicles (GR's first phase uses busy ones only).
pub(super) fn insertion(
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

pub(super) fn columns_from(
    ctx: &Context<'_>,
    trips: Vec<Vec<Rq>>,
    plans: Vec<Plan>,
) -> Vec<Column> {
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

pub(super) fn greedy_columns(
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
pub(super) fn gr_columns(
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
pub(super) fn reference_columns(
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
