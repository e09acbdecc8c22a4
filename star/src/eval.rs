//! `star eval`: every policy × fleet size × seed on one scenario, and the analogues of the
//! paper's Table 3 (five metrics, mean ± std over seeds) and Table 6 (CO2 per passenger and
//! service rate of the learned decoders) as Markdown and CSV, with a bar chart.
//!
//! Learned policies (star, qmix, dqn, td3, deeppool) load `CHECKPOINTS/KIND` (`star` defaults to the shipped checkpoint); the
//! agent network is shared across vehicles, so one checkpoint serves every fleet size.
use crate::sim::SimArgs;
use anyhow::Context as _;
use plotters::prelude::*;
use star_sumo_bridge::SimulationSpec;
use star_sumo_bridge::metrics::Metrics;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Debug, clap::Args)]
pub struct EvalArgs {
    /// Policies to compare; `sumo-greedy`, `sumo-greedyClosest`, `sumo-greedyShared` and
    /// `sumo-routeExtension` are SUMO's own dispatchers on the same scenario (bare SUMO).
    /// `KIND@VARIANT` (e.g. `star@eco`) is a second checkpoint of a learned kind, loaded from
    /// `CHECKPOINTS/KIND@VARIANT` and reported under that name; `+guard[=RULE]` after a
    /// learned entry (`star+guard`, `star+guard=unserved`) runs the same checkpoint with
    /// `--move-guard[=RULE]`.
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

/// SUMO's own taxi dispatchers (`star sim --bare --bare-dispatch ALGO`), compared as policy
/// `sumo-ALGO`: they dispatch and never rebalance.
pub const SUMO_DISPATCHERS: [&str; 4] =
    ["greedy", "greedyClosest", "greedyShared", "routeExtension"];

fn sumo_dispatcher(policy: &str) -> Option<&'static str> {
    let algo = policy.strip_prefix("sumo-")?;
    SUMO_DISPATCHERS.iter().copied().find(|a| *a == algo)
}

const METRICS: [(&str, &str); 10] = [
    ("co2_per_passenger_kg", "CO2 / passenger (kg)"),
    // Counts every request: an unserved one at the CO2 of its trip without this fleet.
    ("system_co2_per_request_kg", "system CO2 / request (kg)"),
    ("co2_per_passenger_km_kg", "CO2 / passenger-km (kg)"),
    ("service_rate", "service rate"),
    // The promise kept: SUMO's own dispatchers also pick up passengers who waited beyond W.
    ("service_rate_within_wait", "service rate within W"),
    ("average_travel_distance_km", "distance / vehicle (km)"),
    ("average_travel_delay_s", "travel delay (s)"),
    ("average_waiting_time_s", "waiting time (s)"),
    ("rebalancing_moves_per_vehicle", "moves / vehicle"),
    ("idle_km_per_vehicle", "idle km / vehicle"),
];

fn metric(m: &Metrics, name: &str) -> Option<f64> {
    match name {
        "co2_per_passenger_kg" => m.co2_per_passenger_kg,
        "service_rate" => m.service_rate,
        "service_rate_within_wait" => m.service_rate_within_wait,
        "average_travel_distance_km" => Some(m.average_travel_distance_km),
        "average_travel_delay_s" => m.average_travel_delay_s,
        "average_waiting_time_s" => m.average_waiting_time_s,
        "system_co2_per_request_kg" => m.operator.system_co2_per_request_kg,
        "co2_per_passenger_km_kg" => m.operator.co2_per_passenger_km_kg,
        "rebalancing_moves_per_vehicle" => Some(m.mechanics.rebalancing_moves_per_vehicle),
        "idle_km_per_vehicle" => Some(m.operator.idle_km_per_vehicle),
        _ => None,
    }
}

/// t_{0.975, df}: the two-sided 95 % quantile of Student's t (df ≥ 1; 1.96 beyond 30).
pub fn t_975(df: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    match df {
        0 => f64::NAN,
        1..=30 => TABLE[df - 1],
        _ => 1.96,
    }
}

/// Half-width of the 95 % confidence interval of a mean of `n` values with sample standard
/// deviation `std` (NaN for one value).
pub fn ci95_half_width(std: f64, n: usize) -> f64 {
    if n < 2 {
        return f64::NAN;
    }
    t_975(n - 1) * std / (n as f64).sqrt()
}

/// A policy against a baseline on the same seeds (same demand, starts and background): the
/// mean of the per-seed differences (policy − baseline), their standard deviation, the 95 %
/// interval of that mean, and the seeds that had both values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Paired {
    pub mean: f64,
    pub std: f64,
    pub low: f64,
    pub high: f64,
    pub n: usize,
}

