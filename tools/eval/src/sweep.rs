//! The sweep: every fleet × `--policies` entry × seed as one [`Run`], run on a pool of jobs
//! (reusing the finished ones on resume) and recorded (each run's metrics.json, and the
//! database's `eval_results` for `--aggregate`).
use crate::entries::{entry_policy, guarded, sumo_dispatcher};
use anyhow::Context as _;
use star_sumo_bridge::SimulationSpec;
use star_closed_loop::metrics::Metrics;
use std::path::{Path, PathBuf};

/// One run of the sweep.
#[derive(Debug, Clone)]
pub struct Run {
    pub fleet: usize,
    /// The `--policies` entry it runs (`star@eco+guard`).
    pub entry: String,
    pub spec: SimulationSpec,
    /// The learned checkpoint it loads, if any.
    pub checkpoint: Option<PathBuf>,
}

impl Run {
    fn cell(&self) -> star_storage::EvalCell {
        star_storage::EvalCell {
            fleet: self.fleet as u64,
            policy: self.entry.clone(),
            seed: self.spec.seed,
        }
    }
}

impl std::fmt::Display for Run {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "fleet {}, policy {}, seed {}",
            self.fleet, self.entry, self.spec.seed
        )
    }
}

/// What a sweep runs: `base` (the scenario and settings of every run) at each fleet size,
/// entry and seed, each run's outputs under `out/fleet-F/ENTRY/seed-S`.
#[derive(Debug, Clone)]
pub struct SweepPlan<'a> {
    pub base: &'a SimulationSpec,
    pub fleets: &'a [usize],
    pub entries: &'a [String],
    pub seeds: std::ops::Range<u64>,
    /// Directory of learned checkpoints, one stem per kind or variant (`DIR/star@eco`).
    pub checkpoints: Option<&'a Path>,
    /// The checkpoint of the base spec's own policy (`--policy-checkpoint`), used without
    /// `checkpoints` for the entry that is that policy.
    pub policy_checkpoint: Option<&'a Path>,
}

impl SweepPlan<'_> {
    /// Every run, fleet by fleet, then entry by entry, then seed by seed (the order `--cell`
    /// indexes).
    pub fn runs(&self) -> Result<Vec<Run>, crate::entries::EntryError> {
        let mut runs = Vec::new();
        for &fleet in self.fleets {
            for entry in self.entries {
                let (checkpoint_name, guard) = guarded(entry)?;
                let policy = entry_policy(entry)?;
                for seed in self.seeds.clone() {
                    let mut spec = self.base.clone();
                    spec.fleet = fleet;
                    spec.policy = policy;
                    spec.seed = seed;
                    spec.move_guard = guard.or(spec.move_guard);
                    if let Some(algo) = sumo_dispatcher(entry) {
                        // Bare SUMO with its own dispatcher on the same scenario, starts and seed.
                        spec.bare_dispatch = Some(algo.to_owned());
                    }
                    // STAR's runs also record its attention weights (the paper's Fig. 5).
                    spec.explain =
                        spec.policy == star_domain::PolicyChoice::Learned(star_domain::LearnedPolicy::Star);
                    spec.out = self
                        .base
                        .out
                        .join(format!("fleet-{fleet}"))
                        .join(entry)
                        .join(format!("seed-{seed}"));
                    let checkpoint = match (self.checkpoints, spec.policy) {
                        (Some(dir), star_domain::PolicyChoice::Learned(_)) => {
                            Some(dir.join(checkpoint_name))
                        }
                        _ => self
                            .policy_checkpoint
                            .map(Path::to_path_buf)
                            .filter(|_| checkpoint_name == self.base.policy.name()),
                    };
                    runs.push(Run {
                        fleet,
                        entry: entry.clone(),
                        spec,
                        checkpoint,
                    });
                }
            }
        }
        Ok(runs)
    }
}

/// Where finished runs are recorded for `--aggregate`: the database's `eval_results` (with
/// --database-url), always also each run's metrics.json under --out.
pub struct Results {
    store: Option<(star_storage::Store, tokio::runtime::Runtime)>,
    evaluation: String,
}

