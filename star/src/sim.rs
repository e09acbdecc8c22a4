//! `star sim`: flags → a [`SimulationSpec`] → [`Simulation::build`]`(spec).run(..)` (the
//! harness in the bridge), served as its checkpoint says ([`star_serving::prepare`]), plus
//! what only the CLI does: printing the run's summary and plotting steps.svg / attention.svg.
//!
//! The scenario is the built-in grid (generated network, synthetic requests and background
//! traffic), a user's network with a person file of requests, or a named scenario. The
//! dispatcher and policy run in-process on loopback gRPC unless `--dispatcher-addr/
//! --policy-addr` name running services; transitions go to SQLite in the output directory
//! unless `--database-url` names Postgres, events to an in-process bus unless `--redis-url`.
use star_serving::{ForecastChoice, Learned, PreparedRun, serve_learned};
use star_domain as d;
use star_roadnet::Regions;
use star_scenarios::catalog::Split;
use star_scenarios::demand::DemandSpec;
use star_sumo_bridge::simulation::{RegionsFrom, ServiceAddrs};
use star_closed_loop::{FleetStart, RewardChoice, RunReport};
use star_sumo_bridge::{ScenarioSource, SimulationSpec};
use std::path::{Path, PathBuf};

/// `star sim`: one run's flags, and what only a single run from the command line does.
#[derive(Debug, Clone, clap::Args)]
pub struct SimCommand {
    #[command(flatten)]
    pub sim: SimArgs,
    /// Also run these policies (comma-separated) on the same scenario and seed, each into
    /// OUT/POLICY, and print their metrics beside this run's: what --policy buys over them.
    #[arg(long, value_delimiter = ',', conflicts_with = "bare", value_parser = policy_choice())]
    pub compare: Vec<d::PolicyChoice>,
    /// An STGCN checkpoint stem served in-process for the run's ĥ_t, or `none`. Default: for
    /// a learned policy served in-process (no --policy-addr), the shipped
    /// `models/stgcn-SCENARIO` where the scenario has one (built with --features torch).
    #[arg(long, conflicts_with = "forecast_addr")]
    pub forecast_checkpoint: Option<PathBuf>,
    /// Serve the operator's dashboard of this run at ADDR (e.g. 127.0.0.1:8090) while it
    /// runs, and keep it up after the run until Ctrl-C.
    #[arg(long, value_name = "ADDR", conflicts_with = "bare")]
    pub dashboard: Option<std::net::SocketAddr>,
}

