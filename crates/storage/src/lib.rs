//! Runs, logged transitions and per-step region volumes, in Postgres (production, what the
//! trainer reads) or an SQLite file (the embedded default of `star sim`). The schema is the
//! same in both (`migrations/postgres`, `migrations/sqlite`), applied at connect.
//!
//! Rows are keyed by (run, step) and written once: a second write of the same key is
//! `AlreadyExists`, so re-running never overwrites another run's rows.
use sqlx::postgres::{PgConnectOptions, PgPoolOptions};
use sqlx::sqlite::{SqliteConnectOptions, SqlitePoolOptions};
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
            sqlx::Error::PoolTimedOut | sqlx::Error::Io(_) | sqlx::Error::PoolClosed => {
                Self::Unavailable(e.to_string())
            }
            _ => Self::Database(e),
        }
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

#[derive(Debug, Clone)]
pub enum Store {
    Postgres(PgPool),
    Sqlite(SqlitePool),
}

const CONNECT_TIMEOUT: Duration = Duration::from_secs(10);

fn json<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string(value).expect("domain types serialise")
}

fn parse<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, StoreError> {
    serde_json::from_str(text).map_err(|e| StoreError::Corrupt(e.to_string()))
}

impl Store {
    /// Connects and applies the migrations. `postgres://…` or `sqlite://FILE` (created if absent).
    pub async fn connect(url: &str) -> Result<Self, StoreError> {
        let bad = |message: String| StoreError::BadUrl {
            url: url.to_owned(),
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
        let what = || format!("run '{}'", info.run);
        let seed = i64::try_from(info.seed)
            .map_err(|_| StoreError::Corrupt("seed above i64::MAX".into()))?;
        let parameters = info.parameters.to_string();
        macro_rules! insert {
            ($pool:expr, $sql:expr) => {
                sqlx::query($sql)
                    .bind(info.run.as_str())
                    .bind(&info.scenario)
                    .bind(&info.policy)
                    .bind(seed)
                    .bind(parameters)
                    .execute($pool)
                    .await
                    .map(drop)
            };
        }
        let result = match self {
            Self::Postgres(pool) => insert!(
                pool,
                "INSERT INTO runs (run_id, scenario, policy, seed, parameters) VALUES ($1, $2, $3, $4, $5::jsonb)"
            ),
            Self::Sqlite(pool) => {
                insert!(
                    pool,
                    "INSERT INTO runs (run_id, scenario, policy, seed, parameters) VALUES (?, ?, ?, ?, ?)"
                )
            }
        };
        result.map_err(|e| StoreError::from_sqlx(e, &info.run, what))
    }

    pub async fn log_transition(&self, t: &Transition) -> Result<(), StoreError> {
        let step =
            i64::try_from(t.step).map_err(|_| StoreError::Corrupt("step above i64::MAX".into()))?;
        let (state, actions, next) = (json(&t.state), json(&t.actions), json(&t.next_state));
        let vehicle_rewards = json(&t.vehicle_rewards);
        macro_rules! insert {
            ($pool:expr, $sql:expr) => {
                sqlx::query($sql)
                    .bind(t.run.as_str())
                    .bind(step)
                    .bind(state)
                    .bind(actions)
                    .bind(t.reward.total)
                    .bind(t.reward.idle)
                    .bind(t.reward.service_rate)
                    .bind(next)
                    .bind(vehicle_rewards)
                    .execute($pool)
                    .await
                    .map(drop)
            };
        }
        let result = match self {
            Self::Postgres(pool) => insert!(
                pool,
                "INSERT INTO transitions (run_id, step, state, actions, reward, reward_idle, reward_service_rate, next_state, vehicle_rewards) \
                 VALUES ($1, $2, $3::jsonb, $4::jsonb, $5, $6, $7, $8::jsonb, $9::jsonb)"
            ),
            Self::Sqlite(pool) => insert!(
                pool,
                "INSERT INTO transitions (run_id, step, state, actions, reward, reward_idle, reward_service_rate, next_state, vehicle_rewards) \
                 VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"
            ),
        };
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
        let step =
            i64::try_from(v.step).map_err(|_| StoreError::Corrupt("step above i64::MAX".into()))?;
        let volumes = json(&v.volumes);
        macro_rules! insert {
            ($pool:expr, $sql:expr) => {
                sqlx::query($sql)
                    .bind(run.as_str())
                    .bind(step)
                    .bind(v.time_s)
                    .bind(volumes)
                    .execute($pool)
                    .await
                    .map(drop)
            };
        }
        let result = match self {
            Self::Postgres(pool) => {
                insert!(
                    pool,
                    "INSERT INTO region_volumes (run_id, step, time_s, volumes) VALUES ($1, $2, $3, $4::jsonb)"
                )
            }
            Self::Sqlite(pool) => insert!(
                pool,
                "INSERT INTO region_volumes (run_id, step, time_s, volumes) VALUES (?, ?, ?, ?)"
            ),
        };
        result.map_err(|e| {
            StoreError::from_sqlx(e, run, || {
                format!("region volumes of run '{run}' step {}", v.step)
            })
        })
    }

    /// A run's transitions in step order (the trainer samples its replay from these).
    pub async fn transitions(&self, run: &RunId) -> Result<Vec<Transition>, StoreError> {
        let read_error = |e: sqlx::Error| StoreError::from_sqlx(e, run, || "read".into());
        let rows: Vec<(i64, String, String, f64, f64, f64, String, String)> = match self {
            Self::Postgres(pool) => sqlx::query(
                "SELECT step, state::text, actions::text, reward, reward_idle, reward_service_rate, next_state::text, vehicle_rewards::text \
                 FROM transitions WHERE run_id = $1 ORDER BY step",
            )
            .bind(run.as_str())
            .fetch_all(pool)
            .await
            .map_err(read_error)?
            .into_iter()
            .map(|r| (r.get(0), r.get(1), r.get(2), r.get(3), r.get(4), r.get(5), r.get(6), r.get(7)))
            .collect(),
            Self::Sqlite(pool) => sqlx::query(
                "SELECT step, state, actions, reward, reward_idle, reward_service_rate, next_state, vehicle_rewards \
                 FROM transitions WHERE run_id = ? ORDER BY step",
            )
                .bind(run.as_str())
                .fetch_all(pool)
                .await
                .map_err(read_error)?
                .into_iter()
                .map(|r| (r.get(0), r.get(1), r.get(2), r.get(3), r.get(4), r.get(5), r.get(6), r.get(7)))
                .collect(),
        };
        rows.into_iter()
            .map(
                |(step, state, actions, total, idle, service_rate, next, vehicle_rewards)| {
                    Ok(Transition {
                        run: run.clone(),
                        step: step as u64,
                        state: parse(&state)?,
                        actions: parse(&actions)?,
                        reward: star_domain::Reward {
                            total,
                            idle,
                            service_rate,
                        },
                        vehicle_rewards: parse(&vehicle_rewards)?,
                        next_state: parse(&next)?,
                    })
                },
            )
            .collect()
    }

    /// A run's observed region volumes in step order.
    pub async fn region_volumes(&self, run: &RunId) -> Result<Vec<RegionVolumes>, StoreError> {
        let read_error = |e: sqlx::Error| StoreError::from_sqlx(e, run, || "read".into());
        let rows: Vec<(i64, f64, String)> = match self {
            Self::Postgres(pool) => {
                sqlx::query("SELECT step, time_s, volumes::text FROM region_volumes WHERE run_id = $1 ORDER BY step")
                    .bind(run.as_str())
                    .fetch_all(pool)
                    .await
                    .map_err(read_error)?
                    .into_iter()
                    .map(|r| (r.get(0), r.get(1), r.get(2)))
                    .collect()
            }
            Self::Sqlite(pool) => {
                sqlx::query("SELECT step, time_s, volumes FROM region_volumes WHERE run_id = ? ORDER BY step")
                    .bind(run.as_str())
                    .fetch_all(pool)
                    .await
                    .map_err(read_error)?
                    .into_iter()
                    .map(|r| (r.get(0), r.get(1), r.get(2)))
                    .collect()
            }
        };
        rows.into_iter()
            .map(|(step, time_s, volumes)| {
                Ok(RegionVolumes {
                    step: step as u64,
                    time_s,
                    volumes: parse(&volumes)?,
                })
            })
            .collect()
    }

    /// Ids of the runs of `scenario`, oldest first (what the trainer reads as days).
    pub async fn runs_of_scenario(&self, scenario: &str) -> Result<Vec<RunId>, StoreError> {
        let map =
            |e: sqlx::Error| StoreError::from_sqlx(e, &RunId(String::new()), || "read".into());
        macro_rules! ids {
            ($pool:expr, $sql:expr) => {
                sqlx::query($sql)
                    .bind(scenario)
                    .fetch_all($pool)
                    .await
                    .map_err(map)?
                    .into_iter()
                    .map(|r| r.get(0))
                    .collect()
            };
        }
        let ids: Vec<String> = match self {
            Self::Postgres(pool) => ids!(
                pool,
                "SELECT run_id FROM runs WHERE scenario = $1 ORDER BY created_at, run_id"
            ),
            Self::Sqlite(pool) => ids!(
                pool,
                "SELECT run_id FROM runs WHERE scenario = ? ORDER BY created_at, run_id"
            ),
        };
        Ok(ids.into_iter().map(RunId).collect())
    }
}
