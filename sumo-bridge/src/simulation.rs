//! A whole simulation as a library call: `Simulation::build(spec)?.run(hook)`.
//!
//! [`SimulationSpec`] says everything a run needs — the scenario (built-in grid, a user's
//! network and requests, or a named scenario), fleet, policy, limits, seed, window, stores and
//! service addresses. [`Simulation::build`] writes the scenario files into `OUT/scenario`
//! and derives the regions; [`Simulation::run`] starts the dispatcher and policy in-process
//! on loopback gRPC (unless the spec names running services), steps SUMO through the closed
//! loop and writes `metrics.json`, `steps.csv`, `trips.csv` (and `attention.csv` with
//! `explain`) into `OUT`. `star sim`, `train`, `eval`, `collect` and `network calibrate` are
//! this call with a spec built from their flags; an operator can embed it without the CLI:
//!
//! ```no_run
//! use star_sumo_bridge::catalog::Split;
//! use star_sumo_bridge::{ScenarioSource, Simulation, SimulationSpec};
//!
//! let scenario = ScenarioSource::Named {
//!     name: "lower-manhattan-weekday".into(),
//!     split: Split::Test,
//!     market_share: None,
//! };
//! let mut spec = SimulationSpec::new(scenario, "out/embedded");
//! spec.fleet = 100;
//! spec.policy = "none".into();
//! let report = Simulation::build(spec)?.run(None)?;
//! println!("service rate {:?}", report.metrics.service_rate);
//! # Ok::<(), anyhow::Error>(())
//! ```
use crate::catalog::{self, CatalogPaths, ResolvedScenario, Split};
use crate::closed_loop::{
    FleetPolicy, LoopConfig, LoopTiming, RunReport, ServiceClients, SimulationInputs, Sinks,
    run_episode,
};
use crate::demand::{self, DemandSpec, FleetSpec};
use crate::{GridSpec, RideRequest, Scenario, SumoInstall, load_person_requests};
use anyhow::Context as _;
use star_dispatcher::{Dispatcher, DispatcherService, SolverConfig};
use star_domain as d;
use star_events::{EventBus, InProcessBus, RECORDING_FILE, RecordingBus, RedisBus};
use star_policy::{PolicyService, Rebalancer};
use star_roadnet::{EdgeIdx, Regions, RoadNetwork};
use star_runtime::{LoopbackServer, ServerSettings, spawn_loopback_server};
use star_storage::Store;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// Events kept per run stream on Redis.
const EVENT_STREAM_MAX_LEN: usize = 100_000;

/// Where a run's world comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum ScenarioSource {
    /// The built-in Manhattan-like grid (`None`: the default size) with synthetic demand.
    Grid { size: Option<(usize, usize)> },
    /// A user's SUMO network and person file of ride requests.
    Files { net: PathBuf, requests: PathBuf },
    /// A named scenario of the catalog (`star scenario list`), generated on first use.
    Named {
        name: String,
        split: Split,
        market_share: Option<f64>,
    },
}

/// Where regions come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RegionsFrom {
    /// Demand for request files and named scenarios, the network for the built-in grid.
    Auto,
    /// k-means over the pickups known before the run.
    Demand,
    /// k-means over edge midpoints.
    Network,
}

impl RegionsFrom {
    pub fn parse(text: &str) -> Result<Self, String> {
        match text {
            "auto" => Ok(Self::Auto),
            "demand" => Ok(Self::Demand),
            "network" => Ok(Self::Network),
            other => Err(format!("expected auto, demand or network, got '{other}'")),
        }
    }
}

/// Running services to use instead of in-process ones.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ServiceAddrs {
    /// Dispatcher and policy go together (or neither, for in-process services).
    pub dispatcher: Option<String>,
    pub policy: Option<String>,
    /// Without a forecaster the state's ĥ_t is the observed h_t.
    pub forecast: Option<String>,
}

/// Where the fleet's taxis stand when the window begins (each on an edge drawn from the
/// known demand, [`SimulationSpec::known_pickups`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FleetStart {
    /// In proportion to pickups: where a perfect rebalancer would have put them, so a short
    /// window measures rebalancing just after one.
    #[default]
    Pickups,
    /// In proportion to drop-offs: where a fleet that has served without rebalancing stands.
    Dropoffs,
    /// Uniformly over the network's usable edges.
    Uniform,
}

impl FleetStart {
    pub const ALL: [Self; 3] = [Self::Pickups, Self::Dropoffs, Self::Uniform];

    pub fn name(self) -> &'static str {
        match self {
            Self::Pickups => "pickups",
            Self::Dropoffs => "dropoffs",
            Self::Uniform => "uniform",
        }
    }
}

/// Which end of a trip [`SimulationSpec::known_trip_ends`] takes.
#[derive(Debug, Clone, Copy)]
enum TripEnd {
    Pickup,
    Dropoff,
}

