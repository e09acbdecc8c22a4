//! Legal places for idle fleet vehicles (`--idle parking`): curb spaces read from an
//! OpenStreetMap extract's street-parking tags, matched to the SUMO network the extract
//! was converted into, written as a places file (`edge,spaces`, one row per edge).
//!
//! The rule, every constant with its reason:
//! - A side of a street is legal when it is tagged as parking (`parking:<side>` or the older
//!   `parking:lane:<side>`, or `…:both`: `lane`, `street_side`, `on_kerb`, `half_on_kerb`,
//!   `layby`, `yes`, `parallel`, `diagonal`, `perpendicular`) and carries no restriction
//!   (`…:restriction` `no_stopping` / `no_standing` / `no_parking` / `loading_only`, or any
//!   `…:restriction:conditional`). Conditional restrictions are taken as in force: in Lower
//!   Manhattan they are weekday daytime rules (e.g. `no_standing @ (Mo-Fr 07:00-19:00)`),
//!   which cover the morning windows every experiment evaluates. An untagged side is not
//!   legal: only what the map states is counted.
//! - A SUMO edge converted from way W is `W#k` (along the way) or `-W#k` (against it). A
//!   vehicle stands on the right of its direction of travel: the way's right side for `W#k`,
//!   its left for `-W#k`; on a one-way street (no edge against the way) both sides.
//! - Spaces on a side: its length / [`CURB_SPACE_M`], of which [`FREE_SHARE`] is free for the
//!   operator (the rest held by everybody else's cars), rounded to the nearest whole space.
//! - Off-street garages are not counted: the extract has 18 garage nodes and no capacity for
//!   any of them.
use crate::scenario::ScenarioError;
use quick_xml::Reader;
use quick_xml::events::Event;
use star_roadnet::RoadNetwork;
use std::collections::{HashMap, HashSet};
use std::io::Read as _;
use std::path::Path;

/// Length of one parallel curb space: 20 ft, the length NYC DOT's Traffic Rules give a
/// metered parking space (and the usual US planning figure).
pub const CURB_SPACE_M: f64 = 6.1;

/// Share of legal curb spaces free for the operator's fleet: 15 %, the free share at which
/// curb parking counts as well managed (Shoup, *The High Cost of Free Parking*, 2005: the
/// 85 % occupancy target; SFpark and NYC DOT's PARK Smart priced toward it). Lower
/// Manhattan's curbs are fuller than that, so this is the generous end.
pub const FREE_SHARE: f64 = 0.15;

/// Shortest edge a vehicle may be parked on (as a cruising leg's end).
pub const MIN_EDGE_M: f64 = 10.0;

/// A place a fleet vehicle cannot use.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlaceError {
    #[error("parking place edge '{0}' is not on the network")]
    NotOnNetwork(String),
    #[error(
        "parking place edge '{0}' is not one a fleet vehicle can stand on (off the main \
         component, not for its class, or under {MIN_EDGE_M} m)"
    )]
    NotParkable(String),
}

/// One place: an edge and the spaces on it the fleet may stand in.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParkingPlace {
    pub edge: String,
    pub spaces: u32,
}

/// Where the fleet may park, with what the places were derived from.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParkingPlaces {
    pub places: Vec<ParkingPlace>,
}

/// What a derivation counted, for the scenario's documentation.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize)]
pub struct ParkingSummary {
    /// Legal curb length on the sides the fleet can use, metres.
    pub legal_curb_m: f64,
    /// All spaces on it, and the share free for the fleet.
    pub curb_spaces: f64,
    pub places: usize,
    pub fleet_spaces: u64,
}

impl ParkingPlaces {
    pub fn total_spaces(&self) -> u64 {
        self.places.iter().map(|p| u64::from(p.spaces)).sum()
    }

