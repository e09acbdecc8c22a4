//! Trip records as the NYC TLC publishes them (and operators keep them): CSV, optionally
//! gzip-compressed, with the TLC column names. Pickup time from `pickup_datetime`,
//! `tpep_pickup_datetime` or `lpep_pickup_datetime`; ends either as coordinates
//! (`pickup_longitude`, `pickup_latitude`, `dropoff_longitude`, `dropoff_latitude`: the
//! 2009–2016 files) or as taxi zones (`PULocationID`, `DOLocationID`: later files, placed
//! with a [`ZoneMap`]). Each trip becomes one ride request, depart in seconds since
//! midnight of the first trip's day.
use crate::requests::RideRequest;
use crate::scenario::ScenarioError;
use crate::zones::ZoneMap;
use chrono::NaiveDateTime;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use star_roadnet::{LonLat, RoadNetwork};
use std::io::Read;
use std::path::{Path, PathBuf};

const TIME_COLUMNS: [&str; 3] = ["pickup_datetime", "tpep_pickup_datetime", "lpep_pickup_datetime"];
const TIME_FORMATS: [&str; 3] = ["%Y-%m-%d %H:%M:%S", "%Y-%m-%dT%H:%M:%S", "%m/%d/%Y %I:%M:%S %p"];

/// What an import read, skipped and wrote (`OUT.manifest.json`).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct TripImportManifest {
    pub source: PathBuf,
    pub network: PathBuf,
    /// The first trip's day, `YYYY-MM-DD`: departs count from its midnight.
    pub day: String,
    pub begin_s: Option<f64>,
    pub end_s: Option<f64>,
    pub rows: usize,
    pub outside_window: usize,
    /// Trips with an end farther than the snap radius from the network (or in a zone
    /// without any part on it).
    pub off_network: usize,
    /// Trips whose ends snapped to the same edge.
    pub same_edge: usize,
    pub requests: usize,
    pub mean_passengers: f64,
}


fn open(path: &Path) -> Result<Box<dyn Read>, ScenarioError> {
    let file = std::fs::File::open(path).map_err(|e| ScenarioError::file(path, format!("cannot read: {e}")))?;
    let gz = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("gz"));
    Ok(if gz {
        Box::new(flate2::read::GzDecoder::new(file))
    } else {
        Box::new(file)
    })
}

fn parse_time(text: &str) -> Option<NaiveDateTime> {
    let text = text.trim();
    TIME_FORMATS
        .iter()
        .find_map(|f| NaiveDateTime::parse_from_str(text, f).ok())
}

