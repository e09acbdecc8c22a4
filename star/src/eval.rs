//! `star eval`: every policy × fleet size × seed on one scenario, and the analogues of the
//! paper's Table 3 (five metrics, mean ± std over seeds) and Table 6 (CO2 per passenger and
//! service rate of the learned decoders) as Markdown and CSV, with a bar chart. The sweep,
//! its records and its tables are `star_eval`'s; this module turns the flags into a plan.
//!
//! Learned policies (star, qmix, dqn, td3, deeppool) load `CHECKPOINTS/KIND` (`star` defaults to the shipped checkpoint); the
//! agent network is shared across vehicles, so one checkpoint serves every fleet size.
use crate::sim::SimArgs;
use anyhow::Context as _;
use star_eval::sweep::{Results, Run, SweepPlan, run_all};
use star_eval::tables;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct EvalArgs {
    /// Policies to compare; `sumo-greedy`, `sumo-greedyClosest`, `sumo-greedyShared` and
    /// `sumo-routeExtension` are SUMO's own dispatchers on the same scenario (bare SUMO).
    /// `KIND@VARIANT` (e.g. `star@eco`) is a second checkpoint of a learned kind, loaded from
    /// `CHECKPOINTS/KIND@VARIANT` and reported under that name; `+guard[=RULE|off]` after a
    /// learned entry (`star+guard`, `star+guard=unserved`, `star+guard=off`) runs the same
    /// checkpoint with `--move-guard[=RULE|off]` (without it, with the rule it ships with).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "none,ha,gr,deeppool,dqn,td3,qmix,star"
    )]
    pub policies: Vec<String>,
    /// Fleet sizes.
    #[arg(long, value_delimiter = ',', default_value = "5,10,100")]
    pub fleets: Vec<usize>,
    /// Seeds per policy and fleet size (seeds SEED-BASE .. SEED-BASE + SEEDS − 1).
    #[arg(long, default_value_t = 10)]
    pub seeds: u64,
    /// First seed; keep it away from the training episodes' seeds.
    #[arg(long, default_value_t = 1000)]
    pub seed_base: u64,
    /// Simulations run at once (each is one SUMO process and about one core).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Reuse every run that already wrote its metrics.json under --out (an interrupted
    /// evaluation goes on where it stopped; a finished one is re-tabulated without running).
    #[arg(long)]
    pub resume: bool,
    /// Run only this cell of the sweep: the runs whose index (fleet, then policy, then seed
    /// order) is CELL modulo --of. Tables are left to `--aggregate`; with --database-url
    /// each finished run is recorded there. In a Kubernetes Indexed Job it defaults to the
    /// pod's JOB_COMPLETION_INDEX.
    #[arg(long, env = "JOB_COMPLETION_INDEX", requires = "of")]
    pub cell: Option<usize>,
    /// How many cells the sweep is split into (with --cell).
    #[arg(long, requires = "cell")]
    pub of: Option<usize>,
    /// Build the tables from the recorded results of every run (the database's with
    /// --database-url, else the metrics.json files under --out) and run nothing; names the
    /// runs that have no result yet.
    #[arg(long, conflicts_with_all = ["cell", "resume"])]
    pub aggregate: bool,
    /// The evaluation's name in the database (default: the name of --out's directory).
    #[arg(long)]
    pub evaluation: Option<String>,
    /// Policies every other one is compared with seed by seed in paired.md / paired.csv (any
    /// entries of --policies; those that did not run are skipped).
    #[arg(long, value_delimiter = ',', default_value = "none,gr,ha,deeppool")]
    pub baselines: Vec<String>,
    /// Directory of learned checkpoints, one stem per kind (DIR/star, DIR/qmix, DIR/dqn,
    /// DIR/td3, DIR/deeppool).
    #[arg(long)]
    pub checkpoints: Option<PathBuf>,
    /// The scenario and its settings (--policy, --fleet and --seed are set per run; --out is
    /// the evaluation's directory).
    #[command(flatten)]
    pub sim: SimArgs,
}