/// Everything a simulation run needs.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationSpec {
    pub scenario: ScenarioSource,
    /// A background route file instead of the generated `demand.background_per_hour`.
    pub background_file: Option<PathBuf>,
    pub regions_from: RegionsFrom,
    pub regions: usize,
    /// The regions a learned checkpoint was trained on, instead of deriving them, so that
    /// it means the same on any demand. Overrides `regions_from` and `regions`.
    pub checkpoint_regions: Option<CheckpointRegions>,
    pub region_seed: u64,
    pub fleet: usize,
    /// Where the taxis stand when the window begins.
    pub fleet_start: FleetStart,
    /// none, ha, random, gr, or a learned kind served through the [`PolicyHook`].
    pub policy: String,
    /// Simulated window, seconds.
    pub begin_s: f64,
    pub end_s: f64,
    /// Seed of everything random in the run (demand, fleet start, SUMO, random policy).
    pub seed: u64,
    /// Output directory (scenario files, metrics, SQLite store by default).
    pub out: PathBuf,
    /// Postgres URL (default: SQLite in `out`); Redis URL (default: an in-process bus).
    pub database_url: Option<String>,
    pub redis_url: Option<String>,
    pub services: ServiceAddrs,
    /// Synthetic demand of the built-in grid (requests and background per hour).
    pub demand: DemandSpec,
    /// C, W, T, N, Δt, the dispatch interval (1 s … Δt) and budget, and the reward's weights.
    pub params: d::StarParameters,
    /// Scales the planner's expected signal waits; `None`: the named scenario's calibration,
    /// else 1.
    pub signal_delay_scale: Option<f64>,
    /// Plan with free-flow travel times instead of SUMO's live ones.
    pub free_flow: bool,
    /// Ask the policy to explain its decisions (attention weights).
    pub explain: bool,
    /// The in-process policy service's action mask for learned policies
    /// (`star_policy::Rebalancer::with_reach_mask`); `None`: every region allowed.
    pub reach_mask: Option<star_policy::ReachMask>,
    /// The in-process policy service keeps a learned policy's vehicle in place unless its
    /// move brings it nearer an open request the rule counts (`star_policy::move_guard`);
    /// `None`: every move is driven.
    pub move_guard: Option<d::MoveGuardRule>,
    /// Run bare SUMO with this taxi dispatch algorithm instead of the closed loop.
    pub bare_dispatch: Option<String>,
    /// What idle fleet vehicles do (a declared assumption of the world).
    pub idle: d::IdleMode,
    /// Serve a learned checkpoint trained in another idle mode (the CLI refuses otherwise).
    pub allow_idle_mismatch: bool,
}

impl SimulationSpec {
    /// The defaults of `star sim`: one hour (08:00–09:00) of the built-in grid with 10 taxis
    /// and `ha`.
    pub fn new(scenario: ScenarioSource, out: impl Into<PathBuf>) -> Self {
        let params = d::StarParameters::default();
        Self {
            scenario,
            background_file: None,
            regions_from: RegionsFrom::Auto,
            regions: Regions::DEFAULT_COUNT,
            checkpoint_regions: None,
            region_seed: 0,
            fleet: 10,
            fleet_start: FleetStart::Pickups,
            policy: "ha".to_owned(),
            begin_s: 28_800.0,
            end_s: 32_400.0,
            seed: 0,
            out: out.into(),
            database_url: None,
            redis_url: None,
            services: ServiceAddrs::default(),
            demand: DemandSpec::default(),
            params,
            signal_delay_scale: None,
            free_flow: false,
            explain: false,
            reach_mask: None,
            move_guard: None,
            bare_dispatch: None,
            idle: d::IdleMode::ParkAnywhere,
            allow_idle_mismatch: false,
        }
    }

    /// `database_url`, else SQLite in `out`.
    pub fn database_url_or_default(&self) -> String {
        self.database_url
            .clone()
            .unwrap_or_else(|| format!("sqlite://{}", self.out.join("star.sqlite").display()))
    }

    fn request_file(&self) -> Option<&PathBuf> {
        match &self.scenario {
            ScenarioSource::Files { requests, .. } => Some(requests),
            _ => None,
        }
    }

    /// Checks the spec; errors name the `star sim` flag of the offending field.
    pub fn validate(&self) -> anyhow::Result<()> {
        anyhow::ensure!(
            self.begin_s.is_finite()
                && self.end_s.is_finite()
                && 0.0 <= self.begin_s
                && self.begin_s < self.end_s,
            "--begin/--end: need 0 <= begin < end, got {} and {}",
            self.begin_s,
            self.end_s
        );
        anyhow::ensure!(self.fleet > 0, "--fleet: need at least one vehicle");
        anyhow::ensure!(
            self.bare_dispatch.is_none() || self.idle == d::IdleMode::ParkAnywhere,
            "--idle {}: bare SUMO runs park idle taxis where they stand (its own idle algorithm); \
             other idle modes need the closed loop",
            self.idle
        );
        let limits = &self.params.limits;
        anyhow::ensure!(limits.capacity > 0, "--capacity: need at least one seat");
        let co2 = self.params.co2_reward_weight_per_kg;
        anyhow::ensure!(
            co2.is_finite() && co2 >= 0.0,
            "--co2-reward-weight (or --eco-weight): need a non-negative number, got {co2}"
        );
        let credit = self.params.passenger_credit_kg;
        anyhow::ensure!(
            credit.is_finite() && credit >= 0.0,
            "--passenger-credit: need a non-negative number of kg, got {credit}"
        );
        anyhow::ensure!(
            credit == 0.0 || co2 > 0.0,
            "--passenger-credit: credits a CO2 price, so it needs --reward eco (or --co2-reward-weight)"
        );
        for (flag, v) in [
            ("--max-wait", limits.max_wait_s),
            ("--max-delay", limits.max_detour_s),
            ("--idle-threshold", self.params.rebalance_idle_threshold_s),
        ] {
            anyhow::ensure!(
                v.is_finite() && v >= 0.0,
                "{flag}: need a non-negative number of seconds, got {v}"
            );
        }
        anyhow::ensure!(
            self.demand.background_per_hour.is_finite() && self.demand.background_per_hour >= 0.0,
            "--background-per-hour: need a non-negative rate"
        );
        if let Some(scale) = self.signal_delay_scale {
            anyhow::ensure!(
                scale.is_finite() && scale >= 0.0,
                "--signal-delay-scale: need a non-negative factor, got {scale}"
            );
        }
        if let Some(mask) = &self.reach_mask {
            mask.validate().map_err(anyhow::Error::msg)?;
        }
        let step_s = self.params.step_s;
        anyhow::ensure!(
            self.params.dispatch_interval_s.is_finite()
                && (1.0..=step_s).contains(&self.params.dispatch_interval_s),
            "--dispatch-interval: need 1 to {step_s} seconds, got {}",
            self.params.dispatch_interval_s
        );
        Ok(())
    }

