//! `star sim`: a whole simulation on SUMO with the services in the loop.
//!
//! The scenario is the built-in grid (generated network, synthetic requests and background
//! traffic) or a user's network with a person file of requests. The dispatcher and policy run
//! in-process on loopback gRPC unless `--dispatcher-addr/--policy-addr` name running services;
//! transitions go to SQLite in the output directory unless `--database-url` names Postgres,
//! events to an in-process bus unless `--redis-url` is given.
use anyhow::Context as _;
use star_dispatcher::{Dispatcher, DispatcherService, SolverConfig};
use star_domain as d;
use star_events::{EventBus, InProcessBus, RedisBus};
use star_policy::{PolicyService, Rebalancer};
use star_roadnet::Regions;
use star_runtime::{LoopbackServer, ServerSettings, spawn_loopback_server};
use star_storage::Store;
use star_sumo_bridge::catalog::{self, CatalogPaths, Split};
use star_sumo_bridge::closed_loop::{
    DEFAULT_DISPATCH_INTERVAL_S, FleetPolicy, LoopConfig, RunReport, ServiceClients,
    SimulationInputs, Sinks, run_episode,
};
use star_sumo_bridge::demand::{self, DemandSpec, FleetSpec};
use star_sumo_bridge::{GridSpec, RideRequest, Scenario, SumoInstall, load_person_requests};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Events kept per run stream on Redis.
const EVENT_STREAM_MAX_LEN: usize = 100_000;

