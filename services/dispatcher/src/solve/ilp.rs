//! The ILP over (vehicle, trip) columns, solved by HiGHS through good_lp.
use super::*;
use good_lp::{
    Expression, ProblemVariables, Solution as _, SolverModel as _, Variable,
    WithInitialSolution as _, variable,
};

/// HiGHS presolve rules switched off: probing (bit 15) and enumeration (bit 16), the two
/// that ignore the time limit on large models (`presolve_rule_off` is a bit mask).
const PRESOLVE_RULES_OFF: i32 = (1 << 15) | (1 << 16);

/// What [`ilp`] found.
pub(super) struct IlpResult {
    pub(super) chosen: Vec<usize>,
    /// Optimality proven.
    pub(super) optimal: bool,
    /// The time limit stopped the solver.
    pub(super) timed_out: bool,
    /// The node limit stopped the solver.
    pub(super) node_capped: bool,
}

/// Maximises served requests, then minimises the added cost, over (vehicle, trip) columns:
/// at most one column per vehicle, each request at most once. The solver gets the time
/// left before `solve_by` once the model is built (building it for thousands of columns
/// takes a share of the budget too) and at most `max_nodes` branch-and-bound nodes.
///
/// The model is built in column, vehicle and request order, never a hash map's: HiGHS's
/// path, and so which of two equally good answers it returns, depends on the row order.
pub(super) fn ilp(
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
