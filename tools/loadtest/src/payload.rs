//! What each call carries: a moment of a fleet — idle vehicles and open requests — drawn at
//! random on a network or taken from a recorded `star sim` run, as the wire message of the
//! call under test.
use anyhow::Context as _;
use rand::{Rng as _, SeedableRng as _};
use star_domain as d;
use star_proto::pb;
use star_roadnet::{Edge, Regions, RoadNetwork};
use std::path::{Path, PathBuf};

/// The call a load sends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rpc {
    Rebalance,
    Dispatch,
    Predict,
}

/// One call's message, ready to send many times. `Health` is the calibration load's no-op
/// call (grpc.health.v1.Health/Check): the floor of the generator, transport and server.
#[derive(Debug, Clone)]
pub enum Payload {
    Rebalance(pb::RebalanceRequest),
    Dispatch(pb::DispatchRequest),
    Predict(pb::PredictRequest),
    Health,
}

impl Payload {
    /// The message as protobuf bytes (what an outside generator such as k6 is given to send
    /// the same call); `None` for the health check, which has no payload of its own.
    pub fn encode(&self) -> Option<Vec<u8>> {
        use prost::Message as _;
        match self {
            Self::Rebalance(m) => Some(m.encode_to_vec()),
            Self::Dispatch(m) => Some(m.encode_to_vec()),
            Self::Predict(m) => Some(m.encode_to_vec()),
            Self::Health => None,
        }
    }

    /// The gRPC method it calls, as `package.Service/Method`.
    pub fn method(&self) -> &'static str {
        match self {
            Self::Rebalance(_) => "star.v1.RebalancingPolicy/Rebalance",
            Self::Dispatch(_) => "star.v1.Dispatcher/Dispatch",
            Self::Predict(_) => "star.v1.Forecast/Predict",
            Self::Health => "grpc.health.v1.Health/Check",
        }
    }
}

/// What the payload is built from.
#[derive(Debug, Clone)]
pub struct PayloadSpec {
    pub rpc: Rpc,
    /// Vehicles in each Rebalance (all idle) or Dispatch call.
    pub fleet: usize,
    /// Open requests in each call.
    pub requests: usize,
    /// Rebalance: the policy asked for.
    pub policy: String,
    pub seed: u64,
    /// A `star sim` output directory to take the moment from (its demand); `None`: random
    /// positions on the network.
    pub recorded_run: Option<PathBuf>,
    /// Send every position as a WGS84 point, as an operator backend does, so that each call
    /// includes the service's map-matching (the network must be geo-referenced).
    pub by_gps: bool,
}

/// The simulated clock of every payload (any time inside a morning window).
const NOW_S: f64 = 30_000.0;

pub fn build(spec: &PayloadSpec, net: &RoadNetwork, regions: &Regions) -> anyhow::Result<Payload> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(spec.seed);
    let (requests, positions) = match &spec.recorded_run {
        Some(dir) => recorded_moment(dir, net, spec, &mut rng)?,
        None => random_moment(net, spec, &mut rng)?,
    };
    let mut volumes = || -> Vec<f64> {
        (0..regions.count())
            .map(|_| rng.random_range(0.0..20.0))
            .collect()
    };
    let mut payload = match spec.rpc {
        Rpc::Rebalance => Payload::Rebalance(
            d::RebalanceQuery {
                run: d::RunId("loadtest".into()),
                now_s: NOW_S,
                policy: Some(spec.policy.clone()),
                vehicles: positions
                    .into_iter()
                    .enumerate()
                    .map(|(i, p)| d::IdleVehicle {
                        vehicle: d::VehicleId(format!("load-v{i}")),
                        position: p,
                        idle_time_s: 300.0,
                        onboard_count: 0,
                    })
                    .collect(),
                open_requests: requests,
                observations: Vec::new(),
                forecast: None,
                explain: false,
                seed: spec.seed,
                // The last step's region volumes: what `ha` and the learned policies read.
                recent_volumes: vec![d::RegionVolumes {
                    step: 0,
                    time_s: NOW_S,
                    volumes: volumes(),
                }],
                observation_params: Some(d::ObservationParams::from(&d::StarParameters::default())),
            }
            .into(),
        ),
        Rpc::Dispatch => Payload::Dispatch(
            d::DispatchProblem {
                now_s: NOW_S,
                vehicles: positions
                    .into_iter()
                    .enumerate()
                    .map(|(i, p)| d::Vehicle {
                        id: d::VehicleId(format!("load-v{i}")),
                        position: p,
                        capacity: d::ServiceLimits::DEFAULT_CAPACITY,
                        onboard: Vec::new(),
                        assigned: Vec::new(),
                        planned_stops: Vec::new(),
                    })
                    .collect(),
                requests,
                limits: d::ServiceLimits::default(),
                time_budget: None,
                method: d::DispatchMethod::Exact,
                tie_break: d::TieBreak::Co2,
                edge_travel_times: Vec::new(),
                travel_time_version: None,
            }
            .into(),
        ),
        Rpc::Predict => Payload::Predict(
            d::PredictQuery {
                run: d::RunId("loadtest".into()),
                history: (0..d::StarParameters::DEFAULT_HISTORY_STEPS as u64)
                    .map(|step| d::RegionVolumes {
                        step,
                        time_s: step as f64 * 90.0,
                        volumes: volumes(),
                    })
                    .collect(),
                horizon_steps: Some(1),
            }
            .into(),
        ),
    };
    if spec.by_gps {
        payload.to_gps(net)?;
    }
    Ok(payload)
}