#[derive(Debug, Clone, clap::Args)]
pub struct SimArgs {
    /// A named scenario (`star scenario list`): its network, demand split and background;
    /// files are generated on first use into $STAR_CACHE_DIR/scenarios.
    #[arg(long, conflicts_with_all = ["net", "requests", "grid"])]
    pub scenario: Option<String>,
    /// The named scenario's demand split: train or test days (they never overlap).
    #[arg(long, default_value = "train", value_parser = Split::parse, requires = "scenario")]
    pub split: Split,
    /// The operator's share of the real flow in `lower-manhattan-weekday` (default 0.15;
    /// the rest drives as background traffic).
    #[arg(long, requires = "scenario")]
    pub market_share: Option<f64>,
    /// A SUMO network to run on instead of the built-in grid.
    #[arg(long, requires = "requests")]
    pub net: Option<PathBuf>,
    /// Ride requests: a SUMO person file (`<person depart><ride from to lines="taxi"/>`).
    #[arg(long, requires = "net")]
    pub requests: Option<PathBuf>,
    /// Background traffic: a SUMO route file (e.g. the `.background.rou.xml` of `star
    /// scenario demand`) instead of the generated --background-per-hour.
    #[arg(long)]
    pub background_file: Option<PathBuf>,
    /// Where regions come from: `demand` (k-means over the pickups of the demand before the
    /// window, or the train split's), `network` (k-means over edge midpoints), or `auto`
    /// (demand for request files and named scenarios, network for the built-in grid, whose
    /// hot spots change with the seed).
    #[arg(long, default_value = "auto", value_parser = ["auto", "demand", "network"])]
    pub regions_from: String,
    /// Size of the built-in grid, AVENUESxSTREETS (default 8x24, about 1.9 × 1.8 km).
    #[arg(long, value_parser = parse_grid)]
    pub grid: Option<(usize, usize)>,
    /// Fleet size.
    #[arg(long, default_value_t = 10)]
    pub fleet: usize,
    /// Rebalancing policy: none, ha, random (with the exact dispatcher), gr (greedy
    /// baseline), or a learned one — star, qmix, dqn, td3, deeppool — from
    /// --policy-checkpoint (built with --features torch; star defaults to the shipped
    /// checkpoint of the default scenario).
    #[arg(long, default_value = "ha", value_parser = ["none", "ha", "random", "gr", "star", "qmix", "dqn", "td3", "deeppool"])]
    pub policy: String,
    /// Checkpoint stem (NAME for NAME.safetensors + NAME.json) of the learned policy.
    #[arg(long)]
    pub policy_checkpoint: Option<PathBuf>,
    /// Simulation start, seconds (default 08:00 of day 0).
    #[arg(long, default_value_t = 28_800.0)]
    pub begin: f64,
    /// Simulation end, seconds (default 09:00: one simulated hour).
    #[arg(long, default_value_t = 32_400.0)]
    pub end: f64,
    /// Seed of everything random in the run (demand, fleet start, SUMO, random policy).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Output directory: scenario files, metrics.json, steps.csv, trips.csv.
    #[arg(long, default_value = "out/sim")]
    pub out: PathBuf,
    /// Postgres URL for runs, transitions and region volumes (default: SQLite in --out).
    #[arg(long, env = "STAR_DATABASE_URL")]
    pub database_url: Option<String>,
    /// Redis URL for the event streams (default: an in-process bus).
    #[arg(long, env = "STAR_REDIS_URL")]
    pub redis_url: Option<String>,
    /// A running dispatcher (default: one in-process on loopback).
    #[arg(long)]
    pub dispatcher_addr: Option<String>,
    /// A running policy service (default: one in-process on loopback).
    #[arg(long)]
    pub policy_addr: Option<String>,
    /// A running forecast service (`star forecast`); without it the state's ĥ_t is the
    /// observed h_t and Rebalance gets no forecast.
    #[arg(long)]
    pub forecast_addr: Option<String>,
    /// Background (human-driven) vehicles departing per hour, scaled by the hourly profile.
    #[arg(long, default_value_t = DemandSpec::default().background_per_hour)]
    pub background_per_hour: f64,
    /// Ride requests per hour for the built-in scenario.
    #[arg(long, default_value_t = DemandSpec::default().requests_per_hour)]
    pub requests_per_hour: f64,
    /// Regions (K).
    #[arg(long, default_value_t = Regions::DEFAULT_COUNT)]
    pub regions: usize,
    /// Seed of the k-means regions (must match a running policy service's).
    #[arg(long, default_value_t = 0)]
    pub region_seed: u64,
    /// Seats per vehicle (C).
    #[arg(long, default_value_t = d::ServiceLimits::DEFAULT_CAPACITY)]
    pub capacity: u32,
    /// Maximum wait (W), seconds.
    #[arg(long, default_value_t = d::ServiceLimits::DEFAULT_MAX_WAIT_S)]
    pub max_wait: f64,
    /// Maximum travel delay (T), seconds.
    #[arg(long, default_value_t = d::ServiceLimits::DEFAULT_MAX_DETOUR_S)]
    pub max_delay: f64,
    /// Reward per kg of fleet CO2 in a step, subtracted from r_t (w3; 0 is the paper's reward).
    #[arg(long, default_value_t = 0.0)]
    pub co2_reward_weight: f64,
    /// Idle time after which a vehicle is rebalanced (N), seconds.
    #[arg(long, default_value_t = 180.0)]
    pub idle_threshold: f64,
    /// Solver budget per decision step, milliseconds.
    #[arg(long, default_value_t = 1_000)]
    pub dispatch_budget_ms: u64,
    /// Multiplies every expected signal wait the planner adds to a signalised turn (1: the
    /// static programs' waits; actuated lights serve waiting vehicles sooner). Default: a
    /// named scenario's calibration (`star network calibrate --scenario NAME`, else its
    /// shipped value), 1 otherwise. A running dispatcher must be started with the same value.
    #[arg(long)]
    pub signal_delay_scale: Option<f64>,
    /// Seconds between dispatches (1 s … Δt = 90 s); rebalancing stays at Δt.
    #[arg(long, default_value_t = DEFAULT_DISPATCH_INTERVAL_S)]
    pub dispatch_interval: f64,
    /// Plan with free-flow travel times instead of SUMO's live ones.
    #[arg(long)]
    pub free_flow: bool,
    /// Ask the policy to explain its decisions: with `star`, writes the attention weights
    /// against congestion and distance to the nearest request (attention.csv, attention.svg).
    #[arg(long)]
    pub explain: bool,
    /// Run bare SUMO on the same scenario (its own taxi dispatch, no TraCI): the baseline of
    /// the bridge's overhead, and of dispatching. Writes metrics.json from SUMO's tripinfo.
    #[arg(long)]
    pub bare: bool,
    /// SUMO's dispatch algorithm for --bare (no wait limit: it also drives to passengers who
    /// waited longer than W; the service rate within W counts only the promise kept).
    #[arg(long, default_value = "greedy", value_parser = ["greedy", "greedyClosest", "greedyShared", "routeExtension"])]
    pub bare_dispatch: String,
}

impl SimArgs {
    /// `--database-url`, else SQLite in `--out`.
    pub fn database_url_or_default(&self) -> String {
        self.database_url
            .clone()
            .unwrap_or_else(|| format!("sqlite://{}", self.out.join("star.sqlite").display()))
    }

