//! `star forecast` (serve the Forecast service) and `star trainer forecast` (train the STGCN
//! on logged region volumes and compare it with the baselines). Built with `--features torch`:
//! they link libtorch, which the simulation itself does not need.
use crate::dispatcher::NetworkRegionArgs;
use anyhow::Context as _;
use star_forecast::baselines::{HistoricalAverage, LinearAutoregressive};
use star_forecast::dataset::{Day, Window, errors, split_by_day};
use star_forecast::train::{TrainSettings, train};
use star_forecast::{
    ForecastService, Forecaster, Matrix, StgcnConfig, chebyshev_basis, region_weights,
    save_checkpoint, scaled_laplacian,
};
use star_runtime::{GrpcServer, ServerSettings, shutdown_signal};
use star_storage::Store;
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

/// The first forecast step of `model` for every window, one row of K volumes per window.
fn first_step_forecasts(
    model: &star_forecast::Stgcn,
    windows: &[Window],
) -> anyhow::Result<Vec<Vec<f64>>> {
    let (x, _) = star_forecast::train::tensors(windows);
    let predicted = tch::no_grad(|| model.forward(&x)); // [windows, horizon, K]
    let per_window = predicted.size()[1..].iter().product::<i64>() as usize;
    let regions = windows[0].target[0].len();
    let predicted: Vec<f32> = Vec::<f32>::try_from(predicted.reshape([-1]))?;
    Ok(predicted
        .chunks(per_window)
        .map(|c| c[..regions].iter().map(|v| f64::from(*v)).collect())
        .collect())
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
    let runs = store.runs_of_scenario(&args.scenario).await?;
    let mut days = Vec::with_capacity(runs.len());
    for run in &runs {
        days.push(Day::from_logged(store.region_volumes(run).await?));
    }
    let (train_days, validation_days, test_days) =
        split_by_day(&days, args.validation_days, args.test_days).with_context(|| {
            format!(
                "{} runs of '{}': need {} or more",
                days.len(),
                args.scenario,
                args.validation_days + args.test_days + 1
            )
        })?;
    let basis = region_basis(&args.graph)?;
    // K as the region graph has it (--scenario-from overrides --regions).
    let regions = basis.first().map_or(0, |m| m.n);
    let config = StgcnConfig::new(regions as i64);
    let (h, p) = (config.history as usize, config.horizon as usize);
    let windows = |set: &[Day]| {
        set.iter()
            .flat_map(|d| d.windows(h, p))
            .collect::<Vec<Window>>()
    };
    let (train_w, validation_w, test_w) = (
        windows(train_days),
        windows(validation_days),
        windows(test_days),
    );
    println!(
        "{} days: {} / {} / {} windows (train / validation / test)",
        days.len(),
        train_w.len(),
        validation_w.len(),
        test_w.len()
    );
    anyhow::ensure!(
        !test_w.is_empty(),
        "the {} test day(s) of '{}' have no window of {h} + {p} steps: log longer runs",
        test_days.len(),
        args.scenario
    );
    anyhow::ensure!(
        test_w[0].target[0].len() == regions,
        "the runs of '{}' logged {} region volumes per step, the region graph has {regions} \
         regions: give the runs' --regions or --scenario-from",
        args.scenario,
        test_w[0].target[0].len()
    );
    if let Some(parent) = args.out.parent() {
        std::fs::create_dir_all(parent)?;
    }
    let trained = (!args.score_only)
        .then(|| train_stgcn(&args, config, &basis, &train_w, &validation_w, &test_w))
        .transpose()?;
    let mut models: Vec<(String, Vec<Vec<f64>>)> = Vec::new();
    if let Some(trained) = &trained {
        models.push((
            "STGCN".to_owned(),
            first_step_forecasts(&trained.model, &test_w)?,
        ));
    }
    for (name, stem) in &args.compare {
        let (_vs, model, meta) = star_forecast::load_model(stem, &basis)
            .with_context(|| format!("--compare {name}={}", stem.display()))?;
        anyhow::ensure!(
            meta.config.history as usize == h,
            "--compare {name}: {} has N_h = {}, the table's windows {h}",
            meta.version,
            meta.config.history
        );
        models.push((name.clone(), first_step_forecasts(&model, &test_w)?));
    }

    // Held-out days: the models against the three baselines.
    let history_days: Vec<Vec<Vec<f64>>> = train_days.iter().map(|d| d.volumes.clone()).collect();
    let average = HistoricalAverage::fit(&history_days);
    let autoregressive = LinearAutoregressive::fit(&history_days, 3)
        .context("too little data for the AR baseline")?;
    let mut rows = models;
    rows.extend([
        (
            "last value".to_owned(),
            test_w.iter().map(|w| w.input[h - 1].clone()).collect(),
        ),
        (
            "historical average".to_owned(),
            test_w
                .iter()
                .map(|w| {
                    average
                        .predict(w.target_step_of_day)
                        .map_or_else(|| w.input[h - 1].clone(), <[f64]>::to_vec)
                })
                .collect(),
        ),
        (
            "linear AR(3)".to_owned(),
            test_w
                .iter()
                .map(|w| autoregressive.predict(&w.input).expect("N_h >= 3"))
                .collect(),
        ),
    ]);
    let truths: Vec<Vec<f64>> = test_w.iter().map(|w| w.target[0].clone()).collect();
    let mut measured = Vec::new();
    for (name, forecasts) in rows {
        let e = errors(
            forecasts
                .iter()
                .zip(&truths)
                .map(|(f, t)| (f.as_slice(), t.as_slice())),
        )
        .context("no test windows")?;
        measured.push((name, e));
    }
    let table = errors_table(
        &args.scenario,
        &measured,
        [train_days, validation_days, test_days].map(<[Day]>::len),
        test_w.len(),
    );
    println!("{table}");
    let table_file = args.out.with_extension("errors.md");
    std::fs::write(&table_file, &table)
        .with_context(|| format!("cannot write {}", table_file.display()))?;
    let json_rows: Vec<serde_json::Value> = measured
        .iter()
        .map(|(name, e)| serde_json::json!({ "forecaster": name, "mae": e.mae, "rmse": e.rmse, "mape_percent": e.mape }))
        .collect();
    let json = serde_json::json!({
        "scenario": args.scenario,
        "version": trained.as_ref().map(|t| &t.version),
        "best_epoch": trained.as_ref().map(|t| t.best_epoch),
        "compared": args.compare.iter().map(|(name, stem)| serde_json::json!({"name": name, "checkpoint": stem})).collect::<Vec<_>>(),
        "days": { "train": train_days.len(), "validation": validation_days.len(), "test": test_days.len() },
        "test_windows": test_w.len(), "errors": json_rows,
    });
    std::fs::write(
        args.out.with_extension("errors.json"),
        serde_json::to_string_pretty(&json)? + "\n",
    )?;
    match &trained {
        Some(trained) => println!(
            "table: {}  learning curve: {}",
            table_file.display(),
            trained.curve_file.display()
        ),
        None => println!("table: {}", table_file.display()),
    }
    Ok(())
}

