//! Streaming parse of SUMO `.net.xml` files into the network's parts.
use crate::error::NetworkError;
use crate::projection::Projection;
use crate::vclass::{Permissions, VehicleClass};
use crate::{Connection, Edge, EdgeIdx, Junction, Lane, Point};
use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};
use std::collections::HashMap;
use std::io::Read;
use std::path::{Path, PathBuf};

pub(crate) struct ParsedNetwork {
    pub edges: Vec<Edge>,
    pub junctions: Vec<Junction>,
    pub connections: Vec<Connection>,
    pub projection: Option<Projection>,
}

pub(crate) fn parse_file(path: &Path, class: VehicleClass) -> Result<ParsedNetwork, NetworkError> {
    let io = |source| NetworkError::Io {
        file: path.to_owned(),
        source,
    };
    let bytes = std::fs::read(path).map_err(io)?;
    // Detect gzip by its magic number, not the file name.
    let text = if bytes.starts_with(&[0x1f, 0x8b]) {
        let mut text = String::new();
        flate2::read::MultiGzDecoder::new(&bytes[..])
            .read_to_string(&mut text)
            .map_err(io)?;
        text
    } else {
        String::from_utf8(bytes)
            .map_err(|e| io(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))?
    };
    parse_str(path, &text, class)
}

struct RawConnection {
    /// Byte offset of the element; turned into a line only for an error (counting lines
    /// for every connection would make loading quadratic).
    pos: usize,
    from: String,
    to: String,
    from_lane: u32,
    to_lane: u32,
    via: Option<String>,
    /// The traffic light controlling the connection and its link index there.
    signal: Option<(String, usize)>,
}

struct Parser<'a> {
    file: PathBuf,
    text: &'a str,
    class: VehicleClass,
}

impl Parser<'_> {
    fn line_at(&self, pos: usize) -> usize {
        self.text.as_bytes()[..pos.min(self.text.len())]
            .iter()
            .filter(|b| **b == b'\n')
            .count()
            + 1
    }

    fn element_error(
        &self,
        pos: usize,
        element: &str,
        id: Option<&str>,
        message: impl Into<String>,
    ) -> NetworkError {
        NetworkError::Element {
            file: self.file.clone(),
            line: self.line_at(pos),
            element: element.to_owned(),
            id: id.map(str::to_owned),
            message: message.into(),
        }
    }
}

/// Attributes of one element, decoded once.
struct Attrs<'p, 'a> {
    parser: &'p Parser<'a>,
    element: String,
    pos: usize,
    values: Vec<(String, String)>,
}

impl<'p, 'a> Attrs<'p, 'a> {
    fn read(parser: &'p Parser<'a>, e: &BytesStart<'_>, pos: usize) -> Result<Self, NetworkError> {
        let element = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        let mut values = Vec::new();
        for attr in e.attributes() {
            let attr = attr.map_err(|err| {
                parser.element_error(pos, &element, None, format!("bad attribute: {err}"))
            })?;
            let key = String::from_utf8_lossy(attr.key.as_ref()).into_owned();
            let value = attr
                .unescape_value()
                .map_err(|err| {
                    parser.element_error(
                        pos,
                        &element,
                        None,
                        format!("bad value of '{key}': {err}"),
                    )
                })?
                .into_owned();
            values.push((key, value));
        }
        Ok(Self {
            parser,
            element,
            pos,
            values,
        })
    }

    fn get(&self, key: &str) -> Option<&str> {
        self.values
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn id(&self) -> Option<&str> {
        self.get("id")
    }

    fn error(&self, message: impl Into<String>) -> NetworkError {
        self.parser
            .element_error(self.pos, &self.element, self.id(), message)
    }

    fn required(&self, key: &str) -> Result<&str, NetworkError> {
        self.get(key)
            .ok_or_else(|| self.error(format!("missing attribute '{key}'")))
    }

    fn number(&self, key: &str) -> Result<f64, NetworkError> {
        let raw = self.required(key)?;
        raw.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| self.error(format!("attribute '{key}' is not a number: '{raw}'")))
    }

    fn unsigned(&self, key: &str) -> Result<u32, NetworkError> {
        let raw = self.required(key)?;
        raw.parse::<u32>().map_err(|_| {
            self.error(format!(
                "attribute '{key}' is not a non-negative integer: '{raw}'"
            ))
        })
    }