    fn validate(&self) -> anyhow::Result<()> {
        anyhow::ensure!(
            self.begin.is_finite()
                && self.end.is_finite()
                && 0.0 <= self.begin
                && self.begin < self.end,
            "--begin/--end: need 0 <= begin < end, got {} and {}",
            self.begin,
            self.end
        );
        anyhow::ensure!(self.fleet > 0, "--fleet: need at least one vehicle");
        anyhow::ensure!(self.capacity > 0, "--capacity: need at least one seat");
        anyhow::ensure!(
            self.co2_reward_weight.is_finite() && self.co2_reward_weight >= 0.0,
            "--co2-reward-weight: need a non-negative number, got {}",
            self.co2_reward_weight
        );
        for (flag, v) in [
            ("--max-wait", self.max_wait),
            ("--max-delay", self.max_delay),
            ("--idle-threshold", self.idle_threshold),
        ] {
            anyhow::ensure!(
                v.is_finite() && v >= 0.0,
                "{flag}: need a non-negative number of seconds, got {v}"
            );
        }
        anyhow::ensure!(
            self.background_per_hour.is_finite() && self.background_per_hour >= 0.0,
            "--background-per-hour: need a non-negative rate"
        );
        if let Some(scale) = self.signal_delay_scale {
            anyhow::ensure!(
                scale.is_finite() && scale >= 0.0,
                "--signal-delay-scale: need a non-negative factor, got {scale}"
            );
        }
        anyhow::ensure!(
            self.dispatch_interval.is_finite()
                && (1.0..=d::StarParameters::default().step_s).contains(&self.dispatch_interval),
            "--dispatch-interval: need 1 to {} seconds, got {}",
            d::StarParameters::default().step_s,
            self.dispatch_interval
        );
        Ok(())
    }
}

/// The scenario files of a run, written into `OUT/scenario`.
struct PreparedScenario {
    inputs: SimulationInputs,
    requests: Vec<RideRequest>,
    background: usize,
}

/// The files of a named scenario for this run (`None` without `--scenario`).
fn named_scenario(args: &SimArgs) -> anyhow::Result<Option<catalog::ResolvedScenario>> {
    let Some(name) = &args.scenario else {
        return Ok(None);
    };
    let resolved = catalog::resolve(
        &CatalogPaths::from_env(),
        name,
        args.split,
        args.seed,
        args.begin,
        args.end,
        args.market_share,
    )
    .with_context(|| format!("--scenario {name}"))?;
    Ok(Some(resolved))
}

/// The road network of a run (`--net`, a named scenario's, or the grid built into `dir`).
fn scenario_network(
    args: &SimArgs,
    named: Option<&catalog::ResolvedScenario>,
    sumo: Option<&SumoInstall>,
    dir: &Path,
) -> anyhow::Result<Scenario> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut scenario = scenario_files(args, named.map(|n| &n.net), sumo, dir)?;
    scenario.network = scenario.network.with_signal_delay_scale(signal_delay_scale(args)?);
    Ok(scenario)
}

/// `--signal-delay-scale`, else the named scenario's calibrated one, else 1.
pub fn signal_delay_scale(args: &SimArgs) -> anyhow::Result<f64> {
    if let Some(scale) = args.signal_delay_scale {
        return Ok(scale);
    }
    match &args.scenario {
        Some(name) => Ok(catalog::signal_delay_scale(&CatalogPaths::from_env(), name)?),
        None => Ok(1.0),
    }
}

fn scenario_files(
    args: &SimArgs,
    named: Option<&PathBuf>,
    sumo: Option<&SumoInstall>,
    dir: &Path,
) -> anyhow::Result<Scenario> {
    match named.or(args.net.as_ref()) {
        Some(net) => Ok(Scenario::from_network_file(net)?),
        None => {
            let sumo = sumo.context("the built-in scenario needs SUMO's netgenerate")?;
            let mut grid = GridSpec::default();
            if let Some((avenues, streets)) = args.grid {
                (grid.avenues, grid.streets) = (avenues, streets);
            }
            Scenario::default_grid(sumo, &grid, dir).with_context(|| {
                format!("failed to build the default scenario in {}", dir.display())
            })
        }
    }
}

/// The run's network (built into OUT/scenario) and its regions, as the run will have them.
#[cfg(feature = "torch")]
pub fn scenario_regions(
    args: &SimArgs,
) -> anyhow::Result<(Arc<star_roadnet::RoadNetwork>, Regions)> {
    let sumo = SumoInstall::from_env()?;
    let named = named_scenario(args)?;
    let scenario = scenario_network(args, named.as_ref(), Some(&sumo), &args.out.join("scenario"))?;
    let requests = match (&named, &args.requests) {
        (Some(n), _) => Some(load_person_requests(&n.requests, Some((args.begin, args.end)))?),
        (None, Some(file)) => Some(load_person_requests(file, Some((args.begin, args.end)))?),
        (None, None) => None,
    };
    let history = known_pickups(args, &scenario.network, named.as_ref(), requests.as_deref())?;
    let regions = build_regions(args, &scenario.network, &history, named.is_some())?;
    Ok((Arc::new(scenario.network), regions))
}