    /// The signal-wait scale of the run on `net`: the spec's, else the named scenario's
    /// calibrated one, the built-in grid's ([`GridSpec::SIGNAL_DELAY_SCALE`]), or for a
    /// user's network its cached calibration ([`catalog::network_signal_delay_scale`]; 1,
    /// the static programs' waits, until it has one).
    pub fn signal_delay_scale(&self, net: &RoadNetwork) -> anyhow::Result<f64> {
        if let Some(scale) = self.signal_delay_scale {
            return Ok(scale);
        }
        let paths = CatalogPaths::from_env();
        match &self.scenario {
            ScenarioSource::Named { name, .. } => Ok(catalog::signal_delay_scale(&paths, name)?),
            ScenarioSource::Grid { .. } => Ok(GridSpec::SIGNAL_DELAY_SCALE),
            ScenarioSource::Files { .. } => {
                Ok(catalog::network_signal_delay_scale(&paths, &net.fingerprint())?.unwrap_or(1.0))
            }
        }
    }

    /// The files of a named scenario for this run (`None` for the others).
    fn resolve_named(&self) -> anyhow::Result<Option<ResolvedScenario>> {
        let ScenarioSource::Named {
            name,
            split,
            market_share,
        } = &self.scenario
        else {
            return Ok(None);
        };
        let resolved = catalog::resolve(
            &CatalogPaths::from_env(),
            name,
            *split,
            self.seed,
            self.begin_s,
            self.end_s,
            *market_share,
        )
        .with_context(|| format!("--scenario {name}"))?;
        Ok(Some(resolved))
    }

    /// The road network of the run (built into `dir` for the grid), with its signal scale.
    fn network(
        &self,
        named: Option<&ResolvedScenario>,
        sumo: Option<&SumoInstall>,
        dir: &Path,
    ) -> anyhow::Result<Scenario> {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let net = match (&self.scenario, named) {
            (_, Some(n)) => Some(&n.net),
            (ScenarioSource::Files { net, .. }, None) => Some(net),
            _ => None,
        };
        let mut scenario = match net {
            Some(net) => Scenario::from_network_file(net)?,
            None => {
                let sumo = sumo.context("the built-in scenario needs SUMO's netgenerate")?;
                let mut grid = GridSpec::default();
                if let ScenarioSource::Grid {
                    size: Some((avenues, streets)),
                } = self.scenario
                {
                    (grid.avenues, grid.streets) = (avenues, streets);
                }
                Scenario::default_grid(sumo, &grid, dir).with_context(|| {
                    format!("failed to build the default scenario in {}", dir.display())
                })?
            }
        };
        let scale = self.signal_delay_scale(&scenario.network)?;
        scenario.network = scenario.network.with_signal_delay_scale(scale);
        Ok(scenario)
    }

    /// Where demand is known to appear before the run, as pickup edges: a named scenario's
    /// train split; else the requests of the request file that depart before the window (the
    /// history an operator has), or the window's own when the file has none before it; for
    /// the built-in grid the hour before the window of the same seed's demand.
    fn known_pickups(
        &self,
        net: &RoadNetwork,
        named: Option<&ResolvedScenario>,
        window: Option<&[RideRequest]>,
    ) -> anyhow::Result<Vec<EdgeIdx>> {
        self.known_trip_ends(net, named, window, TripEnd::Pickup)
    }

    /// The pickup or drop-off edges of the demand [`Self::known_pickups`] describes.
    fn known_trip_ends(
        &self,
        net: &RoadNetwork,
        named: Option<&ResolvedScenario>,
        window: Option<&[RideRequest]>,
        end: TripEnd,
    ) -> anyhow::Result<Vec<EdgeIdx>> {
        let edge_of = |r: RideRequest| match end {
            TripEnd::Pickup => r.from_edge,
            TripEnd::Dropoff => r.to_edge,
        };
        let edges: Vec<String> = match (named, self.request_file()) {
            (Some(n), _) => match end {
                TripEnd::Pickup => n.region_pickups.clone(),
                TripEnd::Dropoff => n.region_dropoffs.clone(),
            },
            (None, Some(file)) => {
                let before = load_person_requests(file, Some((0.0, self.begin_s)))?;
                if before.is_empty() {
                    window
                        .unwrap_or_default()
                        .iter()
                        .cloned()
                        .map(edge_of)
                        .collect()
                } else {
                    before.into_iter().map(edge_of).collect()
                }
            }
            (None, None) => {
                let spec = DemandSpec {
                    seed: self.seed,
                    ..self.demand.clone()
                };
                demand::generate_requests(
                    net,
                    &spec,
                    (self.begin_s - 3600.0).max(0.0),
                    self.begin_s,
                )
                .into_iter()
                .map(edge_of)
                .collect()
            }
        };
        Ok(edges.iter().filter_map(|e| net.edge_idx(e).ok()).collect())
    }

