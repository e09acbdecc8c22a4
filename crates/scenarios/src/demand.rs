//! Synthetic demand for the built-in scenario: ride requests with a time-of-day profile and
//! spatial hot spots, and background (human-driven) traffic from an hourly volume profile with
//! departures sampled uniformly within each hour. Deterministic for a seed.
use crate::requests::RideRequest;
use crate::scenario::ScenarioError;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use star_roadnet::{EdgeIdx, Point, RoadNetwork};
use std::fmt::Write as _;
use std::path::Path;

/// Relative demand per hour of day (mean 1): night trough, morning and evening peaks, the
/// shape of NYC for-hire trips.
pub const HOURLY_PROFILE: [f64; 24] = [
    0.55, 0.40, 0.30, 0.25, 0.25, 0.35, 0.70, 1.15, 1.40, 1.30, 1.15, 1.15, //
    1.20, 1.20, 1.25, 1.30, 1.35, 1.45, 1.50, 1.40, 1.25, 1.10, 0.95, 0.75,
];

#[derive(Debug, Clone, PartialEq)]
pub struct DemandSpec {
    /// Mean ride requests per hour over the day (scaled by [`HOURLY_PROFILE`]).
    pub requests_per_hour: f64,
    /// Number of hot spots requests cluster around.
    pub hot_spots: usize,
    /// Share of requests whose pickup lies near a hot spot.
    pub hot_spot_share: f64,
    pub hot_spot_radius_m: f64,
    /// Pickups and drop-offs are at least this far apart (straight line).
    pub min_trip_m: f64,
    /// Mean background vehicles departing per hour (scaled by [`HOURLY_PROFILE`]).
    pub background_per_hour: f64,
    pub seed: u64,
}

impl Default for DemandSpec {
    fn default() -> Self {
        Self {
            requests_per_hour: 60.0,
            hot_spots: 4,
            hot_spot_share: 0.6,
            hot_spot_radius_m: 250.0,
            min_trip_m: 400.0,
            background_per_hour: 600.0,
            seed: 0,
        }
    }
}

/// A background trip: SUMO routes it at insertion.
#[derive(Debug, Clone, PartialEq)]
pub struct BackgroundTrip {
    pub id: String,
    pub depart_s: f64,
    pub from_edge: String,
    pub to_edge: String,
}

/// Departure times for `per_hour × profile` departures in each hour overlapping
/// [`begin_s`, `end_s`), uniform within the hour, sorted.
fn departures(rng: &mut ChaCha8Rng, per_hour: f64, begin_s: f64, end_s: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let first_hour = (begin_s / 3600.0).floor() as i64;
    let last_hour = (end_s / 3600.0).ceil() as i64;
    for hour in first_hour..last_hour {
        let (start, stop) = (
            (hour as f64 * 3600.0).max(begin_s),
            ((hour + 1) as f64 * 3600.0).min(end_s),
        );
        if stop <= start {
            continue;
        }
        let expected =
            per_hour * HOURLY_PROFILE[hour.rem_euclid(24) as usize] * (stop - start) / 3600.0;
        // Whole departures, with the fractional part kept in expectation.
        let count = expected.floor() as usize + usize::from(rng.random_bool(expected.fract()));
        out.extend((0..count).map(|_| rng.random_range(start..stop)));
    }
    out.sort_by(f64::total_cmp);
    out
}

fn main_edges(net: &RoadNetwork) -> Vec<EdgeIdx> {
    (0..net.edges().len() as u32)
        .map(EdgeIdx)
        .filter(|e| net.edge(*e).in_main_component)
        .collect()
}

fn distance(a: Point, b: Point) -> f64 {
    (a.x - b.x).hypot(a.y - b.y)
}

/// The hot spot centres a seed gives: midpoints of random main-component edges.
pub fn hot_spot_centres(net: &RoadNetwork, spec: &DemandSpec) -> Vec<Point> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed ^ 0x5e_ed0f_5907);
    let edges = main_edges(net);
    (0..spec.hot_spots)
        .map(|_| net.edge(edges[rng.random_range(0..edges.len())]).midpoint())
        .collect()
}

