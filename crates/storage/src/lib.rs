//! Runs, logged transitions and per-step region volumes, in Postgres (production, what the
//! trainer reads) or an SQLite file (the embedded default of `star sim`). The schema is the
//! same in both (`migrations/postgres`, `migrations/sqlite`), applied at connect.
//!
//! Rows are keyed by (run, step) and written once: a second write of the same key is
//! `AlreadyExists`, so re-running never overwrites another run's rows.
use sqlx::postgres::{PgConnectOptions, PgPoolOptions};
use sqlx::sqlite::{SqliteConnectOptions, SqlitePoolOptions};
use sqlx::types::Json;
use sqlx::{PgPool, Row as _, SqlitePool};
use star_domain::{RegionVolumes, RunId, Transition};
use std::str::FromStr as _;
use std::time::Duration;

#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("{what} already exists")]
    AlreadyExists { what: String },
    #[error("unknown run '{0}'")]
    UnknownRun(String),
    #[error("database unavailable: {0}")]
    Unavailable(String),
    #[error("bad database URL '{url}': {message} (expected postgres://… or sqlite://FILE)")]
    BadUrl { url: String, message: String },
    #[error("stored row is unreadable: {0}")]
    Corrupt(String),
    #[error("database error: {0}")]
    Database(sqlx::Error),
}

impl StoreError {
    /// Maps a write error: `what` names the row for a duplicate key, `run` the run a row
    /// refers to for a missing parent.
    fn from_sqlx(e: sqlx::Error, run: &RunId, what: impl FnOnce() -> String) -> Self {
        match &e {
            sqlx::Error::Database(db) if db.is_unique_violation() => {
                Self::AlreadyExists { what: what() }
            }
            sqlx::Error::Database(db) if db.is_foreign_key_violation() => {
                Self::UnknownRun(run.to_string())
            }
            _ if is_outage(&e) => Self::Unavailable(e.to_string()),
            _ => Self::Database(e),
        }
    }
}

/// Whether `e` says the database is away (stopped, restarting, unreachable) rather than that
/// the statement is wrong: the former is worth retrying once it returns.
fn is_outage(e: &sqlx::Error) -> bool {
    match e {
        sqlx::Error::PoolTimedOut
        | sqlx::Error::Io(_)
        | sqlx::Error::PoolClosed
        | sqlx::Error::WorkerCrashed => true,
        // SQLSTATE class 08 (connection exception) and 57P01–57P03 (admin shutdown, crash
        // shutdown, cannot connect now): what a stopping or starting Postgres answers.
        sqlx::Error::Database(db) => db
            .code()
            .is_some_and(|code| code.starts_with("08") || code.starts_with("57P0")),
        _ => false,
    }
}

/// What a run is, recorded when it starts.
#[derive(Debug, Clone, PartialEq)]
pub struct RunInfo {
    pub run: RunId,
    pub scenario: String,
    pub policy: String,
    pub seed: u64,
    /// The run's parameters as JSON (e.g. serialised `StarParameters`).
    pub parameters: serde_json::Value,
}

/// One run of an evaluation sweep: a fleet size, a policy (as `star eval --policies`
/// names it) and a seed.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct EvalCell {
    pub fleet: u64,
    pub policy: String,
    pub seed: u64,
}

fn cell_key(n: u64) -> Result<i64, StoreError> {
    i64::try_from(n).map_err(|_| StoreError::Corrupt("fleet or seed above i64::MAX".into()))
}

#[derive(Debug, Clone)]
pub enum Store {
    Postgres(PgPool),
    Sqlite(SqlitePool),
}

const CONNECT_TIMEOUT: Duration = Duration::from_secs(10);

/// Evaluates `$body` with `$pool` bound to this store's pool, whichever backend it is: each
/// statement is written once, in the dialect both accept (`$N` placeholders; JSON bound and
/// read as [`Json`], which is `jsonb` in Postgres and TEXT in SQLite).
macro_rules! on_pool {
    ($store:expr, |$pool:ident| $body:expr) => {
        match $store {
            Store::Postgres($pool) => $body,
            Store::Sqlite($pool) => $body,
        }
    };
}