/// Where demand is known to appear before the run, as pickup edges: a named scenario's train
/// split; else the requests of `--requests` that depart before the window (the history an
/// operator has), or the window's own when the file has none before it; for the built-in
/// grid the hour before the window of the same seed's demand.
fn known_pickups(
    args: &SimArgs,
    net: &star_roadnet::RoadNetwork,
    named: Option<&catalog::ResolvedScenario>,
    window: Option<&[RideRequest]>,
) -> anyhow::Result<Vec<star_roadnet::EdgeIdx>> {
    let edges: Vec<String> = match (named, &args.requests) {
        (Some(n), _) => n.region_pickups.clone(),
        (None, Some(file)) => {
            let before = load_person_requests(file, Some((0.0, args.begin)))?;
            if before.is_empty() {
                window.unwrap_or_default().iter().map(|r| r.from_edge.clone()).collect()
            } else {
                before.into_iter().map(|r| r.from_edge).collect()
            }
        }
        (None, None) => {
            let spec = DemandSpec {
                seed: args.seed,
                requests_per_hour: args.requests_per_hour,
                ..DemandSpec::default()
            };
            demand::generate_requests(net, &spec, (args.begin - 3600.0).max(0.0), args.begin)
                .into_iter()
                .map(|r| r.from_edge)
                .collect()
        }
    };
    Ok(edges.iter().filter_map(|e| net.edge_idx(e).ok()).collect())
}

/// The run's regions (`--regions-from`), knowing where demand appears.
fn build_regions(
    args: &SimArgs,
    net: &star_roadnet::RoadNetwork,
    pickups: &[star_roadnet::EdgeIdx],
    named: bool,
) -> anyhow::Result<Regions> {
    let from_demand = match args.regions_from.as_str() {
        "demand" => true,
        "network" => false,
        _ => named || args.requests.is_some(),
    };
    if from_demand {
        Regions::from_demand(net, pickups, args.regions, args.region_seed)
            .context("--regions-from demand")
    } else {
        Ok(Regions::kmeans(net, args.regions, args.region_seed)?.with_demand(net, pickups))
    }
}

/// The learned policies `star sim` can serve (with --features torch).
pub const LEARNED_POLICIES: [&str; 5] = ["star", "qmix", "dqn", "td3", "deeppool"];

fn prepare(args: &SimArgs, sumo: Option<&SumoInstall>) -> anyhow::Result<PreparedScenario> {
    let dir = args.out.join("scenario");
    let named = named_scenario(args)?;
    let scenario = scenario_network(args, named.as_ref(), sumo, &dir)?;
    if let Some(n) = &named {
        println!(
            "scenario {} ({} split, day {}): {}",
            n.name,
            args.split.name(),
            n.day,
            n.requests.display()
        );
    }
    let spec = DemandSpec {
        seed: args.seed,
        requests_per_hour: args.requests_per_hour,
        background_per_hour: args.background_per_hour,
        ..DemandSpec::default()
    };
    let request_file = named.as_ref().map(|n| &n.requests).or(args.requests.as_ref());
    let mut requests: Vec<RideRequest> = match request_file {
        Some(file) => load_person_requests(file, Some((args.begin, args.end)))?,
        None => demand::generate_requests(&scenario.network, &spec, args.begin, args.end),
    };
    // SUMO reads route files in departure order.
    requests.sort_by(|a, b| a.depart_s.total_cmp(&b.depart_s));
    let background_file = args
        .background_file
        .clone()
        .or_else(|| named.as_ref().and_then(|n| n.background.clone()));
    let background = match &background_file {
        Some(_) => Vec::new(),
        None => demand::generate_background(&scenario.network, &spec, args.begin, args.end),
    };
    let pickups = known_pickups(args, &scenario.network, named.as_ref(), Some(&requests))?;
    let fleet_file = dir.join("fleet.rou.xml");
    demand::write_fleet_file(
        &fleet_file,
        &scenario.network,
        &FleetSpec {
            size: args.fleet,
            capacity: args.capacity,
            depart_s: args.begin,
            seed: args.seed,
            start_edges: pickups.clone(),
        },
    )?;
    let mut route_files = vec![fleet_file];
    let mut background_count = background.len();
    if let Some(file) = &background_file {
        background_count = count_background_vehicles(file, args.begin, args.end)?;
        route_files.push(file.clone());
    }
    if !background.is_empty() {
        let file = dir.join("background.rou.xml");
        demand::write_background_file(&file, &background)?;
        route_files.push(file);
    }
    let person_file = dir.join("requests.person.xml");
    demand::write_person_file(&person_file, &requests)?;
    route_files.push(person_file);
    let regions = Arc::new(build_regions(args, &scenario.network, &pickups, named.is_some())?);
    let net = Arc::new(scenario.network);
    Ok(PreparedScenario {
        inputs: SimulationInputs {
            net,
            regions,
            net_file: scenario.net_file,
            route_files,
            fleet: demand::fleet_ids(args.fleet),
            scenario_name: named.map_or(scenario.name, |n| n.name),
        },
        requests,
        background: background_count,
    })
}