/// Ride requests departing in [`begin_s`, `end_s`).
pub fn generate_requests(
    net: &RoadNetwork,
    spec: &DemandSpec,
    begin_s: f64,
    end_s: f64,
) -> Vec<RideRequest> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    let edges = main_edges(net);
    let centres = hot_spot_centres(net, spec);
    let times = departures(&mut rng, spec.requests_per_hour, begin_s, end_s);
    let mut out = Vec::with_capacity(times.len());
    for (i, depart_s) in times.into_iter().enumerate() {
        let near_hot_spot =
            !centres.is_empty() && rng.random_bool(spec.hot_spot_share.clamp(0.0, 1.0));
        let (from, offset) = if near_hot_spot {
            let c = centres[rng.random_range(0..centres.len())];
            let (r, angle) = (
                spec.hot_spot_radius_m * rng.random::<f64>().sqrt(),
                rng.random_range(0.0..std::f64::consts::TAU),
            );
            net.nearest_edge(Point {
                x: c.x + r * angle.cos(),
                y: c.y + r * angle.sin(),
            })
            .expect("the network has edges")
        } else {
            let e = edges[rng.random_range(0..edges.len())];
            (e, rng.random_range(0.0..net.edge(e).length_m))
        };
        let origin = net.edge(from).midpoint();
        // A handful of draws finds a destination far enough away on any realistic network.
        let to = (0..50)
            .map(|_| edges[rng.random_range(0..edges.len())])
            .find(|e| *e != from && distance(net.edge(*e).midpoint(), origin) >= spec.min_trip_m)
            .unwrap_or_else(|| edges[(from.index() + 1) % edges.len()]);
        out.push(RideRequest {
            id: format!("req{i}"),
            depart_s,
            from_edge: net.edge(from).id.clone(),
            depart_pos_m: offset,
            to_edge: net.edge(to).id.clone(),
        });
    }
    out
}

/// Background trips departing in [`begin_s`, `end_s`), between random main-component edges.
pub fn generate_background(
    net: &RoadNetwork,
    spec: &DemandSpec,
    begin_s: f64,
    end_s: f64,
) -> Vec<BackgroundTrip> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed.wrapping_add(1));
    let edges = main_edges(net);
    departures(&mut rng, spec.background_per_hour, begin_s, end_s)
        .into_iter()
        .enumerate()
        .map(|(i, depart_s)| {
            let from = edges[rng.random_range(0..edges.len())];
            let mut to = edges[rng.random_range(0..edges.len())];
            if to == from {
                to = edges[(from.index() + 1) % edges.len()];
            }
            BackgroundTrip {
                id: format!("hdv{i}"),
                depart_s,
                from_edge: net.edge(from).id.clone(),
                to_edge: net.edge(to).id.clone(),
            }
        })
        .collect()
}

fn write(path: &Path, text: String) -> Result<(), ScenarioError> {
    std::fs::write(path, text).map_err(|e| ScenarioError::File {
        file: path.to_owned(),
        message: format!("cannot write: {e}"),
    })
}

/// Writes requests as SUMO persons riding a taxi (the format `load_person_requests` reads).
pub fn write_person_file(path: &Path, requests: &[RideRequest]) -> Result<(), ScenarioError> {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n");
    for r in requests {
        let _ = writeln!(
            xml,
            "    <person id=\"{}\" depart=\"{:.2}\" departPos=\"{:.2}\"><ride from=\"{}\" to=\"{}\" lines=\"taxi\"/></person>",
            r.id, r.depart_s, r.depart_pos_m, r.from_edge, r.to_edge
        );
    }
    xml.push_str("</routes>\n");
    write(path, xml)
}

/// Writes background trips with their own vehicle type; SUMO routes each at insertion.
pub fn write_background_file(path: &Path, trips: &[BackgroundTrip]) -> Result<(), ScenarioError> {
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n");
    xml.push_str(
        "    <vType id=\"hdv\" vClass=\"passenger\" emissionClass=\"HBEFA3/PC_G_EU4\"/>\n",
    );
    for t in trips {
        let _ = writeln!(
            xml,
            "    <trip id=\"{}\" type=\"hdv\" depart=\"{:.2}\" from=\"{}\" to=\"{}\" departLane=\"best\"/>",
            t.id, t.depart_s, t.from_edge, t.to_edge
        );
    }
    xml.push_str("</routes>\n");
    write(path, xml)
}

