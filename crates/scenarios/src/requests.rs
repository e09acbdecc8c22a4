//! Ride requests from a SUMO person file: `<person id depart departPos><ride from to lines="taxi"/></person>`,
//! the format of the paper's Lower Manhattan requests.
use crate::scenario::ScenarioError;
use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};
use std::path::Path;

/// One ride request as the file states it.
#[derive(Debug, Clone, PartialEq)]
pub struct RideRequest {
    pub id: String,
    /// Request time, simulation seconds.
    pub depart_s: f64,
    pub from_edge: String,
    /// Metres from the start of `from_edge`.
    pub depart_pos_m: f64,
    pub to_edge: String,
}

/// Requests with `begin <= depart < end` (all when `window` is `None`), in file order.
/// Errors name the file and line.
pub fn load_person_requests(
    path: &Path,
    window: Option<(f64, f64)>,
) -> Result<Vec<RideRequest>, ScenarioError> {
    let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::File {
        file: path.to_owned(),
        message: format!("cannot read: {e}"),
    })?;
    let line_at = |pos: usize| {
        text.as_bytes()[..pos.min(text.len())]
            .iter()
            .filter(|b| **b == b'\n')
            .count()
            + 1
    };
    let error = |pos: usize, message: String| ScenarioError::File {
        file: path.to_owned(),
        message: format!("line {}: {message}", line_at(pos)),
    };
    let attr =
        |e: &BytesStart<'_>, key: &str, pos: usize| -> Result<Option<String>, ScenarioError> {
            for a in e.attributes() {
                let a = a.map_err(|err| error(pos, err.to_string()))?;
                if a.key.as_ref() == key.as_bytes() {
                    return Ok(Some(
                        a.unescape_value()
                            .map_err(|err| error(pos, err.to_string()))?
                            .into_owned(),
                    ));
                }
            }
            Ok(None)
        };
    let number = |raw: Option<String>,
                  key: &str,
                  pos: usize,
                  default: Option<f64>|
     -> Result<f64, ScenarioError> {
        match raw {
            Some(v) => v
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| error(pos, format!("attribute '{key}' is not a number: '{v}'"))),
            None => default.ok_or_else(|| error(pos, format!("missing attribute '{key}'"))),
        }
    };
    let mut reader = Reader::from_str(&text);
    let mut out = Vec::new();
    // The person being read: (id, depart, departPos, element position).
    let mut person: Option<(String, f64, f64, usize)> = None;
    loop {
        let pos = reader.buffer_position() as usize;
        let event = reader
            .read_event()
            .map_err(|e| error(reader.error_position() as usize, e.to_string()))?;
        match event {
            Event::Start(e) if e.name().as_ref() == b"person" => {
                let id = attr(&e, "id", pos)?
                    .ok_or_else(|| error(pos, "<person> without 'id'".into()))?;
                let depart = number(attr(&e, "depart", pos)?, "depart", pos, None)?;
                let depart_pos = number(attr(&e, "departPos", pos)?, "departPos", pos, Some(0.0))?;
                person = Some((id, depart, depart_pos, pos));
            }
            Event::Empty(e) | Event::Start(e) if e.name().as_ref() == b"ride" => {
                let Some((id, depart, depart_pos, _)) = person.as_ref() else {
                    return Err(error(pos, "<ride> outside a <person>".into()));
                };
                let from = attr(&e, "from", pos)?
                    .ok_or_else(|| error(pos, format!("ride of '{id}' without 'from'")))?;
                let to = attr(&e, "to", pos)?
                    .ok_or_else(|| error(pos, format!("ride of '{id}' without 'to'")))?;
                let in_window = window.is_none_or(|(begin, end)| *depart >= begin && *depart < end);
                if in_window {
                    out.push(RideRequest {
                        id: id.clone(),
                        depart_s: *depart,
                        from_edge: from,
                        depart_pos_m: *depart_pos,
                        to_edge: to,
                    });
                }
            }
            Event::End(e) if e.name().as_ref() == b"person" => person = None,
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some((id, _, _, pos)) = person {
        return Err(error(pos, format!("<person id=\"{id}\"> is not closed")));
    }
    Ok(out)
}