/// One run's flags, shared by every command that simulates (`sim`, `train`, `eval`,
/// `forecast collect`, `network calibrate`).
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
    #[arg(long, default_value = "auto", value_parser = RegionsFrom::parse)]
    pub regions_from: RegionsFrom,
    /// Size of the built-in grid, AVENUESxSTREETS (default 8x24, about 1.9 × 1.8 km).
    #[arg(long, value_parser = parse_grid)]
    pub grid: Option<(usize, usize)>,
    /// Fleet size.
    #[arg(long, default_value_t = 10)]
    pub fleet: usize,
    /// Where the taxis stand when the window begins, each on an edge drawn from the demand
    /// known before it (the train split's for named scenarios): `pickups` (in proportion to
    /// pickups: as if just rebalanced), `dropoffs` (in proportion to drop-offs: where a
    /// fleet that has served without rebalancing stands), or `uniform` over the network.
    #[arg(long, default_value = "pickups", value_parser = parse_fleet_start)]
    pub fleet_start: FleetStart,
    /// Rebalancing policy: none, ha, random (with the exact dispatcher), gr (greedy
    /// baseline), oracle (a yardstick told every request before it is made: evaluation
    /// only), oracle-eco (the same, moving only for passengers cheaper than the run's
    /// average CO2 per passenger), or a learned one — star, qmix, dqn, td3, deeppool — from
    /// --policy-checkpoint (built with --features torch; star defaults to the shipped
    /// checkpoint of the default scenario).
    #[arg(long, default_value = "ha", value_parser = policy_choice())]
    pub policy: d::PolicyChoice,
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
    /// A running dispatcher (default: one in-process on loopback): http://HOST:PORT,
    /// https://… (TLS), or dns:///HOST:PORT to balance over every address HOST resolves to
    /// (replicas behind a headless Service; likewise for the other services).
    #[arg(long)]
    pub dispatcher_addr: Option<String>,
    /// A running policy service (default: one in-process on loopback).
    #[arg(long)]
    pub policy_addr: Option<String>,
    /// A running forecast service (`star forecast`); without it (and without
    /// --forecast-checkpoint) the state's ĥ_t is the observed h_t and Rebalance gets no
    /// forecast.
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
    /// The reward: `paper` (Eq. 14–16: idle time is the only CO2 proxy, driving is free) or
    /// `eco` (the paper's plus a price on the fleet's CO2 of each step, --eco-weight per
    /// vehicle-step of driving; see [`RewardChoice`]).
    #[arg(long, default_value = "paper", value_parser = RewardChoice::parse)]
    pub reward: RewardChoice,
    /// With `--reward eco`: what one vehicle driving through a whole decision step at urban
    /// speed costs, in the units of the idle term (whose range per vehicle is ±w1 = ±0.5).
    #[arg(long, default_value_t = RewardChoice::DEFAULT_ECO_WEIGHT)]
    pub eco_weight: f64,
    /// Reward per kg of fleet CO2 in a step, subtracted from r_t (w3), given raw; overrides
    /// what --reward sets (0 with `paper`).
    #[arg(long)]
    pub co2_reward_weight: Option<f64>,
    /// kg of CO2 credited against the CO2 price for each passenger picked up (κ; 0: none), so
    /// the price does not charge serving: a pickup pays when its trip costs less than κ.
    /// A reference CO2 per passenger, e.g. `none`'s on the validation split.
    #[arg(long, default_value_t = 0.0)]
    pub passenger_credit: f64,
    /// Idle time after which a vehicle is rebalanced (N), seconds; also δ of the idle reward.
    #[arg(long, default_value_t = d::StarParameters::DEFAULT_REBALANCE_IDLE_THRESHOLD_S)]
    pub idle_threshold: f64,
    /// Solver budget per dispatch, milliseconds: backs up the work limits, which make a run
    /// reproducible seed for seed while it does not run out first.
    #[arg(long, default_value_t = d::StarParameters::DEFAULT_DISPATCH_BUDGET_MS)]
    pub dispatch_budget_ms: u64,
    #[command(flatten)]
    pub dispatch_work_limits: crate::dispatcher::DispatchWorkLimits,
    /// Multiplies every expected signal wait the planner adds to a signalised turn (1: the
    /// static programs' waits; actuated lights serve waiting vehicles sooner). Default: a
    /// named scenario's calibration (`star network calibrate --scenario NAME`, else its
    /// shipped value), 1 otherwise. A running dispatcher must be started with the same value.
    #[arg(long)]
    pub signal_delay_scale: Option<f64>,
    /// Seconds between dispatches (1 s … Δt = 90 s); rebalancing stays at Δt.
    #[arg(long, default_value_t = d::StarParameters::DEFAULT_DISPATCH_INTERVAL_S)]
    pub dispatch_interval: f64,
    /// Plan with free-flow travel times instead of SUMO's live ones.
    #[arg(long)]
    pub free_flow: bool,
    /// Ask the policy to explain its decisions: with `star`, writes the attention weights
    /// against congestion and distance to the nearest request (attention.csv, attention.svg).
    #[arg(long)]
    pub explain: bool,
    #[command(flatten)]
    pub reach: ReachMaskArgs,
    /// A learned policy's vehicle stays unless its move brings it nearer (free-flow time) the
    /// pickup of some open request the rule counts: `nearer` (the default) every one,
    /// `unserved` only those no idle vehicle reaches within the wait they have left; or, with
    /// `demand`, unless the requests the run left waiting in its target region over the last
    /// hour call for one more vehicle there (one passenger in the next 10 minutes per idle
    /// vehicle). The safety net for serving a policy outside the conditions it was trained in
    /// (`star_policy::move_guard`, `star_policy::demand_guard`). Without the flag a checkpoint
    /// is served with the rule it ships with (`move_guard` in its JSON: `demand` for the
    /// shipped Lower Manhattan STAR); `off` drives every move.
    #[arg(long, value_name = "RULE", num_args = 0..=1, require_equals = true,
          default_missing_value = "nearer", value_parser = star_domain::MoveGuardChoice::parse)]
    pub move_guard: Option<star_domain::MoveGuardChoice>,
    /// What idle fleet vehicles do, a declared assumption of the world: `park-anywhere`
    /// (off the road where they stand, engine off, no capacity limit: the optimistic bound),
    /// `parking` (engine off, only at legal curb places with a free space: it drives to the
    /// nearest, cruises when none is free within 5 minutes; see --parking-places),
    /// `curb-idling` (the same, engine running at a measured idle rate), or `cruise` (driving
    /// on to random edges of its region until dispatched, the paper's own setting; the
    /// bridge drives it, as SUMO's randomCircling leaves a city extract at its dead ends).
    #[arg(long, default_value = "park-anywhere", value_parser = parse_idle_mode)]
    pub idle: d::IdleMode,
    /// `--idle parking`'s legal places: a CSV `edge,spaces` (e.g. from `star scenario
    /// parking`). The named Lower Manhattan scenarios derive theirs from their map.
    #[arg(long, value_name = "FILE")]
    pub parking_places: Option<PathBuf>,
    /// Serve a learned checkpoint in an idle mode it was not trained in (refused otherwise).
    #[arg(long)]
    pub allow_idle_mismatch: bool,
    /// Run bare SUMO on the same scenario (its own taxi dispatch, no TraCI): the baseline of
    /// the bridge's overhead, and of dispatching. Writes metrics.json from SUMO's tripinfo.
    #[arg(long)]
    pub bare: bool,
    /// SUMO's dispatch algorithm for --bare (no wait limit: it also drives to passengers who
    /// waited longer than W; the service rate within W counts only the promise kept).
    #[arg(long, default_value = "greedy", value_parser = ["greedy", "greedyClosest", "greedyShared", "routeExtension"])]
    pub bare_dispatch: String,
    /// Prometheus metrics of the run (`star sim` only): bridge steps, SUMO step time,
    /// fallbacks, and the RPCs of in-process services.
    #[command(flatten)]
    pub metrics: star_runtime::MetricsSettings,
}