/// Writes `copies` of every trip of the background file `src` (as [`write_background_file`]
/// writes them) to `out`: copy 0 keeps its id, copy k is `ID.k`, all with the same departure,
/// origin and destination — what SUMO's `--scale K` does to a route file, for the background
/// alone (`--scale` would copy the fleet too). `speed_dev` sets the background vehicle type's
/// spread of desired speeds (SUMO's `speedDev`; its passenger default is 0.1).
pub fn write_repeated_background(
    src: &Path,
    copies: u32,
    speed_dev: Option<f64>,
    out: &Path,
) -> Result<(), ScenarioError> {
    let text = std::fs::read_to_string(src)
        .map_err(|e| ScenarioError::file(src, format!("cannot read: {e}")))?;
    let mut xml = String::with_capacity(text.len() * copies as usize);
    let mut trips = 0usize;
    for (n, line) in text.lines().enumerate() {
        let Some(rest) = line.trim_start().strip_prefix("<trip id=\"") else {
            match (speed_dev, line.trim_start().strip_prefix("<vType id=\"hdv\" ")) {
                (Some(dev), Some(attributes)) => {
                    let _ = writeln!(xml, "    <vType id=\"hdv\" speedDev=\"{dev}\" {attributes}");
                }
                _ => {
                    xml.push_str(line);
                    xml.push('\n');
                }
            }
            continue;
        };
        let (id, tail) = rest.split_once('"').ok_or_else(|| {
            ScenarioError::file(src, format!("line {}: a trip id that never ends", n + 1))
        })?;
        for k in 0..copies {
            let id = if k == 0 { id.to_owned() } else { format!("{id}.{k}") };
            let _ = writeln!(xml, "    <trip id=\"{id}\"{tail}");
        }
        trips += 1;
    }
    if trips == 0 {
        return Err(ScenarioError::file(src, "no <trip> in it: not a background file"));
    }
    write(out, xml)
}

/// The fleet: taxis with `personCapacity` = C and the paper's emission class, at seeded
/// start edges on the network's strongly connected part.
#[derive(Debug, Clone, PartialEq)]
pub struct FleetSpec {
    pub size: usize,
    pub capacity: u32,
    pub depart_s: f64,
    pub seed: u64,
    /// Where taxis may start, one entry per known pickup or drop-off (so busy edges repeat):
    /// each taxi starts on one drawn uniformly from the usable ones, i.e. in proportion to
    /// them. Empty: uniform over the usable main-component edges.
    pub start_edges: Vec<EdgeIdx>,
}

/// Whether a taxi can start and stop on `edge`: main component, a lane taxis may use, and at
/// least [`star_roadnet::Regions::MIN_TARGET_EDGE_M`] long (SUMO removes a taxi whose start
/// edge is too short to stop on).
pub fn can_stop_on(net: &RoadNetwork, edge: EdgeIdx) -> bool {
    let e = net.edge(edge);
    e.in_main_component
        && e.length_m >= star_roadnet::Regions::MIN_TARGET_EDGE_M
        && e.lanes
            .iter()
            .any(|l| l.permissions.allows(net.routing_class()))
}

/// The vehicle type of the fleet's taxis (also what SUMO is asked to route for).
pub const TAXI_VTYPE: &str = "star-taxi";

/// Vehicle ids of the fleet, `taxi0 … taxi{n-1}`.
pub fn fleet_ids(size: usize) -> Vec<String> {
    (0..size).map(|i| format!("taxi{i}")).collect()
}