/// Vehicles and trips of a route file departing in [begin, end) (for the run's summary).
fn count_background_vehicles(file: &Path, begin: f64, end: f64) -> anyhow::Result<usize> {
    let text = std::fs::read_to_string(file)
        .with_context(|| format!("--background-file {}: cannot read", file.display()))?;
    let mut reader = quick_xml::Reader::from_str(&text);
    let mut count = 0;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e))
                if matches!(e.name().as_ref(), b"trip" | b"vehicle") =>
            {
                let depart = e
                    .try_get_attribute("depart")
                    .ok()
                    .flatten()
                    .and_then(|a| String::from_utf8_lossy(&a.value).parse::<f64>().ok());
                if depart.is_some_and(|t| (begin..end).contains(&t)) {
                    count += 1;
                }
            }
            Ok(quick_xml::events::Event::Eof) => break,
            Ok(_) => {}
            Err(e) => anyhow::bail!(
                "--background-file {}: position {}: {e}",
                file.display(),
                reader.error_position()
            ),
        }
    }
    Ok(count)
}

/// The dispatcher and policy on loopback gRPC, as separate services would be.
/// Learned policies the in-process policy service serves (a trainer passes its own, whose
/// checkpoint and exploration it updates between episodes).
#[cfg(feature = "torch")]
pub type Learned = Option<Arc<star_policy::learned::LearnedPolicies>>;
#[cfg(not(feature = "torch"))]
pub type Learned = Option<std::convert::Infallible>;

/// Where the shipped STAR checkpoint of the default scenario lives.
#[cfg(feature = "torch")]
pub const SHIPPED_STAR_CHECKPOINT: &str = "models/star-grid-8x24";

/// `$STAR_POLICY_CHECKPOINT`, else the shipped one under the working directory (the
/// repository root, as the scripts run), else under the source tree this binary was built from.
#[cfg(feature = "torch")]
fn shipped_star_checkpoint() -> PathBuf {
    if let Some(stem) = std::env::var_os("STAR_POLICY_CHECKPOINT") {
        return PathBuf::from(stem);
    }
    let here = PathBuf::from(SHIPPED_STAR_CHECKPOINT);
    if here.with_extension("json").exists() {
        return here;
    }
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(SHIPPED_STAR_CHECKPOINT)
}

fn is_learned(policy: &str) -> bool {
    LEARNED_POLICIES.contains(&policy)
}

#[cfg(feature = "torch")]
fn learned_policies(args: &SimArgs, regions: usize) -> anyhow::Result<Learned> {
    if !is_learned(&args.policy) {
        return Ok(None);
    }
    let stem = match (&args.policy_checkpoint, args.policy.as_str()) {
        (Some(stem), _) => stem.clone(),
        (None, "star") => shipped_star_checkpoint(),
        (None, other) => {
            anyhow::bail!("--policy {other}: give its checkpoint with --policy-checkpoint")
        }
    };
    let learned = Arc::new(star_policy::learned::LearnedPolicies::new(
        regions,
        d::StarParameters::default().nearest_requests as usize,
    ));
    let (kind, version) = learned
        .load(&stem)
        .map_err(anyhow::Error::msg)
        .with_context(|| format!("--policy-checkpoint {}", stem.display()))?;
    anyhow::ensure!(
        kind == args.policy,
        "--policy-checkpoint {}: a '{kind}' checkpoint, not '{}'",
        stem.display(),
        args.policy
    );
    println!("policy {kind}: checkpoint {version}");
    Ok(Some(learned))
}