impl SimArgs {
    /// `--database-url`, else SQLite in `--out`.
    pub fn database_url_or_default(&self) -> String {
        self.spec().database_url_or_default()
    }

    /// The run these flags describe.
    pub fn spec(&self) -> SimulationSpec {
        let scenario = match (&self.scenario, &self.net, &self.requests) {
            (Some(name), _, _) => ScenarioSource::Named {
                name: name.clone(),
                split: self.split,
                market_share: self.market_share,
            },
            (None, Some(net), Some(requests)) => ScenarioSource::Files {
                net: net.clone(),
                requests: requests.clone(),
            },
            _ => ScenarioSource::Grid { size: self.grid },
        };
        let params = d::StarParameters {
            limits: d::ServiceLimits {
                capacity: self.capacity,
                max_wait_s: self.max_wait,
                max_detour_s: self.max_delay,
            },
            rebalance_idle_threshold_s: self.idle_threshold,
            idle_reward_delta_s: self.idle_threshold,
            dispatch_budget_ms: self.dispatch_budget_ms,
            dispatch_shared_trips_per_vehicle: self.dispatch_work_limits.shared_trips_per_vehicle,
            dispatch_ilp_max_nodes: self.dispatch_work_limits.ilp_max_nodes,
            dispatch_interval_s: self.dispatch_interval,
            co2_reward_weight_per_kg: self.co2_reward_weight.unwrap_or_else(|| {
                self.reward
                    .co2_weight_per_kg(self.eco_weight, d::StarParameters::DEFAULT_STEP_S)
            }),
            passenger_credit_kg: self.passenger_credit,
            ..d::StarParameters::default()
        };
        SimulationSpec {
            background_file: self.background_file.clone(),
            regions_from: self.regions_from,
            regions: self.regions,
            region_seed: self.region_seed,
            fleet: self.fleet,
            fleet_start: self.fleet_start,
            policy: self.policy,
            begin_s: self.begin,
            end_s: self.end,
            seed: self.seed,
            database_url: self.database_url.clone(),
            redis_url: self.redis_url.clone(),
            services: ServiceAddrs {
                dispatcher: self.dispatcher_addr.clone(),
                policy: self.policy_addr.clone(),
                forecast: self.forecast_addr.clone(),
            },
            demand: DemandSpec {
                requests_per_hour: self.requests_per_hour,
                background_per_hour: self.background_per_hour,
                ..DemandSpec::default()
            },
            params,
            signal_delay_scale: self.signal_delay_scale,
            free_flow: self.free_flow,
            explain: self.explain,
            reach_mask: self.reach.mask(),
            move_guard: self.move_guard,
            idle: self.idle,
            parking_places: self.parking_places.clone(),
            allow_idle_mismatch: self.allow_idle_mismatch,
            bare_dispatch: self.bare.then(|| self.bare_dispatch.clone()),
            ..SimulationSpec::new(scenario, self.out.clone())
        }
    }
}

