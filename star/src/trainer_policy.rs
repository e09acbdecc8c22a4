//! `star trainer policy`: flags → [`star_trainer::follow::FollowTraining`] (the separate
//! trainer of the architecture; see that module), stopped by SIGTERM/Ctrl-C under `--follow`.
use star_features::observation::ObservationFrame;
use star_marl::PolicyKind;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Debug, clap::Args)]
pub struct TrainPolicyArgs {
    /// Where the runs were logged (`star sim --database-url`).
    #[arg(long, env = "STAR_DATABASE_URL")]
    pub database_url: String,
    /// The scenario whose runs to learn from (as `star sim` names it, e.g. grid-8x24);
    /// default with --scenario-from: the manifest's.
    #[arg(long, required_unless_present = "scenario_from")]
    pub scenario: Option<String>,
    /// The kind to train: star, qmix, dqn, td3 or deeppool.
    #[arg(long, default_value = "star")]
    pub policy: String,
    /// Checkpoint stem written after each round (what `star policy --checkpoint` watches).
    #[arg(long, default_value = "out/models/star")]
    pub checkpoint: PathBuf,
    /// Continue from this checkpoint's weights.
    #[arg(long)]
    pub resume: Option<PathBuf>,
    /// Gradient steps per round (a round: the runs found at one poll).
    #[arg(long, default_value_t = 2_000)]
    pub gradient_steps: usize,
    /// Keep polling for new runs and publish a new checkpoint after each round.
    #[arg(long)]
    pub follow: bool,
    /// How often `--follow` looks for new runs, milliseconds.
    #[arg(long, default_value_t = 10_000)]
    pub poll_ms: u64,
    #[command(flatten)]
    pub learner: crate::train::LearnerArgs,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The network and regions the runs used: recorded in the checkpoint (which services
    /// on another network or other regions then refuse); TD3 maps its points to their
    /// centroids.
    #[command(flatten)]
    pub graph: crate::dispatcher::NetworkRegionArgs,
}

pub async fn run(args: TrainPolicyArgs) -> anyhow::Result<()> {
    let kind = star_trainer::model::parse_kind(&args.policy)?;
    let (net, regions) = args.graph.load()?;
    let scenario = match (args.scenario, &args.graph.scenario_from) {
        (Some(name), _) => name,
        (None, Some(dir)) => star_sumo_bridge::ScenarioManifest::read(dir)?.name,
        (None, None) => anyhow::bail!("--scenario: name the scenario whose runs to learn from"),
    };
    let serves_on = star_policy::learned::serves_on(&net, &regions);
    let region_points = (kind == PolicyKind::Td3)
        .then(|| ObservationFrame::new(Arc::new(net)).region_points(&regions));
    let spec = star_trainer::follow::FollowTraining {
        database_url: args.database_url,
        scenario,
        kind,
        regions: args.graph.regions,
        region_points,
        serves_on: Some(serves_on),
        settings: args.learner.settings(args.seed),
        checkpoint: args.checkpoint,
        resume: args.resume,
        gradient_steps: args.gradient_steps,
        follow: args.follow,
        poll: std::time::Duration::from_millis(args.poll_ms),
    };
    star_trainer::follow::run(spec, star_runtime::shutdown_signal()).await
}