impl Paired {
    /// `policy[i]` and `baseline[i]` are the same seed's values.
    pub fn of(policy: &[Option<f64>], baseline: &[Option<f64>]) -> Option<Self> {
        let diffs: Vec<Option<f64>> = policy
            .iter()
            .zip(baseline)
            .map(|(a, b)| Some((*a)? - (*b)?))
            .collect();
        let (mean, std, n) = mean_std(&diffs)?;
        let half = ci95_half_width(std, n);
        Some(Self {
            mean,
            std,
            low: mean - half,
            high: mean + half,
            n,
        })
    }

    /// Whether the interval excludes 0 (the difference is not chance at the 5 % level).
    pub fn significant(&self) -> bool {
        self.low > 0.0 || self.high < 0.0
    }
}

/// Mean and sample standard deviation of the defined values (None without any).
pub fn mean_std(values: &[Option<f64>]) -> Option<(f64, f64, usize)> {
    let known: Vec<f64> = values.iter().flatten().copied().collect();
    if known.is_empty() {
        return None;
    }
    let n = known.len() as f64;
    let mean = known.iter().sum::<f64>() / n;
    let var = if known.len() > 1 {
        known.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    Some((mean, var.sqrt(), known.len()))
}

pub fn run(args: EvalArgs) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.seeds > 0 && !args.fleets.is_empty() && !args.policies.is_empty(),
        "need at least one seed, fleet size and policy"
    );
    for p in &args.policies {
        guarded(p).map_err(|e| anyhow::anyhow!("--policies: '{p}': {e}"))?;
        let kind = policy_kind(p);
        anyhow::ensure!(
            (star_domain::ALL_POLICIES.contains(&kind)
                && (kind == p.as_str() || star_domain::LEARNED_POLICIES.contains(&kind)))
                || sumo_dispatcher(p).is_some(),
            "--policies: unknown policy '{p}' (none, ha, random, gr, oracle, oracle-eco, {} — with @VARIANT and +guard[=RULE] —, or sumo-ALGO with ALGO one of {})",
            star_domain::LEARNED_POLICIES.join(", "),
            SUMO_DISPATCHERS.join(", ")
        );
    }
    std::fs::create_dir_all(&args.sim.out)
        .with_context(|| format!("cannot create {}", args.sim.out.display()))?;
    anyhow::ensure!(args.jobs > 0, "--jobs: need at least one");
    let mut runs: Vec<Run> = Vec::new();
    for &fleet in &args.fleets {
        for policy in &args.policies {
            for seed in args.seed_base..args.seed_base + args.seeds {
                let mut sim = args.sim.spec();
                sim.fleet = fleet;
                sim.policy = policy_kind(policy).to_owned();
                sim.seed = seed;
                let (checkpoint_name, guard) = guarded(policy).map_err(anyhow::Error::msg)?;
                sim.move_guard = guard.or(sim.move_guard);
                if let Some(algo) = sumo_dispatcher(policy) {
                    // Bare SUMO with its own dispatcher on the same scenario, starts and seed.
                    sim.bare_dispatch = Some(algo.to_owned());
                    sim.policy = "none".to_owned();
                }
                // STAR's runs also record its attention weights (the paper's Fig. 5).
                sim.explain = sim.policy == "star";
                sim.out = args
                    .sim
                    .out
                    .join(format!("fleet-{fleet}"))
                    .join(policy)
                    .join(format!("seed-{seed}"));
                let checkpoint = match (&args.checkpoints, policy_kind(policy)) {
                    (Some(dir), learned) if star_domain::LEARNED_POLICIES.contains(&learned) => {
                        Some(dir.join(checkpoint_name))
                    }
                    _ => args
                        .sim
                        .policy_checkpoint
                        .clone()
                        .filter(|_| checkpoint_name == args.sim.policy),
                };
                runs.push((fleet, policy.clone(), sim, checkpoint));
            }
        }
    }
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
    if let (Some(cell), Some(of)) = (args.cell, args.of) {
        anyhow::ensure!(
            of > 0 && cell < of,
            "--cell {cell} --of {of}: need 0 <= CELL < OF"
        );
        let mine: Vec<_> = runs
            .into_iter()
            .enumerate()
            .filter(|(i, _)| i % of == cell)
            .map(|(_, r)| r)
            .collect();
        println!("cell {cell} of {of}: {} runs", mine.len());
        let outcomes = run_all(&args, &mine, &results);
        for ((fleet, policy, sim, _), outcome) in mine.iter().zip(outcomes) {
            outcome
                .with_context(|| format!("fleet {fleet}, policy {policy}, seed {}", sim.seed))?;
        }
        println!(
            "cell {cell} of {of} done; when every cell is, `star eval --aggregate` (same options) writes the tables"
        );
        return Ok(());
    }
    let outcomes = run_all(&args, &runs, &results);
    write_outputs(&args, &runs, outcomes)
}

/// One run of the sweep: fleet, `--policies` entry, its simulation, its checkpoint.
type Run = (usize, String, SimulationSpec, Option<PathBuf>);

