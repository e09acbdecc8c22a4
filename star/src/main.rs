//! `star`: one binary, a subcommand per service or tool.
use clap::{Parser, Subcommand};
use star_runtime::{EXIT_BAD_CONFIG, TelemetrySettings, init_telemetry};

use star_cli::{
    collect, dashboard, dispatcher, eval, loadtest, network, policy, report, scenario, sim, traces,
};
#[cfg(feature = "torch")]
use star_cli::{forecast, train, trainer_policy};

#[derive(Debug, Parser)]
#[command(
    name = "star",
    version,
    about = "STAR fleet control for autonomous ride-pooling fleets"
)]
struct Cli {
    #[command(flatten)]
    telemetry: TelemetrySettings,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
#[allow(clippy::large_enum_variant)] // parsed once per process: its size does not matter
enum Command {
    /// Run the simulation on a scenario (default: the built-in Manhattan-like grid).
    Sim(Box<sim::SimCommand>),
    /// Build scenario inputs from users' files (import-osm, demand, import-trips) and list the named scenarios.
    Scenario(scenario::ScenarioArgs),
    /// Load a SUMO network and print what the router, regions and projection see.
    Network(network::NetworkCommand),
    /// Serve the Dispatcher gRPC service.
    Dispatcher(dispatcher::DispatcherArgs),
    /// Serve the RebalancingPolicy gRPC service (heuristic policies none, random, ha).
    Policy(policy::PolicyArgs),
    /// Serve the Forecast gRPC service (STGCN; built with --features torch), or `collect`
    /// simulated days of region volumes for its training.
    Forecast(ForecastCommand),
    /// Train a learned rebalancing policy (star, qmix, dqn, td3, deeppool) over simulation
    /// episodes (built with --features torch).
    #[cfg(feature = "torch")]
    Train(Box<train::TrainArgs>),
    /// Ask a running service's gRPC health: exits 0 when SERVING (a probe for compose,
    /// Kubernetes and scripts).
    Health(loadtest::HealthArgs),
    /// Decision latency of a running service under load (open loop at --rate, or closed
    /// loop at --concurrency): HDR percentiles, throughput, statuses, a report and a plot.
    Loadtest(Box<loadtest::LoadtestArgs>),
    /// Receive OpenTelemetry traces over OTLP/gRPC and show them (span trees at /, JSON at
    /// /api/traces): the trace store `docker compose up` runs.
    Traces(Box<traces::TracesArgs>),
    /// Every policy × fleet size × seed on a scenario: the Table 3 and Table 6 analogues.
    Eval(Box<eval::EvalArgs>),
    /// Tables and charts from finished runs: robustness, moves, duties, by-interval, attention,
    /// worlds, speeds, compare, learning, frontier (each paired against `none` where it compares policies).
    Report(report::ReportCommand),
    /// The operator's dashboard in a browser: finished runs replayed (`--run DIR`, repeat to
    /// compare two), or a run followed live on Redis.
    Dashboard(Box<dashboard::DashboardArgs>),
    /// Train models from logged runs: the STGCN forecaster, or a rebalancing policy (built
    /// with --features torch).
    #[cfg(feature = "torch")]
    #[command(subcommand)]
    Trainer(forecast::TrainerCommand),
}

impl Command {
    /// The `service.name` its exported spans carry: one per process kind, so a trace shows
    /// which process each span ran in.
    fn service_name(&self) -> &'static str {
        match self {
            Command::Sim(_) => "star-sim",
            Command::Scenario(_) | Command::Network(_) => "star-tools",
            Command::Dispatcher(_) => "star-dispatcher",
            Command::Policy(_) => "star-policy",
            Command::Forecast(ForecastCommand {
                action: Some(ForecastAction::Collect(_)),
                ..
            }) => "star-collect",
            Command::Forecast(_) => "star-forecast",
            #[cfg(feature = "torch")]
            Command::Train(_) => "star-train",
            Command::Health(_) => "star-health",
            Command::Loadtest(_) => "star-loadtest",
            Command::Traces(_) => "star-traces",
            Command::Eval(_) | Command::Report(_) => "star-eval",
            Command::Dashboard(_) => "star-dashboard",
            #[cfg(feature = "torch")]
            Command::Trainer(_) => "star-trainer",
        }
    }
}