#[cfg(not(feature = "torch"))]
fn learned_policies(args: &SimArgs, _regions: usize) -> anyhow::Result<Learned> {
    anyhow::ensure!(
        !is_learned(&args.policy),
        "--policy {}: learned policies need a build with --features torch",
        args.policy
    );
    Ok(None)
}

async fn loopback_services(
    inputs: &SimulationInputs,
    budget: Duration,
    learned: Learned,
) -> anyhow::Result<(LoopbackServer, LoopbackServer)> {
    let dispatcher = Dispatcher::new(Arc::clone(&inputs.net), SolverConfig::default(), budget);
    let dispatcher = spawn_loopback_server(
        tonic::service::Routes::new(DispatcherService::new(Arc::new(dispatcher)).into_server()),
        &[star_dispatcher::SERVICE_NAME],
        ServerSettings::default(),
    )
    .await?;
    let rebalancer = Rebalancer::new(Arc::clone(&inputs.net), Arc::clone(&inputs.regions));
    #[cfg(feature = "torch")]
    let rebalancer = match learned {
        Some(learned) => rebalancer.with_learned(learned),
        None => rebalancer,
    };
    #[cfg(not(feature = "torch"))]
    let _ = learned;
    let policy = spawn_loopback_server(
        tonic::service::Routes::new(PolicyService::new(Arc::new(rebalancer)).into_server()),
        &[star_policy::SERVICE_NAME],
        ServerSettings::default(),
    )
    .await?;
    Ok((dispatcher, policy))
}

fn run_id(args: &SimArgs, scenario: &str) -> d::RunId {
    let millis = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis());
    // Milliseconds plus the process id keep concurrent runs apart.
    d::RunId(format!(
        "{scenario}-{}-s{}-{millis}-{}",
        args.policy,
        args.seed,
        std::process::id()
    ))
}

fn write_outputs(out: &Path, report: &RunReport) -> anyhow::Result<()> {
    let json = serde_json::to_string_pretty(report)?;
    std::fs::write(out.join("metrics.json"), json + "\n")
        .with_context(|| format!("cannot write {}", out.join("metrics.json").display()))?;
    star_sumo_bridge::metrics::write_steps_csv(out, &report.steps)?;
    let mut trips = String::from("request,wait_s,planned_wait_s,ride_s,direct_s,direct_free_flow_s,delay_s\n");
    for (id, t) in &report.trips {
        let ride = t.ride_s.map_or(String::new(), |r| format!("{r:.1}"));
        let delay = t
            .ride_s
            .map_or(String::new(), |r| format!("{:.1}", r - t.direct_s));
        let planned = t
            .planned_wait_s
            .map_or(String::new(), |w| format!("{w:.1}"));
        trips.push_str(&format!(
            "{id},{:.1},{planned},{ride},{:.1},{:.1},{delay}\n",
            t.wait_s, t.direct_s, t.direct_free_flow_s
        ));
    }
    std::fs::write(out.join("trips.csv"), trips)?;
    let title = format!(
        "{} — policy {}, seed {}",
        report.scenario, report.policy, report.seed
    );
    crate::plot::write_steps_svg(&out.join("steps.svg"), &report.steps, &title)?;
    if !report.attention.is_empty() {
        let mut csv = String::from(
            "step,vehicle,relative_weight,agents,relative_congestion,nearest_request_m\n",
        );
        for a in &report.attention {
            let nearest = a
                .nearest_request_m
                .map_or(String::new(), |m| format!("{m:.1}"));
            csv.push_str(&format!(
                "{},{},{:.5},{},{:.5},{nearest}\n",
                a.step, a.vehicle, a.relative_weight, a.agents, a.relative_congestion
            ));
        }
        std::fs::write(out.join("attention.csv"), csv)?;
        let points =
            |x: &dyn Fn(&star_sumo_bridge::closed_loop::AttentionRecord) -> Option<f64>| {
                report
                    .attention
                    .iter()
                    .filter(|a| a.agents > 1)
                    .filter_map(|a| Some((x(a)?, a.relative_weight)))
                    .collect::<Vec<_>>()
            };
        crate::plot::write_scatter_panels_svg(
            &out.join("attention.svg"),
            &format!("{title}: attention weight × agents (1 = uniform), steps with 2+ agents"),
            &[
                (
                    "congestion of the vehicle's region / mean",
                    points(&|a| Some(a.relative_congestion).filter(|c| c.is_finite())),
                ),
                (
                    "distance to the nearest open request (m)",
                    points(&|a| a.nearest_request_m),
                ),
            ],
        )?;
    }
    Ok(())
}