/// Where finished runs are recorded for `--aggregate`: the database's `eval_results` (with
/// --database-url), always also each run's metrics.json under --out.
struct Results {
    store: Option<(star_storage::Store, tokio::runtime::Runtime)>,
    evaluation: String,
}

impl Results {
    fn open(database_url: Option<&str>, evaluation: String) -> anyhow::Result<Self> {
        let store = match database_url {
            Some(url) => {
                let runtime = tokio::runtime::Builder::new_multi_thread()
                    .worker_threads(1)
                    .enable_all()
                    .build()?;
                let store = runtime
                    .block_on(star_storage::Store::connect(url))
                    .with_context(|| format!("cannot open {}", star_domain::redact_url(url)))?;
                Some((store, runtime))
            }
            None => None,
        };
        Ok(Self { store, evaluation })
    }

    fn record(&self, run: &Run, metrics: &Metrics) -> anyhow::Result<()> {
        let Some((store, runtime)) = &self.store else {
            return Ok(()); // metrics.json under --out is the record
        };
        let (fleet, policy, sim, _) = run;
        let cell = star_storage::EvalCell {
            fleet: *fleet as u64,
            policy: policy.clone(),
            seed: sim.seed,
        };
        runtime
            .block_on(store.record_eval_result(
                &self.evaluation,
                &cell,
                &serde_json::to_value(metrics)?,
            ))
            .with_context(|| format!("cannot record {cell:?} of evaluation '{}'", self.evaluation))
    }

    /// The recorded metrics of every run, in order; an error naming the runs without one.
    fn of_every(&self, runs: &[Run]) -> anyhow::Result<Vec<Metrics>> {
        let found: Vec<Option<Metrics>> = match &self.store {
            Some((store, runtime)) => {
                let rows = runtime.block_on(store.eval_results(&self.evaluation))?;
                let by_cell: std::collections::HashMap<_, _> = rows.into_iter().collect();
                runs.iter()
                    .map(|(fleet, policy, sim, _)| {
                        let cell = star_storage::EvalCell {
                            fleet: *fleet as u64,
                            policy: policy.clone(),
                            seed: sim.seed,
                        };
                        by_cell
                            .get(&cell)
                            .map(|m| serde_json::from_value(m.clone()))
                            .transpose()
                    })
                    .collect::<Result<_, _>>()
                    .with_context(|| {
                        format!(
                            "evaluation '{}': a recorded result is unreadable",
                            self.evaluation
                        )
                    })?
            }
            None => runs
                .iter()
                .map(|(_, _, sim, _)| {
                    let done = sim.out.join("metrics.json");
                    done.exists().then(|| finished_run(&done, sim)).transpose()
                })
                .collect::<anyhow::Result<_>>()?,
        };
        let missing: Vec<String> = runs
            .iter()
            .zip(&found)
            .filter(|(_, m)| m.is_none())
            .map(|((fleet, policy, sim, _), _)| {
                format!("fleet {fleet}, policy {policy}, seed {}", sim.seed)
            })
            .collect();
        anyhow::ensure!(
            missing.is_empty(),
            "evaluation '{}': {} of {} runs have no result yet ({}{}); wait for every cell to finish",
            self.evaluation,
            missing.len(),
            runs.len(),
            missing[..missing.len().min(3)].join("; "),
            if missing.len() > 3 { "; …" } else { "" }
        );
        Ok(found.into_iter().flatten().collect())
    }
}

/// Runs `runs` on --jobs threads (reusing finished ones with --resume), recording each.
fn run_all(args: &EvalArgs, runs: &[Run], results: &Results) -> Vec<anyhow::Result<Metrics>> {
    let total = runs.len();
    let started = std::time::Instant::now();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let outcomes: Vec<std::sync::Mutex<Option<anyhow::Result<Metrics>>>> =
        (0..total).map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..args.jobs.min(total) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some((fleet, policy, sim, checkpoint)) = runs.get(i) else { break };
                    let done = sim.out.join("metrics.json");
                    let outcome = if args.resume && done.exists() {
                        println!("== run {}/{total}: fleet {fleet}, policy {policy}, seed {}: reused {}", i + 1, sim.seed, done.display());
                        finished_run(&done, sim)
                    } else {
                        println!("== run {}/{total}: fleet {fleet}, policy {policy}, seed {} ({:.0} s elapsed)", i + 1, sim.seed, started.elapsed().as_secs_f64());
                        crate::sim::simulate(sim.clone(), checkpoint.as_deref(), None).map(|r| r.metrics)
                    }
                    .and_then(|metrics| {
                        results.record(&runs[i], &metrics)?;
                        Ok(metrics)
                    })
                    .with_context(|| format!("fleet {fleet}, policy {policy}, seed {}", sim.seed));
                    let failed = outcome.is_err();
                    *outcomes[i].lock().unwrap_or_else(std::sync::PoisonError::into_inner) = Some(outcome);
                    if failed {
                        // The others stop taking runs; the first error is reported below.
                        next.store(total, std::sync::atomic::Ordering::Relaxed);
                    }
                }
            });
        }
    });
    outcomes
        .into_iter()
        .map(|o| {
            o.into_inner()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .context("a run was not started after an earlier failure")?
        })
        .collect()
}