    /// The edges the fleet's taxis start on (drawn from, one per taxi; empty: uniform over
    /// the network), by [`Self::fleet_start`].
    fn fleet_start_edges(
        &self,
        net: &RoadNetwork,
        named: Option<&ResolvedScenario>,
        window: &[RideRequest],
        pickups: &[EdgeIdx],
    ) -> anyhow::Result<Vec<EdgeIdx>> {
        Ok(match self.fleet_start {
            FleetStart::Pickups => pickups.to_vec(),
            FleetStart::Dropoffs => {
                self.known_trip_ends(net, named, Some(window), TripEnd::Dropoff)?
            }
            FleetStart::Uniform => Vec::new(),
        })
    }

    /// The run's regions, knowing where demand appears.
    fn build_regions(&self, net: &RoadNetwork, pickups: &[EdgeIdx]) -> anyhow::Result<Regions> {
        if let Some(given) = &self.checkpoint_regions {
            anyhow::ensure!(
                given.network == net.fingerprint(),
                "--policy-checkpoint: trained on network {}, but this scenario's network is {} \
                 (a checkpoint serves the network it was trained on)",
                given.network,
                net.fingerprint()
            );
            let points: Vec<star_roadnet::Point> = given
                .centroids
                .iter()
                .map(|c| star_roadnet::Point { x: c[0], y: c[1] })
                .collect();
            return Ok(Regions::around(net, &points)
                .context("--policy-checkpoint: its region centroids")?
                .with_demand(net, pickups));
        }
        if self.regions_from_demand() {
            Regions::from_demand(net, pickups, self.regions, self.region_seed)
                .context("--regions-from demand")
        } else {
            Ok(Regions::kmeans(net, self.regions, self.region_seed)?.with_demand(net, pickups))
        }
    }

    /// K-means over the known pickups (else over the network's edges), unless a checkpoint's
    /// regions are given.
    fn regions_from_demand(&self) -> bool {
        match self.regions_from {
            RegionsFrom::Demand => true,
            RegionsFrom::Network => false,
            RegionsFrom::Auto => !matches!(self.scenario, ScenarioSource::Grid { .. }),
        }
    }

    /// The run's network (built into `OUT/scenario`) and its regions, as the run will have
    /// them, without writing the run's demand (what a trainer needs before its episodes).
    pub fn network_and_regions(&self) -> anyhow::Result<(Arc<RoadNetwork>, Regions)> {
        let known = self.scenario_before_the_run(&self.out.join("scenario"))?;
        Ok((Arc::new(known.scenario.network), known.regions))
    }

    /// The scenario's network (built into `dir` for the grid), the pickups known before the
    /// window and the regions they give: what the run will have, without its demand.
    fn scenario_before_the_run(&self, dir: &Path) -> anyhow::Result<KnownScenario> {
        let sumo = SumoInstall::from_env()?;
        let named = self.resolve_named()?;
        let scenario = self.network(named.as_ref(), Some(&sumo), dir)?;
        let window = Some((self.begin_s, self.end_s));
        let requests = match (&named, self.request_file()) {
            (Some(n), _) => Some(load_person_requests(&n.requests, window)?),
            (None, Some(file)) => Some(load_person_requests(file, window)?),
            (None, None) => None,
        };
        let pickups = self.known_pickups(&scenario.network, named.as_ref(), requests.as_deref())?;
        let regions = self.build_regions(&scenario.network, &pickups)?;
        Ok(KnownScenario {
            name: named.map_or_else(|| scenario.name.clone(), |n| n.name),
            scenario,
            pickups,
            regions,
        })
    }
}

/// [`SimulationSpec::scenario_before_the_run`]: the scenario's name as runs record it, its
/// network, the pickups known before the window and the regions.
struct KnownScenario {
    name: String,
    scenario: Scenario,
    pickups: Vec<EdgeIdx>,
    regions: Regions,
}

/// What the services of a run need of its scenario, written by [`SimulationSpec::materialize`]
/// as `scenario.json` beside the files it names (paths relative to that folder), so that a
/// dispatcher, policy, forecaster or trainer started elsewhere (a container, a pod) serves
/// exactly the network and regions the run has (`--scenario-from DIR`).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ScenarioManifest {
    /// The scenario's name as runs record it (`grid-8x24`, `lower-manhattan-weekday`, the
    /// network file's name): what `star trainer policy --scenario` selects.
    pub name: String,
    /// The SUMO network.
    pub net: PathBuf,
    /// The planner's signal-wait scale the run plans with (the dispatcher must use it too).
    pub signal_delay_scale: f64,
    /// K and the k-means seed.
    pub regions: usize,
    pub region_seed: u64,
    /// Regions by k-means over these pickups (`true`) or over the network's edges.
    pub regions_from_demand: bool,
    /// The pickups known before the run, as a SUMO person file (`--region-pickups`): what
    /// demand regions are clustered from, and what marks the regions where requests appear.
    pub region_pickups: PathBuf,
    /// The network's and the regions' fingerprints, to check a reload against.
    pub network_fingerprint: String,
    pub regions_fingerprint: String,
}

