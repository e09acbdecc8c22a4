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
//! spec.policy = star_domain::PolicyChoice::NONE;
//! let report = Simulation::build(spec)?.run(None)?;
//! println!("service rate {:?}", report.metrics.service_rate);
//! # Ok::<(), anyhow::Error>(())
//! ```

mod bare;
mod manifest;
mod outputs;
mod resolve;
mod run;
mod spec;

use bare::count_background_vehicles;
pub use manifest::ScenarioManifest;
// Where the taxis stand when the window begins: the loop reports it, so it is defined there.
use resolve::KnownScenario;
pub use star_closed_loop::FleetStart;

use crate::catalog::{self, CatalogPaths, ResolvedScenario, Split};
use crate::closed_loop::{
    LoopConfig, LoopTiming, RunReport, ServiceClients, SimulationInputs, Sinks, run_episode,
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
    pub fn parse(text: &str) -> Result<Self, d::ParseError> {
        match text {
            "auto" => Ok(Self::Auto),
            "demand" => Ok(Self::Demand),
            "network" => Ok(Self::Network),
            other => Err(d::ParseError::one_of(&["auto", "demand", "network"], other)),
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
    /// none, ha, random, gr, an oracle, or a learned kind served through the [`PolicyHook`].
    pub policy: d::PolicyChoice,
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
    /// `Off`: every move is driven; `None`: the caller did not choose, so the rule the
    /// checkpoint ships with (`PolicyMeta::move_guard`, which `star sim` reads), else none.
    pub move_guard: Option<d::MoveGuardChoice>,
    /// Run bare SUMO with this taxi dispatch algorithm instead of the closed loop.
    pub bare_dispatch: Option<String>,
    /// What idle fleet vehicles do (a declared assumption of the world).
    pub idle: d::IdleMode,
    /// `--idle parking`'s legal places (`edge,spaces`); `None`: derived from the named
    /// scenario's map ([`crate::parking::curb_places_from_osm`]).
    pub parking_places: Option<PathBuf>,
    /// Serve a learned checkpoint trained in another idle mode (the CLI refuses otherwise).
    pub allow_idle_mismatch: bool,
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
        let parking = spec
            .parking(&scenario.network, named.as_ref(), &dir)?
            .map(Arc::new);
        let net = Arc::new(scenario.network);
        let inputs = SimulationInputs {
            net,
            regions,
            net_file: scenario.net_file,
            route_files,
            fleet: demand::fleet_ids(spec.fleet),
            scenario_name: named.map_or(scenario.name, |n| n.name),
            parking,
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