/// The tables and charts of the whole sweep, from every run's outcome in order.
fn write_outputs(
    args: &EvalArgs,
    runs: &[Run],
    outcomes: Vec<anyhow::Result<Metrics>>,
) -> anyhow::Result<()> {
    let mut results: Vec<(usize, String, Vec<Metrics>)> = Vec::new();
    for ((fleet, policy, _, _), outcome) in runs.iter().zip(outcomes) {
        let metrics = outcome?;
        match results.last_mut() {
            Some((f, p, list)) if f == fleet && p == policy => list.push(metrics),
            _ => results.push((*fleet, policy.clone(), vec![metrics])),
        }
    }
    write_tables(&args.sim.out, &results, args.seeds)?;
    write_paired(&args.sim.out, &results, &args.baselines)?;
    write_bars(&args.sim.out.join("eval.svg"), &results)?;
    write_tradeoff(&args.sim.out.join("tradeoff.svg"), &results)?;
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

/// The metrics a finished run wrote (its metrics.json).
/// The metrics of a finished run that `--resume` reuses for `sim`, after checking that the
/// run was made with its seed, window, fleet size, fleet start and idle mode: an --out that holds runs
/// of other settings is refused, not silently mixed into the tables.
fn finished_run(path: &Path, sim: &SimulationSpec) -> anyhow::Result<Metrics> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let report: serde_json::Value =
        serde_json::from_str(&text).with_context(|| format!("{}: not JSON", path.display()))?;
    let metrics: Metrics = serde_json::from_value(report["metrics"].clone())
        .with_context(|| format!("{}: no readable \"metrics\"", path.display()))?;
    // Runs written before `fleet_start` and `idle_mode` were recorded started at the pickups
    // and parked anywhere.
    let fleet_start = report["fleet_start"].as_str().unwrap_or("pickups");
    let idle = report["idle_mode"].as_str().unwrap_or("park-anywhere");
    let recorded = (
        report["seed"].as_u64(),
        report["begin_s"].as_f64(),
        report["end_s"].as_f64(),
        metrics.fleet_size,
        fleet_start,
        idle,
    );
    let wanted = (
        Some(sim.seed),
        Some(sim.begin_s),
        Some(sim.end_s),
        sim.fleet,
        sim.fleet_start.name(),
        sim.idle.name(),
    );
    let shown = |v: Option<String>| v.unwrap_or_else(|| "?".to_owned());
    anyhow::ensure!(
        recorded == wanted,
        "--resume: {} is a run of seed {}, window {}–{} s, fleet {}, --fleet-start {}, --idle {}, \
         not of seed {}, window {}–{} s, fleet {}, --fleet-start {}, --idle {} (use another --out)",
        path.display(),
        shown(recorded.0.map(|v| v.to_string())),
        shown(recorded.1.map(|v| v.to_string())),
        shown(recorded.2.map(|v| v.to_string())),
        recorded.3,
        recorded.4,
        recorded.5,
        sim.seed,
        sim.begin_s,
        sim.end_s,
        sim.fleet,
        wanted.4,
        wanted.5
    );
    Ok(metrics)
}

/// The policy kind a `--policies` entry runs: `star` of `star@eco` and `star+guard`, the
/// entry itself otherwise.
pub fn policy_kind(entry: &str) -> &str {
    let checkpoint = entry.split_once(GUARD_SUFFIX).map_or(entry, |(c, _)| c);
    checkpoint
        .split_once('@')
        .map_or(checkpoint, |(kind, _)| kind)
}

/// A `--policies` entry's checkpoint name and the move guard it runs under
/// (`KIND[@VARIANT]+guard[=RULE]`: the same checkpoint with `--move-guard[=RULE]`; the rule
/// is `nearer` when not named).
pub fn guarded(entry: &str) -> Result<(&str, Option<star_domain::MoveGuardRule>), String> {
    let Some((checkpoint, rest)) = entry.split_once(GUARD_SUFFIX) else {
        return Ok((entry, None));
    };
    let rule = match rest {
        "" => star_domain::MoveGuardRule::Nearer,
        _ => match rest.strip_prefix('=') {
            Some(name) => star_domain::MoveGuardRule::parse(name)?,
            None => {
                return Err(format!(
                    "'{GUARD_SUFFIX}' must end the entry or be followed by =RULE"
                ));
            }
        },
    };
    Ok((checkpoint, Some(rule)))
}

const GUARD_SUFFIX: &str = "+guard";

/// The decoders of the paper's Table 6.
const TABLE6_DECODERS: [&str; 4] = ["dqn", "td3", "qmix", "star"];