    fn shape(&self, key: &str) -> Result<Option<Vec<Point>>, NetworkError> {
        let Some(raw) = self.get(key) else {
            return Ok(None);
        };
        let bad = || {
            self.error(format!(
                "attribute '{key}' is not a list of x,y points: '{raw}'"
            ))
        };
        let points = raw
            .split_whitespace()
            .map(|pair| {
                let mut it = pair.split(',').map(str::parse::<f64>);
                match (it.next(), it.next()) {
                    (Some(Ok(x)), Some(Ok(y))) if x.is_finite() && y.is_finite() => {
                        Ok(Point { x, y })
                    }
                    _ => Err(bad()),
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        if points.len() < 2 {
            return Err(bad());
        }
        Ok(Some(points))
    }
}

pub(crate) fn parse_str(
    path: &Path,
    text: &str,
    class: VehicleClass,
) -> Result<ParsedNetwork, NetworkError> {
    let parser = Parser {
        file: path.to_owned(),
        text,
        class,
    };
    let mut reader = Reader::from_str(text);
    reader.config_mut().trim_text(true);

    let mut edges: Vec<Edge> = Vec::new();
    let mut junctions = Vec::new();
    let mut raw_connections = Vec::new();
    let mut internal_lanes: HashMap<String, (f64, f64)> = HashMap::new();
    let mut projection = None;
    let mut saw_net = false;
    // Traffic-light programs: id → (duration, state) of each phase, in order.
    let mut programs: HashMap<String, Vec<(f64, String)>> = HashMap::new();
    let mut open_program: Option<String> = None;
    // The edge whose <lane> children are being read, and whether it is internal.
    let mut open_edge: Option<(Edge, usize)> = None;
    let mut open_internal = false;

    loop {
        let event = reader.read_event().map_err(|e| NetworkError::Xml {
            file: parser.file.clone(),
            line: parser.line_at(reader.error_position() as usize),
            message: e.to_string(),
        })?;
        let pos = reader.buffer_position() as usize;
        let (start, is_empty) = match &event {
            Event::Start(e) => (Some(e), false),
            Event::Empty(e) => (Some(e), true),
            Event::End(e) => {
                if e.name().as_ref() == b"tlLogic" {
                    open_program = None;
                }
                if e.name().as_ref() == b"edge" {
                    if let Some((edge, edge_pos)) = open_edge.take() {
                        edges.push(finish_edge(&parser, edge, edge_pos)?);
                    }
                    open_internal = false;
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let Some(e) = start else { continue };
        match e.name().as_ref() {
            b"net" => saw_net = true,
            b"location" => {
                let a = Attrs::read(&parser, e, pos)?;
                projection = Projection::from_location(a.get("netOffset"), a.get("projParameter"))
                    .map_err(|m| a.error(m))?;
            }
            b"edge" => {
                let a = Attrs::read(&parser, e, pos)?;
                let id = a.required("id")?.to_owned();
                let function = a.get("function").unwrap_or("normal");
                if function != "normal" {
                    open_internal = function == "internal" && !is_empty;
                    continue;
                }
                let edge = Edge {
                    name: a.get("name").map(str::to_owned),
                    from_junction: a.required("from")?.to_owned(),
                    to_junction: a.required("to")?.to_owned(),
                    id,
                    lanes: Vec::new(),
                    length_m: 0.0,
                    speed_mps: 0.0,
                    routable: false,
                    in_main_component: false,
                };
                if is_empty {
                    return Err(a.error("edge has no lanes"));
                }
                open_edge = Some((edge, pos));
            }
            b"lane" => {
                let a = Attrs::read(&parser, e, pos)?;
                let id = a.required("id")?.to_owned();
                let length_m = a.number("length")?;
                let speed_mps = a.number("speed")?;
                if length_m < 0.0 || speed_mps < 0.0 {
                    return Err(a.error("length and speed must be >= 0"));
                }
                if open_internal {
                    internal_lanes.insert(id, (length_m, speed_mps));
                } else if let Some((edge, _)) = open_edge.as_mut() {
                    let permissions =
                        Permissions::from_attributes(a.get("allow"), a.get("disallow"))
                            .map_err(|e| a.error(e.to_string()))?;
                    let shape = a
                        .shape("shape")?
                        .ok_or_else(|| a.error("missing attribute 'shape'"))?;
                    edge.lanes.push(Lane {
                        id,
                        index: a.unsigned("index")?,
                        length_m,
                        speed_mps,
                        permissions,
                        shape,
                    });
                }
            }
            b"junction" => {
                let a = Attrs::read(&parser, e, pos)?;
                let id = a.required("id")?;
                if a.get("type") == Some("internal") {
                    continue;
                }
                junctions.push(Junction {
                    id: id.to_owned(),
                    position: Point {
                        x: a.number("x")?,
                        y: a.number("y")?,
                    },
                });
            }
            b"tlLogic" => {
                let a = Attrs::read(&parser, e, pos)?;
                let id = a.required("id")?.to_owned();
                // A network may hold several programs per light; the first one is the default.
                if !programs.contains_key(&id) && !is_empty {
                    programs.insert(id.clone(), Vec::new());
                    open_program = Some(id);
                }
            }
            b"phase" => {
                if let Some(id) = &open_program {
                    let a = Attrs::read(&parser, e, pos)?;
                    let duration = a.number("duration")?;
                    if duration < 0.0 {
                        return Err(a.error("phase duration must be >= 0"));
                    }
                    let state = a.required("state")?.to_owned();
                    programs
                        .get_mut(id)
                        .expect("opened")
                        .push((duration, state));
                }
            }
            b"connection" => {
                let a = Attrs::read(&parser, e, pos)?;
                let from = a.required("from")?;
                let to = a.required("to")?;
                // Connections inside junctions (between internal lanes) carry no routing information.
                if from.starts_with(':') || to.starts_with(':') {
                    continue;
                }
                raw_connections.push(RawConnection {
                    pos,
                    from: from.to_owned(),
                    to: to.to_owned(),
                    from_lane: a.unsigned("fromLane")?,
                    to_lane: a.unsigned("toLane")?,
                    via: a.get("via").map(str::to_owned),
                    // linkIndex -1 marks a connection the light does not control.
                    signal: match (a.get("tl"), a.get("linkIndex")) {
                        (Some(tl), Some(_)) => {
                            let link = a.number("linkIndex")?;
                            (link >= 0.0).then(|| (tl.to_owned(), link as usize))
                        }
                        _ => None,
                    },
                });
            }
            _ => {}
        }
    }
    if !saw_net {
        return Err(NetworkError::Network {
            file: parser.file,
            message: "not a SUMO network: no <net> element".into(),
        });
    }
    if edges.is_empty() {
        return Err(NetworkError::Network {
            file: parser.file,
            message: "the network has no normal edges".into(),
        });
    }
    let index: HashMap<&str, EdgeIdx> = edges
        .iter()
        .enumerate()
        .map(|(i, e)| (e.id.as_str(), EdgeIdx(i as u32)))
        .collect();
    if index.len() != edges.len() {
        let mut seen = std::collections::HashSet::new();
        let dup = edges
            .iter()
            .find(|e| !seen.insert(e.id.as_str()))
            .map(|e| e.id.clone())
            .unwrap_or_default();
        return Err(NetworkError::Network {
            file: parser.file,
            message: format!("duplicate edge id '{dup}'"),
        });
    }
    let mut connections = Vec::with_capacity(raw_connections.len());
    for c in raw_connections {
        let conn_error = |message: String| NetworkError::Element {
            file: parser.file.clone(),
            line: parser.line_at(c.pos),
            element: "connection".into(),
            id: None,
            message,
        };
        let from = *index
            .get(c.from.as_str())
            .ok_or_else(|| conn_error(format!("unknown 'from' edge '{}'", c.from)))?;
        let to = *index
            .get(c.to.as_str())
            .ok_or_else(|| conn_error(format!("unknown 'to' edge '{}'", c.to)))?;
        let lane_allows = |edge: EdgeIdx, lane: u32| {
            edges[edge.index()]
                .lanes
                .iter()
                .find(|l| l.index == lane)
                .map(|l| l.permissions.allows(class))
        };
        match (lane_allows(from, c.from_lane), lane_allows(to, c.to_lane)) {
            (Some(true), Some(true)) => {}
            (Some(_), Some(_)) => continue,
            _ => {
                return Err(conn_error(format!(
                    "lane {} or {} does not exist",
                    c.from_lane, c.to_lane
                )));
            }
        }
        let via = match c.via {
            Some(lane) => Some(
                *internal_lanes
                    .get(&lane)
                    .ok_or_else(|| conn_error(format!("unknown 'via' lane '{lane}'")))?,
            ),
            None => None,
        };
        let signal_delay_s = match &c.signal {
            Some((tl, link)) => {
                let program = programs
                    .get(tl)
                    .ok_or_else(|| conn_error(format!("unknown traffic light '{tl}'")))?;
                expected_signal_delay_s(program, *link)
                    .ok_or_else(|| conn_error(format!("traffic light '{tl}' has no link {link}")))?
            }
            None => 0.0,
        };
        connections.push(Connection {
            from,
            to,
            from_lane: c.from_lane,
            to_lane: c.to_lane,
            via,
            signal_delay_s,
        });
    }
    Ok(ParsedNetwork {
        edges,
        junctions,
        connections,
        projection,
    })
}

fn finish_edge(parser: &Parser<'_>, mut edge: Edge, pos: usize) -> Result<Edge, NetworkError> {
    if edge.lanes.is_empty() {
        return Err(parser.element_error(pos, "edge", Some(&edge.id), "edge has no lanes"));
    }
    let usable: Vec<&Lane> = edge
        .lanes
        .iter()
        .filter(|l| l.permissions.allows(parser.class) && l.speed_mps > 0.0)
        .collect();
    edge.length_m = usable.first().unwrap_or(&&edge.lanes[0]).length_m.max(0.01);
    edge.speed_mps = usable.iter().map(|l| l.speed_mps).fold(0.0, f64::max);
    edge.routable = !usable.is_empty();
    Ok(edge)
}

/// The mean wait at a signal for a vehicle arriving at a uniformly random moment of the cycle
/// (Webster's uniform-delay term without queueing): each red interval of length r costs
/// r²/2 over a cycle of length C, so the mean is Σ r² / (2C). Yellow counts as red (a vehicle
/// that arrives on yellow stops). `None` when a phase state is shorter than the link index.
pub(crate) fn expected_signal_delay_s(program: &[(f64, String)], link: usize) -> Option<f64> {
    let cycle: f64 = program.iter().map(|(d, _)| d).sum();
    if cycle <= 0.0 {
        return Some(0.0);
    }
    let stops: Vec<(f64, bool)> = program
        .iter()
        .map(|(d, state)| {
            state
                .as_bytes()
                .get(link)
                .map(|s| (*d, matches!(s, b'r' | b'y' | b'u')))
        })
        .collect::<Option<_>>()?;
    // Red runs, joined across the end of the cycle.
    let mut runs = Vec::new();
    let mut current = 0.0;
    for (d, red) in &stops {
        if *red {
            current += d;
        } else if current > 0.0 {
            runs.push(current);
            current = 0.0;
        }
    }
    if current > 0.0 {
        match (stops.first(), runs.is_empty()) {
            (Some((_, true)), false) => runs[0] += current,
            _ => runs.push(current),
        }
    }
    Some(runs.iter().map(|r| r * r).sum::<f64>() / (2.0 * cycle))
}

#[cfg(test)]
mod signal_tests {
    use super::expected_signal_delay_s;

    fn program(phases: &[(f64, &str)]) -> Vec<(f64, String)> {
        phases.iter().map(|(d, s)| (*d, (*s).to_owned())).collect()
    }

    #[test]
    fn uniform_delay_is_red_squared_over_twice_the_cycle() {
        // SUMO's default two-phase program: 42 s green, 3 s yellow, then the other way.
        let p = program(&[(42.0, "Gr"), (3.0, "yr"), (42.0, "rG"), (3.0, "ry")]);
        // Link 0 is red (yellow included) for 3 + 42 + 3 = 48 s of 90 s.
        assert!((expected_signal_delay_s(&p, 0).unwrap() - 48.0 * 48.0 / 180.0).abs() < 1e-9);
        // Link 1: red 42 + 3 at the start joined with the final 3 s of yellow across the cycle end.
        assert!((expected_signal_delay_s(&p, 1).unwrap() - 48.0 * 48.0 / 180.0).abs() < 1e-9);
        assert_eq!(
            expected_signal_delay_s(&program(&[(30.0, "G")]), 0),
            Some(0.0)
        );
        assert_eq!(expected_signal_delay_s(&p, 2), None, "no such link");
    }
}