impl ScenarioManifest {
    pub const FILE: &'static str = "scenario.json";

    /// Reads `DIR/scenario.json`.
    pub fn read(dir: &Path) -> anyhow::Result<Self> {
        let file = dir.join(Self::FILE);
        let text = std::fs::read_to_string(&file).with_context(|| {
            format!(
                "cannot read {} (write it with `star scenario materialize`)",
                file.display()
            )
        })?;
        serde_json::from_str(&text)
            .with_context(|| format!("{}: not a scenario manifest", file.display()))
    }

    /// The manifest's network and regions, rebuilt from its files and checked against the
    /// fingerprints it recorded (a file changed since it was written is an error).
    pub fn load(&self, dir: &Path) -> anyhow::Result<(RoadNetwork, Regions)> {
        let file = dir.join(Self::FILE);
        let net = RoadNetwork::load(dir.join(&self.net))?
            .with_signal_delay_scale(self.signal_delay_scale);
        anyhow::ensure!(
            net.fingerprint() == self.network_fingerprint,
            "{}: the network {} is {}, not the {} it was written with",
            file.display(),
            self.net.display(),
            net.fingerprint(),
            self.network_fingerprint
        );
        let pickups: Vec<EdgeIdx> = load_person_requests(&dir.join(&self.region_pickups), None)?
            .iter()
            .filter_map(|r| net.edge_idx(&r.from_edge).ok())
            .collect();
        let regions = if self.regions_from_demand {
            Regions::from_demand(&net, &pickups, self.regions, self.region_seed)?
        } else {
            Regions::kmeans(&net, self.regions, self.region_seed)?.with_demand(&net, &pickups)
        };
        anyhow::ensure!(
            regions.fingerprint(&net) == self.regions_fingerprint,
            "{}: its regions came out as {}, not the {} it was written with",
            file.display(),
            regions.fingerprint(&net),
            self.regions_fingerprint
        );
        Ok((net, regions))
    }
}

impl SimulationSpec {
    /// Writes what the services of this run need into `dir`: the network, the pickups its
    /// regions come from, and [`ScenarioManifest`] as `scenario.json`. The regions do not
    /// depend on the seed (named scenarios take them from the train split, request files
    /// from the requests before the window, the built-in grid from its network), so one
    /// manifest serves every run of the scenario and window.
    pub fn materialize(&self, dir: &Path) -> anyhow::Result<ScenarioManifest> {
        self.validate()?;
        let KnownScenario {
            name,
            scenario,
            pickups,
            regions,
        } = self.scenario_before_the_run(dir)?;
        let net_name = PathBuf::from(
            scenario
                .net_file
                .file_name()
                .context("the scenario's network has no file name")?,
        );
        let net_copy = dir.join(&net_name);
        if scenario.net_file != net_copy {
            // A copy written before (by another materialize) is replaced, and the copy is
            // the writer's even when the source is read-only (shared data often is).
            let copy = || -> std::io::Result<()> {
                if net_copy.exists() {
                    std::fs::remove_file(&net_copy)?;
                }
                std::fs::copy(&scenario.net_file, &net_copy)?;
                let mut permissions = std::fs::metadata(&net_copy)?.permissions();
                #[allow(clippy::permissions_set_readonly_false)]
                permissions.set_readonly(false);
                std::fs::set_permissions(&net_copy, permissions)
            };
            copy().with_context(|| {
                format!(
                    "cannot copy {} to {}",
                    scenario.net_file.display(),
                    net_copy.display()
                )
            })?;
        }
        let net = &scenario.network;
        let pickup_requests: Vec<RideRequest> = pickups
            .iter()
            .enumerate()
            .map(|(i, &e)| {
                let edge = net.edge(e).id.clone();
                RideRequest {
                    id: format!("pickup{i}"),
                    depart_s: 0.0,
                    from_edge: edge.clone(),
                    depart_pos_m: 0.0,
                    to_edge: edge,
                }
            })
            .collect();
        let region_pickups = PathBuf::from("region-pickups.person.xml");
        crate::demand::write_person_file(&dir.join(&region_pickups), &pickup_requests)?;
        let manifest = ScenarioManifest {
            name,
            net: net_name,
            signal_delay_scale: net.signal_delay_scale(),
            regions: regions.count(),
            region_seed: self.region_seed,
            regions_from_demand: self.checkpoint_regions.is_none() && self.regions_from_demand(),
            region_pickups,
            network_fingerprint: net.fingerprint(),
            regions_fingerprint: regions.fingerprint(net),
        };
        let json = serde_json::to_string_pretty(&manifest)?;
        star_runtime::write_by_rename(&dir.join(ScenarioManifest::FILE), |partial| {
            std::fs::write(partial, &json)
                .with_context(|| format!("cannot write {}", partial.display()))
        })?;
        Ok(manifest)
    }
}

/// The network (its fingerprint) and the region centroids a learned checkpoint was trained
/// on (`PolicyMeta::serves_on`).
#[derive(Debug, Clone, PartialEq)]
pub struct CheckpointRegions {
    pub network: String,
    pub centroids: Vec<[f64; 2]>,
}

/// Customises the in-process policy service before it starts (a caller adds the learned
/// policies it serves; a trainer its own, whose checkpoint it updates between episodes).
pub type PolicyHook = Box<dyn FnOnce(Rebalancer) -> Rebalancer + Send>;