fn write_tables(
    out: &Path,
    results: &[(usize, String, Vec<Metrics>)],
    seeds: u64,
) -> anyhow::Result<()> {
    let cell = |runs: &[Metrics], name: &str| {
        mean_std(&runs.iter().map(|m| metric(m, name)).collect::<Vec<_>>())
            .map_or("—".to_owned(), |(m, s, _)| format!("{m:.3} ± {s:.3}"))
    };
    let mut md = format!("Mean ± standard deviation over {seeds} seeds.\n\n| fleet | policy |");
    let mut csv = String::from("fleet,policy,metric,mean,std,runs,ci95_low,ci95_high\n");
    let mut csv6 = csv.clone();
    for (_, title) in METRICS {
        write!(md, " {title} |")?;
    }
    md.push_str("\n|---|---|");
    md.push_str(&"---|".repeat(METRICS.len()));
    md.push('\n');
    for (fleet, policy, runs) in results {
        write!(md, "| {fleet} | {policy} |")?;
        for (name, _) in METRICS {
            write!(md, " {} |", cell(runs, name))?;
            if let Some((m, s, n)) =
                mean_std(&runs.iter().map(|r| metric(r, name)).collect::<Vec<_>>())
            {
                let half = ci95_half_width(s, n);
                let row = format!(
                    "{fleet},{policy},{name},{m:.6},{s:.6},{n},{:.6},{:.6}\n",
                    m - half,
                    m + half
                );
                if TABLE6_DECODERS.contains(&policy_kind(policy))
                    && ["co2_per_passenger_kg", "service_rate"].contains(&name)
                {
                    csv6.push_str(&row);
                }
                csv.push_str(&row);
            }
        }
        md.push('\n');
    }
    std::fs::write(out.join("table3.md"), md)?;
    std::fs::write(out.join("table3.csv"), &csv)?;
    let mut md6 = String::from(
        "Decoder ablations.\n\n| fleet | decoder | CO2 / passenger (kg) | service rate |\n|---|---|---|---|\n",
    );
    for (fleet, policy, runs) in results
        .iter()
        .filter(|(_, p, _)| TABLE6_DECODERS.contains(&policy_kind(p)))
    {
        writeln!(
            md6,
            "| {fleet} | {} | {} | {} |",
            policy.to_uppercase(),
            cell(runs, "co2_per_passenger_kg"),
            cell(runs, "service_rate")
        )?;
    }
    std::fs::write(out.join("table6.md"), md6)?;
    std::fs::write(out.join("table6.csv"), csv6)?;
    Ok(())
}

/// paired.md / paired.csv: every policy against each of `baselines` (by default doing
/// nothing, the greedy and heuristic rebalancers and the learned single-agent baseline, the
/// issue's bar) that ran at the same fleet, seed by seed, with the 95 % interval of the mean
/// difference (the 95 % CI of each mean is in table3.csv).
fn write_paired(
    out: &Path,
    results: &[(usize, String, Vec<Metrics>)],
    baselines: &[String],
) -> anyhow::Result<()> {
    let mut md = String::from(
        "Paired differences (policy − baseline) on the same seeds: mean [95 % CI], n seeds; \
         * where the interval excludes 0.\n\n| fleet | policy | baseline |",
    );
    for (_, title) in METRICS {
        write!(md, " {title} |")?;
    }
    md.push_str("\n|---|---|---|");
    md.push_str(&"---|".repeat(METRICS.len()));
    md.push('\n');
    let mut csv =
        String::from("fleet,policy,baseline,metric,mean_difference,std,ci95_low,ci95_high,seeds\n");
    for baseline in baselines {
        for (fleet, policy, runs) in results.iter().filter(|(_, p, _)| p != baseline) {
            let Some((_, _, base)) = results.iter().find(|(f, p, _)| f == fleet && p == baseline)
            else {
                continue;
            };
            write!(md, "| {fleet} | {policy} | {baseline} |")?;
            for (name, _) in METRICS {
                let values =
                    |runs: &[Metrics]| runs.iter().map(|m| metric(m, name)).collect::<Vec<_>>();
                match Paired::of(&values(runs), &values(base)) {
                    // One seed has a difference but no interval.
                    Some(p) if p.n < 2 => write!(md, " {:+.3} [–] n=1 |", p.mean)?,
                    Some(p) => {
                        let star = if p.significant() { "*" } else { "" };
                        write!(
                            md,
                            " {:+.3} [{:+.3}, {:+.3}]{star} n={} |",
                            p.mean, p.low, p.high, p.n
                        )?;
                        writeln!(
                            csv,
                            "{fleet},{policy},{baseline},{name},{:.6},{:.6},{:.6},{:.6},{}",
                            p.mean, p.std, p.low, p.high, p.n
                        )?;
                    }
                    None => md.push_str(" — |"),
                }
            }
            md.push('\n');
        }
    }
    std::fs::write(out.join("paired.md"), md)?;
    std::fs::write(out.join("paired.csv"), csv)?;
    Ok(())
}