/// Writes the fleet's route file; returns the start edge of each taxi.
///
/// The fleet drives at exactly the speed limit (`speedFactor="1"`), the free-flow speed the
/// dispatcher plans with, and stops for boarding only as long as the persons take to board
/// (no extra pick-up or drop-off dwell), so planned and simulated times differ only by traffic.
pub fn write_fleet_file(
    path: &Path,
    net: &RoadNetwork,
    spec: &FleetSpec,
) -> Result<Vec<String>, ScenarioError> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed.wrapping_add(2));
    let mut edges: Vec<EdgeIdx> = spec
        .start_edges
        .iter()
        .copied()
        .filter(|e| can_stop_on(net, *e))
        .collect();
    if edges.is_empty() {
        edges = main_edges(net)
            .into_iter()
            .filter(|e| can_stop_on(net, *e))
            .collect();
    }
    if edges.is_empty() {
        return Err(ScenarioError::File {
            file: path.to_owned(),
            message: format!(
                "network {} has no edge a taxi can stop on",
                net.source().display()
            ),
        });
    }
    let mut xml = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n");
    let _ = writeln!(
        xml,
        "    <vType id=\"{TAXI_VTYPE}\" vClass=\"taxi\" personCapacity=\"{}\" emissionClass=\"HBEFA3/PC_G_EU4\" speedFactor=\"1\">",
        spec.capacity
    );
    xml.push_str("        <param key=\"has.taxi.device\" value=\"true\"/>\n");
    xml.push_str("        <param key=\"device.taxi.pickUpDuration\" value=\"0\"/>\n");
    xml.push_str("        <param key=\"device.taxi.dropOffDuration\" value=\"0\"/>\n");
    xml.push_str("    </vType>\n");
    let mut starts = Vec::with_capacity(spec.size);
    // At most this many taxis start on one edge (redrawn a bounded number of times), so a
    // busy pickup edge does not start half the fleet in one queue.
    const STARTS_PER_EDGE: usize = 2;
    let mut started: std::collections::HashMap<EdgeIdx, usize> = std::collections::HashMap::new();
    for id in fleet_ids(spec.size) {
        let mut choice = edges[rng.random_range(0..edges.len())];
        for _ in 0..20 {
            if started.get(&choice).copied().unwrap_or(0) < STARTS_PER_EDGE {
                break;
            }
            choice = edges[rng.random_range(0..edges.len())];
        }
        *started.entry(choice).or_default() += 1;
        let edge = &net.edge(choice).id;
        // Standing at the start: SUMO's default depart speed is the lane's, and a taxi doing
        // 20 m/s on a 24 m link cannot stop before its end and leaves the simulation.
        let _ = writeln!(
            xml,
            "    <vehicle id=\"{id}\" type=\"{TAXI_VTYPE}\" depart=\"{:.2}\" departSpeed=\"0\" line=\"taxi\"><route edges=\"{edge}\"/></vehicle>",
            spec.depart_s
        );
        starts.push(edge.clone());
    }
    xml.push_str("</routes>\n");
    write(path, xml)?;
    Ok(starts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_repeated_background_holds_every_trip_k_times_under_distinct_ids() {
        let dir = tempfile::tempdir().unwrap();
        let (src, out) = (dir.path().join("bg.rou.xml"), dir.path().join("bg2.rou.xml"));
        let trip = |id: &str, depart_s| BackgroundTrip {
            id: id.into(),
            depart_s,
            from_edge: "a".into(),
            to_edge: "b".into(),
        };
        write_background_file(&src, &[trip("bg0", 1.0), trip("bg1", 2.5)]).unwrap();
        write_repeated_background(&src, 2, Some(0.2), &out).unwrap();
        let text = std::fs::read_to_string(&out).unwrap();
        let ids: Vec<&str> = text
            .lines()
            .filter_map(|l| l.trim().strip_prefix("<trip id=\"")?.split('"').next())
            .collect();
        assert_eq!(ids, ["bg0", "bg0.1", "bg1", "bg1.1"]);
        assert_eq!(text.matches("depart=\"2.50\" from=\"a\" to=\"b\"").count(), 2, "{text}");
        assert!(text.contains("<vType id=\"hdv\""), "the vehicle type is kept once: {text}");
        assert_eq!(text.matches("<vType").count(), 1);
        assert!(text.contains("<vType id=\"hdv\" speedDev=\"0.2\" vClass=\"passenger\""), "{text}");
        write_repeated_background(&src, 1, None, &out).unwrap();
        assert_eq!(std::fs::read_to_string(&out).unwrap(), std::fs::read_to_string(&src).unwrap());
        std::fs::write(&src, "<routes>\n</routes>\n").unwrap();
        let err = write_repeated_background(&src, 2, None, &out).unwrap_err().to_string();
        assert!(err.contains("not a background file"), "{err}");
    }
}