fn bare_sumo(sumo: &SumoInstall, prepared: &PreparedScenario, args: &SimArgs) -> anyhow::Result<RunReport> {
    let inputs = &prepared.inputs;
    let tripinfo = args.out.join("bare-tripinfo.xml");
    let routes = inputs
        .route_files
        .iter()
        .map(|p| p.display().to_string())
        .collect::<Vec<_>>()
        .join(",");
    let started = Instant::now();
    let status = sumo
        .command("sumo")
        .args([
            "--net-file",
            &inputs.net_file.display().to_string(),
            "--route-files",
            &routes,
        ])
        .args([
            "--begin",
            &args.begin.to_string(),
            "--end",
            &args.end.to_string(),
            "--step-length",
            "1",
        ])
        .args([
            "--seed",
            &(args.seed % i32::MAX as u64).to_string(),
            "--device.taxi.dispatch-algorithm",
            &args.bare_dispatch,
            "--device.emissions.explicit",
            &inputs.fleet.join(","),
            "--tripinfo-output",
            &tripinfo.display().to_string(),
            "--tripinfo-output.write-unfinished",
            "true",
        ])
        .args([
            "--ignore-route-errors",
            "true",
            "--no-warnings",
            "true",
            "--no-step-log",
            "true",
            "--duration-log.disable",
            "true",
        ])
        .stdout(std::process::Stdio::null())
        .status()
        .context("cannot start sumo")?;
    anyhow::ensure!(status.success(), "bare sumo failed: {status}");
    let wall = started.elapsed().as_secs_f64();
    let hours = (args.end - args.begin) / 3600.0;
    println!(
        "bare sumo: {wall:.2} s wall for {hours:.2} simulated h ({:.2} s per simulated hour)",
        wall / hours
    );
    std::fs::write(
        args.out.join("bare.json"),
        format!("{{\"wall_s\": {wall:.3}, \"simulated_h\": {hours:.4}}}\n"),
    )?;
    // Direct ride times as the bridge computes them (free flow), for the travel delay.
    let free_flow = star_roadnet::LazyTravelTimes::new(Arc::clone(&inputs.net), inputs.net.free_flow());
    let direct: std::collections::HashMap<String, f64> = prepared
        .requests
        .iter()
        .filter_map(|r| {
            let from = inputs.net.edge_idx(&r.from_edge).ok()?;
            let to = inputs.net.edge_idx(&r.to_edge).ok()?;
            let t = inputs.net.travel_time(&free_flow, (from, r.depart_pos_m), (to, 0.0))?;
            Some((r.id.clone(), t))
        })
        .collect();
    let measurements = star_sumo_bridge::tripinfo::measurements(&tripinfo, &inputs.fleet, &direct, args.max_wait)?;
    Ok(RunReport {
        run: format!("bare-{}-s{}", args.bare_dispatch, args.seed),
        scenario: inputs.scenario_name.clone(),
        policy: format!("sumo-{}", args.bare_dispatch),
        seed: args.seed,
        begin_s: args.begin,
        end_s: args.end,
        metrics: star_sumo_bridge::metrics::Metrics::compute(&measurements),
        timing: star_sumo_bridge::closed_loop::LoopTiming {
            total_s: wall,
            sumo_step_s: wall,
            ..Default::default()
        },
        dispatch_failures: 0,
        rejected_still_in_sumo: 0,
        steps: Vec::new(),
        trips: Vec::new(),
        attention: Vec::new(),
    })
}

pub fn run(args: SimArgs) -> anyhow::Result<()> {
    simulate(args, None).map(|_| ())
}

