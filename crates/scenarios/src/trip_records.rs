//! Trip records as the NYC TLC publishes them (and operators keep them): CSV, optionally
//! gzip-compressed, with the TLC column names. Pickup time from `pickup_datetime`,
//! `tpep_pickup_datetime` or `lpep_pickup_datetime`; ends either as coordinates
//! (`pickup_longitude`, `pickup_latitude`, `dropoff_longitude`, `dropoff_latitude`: the
//! 2009–2016 files) or as taxi zones (`PULocationID`, `DOLocationID`: later files, placed
//! with a [`ZoneMap`]). Parquet files (the TLC's format since 2022) are read the same way.
//! Each trip becomes one ride request, depart in seconds since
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

const TIME_COLUMNS: [&str; 3] = [
    "pickup_datetime",
    "tpep_pickup_datetime",
    "lpep_pickup_datetime",
];
const TIME_FORMATS: [&str; 3] = [
    "%Y-%m-%d %H:%M:%S",
    "%Y-%m-%dT%H:%M:%S",
    "%m/%d/%Y %I:%M:%S %p",
];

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

/// A row of a trip table: where it is, for errors ("line N" or "row N"), and its values in
/// header order.
type Row = (String, Vec<String>);

/// A trip table read row by row, every value as text: CSV (optionally gzip-compressed) or
/// Parquet (told apart by Parquet's `PAR1` magic bytes, whatever the file is called).
struct TripTable {
    headers: Vec<String>,
    rows: Box<dyn Iterator<Item = Result<Row, ScenarioError>>>,
}

fn open(path: &Path) -> Result<TripTable, ScenarioError> {
    let cannot_read = |e: std::io::Error| ScenarioError::file(path, format!("cannot read: {e}"));
    let mut magic = [0u8; 4];
    let mut file = std::fs::File::open(path).map_err(cannot_read)?;
    let is_parquet = file.read_exact(&mut magic).is_ok() && &magic == b"PAR1";
    std::io::Seek::rewind(&mut file).map_err(cannot_read)?;
    if is_parquet {
        return open_parquet(path, file);
    }
    let gz = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("gz"));
    let reader: Box<dyn Read> = if gz {
        Box::new(flate2::read::GzDecoder::new(file))
    } else {
        Box::new(file)
    };
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(reader);
    let headers = reader
        .headers()
        .map_err(|e| ScenarioError::file(path, format!("line 1: {e}")))?
        .iter()
        .map(str::to_owned)
        .collect();
    let owned = path.to_owned();
    let rows = reader.into_records().enumerate().map(move |(i, record)| {
        let line = format!("line {}", i + 2);
        let record = record.map_err(|e| ScenarioError::file(&owned, format!("{line}: {e}")))?;
        Ok((line, record.iter().map(str::to_owned).collect()))
    });
    Ok(TripTable {
        headers,
        rows: Box::new(rows),
    })
}

/// Parquet rows as text in the CSV's shape: timestamps (milli-, micro- or nanoseconds, as
/// pandas and the TLC write them) become `YYYY-MM-DD HH:MM:SS`, numbers their decimal form.
fn open_parquet(path: &Path, file: std::fs::File) -> Result<TripTable, ScenarioError> {
    use parquet::basic::{LogicalType, TimeUnit};
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::record::Field;
    let not_parquet = |e: parquet::errors::ParquetError| {
        ScenarioError::file(path, format!("not a readable Parquet file: {e}"))
    };
    let reader = SerializedFileReader::new(file).map_err(not_parquet)?;
    let schema = reader.metadata().file_metadata().schema_descr_ptr();
    let headers: Vec<String> = schema
        .columns()
        .iter()
        .map(|c| c.name().to_owned())
        .collect();
    // INT64 nanosecond timestamps carry no converted type, so the row reader hands them
    // over as plain integers: the schema says which columns they are.
    let nanos: Vec<bool> = schema
        .columns()
        .iter()
        .map(|c| {
            matches!(
                c.logical_type_ref(),
                Some(LogicalType::Timestamp(t)) if matches!(t.unit, TimeUnit::NANOS)
            )
        })
        .collect();
    let owned = path.to_owned();
    let clock = |t: Option<chrono::DateTime<chrono::Utc>>| {
        t.map_or_else(String::new, |t| {
            t.naive_utc().format("%Y-%m-%d %H:%M:%S").to_string()
        })
    };
    let rows = reader.into_iter().enumerate().map(move |(i, row)| {
        let at = format!("row {}", i + 1);
        let row = row.map_err(|e| ScenarioError::file(&owned, format!("{at}: {e}")))?;
        let mut values = Vec::with_capacity(row.len());
        for (c, (name, field)) in row.get_column_iter().enumerate() {
            values.push(match field {
                Field::Null => String::new(),
                Field::Str(s) => s.clone(),
                Field::Long(v) if nanos.get(c).copied().unwrap_or(false) => {
                    clock(Some(chrono::DateTime::from_timestamp_nanos(*v)))
                }
                Field::TimestampMillis(v) => clock(chrono::DateTime::from_timestamp_millis(*v)),
                Field::TimestampMicros(v) => clock(chrono::DateTime::from_timestamp_micros(*v)),
                Field::Date(days) => clock(chrono::DateTime::from_timestamp(
                    i64::from(*days) * 86_400,
                    0,
                )),
                Field::Bool(_)
                | Field::Byte(_)
                | Field::Short(_)
                | Field::Int(_)
                | Field::Long(_)
                | Field::UByte(_)
                | Field::UShort(_)
                | Field::UInt(_)
                | Field::ULong(_)
                | Field::Float(_)
                | Field::Double(_)
                | Field::Decimal(_) => field.to_string(),
                other => {
                    return Err(ScenarioError::file(
                        &owned,
                        format!(
                            "{at}: column {name} holds a {other:?}, not a number, text or time"
                        ),
                    ));
                }
            });
        }
        Ok((at, values))
    });
    Ok(TripTable {
        headers,
        rows: Box::new(rows),
    })
}