/// A simulation whose scenario files are written and whose regions are derived.
#[derive(Debug)]
pub struct Simulation {
    spec: SimulationSpec,
    sumo: SumoInstall,
    inputs: SimulationInputs,
    requests: Vec<RideRequest>,
    background: usize,
    envelope_check: Option<star_domain::EnvelopeCheck>,
    run: d::RunId,
    event_bus: Option<Arc<dyn EventBus>>,
}

impl Simulation {
    /// Validates `spec`, resolves its scenario and writes the run's files into `OUT/scenario`.
    pub fn build(spec: SimulationSpec) -> anyhow::Result<Self> {
        spec.validate()?;
        let sumo = SumoInstall::from_env()?;
        let dir = spec.out.join("scenario");
        let named = spec.resolve_named()?;
        let scenario = spec.network(named.as_ref(), Some(&sumo), &dir)?;
        if let (Some(n), ScenarioSource::Named { split, .. }) = (&named, &spec.scenario) {
            println!(
                "scenario {} ({} split, day {}): {}",
                n.name,
                split.name(),
                n.day,
                n.requests.display()
            );
        }
        let demand_spec = DemandSpec {
            seed: spec.seed,
            ..spec.demand.clone()
        };
        let window = (spec.begin_s, spec.end_s);
        let request_file = named.as_ref().map(|n| &n.requests).or(spec.request_file());
        let mut requests: Vec<RideRequest> = match request_file {
            Some(file) => load_person_requests(file, Some(window))?,
            None => demand::generate_requests(&scenario.network, &demand_spec, window.0, window.1),
        };
        // SUMO reads route files in departure order.
        requests.sort_by(|a, b| a.depart_s.total_cmp(&b.depart_s));
        let background_file = spec
            .background_file
            .clone()
            .or_else(|| named.as_ref().and_then(|n| n.background.clone()));
        let background = match &background_file {
            Some(_) => Vec::new(),
            None => {
                demand::generate_background(&scenario.network, &demand_spec, window.0, window.1)
            }
        };
        let pickups = spec.known_pickups(&scenario.network, named.as_ref(), Some(&requests))?;
        let fleet_file = dir.join("fleet.rou.xml");
        demand::write_fleet_file(
            &fleet_file,
            &scenario.network,
            &FleetSpec {
                size: spec.fleet,
                capacity: spec.params.limits.capacity,
                depart_s: spec.begin_s,
                seed: spec.seed,
                start_edges: spec.fleet_start_edges(
                    &scenario.network,
                    named.as_ref(),
                    &requests,
                    &pickups,
                )?,
            },
        )?;
        let mut route_files = vec![fleet_file];
        let mut background_count = background.len();
        if let Some(file) = &background_file {
            background_count = count_background_vehicles(file, window.0, window.1)?;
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
        let regions = Arc::new(spec.build_regions(&scenario.network, &pickups)?);
        let net = Arc::new(scenario.network);
        let inputs = SimulationInputs {
            net,
            regions,
            net_file: scenario.net_file,
            route_files,
            fleet: demand::fleet_ids(spec.fleet),
            scenario_name: named.map_or(scenario.name, |n| n.name),
        };
        let run = run_id(&spec, &inputs.scenario_name);
        Ok(Self {
            spec,
            sumo,
            inputs,
            requests,
            background: background_count,
            envelope_check: None,
            run,
            event_bus: None,
        })
    }

    /// The id the run's transitions and events are logged under.
    pub fn run_id(&self) -> &d::RunId {
        &self.run
    }

    /// The SUMO network file the run simulates.
    pub fn network_file(&self) -> &Path {
        &self.inputs.net_file
    }

    /// Publishes the run's events on `bus` (instead of the spec's Redis or a private
    /// in-process bus): how a caller in the same process follows the run as it goes.
    pub fn with_event_bus(mut self, bus: Arc<dyn EventBus>) -> Self {
        self.event_bus = Some(bus);
        self
    }

    pub fn spec(&self) -> &SimulationSpec {
        &self.spec
    }

    /// The network, regions and files the run uses.
    pub fn inputs(&self) -> &SimulationInputs {
        &self.inputs
    }

    /// The ride requests of the window, in departure order.
    pub fn requests(&self) -> &[RideRequest] {
        &self.requests
    }

    /// Background vehicles departing in the window.
    pub fn background_vehicles(&self) -> usize {
        self.background
    }

    /// The ride requests of the run's window and its fleet, as a learned policy's training
    /// envelope is checked against.
    pub fn conditions(&self) -> star_domain::RunConditions {
        star_domain::RunConditions {
            scenario: self.inputs.scenario_name.clone(),
            begin_s: self.spec.begin_s,
            end_s: self.spec.end_s,
            fleet: self.spec.fleet,
            requests: self.requests.len(),
            idle: self.spec.idle,
        }
    }

    /// The same simulation, recording in its metrics.json where it stands against the
    /// training envelope of the learned policy it serves.
    pub fn with_envelope_check(mut self, check: star_domain::EnvelopeCheck) -> Self {
        self.envelope_check = Some(check);
        self
    }

    /// The same simulation asking the forecast service at `url` for ĥ_t (one started for
    /// the run, on its network and regions).
    pub fn with_forecast_addr(mut self, url: String) -> Self {
        self.spec.services.forecast = Some(url);
        self
    }

    /// Runs the closed loop (or bare SUMO with `bare_dispatch`) and writes the outputs.
    /// `hook` customises the in-process policy service (e.g. adds learned policies).
    pub fn run(self, hook: Option<PolicyHook>) -> anyhow::Result<RunReport> {
        let mut report = match &self.spec.bare_dispatch {
            Some(algo) => self.bare_sumo(&self.sumo, algo)?,
            None => self.closed_loop(&self.sumo, hook)?,
        };
        report.fleet_start = self.spec.fleet_start;
        report.training_envelope = self.envelope_check.clone();
        if self.spec.services.policy.is_none() {
            report.reach_mask_s = self.spec.reach_mask.map(|m| m.reach_s);
            report.reach_mask_stays = self.spec.reach_mask.is_some_and(|m| m.masked_stays);
            report.move_guard = self.spec.move_guard;
        }
        write_outputs(&self.spec.out, &report)?;
        Ok(report)
    }

    fn closed_loop(
        &self,
        sumo: &SumoInstall,
        hook: Option<PolicyHook>,
    ) -> anyhow::Result<RunReport> {
        let spec = &self.spec;
        let inputs = &self.inputs;
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .enable_all()
            .build()?;
        // The loop itself runs on this thread (its TraCI calls block); the services and
        // clients run on the runtime's workers.
        runtime.block_on(async {
            let (servers, (dispatcher_url, policy_url)) =
                match (&spec.services.dispatcher, &spec.services.policy) {
                    (Some(d), Some(p)) => (None, (d.clone(), p.clone())),
                    (None, None) => {
                        let (d, p) = loopback_services(inputs, spec, hook).await?;
                        let urls = (d.url(), p.url());
                        (Some((d, p)), urls)
                    }
                    _ => anyhow::bail!(
                        "--dispatcher-addr and --policy-addr go together (or neither, for in-process services)"
                    ),
                };
            let mut clients = ServiceClients::connect(&dispatcher_url, &policy_url).await?;
            if let Some(url) = &spec.services.forecast {
                clients = clients.with_forecast(url).await?;
            }
            let database_url = spec.database_url_or_default();
            let store = Store::connect(&database_url).await?;
            let bus: Arc<dyn EventBus> = match (&self.event_bus, &spec.redis_url) {
                (Some(bus), _) => bus.clone(),
                (None, Some(url)) => Arc::new(RedisBus::connect(url, EVENT_STREAM_MAX_LEN).await?),
                (None, None) => Arc::new(InProcessBus::new(EVENT_STREAM_MAX_LEN)),
            };
            // Every run keeps its events beside its metrics, so any run can be replayed.
            let recording = RecordingBus::create(bus, &spec.out.join(RECORDING_FILE))?;
            let sinks = Sinks {
                store,
                bus: Arc::new(recording.clone()),
            };
            let mut cfg = LoopConfig::new(FleetPolicy::parse(&spec.policy), spec.begin_s, spec.end_s, spec.seed);
            cfg.params = spec.params.clone();
            cfg.live_travel_times = !spec.free_flow;
            cfg.explain = spec.explain;
            cfg.reach_mask = spec.reach_mask;
            cfg.idle = spec.idle;
            if matches!(cfg.policy, FleetPolicy::Oracle { .. }) {
                // The yardstick alone is told the run's demand (sorted: SUMO's order).
                cfg.upcoming_requests = self
                    .requests
                    .iter()
                    .filter_map(|r| {
                        Some(crate::closed_loop::oracle::UpcomingRequest {
                            depart_s: r.depart_s,
                            pickup: inputs.net.edge_idx(&r.from_edge).ok()?,
                            dropoff: inputs.net.edge_idx(&r.to_edge).ok()?,
                        })
                    })
                    .collect();
            }
            let run = self.run.clone();
            println!(
                "run {run}: transitions to {}",
                star_domain::redact_url(&database_url)
            );
            let bar = indicatif::ProgressBar::new((spec.end_s - spec.begin_s) as u64);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:40}] {pos}/{len} simulated s  {msg}",
                )
                .expect("valid template")
                .progress_chars("=> "),
            );
            let report = run_episode(sumo, inputs, &cfg, &mut clients, &sinks, run, Some(&bar)).await;
            bar.finish_and_clear();
            if let Err(e) = recording.finish() {
                tracing::warn!("the run's event recording is incomplete: {e}");
            }
            if let Some((d, p)) = servers {
                d.stop().await?;
                p.stop().await?;
            }
            Ok(report?)
        })
    }

    fn bare_sumo(&self, sumo: &SumoInstall, algo: &str) -> anyhow::Result<RunReport> {
        let spec = &self.spec;
        let inputs = &self.inputs;
        let tripinfo = spec.out.join("bare-tripinfo.xml");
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
                &spec.begin_s.to_string(),
                "--end",
                &spec.end_s.to_string(),
                "--step-length",
                "1",
            ])
            .args([
                "--seed",
                &(spec.seed % i32::MAX as u64).to_string(),
                "--device.taxi.dispatch-algorithm",
                algo,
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
        let hours = (spec.end_s - spec.begin_s) / 3600.0;
        println!(
            "bare sumo: {wall:.2} s wall for {hours:.2} simulated h ({:.2} s per simulated hour)",
            wall / hours
        );
        std::fs::write(
            spec.out.join("bare.json"),
            format!("{{\"wall_s\": {wall:.3}, \"simulated_h\": {hours:.4}}}\n"),
        )?;
        // Direct ride times as the bridge computes them (free flow): bare SUMO has no TraCI
        // to ask for its own estimate.
        let free_flow =
            star_roadnet::LazyTravelTimes::new(Arc::clone(&inputs.net), inputs.net.free_flow());
        let direct: std::collections::HashMap<String, f64> = self
            .requests
            .iter()
            .filter_map(|r| {
                let from = inputs.net.edge_idx(&r.from_edge).ok()?;
                let to = inputs.net.edge_idx(&r.to_edge).ok()?;
                let t = inputs
                    .net
                    .travel_time(&free_flow, (from, r.depart_pos_m), (to, 0.0))?;
                Some((r.id.clone(), t))
            })
            .collect();
        let measurements = crate::tripinfo::measurements(
            &tripinfo,
            &inputs.fleet,
            &direct,
            spec.params.limits.max_wait_s,
        )?;
        Ok(RunReport {
            run: format!("bare-{algo}-s{}", spec.seed),
            scenario: inputs.scenario_name.clone(),
            network: inputs.net.fingerprint(),
            regions: inputs.regions.fingerprint(&inputs.net),
            policy: format!("sumo-{algo}"),
            seed: spec.seed,
            begin_s: spec.begin_s,
            end_s: spec.end_s,
            metrics: crate::metrics::Metrics::compute(&measurements),
            timing: LoopTiming {
                total_s: wall,
                sumo_step_s: wall,
                ..Default::default()
            },
            dispatch_failures: 0,
            dispatch_timed_out: 0,
            rebalance_fallbacks: 0,
            forecast_fallbacks: 0,
            reach_mask_s: None,
            reach_mask_stays: false,
            move_guard: None,
            training_envelope: None,
            fleet_start: Default::default(),
            idle_mode: spec.idle,
            held_back_writes_max: 0,
            failed_write_attempts: 0,
            rejected_still_in_sumo: 0,
            steps: Vec::new(),
            trips: Vec::new(),
            attention: Vec::new(),
        })
    }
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
async fn loopback_services(
    inputs: &SimulationInputs,
    spec: &SimulationSpec,
    hook: Option<PolicyHook>,
) -> anyhow::Result<(LoopbackServer, LoopbackServer)> {
    let budget = spec.params.dispatch_budget();
    let config = SolverConfig {
        shared_trips_per_vehicle: spec.params.dispatch_shared_trips_per_vehicle,
        ilp_max_nodes: spec.params.dispatch_ilp_max_nodes,
        ..SolverConfig::default()
    };
    let dispatcher = Dispatcher::new(Arc::clone(&inputs.net), config, budget);
    let dispatcher = spawn_loopback_server(
        tonic::service::Routes::new(DispatcherService::new(Arc::new(dispatcher)).into_server()),
        &[star_dispatcher::SERVICE_NAME],
        ServerSettings::default(),
    )
    .await?;
    let mut rebalancer = Rebalancer::new(Arc::clone(&inputs.net), Arc::clone(&inputs.regions))
        .with_reach_mask(spec.reach_mask)
        .with_move_guard(spec.move_guard);
    if let Some(hook) = hook {
        rebalancer = hook(rebalancer);
    }
    let policy = spawn_loopback_server(
        tonic::service::Routes::new(PolicyService::new(Arc::new(rebalancer)).into_server()),
        &[star_policy::SERVICE_NAME],
        ServerSettings::default(),
    )
    .await?;
    Ok((dispatcher, policy))
}

fn run_id(spec: &SimulationSpec, scenario: &str) -> d::RunId {
    let millis = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis());
    // Milliseconds plus the process id keep concurrent runs apart.
    d::RunId(format!(
        "{scenario}-{}-s{}-{millis}-{}",
        spec.policy,
        spec.seed,
        std::process::id()
    ))
}