/// The held-out table: one row per forecaster, with the first one's MAE gain over each.
fn errors_table(
    scenario: &str,
    measured: &[(String, star_forecast::dataset::Errors)],
    [train, validation, test]: [usize; 3],
    test_windows: usize,
) -> String {
    let reference = &measured[0];
    let mut table = format!(
        "Test days of '{}' ({} days: {train} train / {validation} validation / {test} test; \
         {test_windows} test windows)\n\n| forecaster | MAE | RMSE | MAPE % | {}'s MAE gain |\n|---|---|---|---|---|\n",
        scenario,
        train + validation + test,
        reference.0
    );
    for (i, (name, e)) in measured.iter().enumerate() {
        let gain = if i == 0 {
            "—".to_owned()
        } else {
            format!("{:+.1} %", 100.0 * (1.0 - reference.1.mae / e.mae))
        };
        table.push_str(&format!(
            "| {name} | {:.3} | {:.3} | {:.1} | {gain} |\n",
            e.mae, e.rmse, e.mape
        ));
    }
    table
}

struct TrainedStgcn {
    // Keeps the weights alive: the model's tensors live in this store.
    _vs: tch::nn::VarStore,
    model: star_forecast::Stgcn,
    version: String,
    best_epoch: usize,
    curve_file: PathBuf,
}

/// Trains the STGCN, writes its checkpoint (--out) and learning curve.
fn train_stgcn(
    args: &TrainForecastArgs,
    config: StgcnConfig,
    basis: &[Matrix],
    train_w: &[Window],
    validation_w: &[Window],
    test_w: &[Window],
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
    let trained = train(
        config,
        basis,
        train_w,
        validation_w,
        test_w,
        &settings,
        |e| {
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
        },
    )
    .map_err(anyhow::Error::msg)?;
    bar.finish_and_clear();
    let version = format!("stgcn-{}-e{}", args.scenario, trained.best_epoch);
    save_checkpoint(&trained.vs, &trained.model, &args.out, &version)?;
    println!(
        "best epoch {} → {} ({}.safetensors)",
        trained.best_epoch,
        version,
        args.out.display()
    );
    let curve: Vec<(usize, [f64; 3])> = trained
        .epochs
        .iter()
        .map(|e| (e.epoch, [e.train_mae, e.validation_mae, e.test_mae]))
        .collect();
    let curve_file = args.out.with_extension("curve.svg");
    star_eval::plot::write_lines_svg(
        &curve_file,
        &format!("STGCN on {}: MAE per epoch", args.scenario),
        "epoch",
        "MAE (vehicles per region)",
        &["train", "validation", "test"],
        &curve,
    )?;
    Ok(TrainedStgcn {
        _vs: trained.vs,
        model: trained.model,
        version,
        best_epoch: trained.best_epoch,
        curve_file,
    })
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