    /// Reads a places file (`edge,spaces` with that header). Errors name the file and line.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let file_error = |message: String| ScenarioError::File {
            file: path.to_owned(),
            message,
        };
        let mut reader = csv::Reader::from_path(path)
            .map_err(|e| file_error(format!("cannot read: {e}")))?;
        let headers = reader
            .headers()
            .map_err(|e| file_error(format!("line 1: {e}")))?
            .clone();
        if headers.iter().collect::<Vec<_>>() != ["edge", "spaces"] {
            return Err(file_error(format!(
                "line 1: the header must be 'edge,spaces', not '{}'",
                headers.iter().collect::<Vec<_>>().join(",")
            )));
        }
        let mut places = Vec::new();
        let mut seen = HashSet::new();
        for (i, row) in reader.records().enumerate() {
            let line = i + 2;
            let row = row.map_err(|e| file_error(format!("line {line}: {e}")))?;
            let edge = row.get(0).unwrap_or("").trim().to_owned();
            if edge.is_empty() {
                return Err(file_error(format!("line {line}: empty edge")));
            }
            let raw = row.get(1).unwrap_or("").trim();
            let spaces = raw.parse::<u32>().ok().filter(|s| *s > 0).ok_or_else(|| {
                file_error(format!(
                    "line {line}: spaces must be a whole number above 0, not '{raw}'"
                ))
            })?;
            if !seen.insert(edge.clone()) {
                return Err(file_error(format!("line {line}: edge '{edge}' listed twice")));
            }
            places.push(ParkingPlace { edge, spaces });
        }
        if places.is_empty() {
            return Err(file_error("no place listed".into()));
        }
        Ok(Self { places })
    }

    pub fn write(&self, path: &Path) -> Result<(), ScenarioError> {
        let mut text = String::from("edge,spaces\n");
        for p in &self.places {
            text.push_str(&format!("{},{}\n", p.edge, p.spaces));
        }
        std::fs::write(path, text).map_err(|e| ScenarioError::File {
            file: path.to_owned(),
            message: format!("cannot write: {e}"),
        })
    }

    /// Places on `net` whose edges the fleet can stand on; names the first one that is not.
    pub fn check_on(&self, net: &RoadNetwork) -> Result<(), PlaceError> {
        for p in &self.places {
            let idx = net
                .edge_idx(&p.edge)
                .map_err(|_| PlaceError::NotOnNetwork(p.edge.clone()))?;
            if !parkable(net, idx) {
                return Err(PlaceError::NotParkable(p.edge.clone()));
            }
        }
        Ok(())
    }
}

/// An edge a fleet vehicle can drive to and stand on.
pub fn parkable(net: &RoadNetwork, idx: star_roadnet::EdgeIdx) -> bool {
    let e = net.edge(idx);
    e.routable
        && e.in_main_component
        && e.length_m >= MIN_EDGE_M
        && e
            .lanes
            .first()
            .is_some_and(|l| l.permissions.allows(net.routing_class()))
}

/// Which sides of one way are legal curb.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct LegalSides {
    left: bool,
    right: bool,
}

const PARKING_VALUES: [&str; 9] = [
    "lane",
    "street_side",
    "on_kerb",
    "half_on_kerb",
    "layby",
    "yes",
    "parallel",
    "diagonal",
    "perpendicular",
];
const RESTRICTIONS: [&str; 4] = ["no_stopping", "no_standing", "no_parking", "loading_only"];

fn side_is_legal(tags: &HashMap<String, String>, side: &str) -> bool {
    let tag = |scheme: &str, suffix: &str| {
        tags.get(&format!("{scheme}:{side}{suffix}"))
            .or_else(|| tags.get(&format!("{scheme}:both{suffix}")))
    };
    let kind = tag("parking", "").or_else(|| tag("parking:lane", ""));
    let legal = kind.is_some_and(|v| PARKING_VALUES.contains(&v.as_str()));
    let restricted = tag("parking", ":restriction")
        .is_some_and(|v| RESTRICTIONS.contains(&v.as_str()))
        || tag("parking", ":restriction:conditional").is_some()
        || tag("parking:condition", "").is_some_and(|v| {
            ["no_stopping", "no_standing", "no_parking", "loading"].contains(&v.as_str())
        });
    legal && !restricted
}