/// Reads `path`, places the trips on `net` (coordinates snapped to the nearest taxi lane
/// within [`ZoneMap::SNAP_RADIUS_M`], or zone ids sampled inside `zones` with `seed`) and
/// keeps those whose pickup time of day lies in `[begin_s, end_s)` when a window is given.
pub fn import_trips(
    path: &Path,
    net: &RoadNetwork,
    zones: Option<&ZoneMap>,
    window: Option<(f64, f64)>,
    seed: u64,
) -> Result<(Vec<RideRequest>, TripImportManifest), ScenarioError> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(open(path)?);
    let headers = reader
        .headers()
        .map_err(|e| ScenarioError::file(path, format!("line 1: {e}")))?
        .clone();
    let column = |names: &[&str]| {
        names
            .iter()
            .find_map(|n| headers.iter().position(|h| h.eq_ignore_ascii_case(n)))
    };
    let time_col = column(&TIME_COLUMNS).ok_or_else(|| {
        ScenarioError::file(path, format!("line 1: no pickup time column ({})", TIME_COLUMNS.join(", ")))
    })?;
    let passengers_col = column(&["passenger_count"]);
    let coordinates = [
        column(&["pickup_longitude"]),
        column(&["pickup_latitude"]),
        column(&["dropoff_longitude"]),
        column(&["dropoff_latitude"]),
    ];
    let zone_cols = (column(&["PULocationID"]), column(&["DOLocationID"]));
    enum Ends {
        Coordinates([usize; 4]),
        Zones(usize, usize),
    }
    let ends = match (coordinates, zone_cols) {
        ([Some(a), Some(b), Some(c), Some(d)], _) => Ends::Coordinates([a, b, c, d]),
        (_, (Some(pu), Some(dz))) if zones.is_some() => Ends::Zones(pu, dz),
        (_, (Some(_), Some(_))) => {
            return Err(ScenarioError::file(
                path,
                "line 1: trips are given by PULocationID/DOLocationID: pass the zones with --zones",
            ));
        }
        _ => {
            return Err(ScenarioError::file(
                path,
                "line 1: need pickup_/dropoff_longitude and _latitude, or PULocationID and DOLocationID",
            ));
        }
    };
    if net.projection().is_none() {
        return Err(ScenarioError::file(
            net.source(),
            "the network has no geo-reference (projParameter), so trips cannot be placed on it",
        ));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut manifest = TripImportManifest {
        source: path.to_owned(),
        network: net.source().to_owned(),
        begin_s: window.map(|w| w.0),
        end_s: window.map(|w| w.1),
        ..TripImportManifest::default()
    };
    let mut first_day: Option<chrono::NaiveDate> = None;
    let mut requests = Vec::new();
    let mut passengers_total = 0.0;
    let snap = |lon: f64, lat: f64| {
        let p = net.from_lon_lat(LonLat { lon, lat }).ok()?;
        let (edge, offset, distance) = net.nearest_edge_with_distance(p)?;
        (distance <= ZoneMap::SNAP_RADIUS_M).then_some((edge, offset))
    };
    for (i, record) in reader.records().enumerate() {
        let line = i + 2;
        let record = record.map_err(|e| ScenarioError::file(path, format!("line {line}: {e}")))?;
        manifest.rows += 1;
        let field = |col: usize| record.get(col).unwrap_or("");
        let time = parse_time(field(time_col)).ok_or_else(|| {
            ScenarioError::file(
                path,
                format!("line {line}: '{}' is not a date and time (YYYY-MM-DD HH:MM:SS)", field(time_col)),
            )
        })?;
        let day = *first_day.get_or_insert(time.date());
        let depart_s = (time - day.and_hms_opt(0, 0, 0).expect("midnight exists")).num_milliseconds() as f64 / 1000.0;
        if let Some((begin, end)) = window
            && !(begin..end).contains(&depart_s.rem_euclid(86_400.0))
        {
            manifest.outside_window += 1;
            continue;
        }
        let number = |col: usize, what: &str| -> Result<f64, ScenarioError> {
            field(col)
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| ScenarioError::file(path, format!("line {line}: {what} '{}' is not a number", field(col))))
        };
        let placed = match &ends {
            Ends::Coordinates([a, b, c, d]) => {
                let (plon, plat) = (number(*a, "pickup_longitude")?, number(*b, "pickup_latitude")?);
                let (dlon, dlat) = (number(*c, "dropoff_longitude")?, number(*d, "dropoff_latitude")?);
                snap(plon, plat).zip(snap(dlon, dlat))
            }
            Ends::Zones(pu, dz) => {
                let zones = zones.expect("checked above");
                let zone = |col: usize, what: &str| -> Result<u32, ScenarioError> {
                    field(col).parse::<u32>().map_err(|_| {
                        ScenarioError::file(path, format!("line {line}: {what} '{}' is not a zone id", field(col)))
                    })
                };
                let (o, d) = (zone(*pu, "PULocationID")?, zone(*dz, "DOLocationID")?);
                zones
                    .sample(net, o, &mut rng)
                    .zip(zones.sample(net, d, &mut rng))
                    .map(|(a, b)| ((a.edge, a.offset_m), (b.edge, b.offset_m)))
            }
        };
        let Some(((from, offset), (to, _))) = placed else {
            manifest.off_network += 1;
            continue;
        };
        if from == to {
            manifest.same_edge += 1;
            continue;
        }
        passengers_total += passengers_col
            .and_then(|c| field(c).parse::<f64>().ok())
            .filter(|p| *p >= 1.0)
            .unwrap_or(1.0);
        requests.push(RideRequest {
            id: String::new(),
            depart_s,
            from_edge: net.edge(from).id.clone(),
            depart_pos_m: offset,
            to_edge: net.edge(to).id.clone(),
        });
    }
    requests.sort_by(|a, b| a.depart_s.total_cmp(&b.depart_s));
    for (i, r) in requests.iter_mut().enumerate() {
        r.id = format!("trip{i}");
    }
    manifest.day = first_day.map_or_else(String::new, |d| d.to_string());
    manifest.requests = requests.len();
    manifest.mean_passengers = if requests.is_empty() {
        0.0
    } else {
        passengers_total / requests.len() as f64
    };
    Ok((requests, manifest))
}