/// metrics.json, steps.csv, trips.csv and (with attention records) attention.csv.
fn write_outputs(out: &Path, report: &RunReport) -> anyhow::Result<()> {
    let json = serde_json::to_string_pretty(report)?;
    std::fs::write(out.join("metrics.json"), json + "\n")
        .with_context(|| format!("cannot write {}", out.join("metrics.json").display()))?;
    crate::metrics::write_steps_csv(out, &report.steps)?;
    let mut trips =
        String::from("request,wait_s,planned_wait_s,ride_s,direct_s,direct_free_flow_s,delay_s\n");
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
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spec_is_checked_field_by_field() {
        let ok = SimulationSpec::new(ScenarioSource::Grid { size: None }, "out/x");
        assert!(ok.validate().is_ok());
        let bad = |f: &dyn Fn(&mut SimulationSpec)| {
            let mut s = ok.clone();
            f(&mut s);
            s.validate().unwrap_err().to_string()
        };
        assert!(bad(&|s| s.end_s = s.begin_s).contains("--begin/--end"));
        assert!(bad(&|s| s.fleet = 0).contains("--fleet"));
        assert!(bad(&|s| s.params.limits.max_wait_s = f64::NAN).contains("--max-wait"));
        assert!(bad(&|s| s.params.dispatch_interval_s = 91.0).contains("--dispatch-interval"));
        assert!(bad(&|s| s.signal_delay_scale = Some(-1.0)).contains("--signal-delay-scale"));
    }

    #[test]
    fn regions_come_from_demand_except_on_the_grid_by_default() {
        assert_eq!(RegionsFrom::parse("auto"), Ok(RegionsFrom::Auto));
        assert!(RegionsFrom::parse("zones").is_err());
    }
}