/// The rows `$sql` selects for `$run` (its one parameter), each made a value by `$make`.
macro_rules! rows_of_run {
    ($store:expr, $sql:expr, $run:expr, |$row:ident| $make:expr) => {
        on_pool!($store, |pool| {
            sqlx::query($sql)
                .bind($run.as_str())
                .fetch_all(pool)
                .await
                .map_err(read_error($run))?
                .iter()
                .map(|$row| $make)
                .collect::<Result<Vec<_>, StoreError>>()?
        })
    };
}

fn step_key(step: u64) -> Result<i64, StoreError> {
    i64::try_from(step).map_err(|_| StoreError::Corrupt("step above i64::MAX".into()))
}

fn read_error(run: &RunId) -> impl Fn(sqlx::Error) -> StoreError + '_ {
    move |e| StoreError::from_sqlx(e, run, || "read".into())
}

/// A JSON column's value, or `Corrupt` when it does not decode as `T`.
fn json_column<T: serde::de::DeserializeOwned, R: sqlx::Row>(
    row: &R,
    index: usize,
) -> Result<T, StoreError>
where
    usize: sqlx::ColumnIndex<R>,
    for<'r> Json<T>: sqlx::Decode<'r, R::Database> + sqlx::Type<R::Database>,
{
    row.try_get::<Json<T>, _>(index)
        .map(|j| j.0)
        .map_err(|e| StoreError::Corrupt(e.to_string()))
}

impl Store {
    /// Connects and applies the migrations. `postgres://…` or `sqlite://FILE` (created if absent).
    pub async fn connect(url: &str) -> Result<Self, StoreError> {
        // The URL may carry a password: errors quote it redacted.
        let bad = |message: String| StoreError::BadUrl {
            url: star_domain::redact_url(url),
            message,
        };
        let store = if url.starts_with("postgres://") || url.starts_with("postgresql://") {
            let options = PgConnectOptions::from_str(url).map_err(|e| bad(e.to_string()))?;
            Self::postgres(options).await?
        } else if url.starts_with("sqlite:") {
            let options = SqliteConnectOptions::from_str(url)
                .map_err(|e| bad(e.to_string()))?
                .create_if_missing(true)
                .foreign_keys(true);
            let pool = SqlitePoolOptions::new()
                .acquire_timeout(CONNECT_TIMEOUT)
                .connect_with(options)
                .await
                .map_err(|e| StoreError::Unavailable(e.to_string()))?;
            Self::Sqlite(pool)
        } else {
            return Err(bad("unknown scheme".into()));
        };
        store.migrate().await?;
        Ok(store)
    }

    /// Postgres with explicit options (tests use them to pick a schema).
    pub async fn postgres(options: PgConnectOptions) -> Result<Self, StoreError> {
        let pool = PgPoolOptions::new()
            .acquire_timeout(CONNECT_TIMEOUT)
            .max_connections(8)
            .connect_with(options)
            .await
            .map_err(|e| StoreError::Unavailable(e.to_string()))?;
        let store = Self::Postgres(pool);
        store.migrate().await?;
        Ok(store)
    }

    async fn migrate(&self) -> Result<(), StoreError> {
        let result = match self {
            Self::Postgres(pool) => sqlx::migrate!("migrations/postgres").run(pool).await,
            Self::Sqlite(pool) => sqlx::migrate!("migrations/sqlite").run(pool).await,
        };
        result.map_err(|e| StoreError::Database(e.into()))
    }

    pub async fn create_run(&self, info: &RunInfo) -> Result<(), StoreError> {
        let seed = i64::try_from(info.seed)
            .map_err(|_| StoreError::Corrupt("seed above i64::MAX".into()))?;
        let result = on_pool!(self, |pool| {
            sqlx::query(
                "INSERT INTO runs (run_id, scenario, policy, seed, parameters) VALUES ($1, $2, $3, $4, $5)",
            )
            .bind(info.run.as_str())
            .bind(&info.scenario)
            .bind(&info.policy)
            .bind(seed)
            .bind(Json(&info.parameters))
            .execute(pool)
            .await
            .map(drop)
        });
        result.map_err(|e| StoreError::from_sqlx(e, &info.run, || format!("run '{}'", info.run)))
    }