impl std::fmt::Debug for Results {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Results")
            .field("evaluation", &self.evaluation)
            .field("in_database", &self.store.is_some())
            .finish()
    }
}

impl Results {
    pub fn open(database_url: Option<&str>, evaluation: String) -> anyhow::Result<Self> {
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

    pub fn record(&self, run: &Run, metrics: &Metrics) -> anyhow::Result<()> {
        let Some((store, runtime)) = &self.store else {
            return Ok(()); // metrics.json under --out is the record
        };
        let cell = run.cell();
        runtime
            .block_on(store.record_eval_result(
                &self.evaluation,
                &cell,
                &serde_json::to_value(metrics)?,
            ))
            .with_context(|| format!("cannot record {cell:?} of evaluation '{}'", self.evaluation))
    }

    /// The recorded metrics of every run, in order; an error naming the runs without one.
    pub fn of_every(&self, runs: &[Run]) -> anyhow::Result<Vec<Metrics>> {
        let found: Vec<Option<Metrics>> = match &self.store {
            Some((store, runtime)) => {
                let rows = runtime.block_on(store.eval_results(&self.evaluation))?;
                let by_cell: std::collections::HashMap<_, _> = rows.into_iter().collect();
                runs.iter()
                    .map(|run| {
                        by_cell
                            .get(&run.cell())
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
                .map(|run| {
                    let done = run.spec.out.join("metrics.json");
                    done.exists()
                        .then(|| finished_run(&done, &run.spec))
                        .transpose()
                })
                .collect::<anyhow::Result<_>>()?,
        };
        let missing: Vec<String> = runs
            .iter()
            .zip(&found)
            .filter(|(_, m)| m.is_none())
            .map(|(run, _)| run.to_string())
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

/// Runs `runs` by `simulate` on `jobs` threads (reusing finished ones when `resume`),
/// recording each; the outcomes in run order. After a failure no further run is started.
pub fn run_all(
    runs: &[Run],
    jobs: usize,
    resume: bool,
    results: &Results,
    simulate: &(dyn Fn(&Run) -> anyhow::Result<Metrics> + Sync),
) -> Vec<anyhow::Result<Metrics>> {
    let total = runs.len();
    let started = std::time::Instant::now();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let outcomes: Vec<std::sync::Mutex<Option<anyhow::Result<Metrics>>>> =
        (0..total).map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..jobs.min(total) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(run) = runs.get(i) else { break };
                    let done = run.spec.out.join("metrics.json");
                    let outcome = if resume && done.exists() {
                        println!("== run {}/{total}: {run}: reused {}", i + 1, done.display());
                        finished_run(&done, &run.spec)
                    } else {
                        println!(
                            "== run {}/{total}: {run} ({:.0} s elapsed)",
                            i + 1,
                            started.elapsed().as_secs_f64()
                        );
                        simulate(run)
                    }
                    .and_then(|metrics| {
                        results.record(run, &metrics)?;
                        Ok(metrics)
                    })
                    .with_context(|| run.to_string());
                    let failed = outcome.is_err();
                    *outcomes[i]
                        .lock()
                        .unwrap_or_else(std::sync::PoisonError::into_inner) = Some(outcome);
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

/// What a finished run's metrics.json records about how it was made, and its metrics: the
/// part of `star_closed_loop::RunReport` a sweep reads back, by type. Runs written before
/// `fleet_start` and `idle_mode` were recorded started at the pickups and parked anywhere
/// (the defaults).
#[derive(Debug, Clone, serde::Deserialize)]
pub struct RecordedRun {
    pub seed: u64,
    pub begin_s: f64,
    pub end_s: f64,
    #[serde(default)]
    pub fleet_start: star_closed_loop::FleetStart,
    #[serde(default)]
    pub idle_mode: star_domain::IdleMode,
    pub metrics: Metrics,
}

impl RecordedRun {
    /// Reads `path` (a run's metrics.json); the error names the file.
    pub fn read(path: &Path) -> crate::error::Result<Self> {
        use crate::error::ReportError;
        let text = std::fs::read_to_string(path).map_err(ReportError::read(path))?;
        serde_json::from_str(&text).map_err(|source| ReportError::NotMetrics {
            path: path.to_owned(),
            source,
        })
    }
}

/// The metrics of a finished run that `--resume` reuses for `sim`, after checking that the
/// run was made with its seed, window, fleet size, fleet start and idle mode: an --out that
/// holds runs of other settings is refused, not silently mixed into the tables.
pub fn finished_run(path: &Path, sim: &SimulationSpec) -> anyhow::Result<Metrics> {
    let run = RecordedRun::read(path)?;
    let recorded = (
        run.seed,
        run.begin_s,
        run.end_s,
        run.metrics.fleet_size,
        run.fleet_start,
        run.idle_mode,
    );
    let wanted = (
        sim.seed,
        sim.begin_s,
        sim.end_s,
        sim.fleet,
        sim.fleet_start,
        sim.idle,
    );
    anyhow::ensure!(
        recorded == wanted,
        "--resume: {} is a run of seed {}, window {}–{} s, fleet {}, --fleet-start {}, --idle {}, \
         not of seed {}, window {}–{} s, fleet {}, --fleet-start {}, --idle {} (use another --out)",
        path.display(),
        run.seed,
        run.begin_s,
        run.end_s,
        run.metrics.fleet_size,
        run.fleet_start.name(),
        run.idle_mode.name(),
        sim.seed,
        sim.begin_s,
        sim.end_s,
        sim.fleet,
        sim.fleet_start.name(),
        sim.idle.name()
    );
    Ok(run.metrics)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tables::tests::run_at;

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
        sim.fleet_start = star_closed_loop::FleetStart::Dropoffs;
        write(Some("dropoffs"));
        assert_eq!(finished_run(&file, &sim).unwrap(), metrics);
        let refused = |sim: &SimulationSpec| format!("{:#}", finished_run(&file, sim).unwrap_err());
        let other_start = SimulationSpec {
            fleet_start: star_closed_loop::FleetStart::Pickups,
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
    fn a_sweep_runs_every_fleet_entry_and_seed_with_its_own_checkpoint_and_guard() {
        let mut base =
            SimulationSpec::new(star_sumo_bridge::ScenarioSource::Grid { size: None }, "ev");
        base.policy = star_domain::PolicyChoice::parse("ha").unwrap();
        let entries = [
            "none".to_owned(),
            "star@eco+guard=demand".to_owned(),
            "sumo-greedy".to_owned(),
        ];
        let plan = SweepPlan {
            base: &base,
            fleets: &[5, 10],
            entries: &entries,
            seeds: 1000..1002,
            checkpoints: Some(Path::new("ck")),
            policy_checkpoint: None,
        };
        let runs = plan.runs().unwrap();
        assert_eq!(runs.len(), 2 * 3 * 2);
        // Fleet, then entry, then seed: the order `--cell` indexes.
        let order: Vec<String> = runs.iter().map(Run::to_string).collect();
        assert_eq!(order[0], "fleet 5, policy none, seed 1000");
        assert_eq!(order[3], "fleet 5, policy star@eco+guard=demand, seed 1001");
        assert_eq!(order[6], "fleet 10, policy none, seed 1000");
        let star = &runs[2];
        assert_eq!(star.spec.policy, "star");
        assert_eq!(
            star.spec.move_guard,
            Some(star_domain::MoveGuardChoice::Rule(
                star_domain::MoveGuardRule::Demand
            ))
        );
        assert_eq!(star.checkpoint.as_deref(), Some(Path::new("ck/star@eco")));
        assert!(star.spec.explain);
        assert_eq!(
            star.spec.out,
            Path::new("ev/fleet-5/star@eco+guard=demand/seed-1000")
        );
        let bare = &runs[4];
        assert_eq!(
            (
                bare.spec.policy.name(),
                bare.spec.bare_dispatch.as_deref()
            ),
            ("none", Some("greedy"))
        );
        assert_eq!(
            (bare.checkpoint.as_ref(), runs[0].checkpoint.as_ref()),
            (None, None)
        );
    }
}