/// CO2 per passenger and service rate per policy, grouped by fleet size, with ±1 std bars.
fn write_bars(path: &Path, results: &[(usize, String, Vec<Metrics>)]) -> anyhow::Result<()> {
    let root = SVGBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 1));
    let groups: Vec<usize> = results
        .iter()
        .map(|(f, _, _)| *f)
        .fold(Vec::new(), |mut v, f| {
            if !v.contains(&f) {
                v.push(f);
            }
            v
        });
    let policies: Vec<&str> =
        results
            .iter()
            .map(|(_, p, _)| p.as_str())
            .fold(Vec::new(), |mut v, p| {
                if !v.contains(&p) {
                    v.push(p);
                }
                v
            });
    for ((name, title), area) in [
        ("co2_per_passenger_kg", "CO2 per passenger (kg)"),
        ("service_rate", "service rate"),
    ]
    .into_iter()
    .zip(panels)
    {
        let bars: Vec<(usize, usize, f64, f64)> = results
            .iter()
            .filter_map(|(f, p, runs)| {
                let (m, s, _) =
                    mean_std(&runs.iter().map(|r| metric(r, name)).collect::<Vec<_>>())?;
                Some((
                    groups.iter().position(|g| g == f)?,
                    policies.iter().position(|q| q == p)?,
                    m,
                    s,
                ))
            })
            .collect();
        let top = bars
            .iter()
            .map(|(_, _, m, s)| m + s)
            .fold(0.0, f64::max)
            .max(1e-3)
            * 1.1;
        let width = policies.len() as f64 + 1.0;
        let mut chart = ChartBuilder::on(&area)
            .caption(title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..width * groups.len() as f64, 0.0..top)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(groups.len() * 2)
            .x_label_formatter(&|x| {
                let g = (*x / width).floor() as usize;
                groups
                    .get(g)
                    .map_or(String::new(), |f| format!("fleet {f}"))
            })
            .draw()?;
        for (g, p, m, s) in &bars {
            let x0 = *g as f64 * width + *p as f64 + 0.5;
            let color = Palette99::pick(*p).to_rgba();
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x0, 0.0), (x0 + 0.8, *m)],
                color.filled(),
            )))?;
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(x0 + 0.4, (m - s).max(0.0)), (x0 + 0.4, m + s)],
                BLACK,
            )))?;
        }
        for (p, policy) in policies.iter().enumerate() {
            let color = Palette99::pick(p).to_rgba();
            chart
                .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
                .label(*policy)
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 10, y + 5)], color.filled())
                });
        }
        crate::plot::draw_legend(&mut chart)?;
    }
    root.present()?;
    Ok(())
}

