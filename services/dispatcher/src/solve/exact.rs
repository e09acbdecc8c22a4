//! The exact method: shareability, trip enumeration, then the ILP over the columns.
use super::heuristics::{gr_columns, greedy_columns};
use super::ilp::{IlpResult, ilp};
use super::*;

pub(super) fn exact(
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
