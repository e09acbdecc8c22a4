//! `star forecast` (serve the Forecast service) and `star trainer forecast` (train the STGCN
//! on logged region volumes and compare it with the baselines). Built with `--features torch`:
//! they link libtorch, which the simulation itself does not need.
use crate::dispatcher::NetworkRegionArgs;
use anyhow::Context as _;
use star_forecast::train::TrainSettings;
use star_forecast::{
    ForecastService, Forecaster, Matrix, chebyshev_basis, region_weights, scaled_laplacian,
};
use star_runtime::{GrpcServer, ServerSettings, shutdown_signal};
use star_storage::Store;
use star_trainer::forecast::{HeldOutDays, TrainedStgcn};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;

pub const DEFAULT_LISTEN: &str = "127.0.0.1:50052";
/// Chebyshev basis size the service prepares (a checkpoint may use fewer).
const MAX_KS: usize = 3;

fn region_basis(args: &NetworkRegionArgs) -> anyhow::Result<Vec<Matrix>> {
    let (net, regions) = args.load()?;
    let weights = region_weights(&net, &regions)?;
    Ok(chebyshev_basis(&scaled_laplacian(&weights)?, MAX_KS)?)
}

#[derive(Debug, clap::Args)]
pub struct ForecastArgs {
    #[arg(long, env = "STAR_FORECAST_LISTEN", default_value = DEFAULT_LISTEN)]
    pub listen: SocketAddr,
    /// Checkpoint stem (NAME for NAME.safetensors + NAME.json); without it, the fallback.
    #[arg(long)]
    pub checkpoint: Option<PathBuf>,
    /// Start even when --checkpoint does not exist yet (serving the fallback), and load it
    /// when it appears: a trainer that publishes it later (Kubernetes, compose).
    #[arg(long, requires = "checkpoint")]
    pub checkpoint_optional: bool,
    /// Steps of history (N_h).
    #[arg(long, default_value_t = 12)]
    pub history: usize,
    /// Follow every run's region volumes on this Redis (the bridge's `--redis-url`), besides
    /// `ObserveVolumes` calls.
    #[arg(long, env = "STAR_REDIS_URL")]
    pub redis_url: Option<String>,
    /// How often the checkpoint's JSON file is checked for a new version, milliseconds
    /// (SIGHUP reloads at once).
    #[arg(long, default_value_t = 1_000)]
    pub reload_poll_ms: u64,
    /// libtorch intra-op threads; one suits this small model best (requests are batched).
    #[arg(long, default_value_t = 1)]
    pub torch_threads: i32,
    #[command(flatten)]
    pub graph: NetworkRegionArgs,
    #[command(flatten)]
    pub server: ServerSettings,
}

pub async fn serve(args: ForecastArgs) -> anyhow::Result<()> {
    anyhow::ensure!(args.torch_threads > 0, "--torch-threads: need at least one");
    tch::set_num_threads(args.torch_threads);
    let forecaster = Arc::new(Forecaster::new(region_basis(&args.graph)?, args.history));
    let mut background = tokio::task::JoinSet::new();
    if let Some(stem) = &args.checkpoint {
        if args.checkpoint_optional && !star_runtime::stem_file(stem, "json").exists() {
            tracing::warn!(checkpoint = %stem.display(), "no checkpoint yet: serving the fallback until one is written");
        } else {
            let version = forecaster.load_checkpoint(stem)?;
            tracing::info!(%version, "checkpoint loaded");
        }
        let reload = star_runtime::reload_on_hangup()?;
        let interval = std::time::Duration::from_millis(args.reload_poll_ms.max(10));
        background.spawn(star_forecast::feed::watch_checkpoint(
            Arc::clone(&forecaster),
            stem.clone(),
            interval,
            reload,
        ));
    }
    if let Some(url) = &args.redis_url {
        let bus: Arc<dyn star_events::EventBus> =
            Arc::new(star_events::RedisBus::connect(url, star_events::DEFAULT_MAX_LEN).await?);
        background.spawn(star_forecast::feed::follow_volumes(
            Arc::clone(&forecaster),
            bus,
            star_events::StreamPosition::start(),
        ));
        tracing::info!("following region volumes on the event bus");
    }
    let limits = args.server.limits.clone();
    // Before saying it listens: a stop signal from then on drains the server.
    let shutdown = shutdown_signal();
    let server = GrpcServer::bind(args.listen, args.server).await?;
    println!("forecast listening on {}", server.local_addr());
    let routes = tonic::service::Routes::new(
        ForecastService::new(forecaster)
            .with_limits(limits)
            .into_server(),
    );
    server
        .serve(routes, &[star_forecast::SERVICE_NAME], shutdown)
        .await
}