pub fn run(args: EvalArgs) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.seeds > 0 && !args.fleets.is_empty() && !args.policies.is_empty(),
        "need at least one seed, fleet size and policy"
    );
    for p in &args.policies {
        star_eval::entries::check(p).map_err(|e| anyhow::anyhow!("--policies: {e}"))?;
    }
    std::fs::create_dir_all(&args.sim.out)
        .with_context(|| format!("cannot create {}", args.sim.out.display()))?;
    anyhow::ensure!(args.jobs > 0, "--jobs: need at least one");
    let base = args.sim.spec();
    let runs = SweepPlan {
        base: &base,
        fleets: &args.fleets,
        entries: &args.policies,
        seeds: args.seed_base..args.seed_base + args.seeds,
        checkpoints: args.checkpoints.as_deref(),
        policy_checkpoint: args.sim.policy_checkpoint.as_deref(),
    }
    .runs()
    .map_err(|e| anyhow::anyhow!("--policies: {e}"))?;
    let evaluation = match &args.evaluation {
        Some(name) => name.clone(),
        None => args
            .sim
            .out
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .context("--evaluation: --out has no directory name to default to")?,
    };
    let results = Results::open(args.sim.database_url.as_deref(), evaluation)?;
    if args.aggregate {
        let metrics = results.of_every(&runs)?;
        return write_outputs(&args, &runs, metrics.into_iter().map(Ok).collect());
    }
    let simulate = |run: &Run| {
        crate::sim::simulate(run.spec.clone(), run.checkpoint.as_deref(), None).map(|r| r.metrics)
    };
    if let (Some(cell), Some(of)) = (args.cell, args.of) {
        anyhow::ensure!(
            of > 0 && cell < of,
            "--cell {cell} --of {of}: need 0 <= CELL < OF"
        );
        let mine: Vec<Run> = runs
            .into_iter()
            .enumerate()
            .filter(|(i, _)| i % of == cell)
            .map(|(_, r)| r)
            .collect();
        println!("cell {cell} of {of}: {} runs", mine.len());
        for outcome in run_all(&mine, args.jobs, args.resume, &results, &simulate) {
            outcome?;
        }
        println!(
            "cell {cell} of {of} done; when every cell is, `star eval --aggregate` (same options) writes the tables"
        );
        return Ok(());
    }
    let outcomes = run_all(&runs, args.jobs, args.resume, &results, &simulate);
    write_outputs(&args, &runs, outcomes)
}

/// The tables and charts of the whole sweep, from every run's outcome in order.
fn write_outputs(
    args: &EvalArgs,
    runs: &[Run],
    outcomes: Vec<anyhow::Result<star_closed_loop::metrics::Metrics>>,
) -> anyhow::Result<()> {
    let cells = tables::cells(runs.iter().map(|r| (r.fleet, r.entry.as_str())), outcomes)?;
    tables::write_all(&args.sim.out, &cells, args.seeds, &args.baselines)?;
    println!(
        "{}",
        std::fs::read_to_string(args.sim.out.join("table3.md"))?
    );
    println!(
        "tables: {0}/table3.md, {0}/table6.md, {0}/paired.md (and .csv); charts: {0}/eval.svg, {0}/tradeoff.svg",
        args.sim.out.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_policy_entries_are_refused_before_anything_runs() {
        let args = |policies: &str| {
            use clap::Parser as _;
            #[derive(clap::Parser)]
            struct Cli {
                #[command(flatten)]
                eval: EvalArgs,
            }
            Cli::parse_from(["eval", "--policies", policies, "--out", "/nonexistent/x"]).eval
        };
        let e = run(args("none,ha@fast")).unwrap_err().to_string();
        assert!(e.contains("--policies: unknown policy 'ha@fast'"), "{e}");
        let e = run(args("none,star+guard=far")).unwrap_err().to_string();
        assert!(e.contains("--policies: 'star+guard=far'"), "{e}");
    }
}