/// Every way's legal sides, from an OSM XML extract (`.osm`, or gzip-compressed).
fn legal_sides_by_way(osm: &Path) -> Result<HashMap<String, LegalSides>, ScenarioError> {
    let file_error = |message: String| ScenarioError::File {
        file: osm.to_owned(),
        message,
    };
    let mut bytes = Vec::new();
    std::fs::File::open(osm)
        .and_then(|mut f| f.read_to_end(&mut bytes))
        .map_err(|e| file_error(format!("cannot read: {e}")))?;
    let text = if bytes.starts_with(&[0x1f, 0x8b]) {
        let mut s = String::new();
        flate2::read::MultiGzDecoder::new(&bytes[..])
            .read_to_string(&mut s)
            .map_err(|e| file_error(format!("cannot decompress: {e}")))?;
        s
    } else {
        String::from_utf8(bytes).map_err(|e| file_error(format!("not UTF-8: {e}")))?
    };
    let line_at = |pos: usize| text.as_bytes()[..pos.min(text.len())].iter().filter(|b| **b == b'\n').count() + 1;
    let mut reader = Reader::from_str(&text);
    let mut out = HashMap::new();
    let mut way: Option<(String, HashMap<String, String>)> = None;
    let mut saw_osm = false;
    loop {
        let event = reader.read_event().map_err(|e| {
            file_error(format!(
                "line {}: {e}",
                line_at(reader.error_position() as usize)
            ))
        })?;
        match event {
            Event::Start(e) | Event::Empty(e) => {
                let attr = |key: &[u8]| {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == key)
                        .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
                };
                match e.name().as_ref() {
                    b"osm" => saw_osm = true,
                    b"way" => way = attr(b"id").map(|id| (id, HashMap::new())),
                    b"tag" => {
                        if let (Some((_, tags)), Some(k), Some(v)) =
                            (way.as_mut(), attr(b"k"), attr(b"v"))
                        {
                            tags.insert(k, v);
                        }
                    }
                    _ => {}
                }
            }
            Event::End(e) if e.name().as_ref() == b"way" => {
                if let Some((id, tags)) = way.take() {
                    let sides = LegalSides {
                        left: side_is_legal(&tags, "left"),
                        right: side_is_legal(&tags, "right"),
                    };
                    if sides != LegalSides::default() {
                        out.insert(id, sides);
                    }
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !saw_osm {
        return Err(file_error("not an OpenStreetMap XML file (no <osm> element)".into()));
    }
    Ok(out)
}

/// The way an edge was converted from and whether it runs against it: `-123#2` → (123, true).
fn way_of_edge(edge_id: &str) -> Option<(&str, bool)> {
    if edge_id.starts_with(':') {
        return None; // internal (junction) edge
    }
    let (reverse, rest) = match edge_id.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, edge_id),
    };
    let way = rest.split('#').next().unwrap_or(rest);
    way.bytes().all(|b| b.is_ascii_digit()).then_some((way, reverse))
}

/// Curb places of `net` from the OSM extract it was converted from, by the rule above.
pub fn curb_places_from_osm(
    osm: &Path,
    net: &RoadNetwork,
) -> Result<(ParkingPlaces, ParkingSummary), ScenarioError> {
    let legal = legal_sides_by_way(osm)?;
    let against: HashSet<&str> = net
        .edges()
        .iter()
        .filter_map(|e| way_of_edge(&e.id))
        .filter(|(_, reverse)| *reverse)
        .map(|(way, _)| way)
        .collect();
    let mut summary = ParkingSummary::default();
    let mut places = Vec::new();
    for (i, e) in net.edges().iter().enumerate() {
        let Some((way, reverse)) = way_of_edge(&e.id) else {
            continue;
        };
        let Some(sides) = legal.get(way) else {
            continue;
        };
        if !parkable(net, star_roadnet::EdgeIdx(i as u32)) {
            continue;
        }
        let one_way = !against.contains(way);
        let usable_sides = match (reverse, one_way) {
            (_, true) => u32::from(sides.left) + u32::from(sides.right),
            (false, false) => u32::from(sides.right),
            (true, false) => u32::from(sides.left),
        };
        if usable_sides == 0 {
            continue;
        }
        let curb_m = e.length_m * f64::from(usable_sides);
        let spaces = (curb_m / CURB_SPACE_M).floor();
        summary.legal_curb_m += curb_m;
        summary.curb_spaces += spaces;
        let fleet = (spaces * FREE_SHARE).round() as u32;
        if fleet > 0 {
            places.push(ParkingPlace {
                edge: e.id.clone(),
                spaces: fleet,
            });
        }
    }
    let places = ParkingPlaces { places };
    summary.places = places.places.len();
    summary.fleet_spaces = places.total_spaces();
    Ok((places, summary))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tags(pairs: &[(&str, &str)]) -> HashMap<String, String> {
        pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect()
    }

    #[test]
    fn a_side_is_legal_only_when_tagged_parking_and_unrestricted() {
        let t = tags(&[("parking:both", "lane")]);
        assert!(side_is_legal(&t, "left") && side_is_legal(&t, "right"));
        let t = tags(&[("parking:right", "lane"), ("parking:left", "no")]);
        assert!(side_is_legal(&t, "right") && !side_is_legal(&t, "left"));
        let t = tags(&[("parking:both", "lane"), ("parking:right:restriction", "no_standing")]);
        assert!(side_is_legal(&t, "left") && !side_is_legal(&t, "right"));
        let t = tags(&[
            ("parking:left", "lane"),
            ("parking:left:restriction:conditional", "no_standing @ (Mo-Fr 07:00-19:00)"),
        ]);
        assert!(!side_is_legal(&t, "left"), "a conditional rule is in force");
        let t = tags(&[("parking:lane:left", "parallel")]);
        assert!(side_is_legal(&t, "left"), "the older scheme");
        let t = tags(&[("parking:lane:left", "no_parking")]);
        assert!(!side_is_legal(&t, "left"));
        assert!(!side_is_legal(&tags(&[]), "left"), "untagged is not legal");
    }

    #[test]
    fn edges_map_to_their_way_and_direction() {
        assert_eq!(way_of_edge("-1004369132#1"), Some(("1004369132", true)));
        assert_eq!(way_of_edge("42#0"), Some(("42", false)));
        assert_eq!(way_of_edge("42"), Some(("42", false)));
        assert_eq!(way_of_edge(":cluster_1_0"), None);
        assert_eq!(way_of_edge("E1"), None, "not converted from OSM");
    }

    #[test]
    fn a_places_file_with_a_bad_row_is_refused_with_its_line() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("places.csv");
        std::fs::write(&path, "edge,spaces\nE1,3\nE2,0\n").unwrap();
        let err = ParkingPlaces::load(&path).unwrap_err().to_string();
        assert!(err.contains("places.csv") && err.contains("line 3"), "{err}");
        std::fs::write(&path, "edge,spaces\nE1,3\nE1,2\n").unwrap();
        let err = ParkingPlaces::load(&path).unwrap_err().to_string();
        assert!(err.contains("line 3") && err.contains("twice"), "{err}");
        std::fs::write(&path, "edge,count\nE1,3\n").unwrap();
        let err = ParkingPlaces::load(&path).unwrap_err().to_string();
        assert!(err.contains("line 1"), "{err}");
        std::fs::write(&path, "edge,spaces\nE1,3\nE2,12\n").unwrap();
        let places = ParkingPlaces::load(&path).unwrap();
        assert_eq!(places.total_spaces(), 15);
        let again = dir.path().join("again.csv");
        places.write(&again).unwrap();
        assert_eq!(ParkingPlaces::load(&again).unwrap(), places);
    }

    /// Three streets: way 100 two-way (edges 100#0 and -100#0, 61 m), way 200 one-way
    /// (200#0, 122 m), connected in a loop so every edge is on the main component.
    fn three_streets() -> RoadNetwork {
        let edge = |id: &str, from: &str, to: &str, len: f64| {
            format!(
                "<edge id=\"{id}\" from=\"{from}\" to=\"{to}\"><lane id=\"{id}_0\" index=\"0\" \
                 speed=\"10\" length=\"{len}\" shape=\"0,0 {len},0\"/></edge>\n"
            )
        };
        let mut xml = String::from("<net version=\"1.20\"><location netOffset=\"0,0\" convBoundary=\"0,0,200,200\" origBoundary=\"0,0,200,200\" projParameter=\"!\"/>\n");
        xml += &edge("100#0", "A", "B", 61.0);
        xml += &edge("-100#0", "B", "A", 61.0);
        xml += &edge("200#0", "B", "A", 122.0);
        for (j, x) in [("A", 0), ("B", 100)] {
            xml += &format!("<junction id=\"{j}\" type=\"priority\" x=\"{x}\" y=\"0\"/>\n");
        }
        for (from, to) in [("100#0", "-100#0"), ("100#0", "200#0"), ("-100#0", "100#0"), ("200#0", "100#0")] {
            xml += &format!("<connection from=\"{from}\" to=\"{to}\" fromLane=\"0\" toLane=\"0\" dir=\"s\" state=\"M\"/>\n");
        }
        xml += "</net>\n";
        RoadNetwork::from_xml("three-streets", &xml, star_roadnet::VehicleClass::TAXI).unwrap()
    }

    #[test]
    fn curb_places_count_the_legal_side_a_vehicle_stands_on_at_the_free_share() {
        let net = three_streets();
        let dir = tempfile::tempdir().unwrap();
        let osm = dir.path().join("extract.osm");
        std::fs::write(
            &osm,
            r#"<?xml version="1.0"?><osm version="0.6">
            <way id="100"><nd ref="1"/><nd ref="2"/>
              <tag k="highway" v="residential"/><tag k="parking:right" v="lane"/>
              <tag k="parking:left" v="lane"/><tag k="parking:left:restriction" v="no_standing"/></way>
            <way id="200"><nd ref="2"/><nd ref="1"/>
              <tag k="highway" v="residential"/><tag k="oneway" v="yes"/><tag k="parking:both" v="lane"/></way>
            </osm>"#,
        )
        .unwrap();
        let (places, summary) = curb_places_from_osm(&osm, &net).unwrap();
        // 100#0 runs along way 100: its right side, 61 m = 10 spaces, 15 % = 1.5 → 2.
        // -100#0 runs against it: the way's left side, restricted: none.
        // 200#0, one-way: both sides, 244 m = 40 spaces, 15 % = 6.
        assert_eq!(
            places.places,
            vec![
                ParkingPlace { edge: "100#0".into(), spaces: 2 },
                ParkingPlace { edge: "200#0".into(), spaces: 6 },
            ]
        );
        assert_eq!(summary.curb_spaces, 50.0);
        assert_eq!(summary.fleet_spaces, 8);
        assert!((summary.legal_curb_m - 305.0).abs() < 1e-9);
        places.check_on(&net).unwrap();
        let elsewhere = ParkingPlaces { places: vec![ParkingPlace { edge: "nowhere".into(), spaces: 1 }] };
        assert_eq!(elsewhere.check_on(&net), Err(PlaceError::NotOnNetwork("nowhere".into())));

        std::fs::write(&osm, "<net/>").unwrap();
        let err = curb_places_from_osm(&osm, &net).unwrap_err().to_string();
        assert!(err.contains("extract.osm") && err.contains("OpenStreetMap"), "{err}");
    }
}