    /// What `run` was recorded as when it started.
    pub async fn run_info(&self, run: &RunId) -> Result<RunInfo, StoreError> {
        const SQL: &str = "SELECT scenario, policy, seed, parameters FROM runs WHERE run_id = $1";
        let info = on_pool!(self, |pool| {
            let row = sqlx::query(SQL)
                .bind(run.as_str())
                .fetch_optional(pool)
                .await
                .map_err(read_error(run))?
                .ok_or_else(|| StoreError::UnknownRun(run.to_string()))?;
            let seed: i64 = row.get(2);
            RunInfo {
                run: run.clone(),
                scenario: row.get(0),
                policy: row.get(1),
                seed: u64::try_from(seed)
                    .map_err(|_| StoreError::Corrupt(format!("run '{run}': negative seed")))?,
                parameters: json_column(&row, 3)?,
            }
        });
        Ok(info)
    }

    pub async fn log_transition(&self, t: &Transition) -> Result<(), StoreError> {
        let step = step_key(t.step)?;
        let result = on_pool!(self, |pool| {
            sqlx::query(
                "INSERT INTO transitions (run_id, step, state, actions, reward, reward_idle, reward_service_rate, next_state, vehicle_rewards) \
                 VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9)",
            )
            .bind(t.run.as_str())
            .bind(step)
            .bind(Json(&t.state))
            .bind(Json(&t.actions))
            .bind(t.reward.total)
            .bind(t.reward.idle)
            .bind(t.reward.service_rate)
            .bind(Json(&t.next_state))
            .bind(Json(&t.vehicle_rewards))
            .execute(pool)
            .await
            .map(drop)
        });
        result.map_err(|e| {
            StoreError::from_sqlx(e, &t.run, || {
                format!("transition of run '{}' step {}", t.run, t.step)
            })
        })
    }

    pub async fn log_region_volumes(
        &self,
        run: &RunId,
        v: &RegionVolumes,
    ) -> Result<(), StoreError> {
        let step = step_key(v.step)?;
        let result = on_pool!(self, |pool| {
            sqlx::query(
                "INSERT INTO region_volumes (run_id, step, time_s, volumes) VALUES ($1, $2, $3, $4)",
            )
            .bind(run.as_str())
            .bind(step)
            .bind(v.time_s)
            .bind(Json(&v.volumes))
            .execute(pool)
            .await
            .map(drop)
        });
        result.map_err(|e| {
            StoreError::from_sqlx(e, run, || {
                format!("region volumes of run '{run}' step {}", v.step)
            })
        })
    }

    /// The events a run published in decision step `step`, in order.
    pub async fn log_step_events(
        &self,
        run: &RunId,
        step: u64,
        events: &[star_domain::Event],
    ) -> Result<(), StoreError> {
        let key = step_key(step)?;
        let result = on_pool!(self, |pool| {
            sqlx::query("INSERT INTO step_events (run_id, step, events) VALUES ($1, $2, $3)")
                .bind(run.as_str())
                .bind(key)
                .bind(Json(events))
                .execute(pool)
                .await
                .map(drop)
        });
        result.map_err(|e| {
            StoreError::from_sqlx(e, run, || format!("events of run '{run}' step {step}"))
        })
    }

    /// Every event a run logged, in step and publishing order (the dashboard's replay).
    pub async fn run_events(&self, run: &RunId) -> Result<Vec<star_domain::Event>, StoreError> {
        const SQL: &str = "SELECT events FROM step_events WHERE run_id = $1 ORDER BY step";
        let steps: Vec<Vec<star_domain::Event>> =
            rows_of_run!(self, SQL, run, |row| json_column(row, 0));
        Ok(steps.into_iter().flatten().collect())
    }

    /// A run's transitions in step order (the trainer samples its replay from these).
    pub async fn transitions(&self, run: &RunId) -> Result<Vec<Transition>, StoreError> {
        const SQL: &str = "SELECT step, state, actions, reward, reward_idle, reward_service_rate, next_state, vehicle_rewards \
                           FROM transitions WHERE run_id = $1 ORDER BY step";
        let transitions = rows_of_run!(self, SQL, run, |row| {
            Ok(Transition {
                run: run.clone(),
                step: row.get::<i64, _>(0) as u64,
                state: json_column(row, 1)?,
                actions: json_column(row, 2)?,
                reward: star_domain::Reward {
                    total: row.get(3),
                    idle: row.get(4),
                    service_rate: row.get(5),
                },
                next_state: json_column(row, 6)?,
                vehicle_rewards: json_column(row, 7)?,
            })
        });
        Ok(transitions)
    }