fn parse_idle_mode(s: &str) -> Result<d::IdleMode, String> {
    s.parse()
}

/// The action mask for learned policies, as `star sim` (and so train and eval) and
/// `star policy` take it.
#[derive(Debug, Clone, clap::Args)]
pub struct ReachMaskArgs {
    /// Action masking for learned policies: a vehicle may only be sent to its own region or
    /// to one whose nearest target edge it reaches within SECONDS at free flow (regions
    /// farther than the demand waits cannot pay). Default: every region.
    #[arg(long, value_name = "SECONDS")]
    pub reach_mask: Option<f64>,
    /// With --reach-mask: a vehicle whose chosen region is masked stays, instead of taking
    /// its best allowed region.
    #[arg(long, requires = "reach_mask")]
    pub reach_mask_stays: bool,
}

impl ReachMaskArgs {
    pub fn mask(&self) -> Option<star_policy::ReachMask> {
        self.reach_mask.map(|reach_s| star_policy::ReachMask {
            reach_s,
            masked_stays: self.reach_mask_stays,
        })
    }
}

pub fn run(command: SimCommand) -> anyhow::Result<()> {
    let SimCommand {
        sim: args,
        compare,
        forecast_checkpoint,
        dashboard,
    } = command;
    // Scraped for the bridge's steps, SUMO step time and the in-process services' RPCs.
    let _metrics = args.metrics.serve_in_background()?;
    let spec = args.spec();
    anyhow::ensure!(
        !compare.contains(&spec.policy),
        "--compare: {} is already the run's --policy",
        spec.policy
    );
    // A running policy service takes ĥ_t from its own forecaster (`star policy
    // --forecast-addr`); the run serves one only to its in-process policy.
    let forecast = if spec.services.forecast.is_some() || spec.services.policy.is_some() {
        ForecastChoice::Observed
    } else {
        ForecastChoice::from_flag(forecast_checkpoint.as_deref())
    };
    anyhow::ensure!(
        dashboard.is_none() || spec.redis_url.is_none(),
        "--dashboard follows the run on its in-process bus; to watch a run on Redis, run \
         `star dashboard --redis-url URL --run-id ID --net FILE` beside it"
    );
    let (report, watched) = simulate_watched(
        spec.clone(),
        args.policy_checkpoint.as_deref(),
        None,
        &forecast,
        dashboard,
    )?;
    let steps = report.steps.len();
    let finish = move || match watched {
        Some(live) => live.run_finished_then_wait(steps),
        None => Ok(()),
    };
    if compare.is_empty() {
        return finish();
    }
    let mut columns = vec![(spec.policy, report.metrics)];
    for &policy in &compare {
        println!("\n{policy} on the same scenario and seed:");
        let compared = SimulationSpec {
            policy,
            out: spec.out.join(policy.name()),
            ..spec.clone()
        };
        columns.push((policy, simulate(compared, None, None)?.metrics));
    }
    let named: Vec<(&str, &star_closed_loop::metrics::Metrics)> =
        columns.iter().map(|(p, m)| (p.name(), m)).collect();
    let compared: Vec<&str> = compare.iter().map(|p| p.name()).collect();
    println!(
        "\n{} and {} on the same scenario and seed {}:\n{}",
        spec.policy,
        compared.join(", "),
        spec.seed,
        star_closed_loop::metrics::Metrics::side_by_side(&named)
    );
    finish()
}

/// Runs one simulation, prints its summary and writes its outputs and plots; `learned`
/// replaces the policies loaded from `checkpoint` (a trainer's). ĥ_t is the observed h_t
/// unless the spec names a forecast service.
pub fn simulate(
    spec: SimulationSpec,
    checkpoint: Option<&Path>,
    learned: Learned,
) -> anyhow::Result<RunReport> {
    simulate_with_forecast(spec, checkpoint, learned, &ForecastChoice::Observed)
}

/// [`simulate`], with an STGCN served in-process as `forecast` chooses.
pub fn simulate_with_forecast(
    spec: SimulationSpec,
    checkpoint: Option<&Path>,
    learned: Learned,
    forecast: &ForecastChoice,
) -> anyhow::Result<RunReport> {
    Ok(simulate_watched(spec, checkpoint, learned, forecast, None)?.0)
}

