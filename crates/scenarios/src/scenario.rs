//! Scenarios: the road network (and, with the simulation loop, demand and background traffic)
//! a run uses.
//!
//! The built-in default is a Manhattan-like grid: netgenerate lays out avenues (north–south)
//! and streets (east–west); interior avenues and streets are then made one-way in alternating
//! directions, as in Manhattan, while the perimeter stays two-way so that every edge can reach
//! every other one.
use star_traci::sumo::{SumoError, SumoInstall};
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, Writer};
use star_roadnet::{NetworkError, QueryError, RoadNetwork};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error(transparent)]
    Sumo(#[from] SumoError),
    #[error(transparent)]
    Network(#[from] NetworkError),
    #[error(transparent)]
    Query(#[from] QueryError),
    #[error("{}: {message}", file.display())]
    File { file: PathBuf, message: String },
    #[error("invalid grid: {0}")]
    Grid(String),
}

impl From<star_files::WriteError> for ScenarioError {
    fn from(e: star_files::WriteError) -> Self {
        Self::File {
            file: e.file,
            message: e.message,
        }
    }
}

impl ScenarioError {
    /// An error about `file`.
    pub fn file(file: &Path, message: impl Into<String>) -> Self {
        Self::File {
            file: file.to_owned(),
            message: message.into(),
        }
    }
}

/// Shape of the default grid.
#[derive(Debug, Clone, PartialEq)]
pub struct GridSpec {
    /// Avenues (north–south lines), at least 3.
    pub avenues: usize,
    /// Streets (east–west lines), at least 3.
    pub streets: usize,
    pub avenue_spacing_m: f64,
    pub street_spacing_m: f64,
    pub lanes: u32,
    pub speed_mps: f64,
}

impl Default for GridSpec {
    /// Manhattan's proportions: long blocks between avenues (~270 m), short ones between
    /// streets (~80 m); 8 × 24 lines cover about 1.9 × 1.8 km.
    fn default() -> Self {
        Self {
            avenues: 8,
            streets: 24,
            avenue_spacing_m: 270.0,
            street_spacing_m: 80.0,
            lanes: 2,
            speed_mps: 13.89,
        }
    }
}

impl GridSpec {
    /// The planner's signal-wait scale on the built-in grid: `star network calibrate --fleet
    /// 20` on the default 8x24 grid fitted 1.311 (median planned/actual pickup 0.865 at scale
    /// 1, 1.002 at 1.311); its fixed-time lights make vehicles wait longer than the expected
    /// red²/2·cycle of the static program. The median moves by several per cent between
    /// nearby scales and seeds (about 70 pickups an hour), so this is a fit, not a constant
    /// of nature.
    pub const SIGNAL_DELAY_SCALE: f64 = 1.31;

    fn validate(&self) -> Result<(), ScenarioError> {
        if self.avenues < 3 || self.streets < 3 {
            return Err(ScenarioError::Grid(format!(
                "needs at least 3 avenues and 3 streets, got {} × {}",
                self.avenues, self.streets
            )));
        }
        if !(self.avenue_spacing_m > 10.0
            && self.street_spacing_m > 10.0
            && self.speed_mps > 0.0
            && self.lanes > 0)
        {
            return Err(ScenarioError::Grid(
                "spacings must exceed 10 m, speed and lanes must be positive".into(),
            ));
        }
        Ok(())
    }
}

/// A built scenario: its files and the loaded network.
#[derive(Debug)]
pub struct Scenario {
    pub name: String,
    pub net_file: PathBuf,
    pub network: RoadNetwork,
}

impl Scenario {
    /// Builds the default Manhattan-like grid in `dir` and loads it.
    pub fn default_grid(
        sumo: &SumoInstall,
        spec: &GridSpec,
        dir: &Path,
    ) -> Result<Self, ScenarioError> {
        let net_file = build_grid_network(sumo, spec, dir)?;
        let network = RoadNetwork::load(&net_file)?;
        Ok(Self {
            name: format!("grid-{}x{}", spec.avenues, spec.streets),
            net_file,
            network,
        })
    }

    /// A user-supplied SUMO network.
    pub fn from_network_file(path: &Path) -> Result<Self, ScenarioError> {
        let network = RoadNetwork::load(path)?;
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "network".into());
        Ok(Self {
            name,
            net_file: path.to_owned(),
            network,
        })
    }
}

/// Writes `grid.net.xml` into `dir` (created if needed) and returns its path. The network and
/// the tools' intermediate files are built in a private folder inside `dir` and the network
/// renamed into place, so that services started side by side on the same `dir` each see a
/// whole file, never one another's half-written one.
pub fn build_grid_network(
    sumo: &SumoInstall,
    spec: &GridSpec,
    dir: &Path,
) -> Result<PathBuf, ScenarioError> {
    spec.validate()?;
    std::fs::create_dir_all(dir).map_err(|e| ScenarioError::File {
        file: dir.to_owned(),
        message: format!("cannot create: {e}"),
    })?;
    let build = tempfile::Builder::new()
        .prefix(".grid-build")
        .tempdir_in(dir)
        .map_err(|e| ScenarioError::File {
            file: dir.to_owned(),
            message: format!("cannot create a build folder in it: {e}"),
        })?;
    let (avenues, streets) = (spec.avenues.to_string(), spec.streets.to_string());
    let (dx, dy) = (
        spec.avenue_spacing_m.to_string(),
        spec.street_spacing_m.to_string(),
    );
    let (lanes, speed) = (spec.lanes.to_string(), spec.speed_mps.to_string());
    sumo.run(
        "netgenerate",
        &[
            "--grid",
            "--grid.x-number",
            &avenues,
            "--grid.y-number",
            &streets,
            "--grid.x-length",
            &dx,
            "--grid.y-length",
            &dy,
            "--default.lanenumber",
            &lanes,
            "--default.speed",
            &speed,
            "--default-junction-type",
            "traffic_light",
            "--plain-output-prefix",
            "grid-plain",
            "--output-file",
            "grid-two-way.net.xml",
        ],
        build.path(),
    )?;
    let nodes = read_node_positions(&build.path().join("grid-plain.nod.xml"))?;
    make_interior_one_way(
        &build.path().join("grid-plain.edg.xml"),
        &build.path().join("grid-one-way.edg.xml"),
        &nodes,
    )?;
    sumo.run(
        "netconvert",
        &[
            "--node-files",
            "grid-plain.nod.xml",
            "--edge-files",
            "grid-one-way.edg.xml",
            "--no-turnarounds",
            "true",
            "--output-file",
            "grid.net.xml",
        ],
        build.path(),
    )?;
    let net_file = dir.join("grid.net.xml");
    std::fs::rename(build.path().join("grid.net.xml"), &net_file).map_err(|e| {
        ScenarioError::File {
            file: net_file.clone(),
            message: format!("cannot move the built network into place: {e}"),
        }
    })?;
    Ok(net_file)
}

fn xml_error(file: &Path, e: impl std::fmt::Display) -> ScenarioError {
    ScenarioError::File {
        file: file.to_owned(),
        message: e.to_string(),
    }
}

fn attr(e: &BytesStart<'_>, file: &Path, key: &str) -> Result<String, ScenarioError> {
    for a in e.attributes() {
        let a = a.map_err(|err| xml_error(file, err))?;
        if a.key.as_ref() == key.as_bytes() {
            return Ok(a
                .unescape_value()
                .map_err(|err| xml_error(file, err))?
                .into_owned());
        }
    }
    Err(xml_error(
        file,
        format!(
            "<{}> without '{key}'",
            String::from_utf8_lossy(e.name().as_ref())
        ),
    ))
}

fn read_node_positions(file: &Path) -> Result<HashMap<String, (f64, f64)>, ScenarioError> {
    let text = std::fs::read_to_string(file).map_err(|e| xml_error(file, e))?;
    let mut reader = Reader::from_str(&text);
    let mut nodes = HashMap::new();
    loop {
        match reader.read_event().map_err(|e| xml_error(file, e))? {
            Event::Empty(e) | Event::Start(e) if e.name().as_ref() == b"node" => {
                let number = |key: &str| -> Result<f64, ScenarioError> {
                    attr(&e, file, key)?
                        .parse()
                        .map_err(|err| xml_error(file, format!("node {key}: {err}")))
                };
                nodes.insert(attr(&e, file, "id")?, (number("x")?, number("y")?));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(nodes)
}

/// Keeps perimeter edges in both directions and one direction of each interior line,
/// alternating from line to line.
fn make_interior_one_way(
    input: &Path,
    output: &Path,
    nodes: &HashMap<String, (f64, f64)>,
) -> Result<(), ScenarioError> {
    let line_index = |values: Vec<f64>| {
        let mut v = values;
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() < 0.01);
        v
    };
    let xs = line_index(nodes.values().map(|p| p.0).collect());
    let ys = line_index(nodes.values().map(|p| p.1).collect());
    let index_of =
        |lines: &[f64], v: f64| lines.iter().position(|l| (l - v).abs() < 0.01).unwrap_or(0);
    let keep = |from: (f64, f64), to: (f64, f64)| -> bool {
        if (from.0 - to.0).abs() < 0.01 {
            // An avenue segment: column i, two-way on the outer columns.
            let i = index_of(&xs, from.0);
            i == 0 || i == xs.len() - 1 || ((to.1 > from.1) == (i % 2 == 1))
        } else {
            let j = index_of(&ys, from.1);
            j == 0 || j == ys.len() - 1 || ((to.0 > from.0) == (j % 2 == 0))
        }
    };
    let text = std::fs::read_to_string(input).map_err(|e| xml_error(input, e))?;
    let mut reader = Reader::from_str(&text);
    let mut writer = Writer::new(Vec::new());
    let mut skipping = 0usize;
    loop {
        let event = reader.read_event().map_err(|e| xml_error(input, e))?;
        match &event {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) if skipping == 0 && e.name().as_ref() == b"edge" => {
                let position = |key: &str| -> Result<(f64, f64), ScenarioError> {
                    let id = attr(e, input, key)?;
                    nodes.get(&id).copied().ok_or_else(|| {
                        xml_error(input, format!("edge refers to unknown node '{id}'"))
                    })
                };
                if !keep(position("from")?, position("to")?) {
                    if matches!(event, Event::Start(_)) {
                        skipping = 1;
                    }
                    continue;
                }
            }
            Event::Start(_) if skipping > 0 => {
                skipping += 1;
                continue;
            }
            Event::End(_) if skipping > 0 => {
                skipping -= 1;
                continue;
            }
            _ if skipping > 0 => continue,
            _ => {}
        }
        writer
            .write_event(event)
            .map_err(|e| xml_error(output, e))?;
    }
    std::fs::write(output, writer.into_inner()).map_err(|e| xml_error(output, e))
}

/// Converts an OpenStreetMap extract (`.osm`, `.osm.xml` or `.osm.xml.gz`) into a SUMO
/// network with the options of the paper's `osm.netccfg.xml` (OSM type map, guessed
/// roundabouts, ramps and signals, joined junctions and traffic lights, actuated signals),
/// and loads it to check that passenger cars can route on it.
pub fn import_osm(
    sumo: &SumoInstall,
    osm: &Path,
    output: &Path,
) -> Result<Scenario, ScenarioError> {
    if !osm.is_file() {
        return Err(ScenarioError::File {
            file: osm.to_owned(),
            message: "no such file".into(),
        });
    }
    let absolute = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_owned());
    let (osm, output) = (absolute(osm), absolute(output));
    if let Some(parent) = output.parent() {
        std::fs::create_dir_all(parent).map_err(|e| ScenarioError::File {
            file: parent.to_owned(),
            message: format!("cannot create: {e}"),
        })?;
    }
    let type_map = sumo.home().join("data/typemap/osmNetconvert.typ.xml");
    let (osm_arg, out_arg, types_arg) = (
        osm.display().to_string(),
        output.display().to_string(),
        type_map.display().to_string(),
    );
    let cwd = output.parent().unwrap_or(Path::new("."));
    sumo.run(
        "netconvert",
        &[
            "--type-files",
            &types_arg,
            "--osm-files",
            &osm_arg,
            "--output-file",
            &out_arg,
            "--output.street-names",
            "true",
            "--output.original-names",
            "true",
            "--geometry.remove",
            "true",
            "--roundabouts.guess",
            "true",
            "--tls.discard-simple",
            "true",
            "--tls.join",
            "true",
            "--tls.guess-signals",
            "true",
            "--tls.default-type",
            "actuated",
            "--ramps.guess",
            "true",
            "--junctions.join",
            "true",
            "--junctions.corner-detail",
            "5",
        ],
        cwd,
    )?;
    Scenario::from_network_file(&output)
}