#[derive(Debug, clap::Args)]
pub struct TrainForecastArgs {
    /// Where `star sim` logged region volumes (each run is a day).
    #[arg(long, env = "STAR_DATABASE_URL")]
    pub database_url: String,
    /// The scenario name the runs were logged under (e.g. grid-8x24).
    #[arg(long)]
    pub scenario: String,
    /// Checkpoint stem to write.
    #[arg(long, default_value = "out/forecast/stgcn")]
    pub out: PathBuf,
    #[arg(long, default_value_t = 1)]
    pub validation_days: usize,
    #[arg(long, default_value_t = 1)]
    pub test_days: usize,
    #[arg(long, default_value_t = 100)]
    pub epochs: usize,
    #[arg(long, default_value_t = 0)]
    pub seed: i64,
    /// Also score this STGCN checkpoint on the same held-out days, as a row NAME of the table
    /// (`NAME=STEM`, or `STEM` to name it by its file): e.g. the encoder `star train --encoder
    /// joint` tuned, against the checkpoint it started from. Repeatable.
    #[arg(long = "compare", value_name = "NAME=STEM", value_parser = parse_compared)]
    pub compare: Vec<(String, PathBuf)>,
    /// Train nothing: score only the --compare checkpoints and the baselines (--out names the
    /// table's files).
    #[arg(long, requires = "compare")]
    pub score_only: bool,
    #[command(flatten)]
    pub graph: NetworkRegionArgs,
}

/// `NAME=STEM` or `STEM` (named by its file name).
fn parse_compared(value: &str) -> Result<(String, PathBuf), String> {
    let (name, stem) = match value.split_once('=') {
        Some((name, stem)) => (name.trim().to_owned(), PathBuf::from(stem)),
        None => {
            let stem = PathBuf::from(value);
            let name = stem
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            (name, stem)
        }
    };
    if name.is_empty() || stem.as_os_str().is_empty() {
        return Err(format!("need NAME=STEM or STEM, got '{value}'"));
    }
    Ok((name, stem))
}

#[derive(Debug, clap::Subcommand)]
pub enum TrainerCommand {
    /// Train the STGCN forecaster on logged region volumes.
    Forecast(TrainForecastArgs),
    /// Train a learned rebalancing policy on logged transitions (`--follow`: keep learning
    /// from new runs and publishing checkpoints).
    Policy(crate::trainer_policy::TrainPolicyArgs),
}

pub async fn train_forecast(args: TrainForecastArgs) -> anyhow::Result<()> {
    let store = Store::connect(&args.database_url).await?;
    let basis = region_basis(&args.graph)?;
    let days = HeldOutDays::load(
        &store,
        &args.scenario,
        args.validation_days,
        args.test_days,
        &basis,
    )
    .await?;
    println!("{}", days.summary());
    if let Some(parent) = args.out.parent() {
        std::fs::create_dir_all(parent)?;
    }
    let trained = (!args.score_only)
        .then(|| train_stgcn(&args, &days, &basis))
        .transpose()?;
    let scores = days.score(trained.as_ref(), &args.compare, &basis)?;
    let table = days.table(&scores);
    println!("{table}");
    let table_file = args.out.with_extension("errors.md");
    std::fs::write(&table_file, &table)
        .with_context(|| format!("cannot write {}", table_file.display()))?;
    let json = days.scores_json(&scores, trained.as_ref(), &args.compare);
    std::fs::write(
        args.out.with_extension("errors.json"),
        serde_json::to_string_pretty(&json)? + "\n",
    )?;
    match &trained {
        Some(_) => println!(
            "table: {}  learning curve: {}",
            table_file.display(),
            args.out.with_extension("curve.svg").display()
        ),
        None => println!("table: {}", table_file.display()),
    }
    Ok(())
}

/// Trains the STGCN with a progress bar, writes its checkpoint (--out) and learning curve.
fn train_stgcn(
    args: &TrainForecastArgs,
    days: &HeldOutDays,
    basis: &[Matrix],
) -> anyhow::Result<TrainedStgcn> {
    let settings = TrainSettings {
        max_epochs: args.epochs,
        seed: args.seed,
        ..TrainSettings::default()
    };
    let bar = indicatif::ProgressBar::new(args.epochs as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] epoch {pos}/{len}  {msg}",
        )
        .expect("valid template"),
    );
    let trained = days.train_stgcn(basis, &settings, &args.out, |e| {
        bar.set_position(e.epoch as u64);
        bar.set_message(format!(
            "train MAE {:.3}  validation MAE {:.3}  test MAE {:.3}",
            e.train_mae, e.validation_mae, e.test_mae
        ));
        let line = format!(
            "epoch {:>3}: train MAE {:.4}, validation MAE {:.4}, test MAE {:.4}",
            e.epoch, e.train_mae, e.validation_mae, e.test_mae
        );
        if bar.is_hidden() {
            println!("{line}")
        } else {
            bar.println(line)
        }
    })?;
    bar.finish_and_clear();
    println!(
        "best epoch {} → {} ({}.safetensors)",
        trained.best_epoch,
        trained.version,
        args.out.display()
    );
    star_eval::plot::write_lines_svg(
        &args.out.with_extension("curve.svg"),
        &format!("STGCN on {}: MAE per epoch", args.scenario),
        "epoch",
        "MAE (vehicles per region)",
        &["train", "validation", "test"],
        &trained.curve,
    )?;
    Ok(trained)
}

#[cfg(test)]
mod tests {
    use super::parse_compared;
    use std::path::PathBuf;

    #[test]
    fn a_compared_checkpoint_is_named_or_named_by_its_file() {
        assert_eq!(
            parse_compared("before=out/models/stgcn"),
            Ok(("before".to_owned(), PathBuf::from("out/models/stgcn")))
        );
        assert_eq!(
            parse_compared("out/train/star-encoder"),
            Ok((
                "star-encoder".to_owned(),
                PathBuf::from("out/train/star-encoder")
            ))
        );
        for bad in ["", "=out/stgcn", "name="] {
            assert!(parse_compared(bad).is_err(), "'{bad}' is refused");
        }
    }
}