impl Payload {
    /// Replaces every edge position by its WGS84 point.
    fn to_gps(&mut self, net: &RoadNetwork) -> anyhow::Result<()> {
        let mut positions: Vec<&mut pb::Position> = Vec::new();
        match self {
            Self::Rebalance(m) => {
                positions.extend(m.vehicles.iter_mut().filter_map(|v| v.position.as_mut()));
                for r in &mut m.open_requests {
                    positions.extend(r.pickup.as_mut());
                    positions.extend(r.dropoff.as_mut());
                }
            }
            Self::Dispatch(m) => {
                positions.extend(m.vehicles.iter_mut().filter_map(|v| v.position.as_mut()));
                for r in &mut m.requests {
                    positions.extend(r.pickup.as_mut());
                    positions.extend(r.dropoff.as_mut());
                }
            }
            Self::Predict(_) | Self::Health => {
                anyhow::bail!("--by-gps: a {} call has no positions", self.method())
            }
        }
        for p in positions {
            let edge = net
                .edge_idx(&p.edge_id)
                .map_err(|e| anyhow::anyhow!("--by-gps: {e}"))?;
            let ll = net
                .lon_lat_at(edge, p.offset_m)
                .map_err(|e| anyhow::anyhow!("--by-gps: the network has no geo-reference ({e})"))?;
            *p = pb::Position {
                point: Some(star_proto::geo::point((ll.lat, ll.lon))),
                ..Default::default()
            };
        }
        Ok(())
    }
}

/// Open requests and vehicle positions drawn at random on the network.
fn random_moment(
    net: &RoadNetwork,
    spec: &PayloadSpec,
    rng: &mut rand::rngs::StdRng,
) -> anyhow::Result<(Vec<d::Request>, Vec<d::Position>)> {
    let edges: Vec<&Edge> = net.edges().iter().filter(|e| e.in_main_component).collect();
    anyhow::ensure!(!edges.is_empty(), "the network has no routable edge");
    let mut position = || {
        let e = edges[rng.random_range(0..edges.len())];
        d::Position::new(e.id.clone(), rng.random_range(0.0..1.0) * e.length_m)
    };
    let requests = (0..spec.requests)
        .map(|i| d::Request {
            id: d::RequestId(format!("load-r{i}")),
            request_time_s: NOW_S - 30.0,
            pickup: position(),
            dropoff: position(),
            passengers: 1,
        })
        .collect();
    let positions = (0..spec.fleet).map(|_| position()).collect();
    Ok((requests, positions))
}

/// A moment of a recorded run: `requests` consecutive requests of its demand (from a seeded
/// start) open at once, and `fleet` vehicles at the drop-offs of its requests (where a fleet
/// waits).
fn recorded_moment(
    dir: &Path,
    net: &RoadNetwork,
    spec: &PayloadSpec,
    rng: &mut rand::rngs::StdRng,
) -> anyhow::Result<(Vec<d::Request>, Vec<d::Position>)> {
    let file = newest_file(dir, ".person.xml")?;
    let on_network = |edge: &str| {
        net.edge_idx(edge)
            .ok()
            .filter(|&e| net.edge(e).in_main_component)
            .map(|e| net.edge(e))
    };
    let demand: Vec<(&Edge, f64, &Edge)> = star_scenarios::load_person_requests(&file, None)
        .with_context(|| format!("--payload-from {}", file.display()))?
        .iter()
        .filter_map(|r| {
            Some((
                on_network(&r.from_edge)?,
                r.depart_pos_m,
                on_network(&r.to_edge)?,
            ))
        })
        .collect();
    anyhow::ensure!(
        !demand.is_empty(),
        "--payload-from {}: none of its requests is on the network's main component",
        file.display()
    );
    let start = rng.random_range(0..demand.len());
    let requests = (0..spec.requests)
        .map(|i| {
            let (from, offset, to) = demand[(start + i) % demand.len()];
            d::Request {
                id: d::RequestId(format!("load-r{i}")),
                request_time_s: NOW_S - 30.0,
                pickup: d::Position::new(from.id.clone(), offset.clamp(0.0, from.length_m)),
                dropoff: d::Position::new(to.id.clone(), to.length_m / 2.0),
                passengers: 1,
            }
        })
        .collect();
    let positions = (0..spec.fleet)
        .map(|_| {
            let (_, _, to) = demand[rng.random_range(0..demand.len())];
            d::Position::new(to.id.clone(), rng.random_range(0.0..1.0) * to.length_m)
        })
        .collect();
    Ok((requests, positions))
}

/// The newest `*SUFFIX` (or `*SUFFIX.gz`) file in `dir` or `dir/scenario` (a `star sim`
/// output directory keeps its scenario there; the network it ran on is written last).
pub fn newest_file(dir: &Path, suffix: &str) -> anyhow::Result<PathBuf> {
    anyhow::ensure!(
        dir.is_dir(),
        "--payload-from {}: not a directory",
        dir.display()
    );
    let mut found: Vec<(std::time::SystemTime, PathBuf)> = Vec::new();
    for folder in [dir.to_owned(), dir.join("scenario")] {
        let Ok(entries) = std::fs::read_dir(&folder) else {
            continue;
        };
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if name.ends_with(suffix) || name.ends_with(&format!("{suffix}.gz")) {
                let modified = entry
                    .metadata()
                    .and_then(|m| m.modified())
                    .unwrap_or(std::time::UNIX_EPOCH);
                found.push((modified, entry.path()));
            }
        }
    }
    found
        .into_iter()
        .max()
        .map(|(_, path)| path)
        .with_context(|| {
            format!(
                "--payload-from {}: no *{suffix} file there or in its scenario/ (a `star sim` output directory has one)",
                dir.display()
            )
        })
}