/// [`simulate_with_forecast`], and with `dashboard` the run served live on the operator's
/// dashboard at that address (returned, still serving, once the run has ended).
pub fn simulate_watched(
    spec: SimulationSpec,
    checkpoint: Option<&Path>,
    learned: Learned,
    forecast: &ForecastChoice,
    dashboard: Option<std::net::SocketAddr>,
) -> anyhow::Result<(RunReport, Option<crate::dashboard::LiveDashboard>)> {
    crate::network::calibrate_on_first_use(&spec)?;
    let PreparedRun {
        mut simulation,
        learned,
        forecaster,
        notes,
    } = star_serving::prepare(spec, checkpoint, learned, forecast)?;
    for note in &notes {
        println!("{note}");
    }
    let (spec, inputs) = (simulation.spec(), simulation.inputs());
    println!(
        "scenario: {} ({})",
        inputs.scenario_name,
        inputs.net_file.display()
    );
    crate::network::print_network(&inputs.net, &inputs.regions)?;
    println!(
        "demand {:.0}-{:.0} s: {} ride requests, {} background vehicles, fleet of {} (policy {})",
        spec.begin_s,
        spec.end_s,
        simulation.requests().len(),
        simulation.background_vehicles(),
        spec.fleet,
        spec.policy
    );
    let (out, hours, bare) = (
        spec.out.clone(),
        (spec.end_s - spec.begin_s) / 3600.0,
        spec.bare_dispatch.is_some(),
    );
    let watched = match dashboard {
        Some(addr) => {
            let bus: std::sync::Arc<dyn star_events::EventBus> =
                std::sync::Arc::new(star_events::InProcessBus::new(star_events::DEFAULT_MAX_LEN));
            simulation = simulation.with_event_bus(bus.clone());
            let label = format!("{} (live)", simulation.spec().policy);
            Some(crate::dashboard::LiveDashboard::start(
                addr,
                bus,
                simulation.run_id(),
                &label,
                simulation.network_file(),
            )?)
        }
        None => None,
    };
    let report = simulation.run(serve_learned(learned))?;
    drop(forecaster);
    star_eval::plot::write_run_plots(&out, &report)?;
    println!("{}", report.metrics.table());
    if !bare {
        println!(
            "wall time {:.1} s ({:.1} s per simulated hour; SUMO stepping {:.1} s, dispatch {:.1} s, rebalance {:.1} s)",
            report.timing.total_s,
            report.timing.total_s / hours,
            report.timing.sumo_step_s,
            report.timing.dispatch_s,
            report.timing.rebalance_s
        );
        if let (Some(own), Some(sumo)) =
            (report.peak_rss_mib.loop_mib, report.peak_rss_mib.sumo_mib)
        {
            println!("peak memory {own:.0} MiB (this process), {sumo:.0} MiB (SUMO)");
        }
    }
    if report.dispatch_timed_out > 0 {
        println!(
            "{} dispatch calls ran out of time before their work limits: this run depends on the machine's speed (raise --dispatch-budget-ms to make it reproducible)",
            report.dispatch_timed_out
        );
    }
    println!("metrics: {}", out.join("metrics.json").display());
    Ok((report, watched))
}

/// `--policy`'s parser: its help lists the names, and the value is the one choice every
/// later step matches on.
fn policy_choice() -> impl clap::builder::TypedValueParser<Value = d::PolicyChoice> {
    use clap::builder::TypedValueParser as _;
    clap::builder::PossibleValuesParser::new(d::PolicyChoice::names())
        .try_map(|name| d::PolicyChoice::parse(&name))
}

fn parse_fleet_start(text: &str) -> Result<FleetStart, String> {
    FleetStart::ALL
        .into_iter()
        .find(|start| start.name() == text)
        .ok_or_else(|| {
            let names: Vec<&str> = FleetStart::ALL.iter().map(|s| s.name()).collect();
            format!("'{text}': expected one of {}", names.join(", "))
        })
}

fn parse_grid(text: &str) -> Result<(usize, usize), String> {
    let bad = || format!("expected AVENUESxSTREETS such as 8x24, got '{text}'");
    let (a, s) = text.split_once('x').ok_or_else(bad)?;
    Ok((
        a.trim().parse().map_err(|_| bad())?,
        s.trim().parse().map_err(|_| bad())?,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fleet_start_is_parsed_by_name_and_a_bad_one_lists_the_choices() {
        for start in FleetStart::ALL {
            assert_eq!(parse_fleet_start(start.name()), Ok(start));
        }
        let err = parse_fleet_start("depot").unwrap_err();
        assert!(
            err.contains("'depot'") && err.contains("pickups, dropoffs, uniform"),
            "{err}"
        );
    }
}