    /// A run's observed region volumes in step order.
    pub async fn region_volumes(&self, run: &RunId) -> Result<Vec<RegionVolumes>, StoreError> {
        const SQL: &str =
            "SELECT step, time_s, volumes FROM region_volumes WHERE run_id = $1 ORDER BY step";
        let volumes = rows_of_run!(self, SQL, run, |row| {
            Ok(RegionVolumes {
                step: row.get::<i64, _>(0) as u64,
                time_s: row.get(1),
                volumes: json_column(row, 2)?,
            })
        });
        Ok(volumes)
    }

    /// Records that `run` finished with everything it logged delivered.
    pub async fn mark_completed(&self, run: &RunId) -> Result<(), StoreError> {
        const SQL: &str = "UPDATE runs SET completed_at = CURRENT_TIMESTAMP WHERE run_id = $1";
        let updated = on_pool!(self, |pool| {
            sqlx::query(SQL)
                .bind(run.as_str())
                .execute(pool)
                .await
                .map_err(read_error(run))?
                .rows_affected()
        });
        if updated == 0 {
            return Err(StoreError::UnknownRun(run.to_string()));
        }
        Ok(())
    }

    /// Whether `run` was marked completed.
    pub async fn completed(&self, run: &RunId) -> Result<bool, StoreError> {
        const SQL: &str = "SELECT completed_at IS NOT NULL FROM runs WHERE run_id = $1";
        let done: Option<bool> = on_pool!(self, |pool| {
            sqlx::query_scalar(SQL)
                .bind(run.as_str())
                .fetch_optional(pool)
                .await
                .map_err(read_error(run))?
        });
        done.ok_or_else(|| StoreError::UnknownRun(run.to_string()))
    }

    /// Records the metrics of one finished run of evaluation `evaluation`; a cell that runs
    /// again (a retried job) replaces its row.
    pub async fn record_eval_result(
        &self,
        evaluation: &str,
        cell: &EvalCell,
        metrics: &serde_json::Value,
    ) -> Result<(), StoreError> {
        const SQL: &str = "INSERT INTO eval_results (evaluation, fleet, policy, seed, metrics) \
             VALUES ($1, $2, $3, $4, $5) \
             ON CONFLICT (evaluation, fleet, policy, seed) \
             DO UPDATE SET metrics = excluded.metrics, recorded_at = CURRENT_TIMESTAMP";
        let (fleet, seed) = (cell_key(cell.fleet)?, cell_key(cell.seed)?);
        let no_run = RunId(String::new());
        on_pool!(self, |pool| {
            sqlx::query(SQL)
                .bind(evaluation)
                .bind(fleet)
                .bind(&cell.policy)
                .bind(seed)
                .bind(Json(metrics))
                .execute(pool)
                .await
                .map(drop)
                .map_err(|e| StoreError::from_sqlx(e, &no_run, || format!("result of {cell:?}")))?
        });
        Ok(())
    }

    /// Every recorded run of evaluation `evaluation`, by fleet, policy and seed.
    pub async fn eval_results(
        &self,
        evaluation: &str,
    ) -> Result<Vec<(EvalCell, serde_json::Value)>, StoreError> {
        const SQL: &str = "SELECT fleet, policy, seed, metrics FROM eval_results \
             WHERE evaluation = $1 ORDER BY fleet, policy, seed";
        let no_run = RunId(String::new());
        let rows = on_pool!(self, |pool| {
            sqlx::query(SQL)
                .bind(evaluation)
                .fetch_all(pool)
                .await
                .map_err(read_error(&no_run))?
                .iter()
                .map(|row| {
                    let cell = EvalCell {
                        fleet: row.get::<i64, _>(0) as u64,
                        policy: row.get(1),
                        seed: row.get::<i64, _>(2) as u64,
                    };
                    Ok((cell, json_column(row, 3)?))
                })
                .collect::<Result<Vec<_>, StoreError>>()?
        });
        Ok(rows)
    }

    /// Ids of the runs of `scenario`, oldest first (what the trainer reads as days).
    pub async fn runs_of_scenario(&self, scenario: &str) -> Result<Vec<RunId>, StoreError> {
        const SQL: &str = "SELECT run_id FROM runs WHERE scenario = $1 ORDER BY created_at, run_id";
        let no_run = RunId(String::new());
        let ids: Vec<String> = on_pool!(self, |pool| {
            sqlx::query_scalar(SQL)
                .bind(scenario)
                .fetch_all(pool)
                .await
                .map_err(read_error(&no_run))?
        });
        Ok(ids.into_iter().map(RunId).collect())
    }
}