/// Runs one simulation and writes its outputs; `learned` replaces the policies loaded from
/// `--policy-checkpoint` (a trainer's). Returns the report (None for `--bare`).
pub fn simulate(args: SimArgs, learned: Learned) -> anyhow::Result<Option<RunReport>> {
    args.validate()?;
    let sumo = SumoInstall::from_env()?;
    let prepared = prepare(&args, Some(&sumo))?;
    let inputs = &prepared.inputs;
    println!(
        "scenario: {} ({})",
        inputs.scenario_name,
        inputs.net_file.display()
    );
    crate::network::print_network(&inputs.net, &inputs.regions)?;
    println!(
        "demand {:.0}-{:.0} s: {} ride requests, {} background vehicles, fleet of {} (policy {})",
        args.begin, args.end, prepared.requests.len(), prepared.background, args.fleet, args.policy
    );
    if args.bare {
        let report = bare_sumo(&sumo, &prepared, &args)?;
        write_outputs(&args.out, &report)?;
        println!("{}", report.metrics.table());
        println!("metrics: {}", args.out.join("metrics.json").display());
        return Ok(Some(report));
    }
    let learned = match learned {
        Some(learned) => Some(learned),
        None => learned_policies(&args, inputs.regions.count())?,
    };
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    // The loop itself runs on this thread (its TraCI calls block); the services and clients
    // run on the runtime's workers.
    let report = runtime.block_on(async {
        let budget = Duration::from_millis(args.dispatch_budget_ms);
        let (servers, (dispatcher_url, policy_url)) = match (&args.dispatcher_addr, &args.policy_addr) {
            (Some(d), Some(p)) => (None, (d.clone(), p.clone())),
            (None, None) => {
                let (d, p) = loopback_services(inputs, budget, learned).await?;
                let urls = (d.url(), p.url());
                (Some((d, p)), urls)
            }
            _ => anyhow::bail!("--dispatcher-addr and --policy-addr go together (or neither, for in-process services)"),
        };
        let mut clients = ServiceClients::connect(&dispatcher_url, &policy_url).await?;
        if let Some(url) = &args.forecast_addr {
            clients = clients.with_forecast(url).await?;
        }
        let database_url = args.database_url_or_default();
        let store = Store::connect(&database_url).await?;
        let bus: Arc<dyn EventBus> = match &args.redis_url {
            Some(url) => Arc::new(RedisBus::connect(url, EVENT_STREAM_MAX_LEN).await?),
            None => Arc::new(InProcessBus::new(EVENT_STREAM_MAX_LEN)),
        };
        let sinks = Sinks { store, bus };
        let mut cfg = LoopConfig::new(FleetPolicy::parse(&args.policy), args.begin, args.end, args.seed);
        cfg.params.limits = d::ServiceLimits { capacity: args.capacity, max_wait_s: args.max_wait, max_detour_s: args.max_delay };
        cfg.params.rebalance_idle_threshold_s = args.idle_threshold;
        cfg.params.co2_reward_weight_per_kg = args.co2_reward_weight;
        cfg.params.regions = args.regions as u32;
        cfg.idle_reward_delta_s = args.idle_threshold;
        cfg.dispatch_budget = budget;
        cfg.dispatch_interval_s = args.dispatch_interval;
        cfg.live_travel_times = !args.free_flow;
        cfg.explain = args.explain;
        let run = run_id(&args, &inputs.scenario_name);
        println!("run {run}: transitions to {}", redact(&database_url));
        let bar = indicatif::ProgressBar::new((args.end - args.begin) as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} simulated s  {msg}")
                .expect("valid template")
                .progress_chars("=> "),
        );
        let report = run_episode(&sumo, inputs, &cfg, &mut clients, &sinks, run, Some(&bar)).await;
        bar.finish_and_clear();
        if let Some((d, p)) = servers {
            d.stop().await?;
            p.stop().await?;
        }
        report
    })?;
    write_outputs(&args.out, &report)?;
    println!("{}", report.metrics.table());
    let hours = (args.end - args.begin) / 3600.0;
    println!(
        "wall time {:.1} s ({:.1} s per simulated hour; SUMO stepping {:.1} s, dispatch {:.1} s, rebalance {:.1} s)",
        report.timing.total_s,
        report.timing.total_s / hours,
        report.timing.sumo_step_s,
        report.timing.dispatch_s,
        report.timing.rebalance_s
    );
    println!("metrics: {}", args.out.join("metrics.json").display());
    Ok(Some(report))
}

fn parse_grid(text: &str) -> Result<(usize, usize), String> {
    let bad = || format!("expected AVENUESxSTREETS such as 8x24, got '{text}'");
    let (a, s) = text.split_once('x').ok_or_else(bad)?;
    Ok((
        a.trim().parse().map_err(|_| bad())?,
        s.trim().parse().map_err(|_| bad())?,
    ))
}

/// A database URL without its password, for printing.
/// A database URL with its password hidden, for printing.
pub(crate) fn redact(url: &str) -> String {
    match (url.find("://"), url.rfind('@')) {
        (Some(scheme), Some(at)) if at > scheme => {
            let credentials = &url[scheme + 3..at];
            match credentials.split_once(':') {
                Some((user, _)) => format!("{}{user}:***{}", &url[..scheme + 3], &url[at..]),
                None => url.to_owned(),
            }
        }
        _ => url.to_owned(),
    }
}