/// The trade-off: each policy × fleet as one point, service rate against CO2 per passenger,
/// with ±1 std bars both ways (down and right is better). An eco-weight sweep run as
/// `star@eco-W` variants shows as a curve of points beside the baselines.
fn write_tradeoff(path: &Path, results: &[(usize, String, Vec<Metrics>)]) -> anyhow::Result<()> {
    let points: Vec<(String, f64, f64, f64, f64)> = results
        .iter()
        .filter_map(|(fleet, policy, runs)| {
            let of = |name| mean_std(&runs.iter().map(|r| metric(r, name)).collect::<Vec<_>>());
            let (sr, sr_std, _) = of("service_rate")?;
            let (co2, co2_std, _) = of("co2_per_passenger_kg")?;
            Some((
                format!("{policy} (fleet {fleet})"),
                sr,
                sr_std,
                co2,
                co2_std,
            ))
        })
        .collect();
    if points.is_empty() {
        return Ok(());
    }
    let span = |lo: f64, hi: f64| {
        let pad = ((hi - lo) * 0.1).max(1e-3);
        (lo - pad)..(hi + pad)
    };
    let (x_lo, x_hi) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.1 - p.2), hi.max(p.1 + p.2))
        });
    let (y_lo, y_hi) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.3 - p.4), hi.max(p.3 + p.4))
        });
    let root = SVGBackend::new(path, (900, 650)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "CO2 per passenger against service rate (mean ± std over seeds)",
            ("sans-serif", 18),
        )
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(span(x_lo, x_hi), span(y_lo, y_hi))?;
    chart
        .configure_mesh()
        .x_desc("service rate")
        .y_desc("CO2 per passenger (kg)")
        .draw()?;
    for (i, (label, sr, sr_std, co2, co2_std)) in points.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(sr - sr_std, *co2), (sr + sr_std, *co2)],
            color,
        )))?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(*sr, co2 - co2_std), (*sr, co2 + co2_std)],
            color,
        )))?;
        chart
            .draw_series(std::iter::once(Circle::new((*sr, *co2), 5, color.filled())))?
            .label(label.as_str())
            .legend(move |(x, y)| Circle::new((x + 5, y), 4, color.filled()));
    }
    crate::plot::draw_legend(&mut chart)?;
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_sample_std_skip_undefined_runs() {
        let (m, s, n) = mean_std(&[Some(1.0), None, Some(3.0)]).unwrap();
        assert_eq!((m, n), (2.0, 2));
        assert!((s - std::f64::consts::SQRT_2).abs() < 1e-12);
        assert_eq!(mean_std(&[None]), None);
        assert_eq!(mean_std(&[Some(4.0)]), Some((4.0, 0.0, 1)));
    }

    #[test]
    fn a_paired_comparison_is_the_interval_of_the_per_seed_differences() {
        // Differences 2, 2.5, 3 (one seed lacks the baseline): mean 2.5, sd 0.5, t(2) = 4.303.
        let policy = [Some(12.0), Some(12.5), Some(13.0), Some(99.0)];
        let baseline = [Some(10.0), Some(10.0), Some(10.0), None];
        let p = Paired::of(&policy, &baseline).unwrap();
        assert_eq!((p.mean, p.std, p.n), (2.5, 0.5, 3));
        let half = 4.303 * 0.5 / 3f64.sqrt();
        assert!((p.low - (2.5 - half)).abs() < 1e-9 && (p.high - (2.5 + half)).abs() < 1e-9);
        assert!(p.significant());
        // Differences 1, 2, 3: mean 2 but sd 1 over three seeds, so the interval spans 0.
        let wide = Paired::of(&[Some(11.0), Some(12.0), Some(13.0)], &[Some(10.0); 3]).unwrap();
        assert!(wide.low < 0.0 && !wide.significant());
        // Same means seed by seed, but noise around them: not significant.
        let q = Paired::of(&[Some(1.0), Some(-1.0)], &[Some(0.0), Some(0.0)]).unwrap();
        assert_eq!(q.mean, 0.0);
        assert!(!q.significant());
        // Pairing matters: a constant offset on noisy seeds is significant paired.
        let noisy = [Some(5.0), Some(9.0), Some(2.0), Some(7.0)];
        let shifted: Vec<Option<f64>> = noisy.iter().map(|v| v.map(|x| x + 0.5)).collect();
        let r = Paired::of(&shifted, &noisy).unwrap();
        assert_eq!((r.mean, r.std), (0.5, 0.0));
        assert!(r.significant());
        assert_eq!(Paired::of(&[None], &[Some(1.0)]), None);
        assert_eq!(t_975(10), 2.228);
        assert_eq!(t_975(100), 1.96);
        assert!(ci95_half_width(1.0, 1).is_nan());
    }

    /// A run of 2 vehicles that served 5 of 10 requests at `co2` kg each.
    fn run_at(co2: f64) -> Metrics {
        Metrics {
            co2_per_passenger_kg: Some(co2),
            service_rate: Some(0.5),
            average_travel_distance_km: 1.0,
            average_travel_delay_s: None,
            average_waiting_time_s: None,
            requests_received: 10,
            requests_served: 5,
            requests_rejected: 5,
            passengers_delivered: 5,
            fleet_co2_kg: co2 * 5.0,
            fleet_size: 2,
            service_rate_within_wait: Some(0.5),
            late_pickups: 0,
            operator: Default::default(),
            mechanics: Default::default(),
        }
    }

    #[test]
    fn paired_tables_compare_with_the_chosen_baselines_only() {
        let results = vec![
            (2, "none".to_owned(), vec![run_at(1.0), run_at(2.0)]),
            (2, "star".to_owned(), vec![run_at(1.5), run_at(2.5)]),
            (2, "star@masked".to_owned(), vec![run_at(1.25), run_at(2.0)]),
        ];
        let dir = tempfile::tempdir().unwrap();
        let baselines = ["star".to_owned(), "gr".to_owned()];
        write_paired(dir.path(), &results, &baselines).unwrap();
        let csv = std::fs::read_to_string(dir.path().join("paired.csv")).unwrap();
        let co2: Vec<&str> = csv
            .lines()
            .filter(|l| l.contains(",co2_per_passenger_kg,"))
            .collect();
        // Against star only (gr did not run; none is not a chosen baseline).
        assert_eq!(
            co2,
            [
                "2,none,star,co2_per_passenger_kg,-0.500000,0.000000,-0.500000,-0.500000,2",
                "2,star@masked,star,co2_per_passenger_kg,-0.375000,0.176777,-1.963250,1.213250,2",
            ]
        );
    }

    #[test]
    fn a_single_paired_seed_shows_its_difference_without_an_interval() {
        let results = vec![
            (2, "none".to_owned(), vec![run_at(1.0)]),
            (2, "star".to_owned(), vec![run_at(1.5)]),
        ];
        let dir = tempfile::tempdir().unwrap();
        write_paired(dir.path(), &results, &["none".to_owned()]).unwrap();
        let md = std::fs::read_to_string(dir.path().join("paired.md")).unwrap();
        let row = md
            .lines()
            .find(|l| l.starts_with("| 2 | star | none |"))
            .unwrap();
        assert!(row.contains("+0.500 [–] n=1"), "{row}");
        assert!(!row.contains("NaN"), "{row}");
    }

    #[test]
    fn resume_reuses_only_runs_of_the_same_seed_window_fleet_start_and_idle_mode() {
        let metrics = run_at(0.8);
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("metrics.json");
        let write = |start: Option<&str>| {
            let mut report = serde_json::json!({
                "seed": 3, "begin_s": 28800.0, "end_s": 30600.0, "metrics": metrics,
            });
            if let Some(start) = start {
                report["fleet_start"] = start.into();
            }
            std::fs::write(&file, report.to_string()).unwrap();
        };
        let mut sim =
            SimulationSpec::new(star_sumo_bridge::ScenarioSource::Grid { size: None }, "x");
        (sim.seed, sim.begin_s, sim.end_s, sim.fleet) = (3, 28_800.0, 30_600.0, 2);
        sim.fleet_start = star_sumo_bridge::FleetStart::Dropoffs;
        write(Some("dropoffs"));
        assert_eq!(finished_run(&file, &sim).unwrap(), metrics);
        let refused = |sim: &SimulationSpec| format!("{:#}", finished_run(&file, sim).unwrap_err());
        let other_start = SimulationSpec {
            fleet_start: star_sumo_bridge::FleetStart::Pickups,
            ..sim.clone()
        };
        let e = refused(&other_start);
        assert!(
            e.contains("--resume") && e.contains("--fleet-start dropoffs"),
            "{e}"
        );
        assert!(
            refused(&SimulationSpec {
                seed: 4,
                ..sim.clone()
            })
            .contains("seed 3,")
        );
        assert!(
            refused(&SimulationSpec {
                end_s: 39_600.0,
                ..sim.clone()
            })
            .contains("39600")
        );
        assert!(
            refused(&SimulationSpec {
                fleet: 3,
                ..sim.clone()
            })
            .contains("fleet 2,")
        );
        assert!(
            refused(&SimulationSpec {
                idle: star_domain::IdleMode::Cruise,
                ..sim.clone()
            })
            .contains("--idle park-anywhere, not")
        );
        // A run written before the start was recorded started at the pickups.
        write(None);
        assert!(finished_run(&file, &other_start).is_ok());
        assert!(refused(&sim).contains("--fleet-start pickups"));
    }

    #[test]
    fn a_variant_runs_its_kind_under_its_own_name() {
        assert_eq!(policy_kind("star@eco"), "star");
        assert_eq!(policy_kind("star"), "star");
        assert_eq!(policy_kind("sumo-greedy"), "sumo-greedy");
        assert_eq!(policy_kind("star@eco+guard"), "star");
        assert_eq!(policy_kind("star+guard=unserved"), "star");
        use star_domain::MoveGuardRule::{Demand, Nearer, Unserved};
        assert_eq!(guarded("star@eco+guard"), Ok(("star@eco", Some(Nearer))));
        assert_eq!(guarded("star+guard=unserved"), Ok(("star", Some(Unserved))));
        assert_eq!(guarded("star+guard=nearer"), Ok(("star", Some(Nearer))));
        assert_eq!(guarded("star+guard=demand"), Ok(("star", Some(Demand))));
        assert_eq!(guarded("star"), Ok(("star", None)));
        let args = |policies: &str| {
            use clap::Parser as _;
            #[derive(clap::Parser)]
            struct Cli {
                #[command(flatten)]
                eval: EvalArgs,
            }
            Cli::parse_from(["eval", "--policies", policies, "--out", "/nonexistent/x"]).eval
        };
        // A variant of a rule-based policy means nothing: refused before anything runs.
        let e = run(args("none,ha@fast")).unwrap_err().to_string();
        assert!(e.contains("unknown policy 'ha@fast'"), "{e}");
        // …and so does the guard, which only ever keeps a learned policy's moves.
        let e = run(args("none,ha+guard")).unwrap_err().to_string();
        assert!(e.contains("unknown policy 'ha+guard'"), "{e}");
        // An unknown rule is named with the rules there are.
        let e = run(args("none,star+guard=far")).unwrap_err().to_string();
        assert!(
            e.contains("'star+guard=far'")
                && e.contains("unknown move-guard rule 'far' (one of nearer, unserved, demand)"),
            "{e}"
        );
        let e = run(args("none,star+guardx")).unwrap_err().to_string();
        assert!(e.contains("'star+guardx'") && e.contains("=RULE"), "{e}");
    }

    #[test]
    fn sumo_dispatchers_are_policies_by_name() {
        assert_eq!(sumo_dispatcher("sumo-greedyClosest"), Some("greedyClosest"));
        assert_eq!(sumo_dispatcher("sumo-greedy"), Some("greedy"));
        assert_eq!(sumo_dispatcher("sumo-fastest"), None);
        assert_eq!(sumo_dispatcher("greedy"), None);
    }
}