fn parse_time(text: &str) -> Option<NaiveDateTime> {
    let text = text.trim();
    TIME_FORMATS
        .iter()
        .find_map(|f| NaiveDateTime::parse_from_str(text, f).ok())
}

/// A TLC zone id; Parquet files written through pandas may hold them as floats (`132.0`).
fn parse_zone(text: &str) -> Option<u32> {
    text.parse::<u32>().ok().or_else(|| {
        let v = text.parse::<f64>().ok()?;
        (v.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&v)).then_some(v as u32)
    })
}

/// Reads `path` (CSV, gzip CSV or Parquet), places the trips on `net` (coordinates snapped to
/// the nearest taxi lane within [`ZoneMap::SNAP_RADIUS_M`], or zone ids sampled inside
/// `zones` with `seed`) and keeps those whose pickup time of day lies in `[begin_s, end_s)`
/// when a window is given.
pub fn import_trips(
    path: &Path,
    net: &RoadNetwork,
    zones: Option<&ZoneMap>,
    window: Option<(f64, f64)>,
    seed: u64,
) -> Result<(Vec<RideRequest>, TripImportManifest), ScenarioError> {
    let TripTable { headers, rows } = open(path)?;
    let column = |names: &[&str]| {
        names
            .iter()
            .find_map(|n| headers.iter().position(|h| h.eq_ignore_ascii_case(n)))
    };
    let time_col = column(&TIME_COLUMNS).ok_or_else(|| {
        ScenarioError::file(
            path,
            format!(
                "line 1: no pickup time column ({})",
                TIME_COLUMNS.join(", ")
            ),
        )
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
    for row in rows {
        let (line, record) = row?;
        manifest.rows += 1;
        let field = |col: usize| record.get(col).map_or("", String::as_str);
        let time = parse_time(field(time_col)).ok_or_else(|| {
            ScenarioError::file(
                path,
                format!(
                    "{line}: '{}' is not a date and time (YYYY-MM-DD HH:MM:SS)",
                    field(time_col)
                ),
            )
        })?;
        let day = *first_day.get_or_insert(time.date());
        let depart_s = (time - day.and_hms_opt(0, 0, 0).expect("midnight exists"))
            .num_milliseconds() as f64
            / 1000.0;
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
                .ok_or_else(|| {
                    ScenarioError::file(
                        path,
                        format!("{line}: {what} '{}' is not a number", field(col)),
                    )
                })
        };
        let placed = match &ends {
            Ends::Coordinates([a, b, c, d]) => {
                let (plon, plat) = (
                    number(*a, "pickup_longitude")?,
                    number(*b, "pickup_latitude")?,
                );
                let (dlon, dlat) = (
                    number(*c, "dropoff_longitude")?,
                    number(*d, "dropoff_latitude")?,
                );
                snap(plon, plat).zip(snap(dlon, dlat))
            }
            Ends::Zones(pu, dz) => {
                let zones = zones.expect("checked above");
                let zone = |col: usize, what: &str| -> Result<u32, ScenarioError> {
                    parse_zone(field(col)).ok_or_else(|| {
                        ScenarioError::file(
                            path,
                            format!("{line}: {what} '{}' is not a zone id", field(col)),
                        )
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