#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
struct ForecastCommand {
    #[command(subcommand)]
    action: Option<ForecastAction>,
    #[cfg(feature = "torch")]
    #[command(flatten)]
    serve: forecast::ForecastArgs,
}

#[derive(Debug, Subcommand)]
enum ForecastAction {
    /// Simulate days (one `star sim` run each) and log their region volumes.
    Collect(collect::CollectArgs),
}

fn forecast_main(command: ForecastCommand) -> anyhow::Result<()> {
    match command.action {
        Some(ForecastAction::Collect(args)) => collect::run(args),
        #[cfg(feature = "torch")]
        None => tokio_main(forecast::serve(command.serve)),
        #[cfg(not(feature = "torch"))]
        None => anyhow::bail!("serving forecasts needs libtorch: build star with --features torch"),
    }
}

fn tokio_main(
    service: impl std::future::Future<Output = anyhow::Result<()>>,
) -> anyhow::Result<()> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?
        .block_on(service)
}

fn main() {
    // A reader that closes the pipe early (`star scenario list | head`) ends the program
    // quietly, as it does any Unix tool, instead of a panic inside println!.
    sigpipe::reset();
    let mut cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if e.use_stderr() => {
            let _ = e.print();
            std::process::exit(EXIT_BAD_CONFIG);
        }
        Err(e) => e.exit(),
    };
    // `star sim` shows a progress bar and a table; its in-process services log only problems.
    let quiet = match &cli.command {
        Command::Network(network::NetworkCommand {
            action: Some(_), ..
        }) => true,
        Command::Sim(_)
        | Command::Eval(_)
        | Command::Report(_)
        | Command::Loadtest(_)
        | Command::Forecast(ForecastCommand {
            action: Some(ForecastAction::Collect(_)),
            ..
        }) => true,
        #[cfg(feature = "torch")]
        Command::Train(_) => true,
        _ => false,
    };
    let default_filter = if quiet { "warn" } else { "info" };
    if matches!(cli.command, Command::Traces(_)) {
        // Its own spans (one per export received) would come back to it without end.
        cli.telemetry.otlp_endpoint = None;
    }
    let _telemetry =
        match init_telemetry(&cli.telemetry, cli.command.service_name(), default_filter) {
            Ok(guard) => guard,
            Err(e) => {
                eprintln!("error: {e:#}");
                std::process::exit(EXIT_BAD_CONFIG);
            }
        };
    let result = match cli.command {
        Command::Sim(args) => sim::run(*args),
        Command::Network(args) => network::run(args),
        Command::Scenario(args) => scenario::run(args),
        Command::Dispatcher(args) => tokio_main(dispatcher::run(args)),
        Command::Policy(args) => tokio_main(policy::run(args)),
        Command::Forecast(command) => forecast_main(command),
        Command::Eval(args) => eval::run(*args),
        Command::Report(args) => report::run(args),
        Command::Dashboard(args) => dashboard::run(*args),
        Command::Loadtest(args) => loadtest::run(*args),
        Command::Health(args) => tokio_main(loadtest::health(args)),
        Command::Traces(args) => tokio_main(traces::run(*args)),
        #[cfg(feature = "torch")]
        Command::Train(args) => train::run(*args),
        #[cfg(feature = "torch")]
        Command::Trainer(forecast::TrainerCommand::Forecast(args)) => {
            tokio_main(forecast::train_forecast(args))
        }
        #[cfg(feature = "torch")]
        Command::Trainer(forecast::TrainerCommand::Policy(args)) => {
            tokio_main(trainer_policy::run(args))
        }
    };
    if let Err(e) = result {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}

#[cfg(test)]
mod tests {
    /// Every subcommand's flags are well formed (no two with one name, conflicts naming
    /// flags that exist): clap checks this only when a subcommand is first parsed.
    #[test]
    fn the_command_line_is_well_formed() {
        use clap::CommandFactory as _;
        super::Cli::command().debug_assert();
    }
}
