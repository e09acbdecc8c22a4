//! Street friction: a network whose every lane's speed limit is scaled by a factor, so that
//! SUMO, the dispatcher and the policy all drive and plan on the slower streets (what
//! signals-to-pedestrians-to-double-parking friction does to the speeds drivers reach; the
//! calibration behind the factor a scenario uses is
//! `experiments/can-street-friction-make-lower-manhattan-as-slow-as-it-is/`).
use crate::scenario::ScenarioError;
use std::io::{Read as _, Write as _};
use std::path::Path;

/// Why a network's lane speeds could not be scaled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrictionError {
    #[error("the friction factor must be in (0, 1], got {0}")]
    Factor(f64),
    /// A `<lane>` tag the scaling cannot read, by its line in the file.
    #[error("line {line}: {message}")]
    Lane { line: usize, message: String },
    #[error("no <lane> with a speed: not a SUMO network")]
    NoLanes,
}

/// `xml` (a SUMO `.net.xml`) with every `<lane>`'s `speed` multiplied by `factor`, junction
/// lanes included; nothing else changes. Errors name the line of a lane whose speed is not a
/// number, and a network with no lane speed at all.
pub fn scale_lane_speeds(xml: &str, factor: f64) -> Result<String, FrictionError> {
    if !(factor > 0.0 && factor <= 1.0) {
        return Err(FrictionError::Factor(factor));
    }
    let lane = |rest: &str, at: usize, message: String| FrictionError::Lane {
        line: line_of(xml, rest, at),
        message,
    };
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    let mut scaled = 0usize;
    while let Some(at) = rest.find("<lane ") {
        let tag_end = rest[at..]
            .find('>')
            .map(|e| at + e)
            .ok_or_else(|| lane(rest, at, "a <lane> tag that never ends".into()))?;
        let tag = &rest[at..tag_end];
        out.push_str(&rest[..at]);
        match tag.find(" speed=\"") {
            Some(s) => {
                let value_start = s + " speed=\"".len();
                let value_end = tag[value_start..]
                    .find('"')
                    .map(|e| value_start + e)
                    .ok_or_else(|| lane(rest, at, "an unquoted lane speed".into()))?;
                let speed: f64 = tag[value_start..value_end].parse().map_err(|_| {
                    let value = &tag[value_start..value_end];
                    lane(rest, at, format!("lane speed '{value}' is not a number"))
                })?;
                out.push_str(&tag[..value_start]);
                out.push_str(&format!("{:.4}", speed * factor));
                out.push_str(&tag[value_end..]);
                scaled += 1;
            }
            None => out.push_str(tag),
        }
        rest = &rest[tag_end..];
    }
    out.push_str(rest);
    if scaled == 0 {
        return Err(FrictionError::NoLanes);
    }
    Ok(out)
}

fn line_of(xml: &str, rest: &str, at: usize) -> usize {
    let offset = xml.len() - rest.len() + at;
    xml[..offset].matches('\n').count() + 1
}

/// Writes `net` (`.net.xml`, or `.gz`) with its lane speeds scaled by `factor` to `out`
/// (gzip-compressed when it ends in `.gz`), whole or not at all.
pub fn write_friction_network(net: &Path, factor: f64, out: &Path) -> Result<(), ScenarioError> {
    let bytes = std::fs::read(net).map_err(|e| ScenarioError::file(net, format!("cannot read: {e}")))?;
    let mut xml = String::new();
    let read = if net.extension().is_some_and(|e| e == "gz") {
        flate2::read::MultiGzDecoder::new(&bytes[..]).read_to_string(&mut xml)
    } else {
        (&bytes[..]).read_to_string(&mut xml)
    };
    read.map_err(|e| ScenarioError::file(net, format!("cannot read: {e}")))?;
    let scaled =
        scale_lane_speeds(&xml, factor).map_err(|e| ScenarioError::file(net, e.to_string()))?;
    star_files::write_by_rename(out, |tmp| {
        let file = std::fs::File::create(tmp)
            .map_err(|e| ScenarioError::file(tmp, format!("cannot write: {e}")))?;
        let written = if out.extension().is_some_and(|e| e == "gz") {
            let mut gz = flate2::write::GzEncoder::new(file, flate2::Compression::default());
            gz.write_all(scaled.as_bytes()).and_then(|()| gz.finish().map(drop))
        } else {
            let mut file = file;
            file.write_all(scaled.as_bytes())
        };
        written.map_err(|e| ScenarioError::file(tmp, format!("cannot write: {e}")))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const NET: &str = r#"<net>
    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" speed="6.50" length="5.0" shape="0,0 1,1"/>
    </edge>
    <edge id="a" from="j0" to="j1">
        <lane id="a_0" index="0" disallow="pedestrian" speed="11.18" length="80.0" shape="0,0 80,0"/>
        <lane id="a_1" index="1" speed="11.18" length="80.0" shape="0,3 80,3"/>
    </edge>
    <type id="highway.residential" speed="13.89"/>
</net>
"#;

    #[test]
    fn every_lane_speed_is_scaled_and_nothing_else_changes() {
        let scaled = scale_lane_speeds(NET, 0.5).unwrap();
        assert!(scaled.contains(r#"id=":j0_0_0" index="0" speed="3.2500" length="5.0""#), "{scaled}");
        assert_eq!(scaled.matches(r#"speed="5.5900""#).count(), 2, "{scaled}");
        // Not a lane: the type's speed (netconvert's, unused by SUMO's run) is left alone.
        assert!(scaled.contains(r#"<type id="highway.residential" speed="13.89"/>"#));
        assert_eq!(
            scaled.replace("3.2500", "6.50").replace("5.5900", "11.18"),
            NET,
            "only the lane speeds differ"
        );
    }

    #[test]
    fn a_bad_factor_or_speed_is_an_error_naming_it() {
        assert_eq!(scale_lane_speeds(NET, 0.0), Err(FrictionError::Factor(0.0)));
        assert!(scale_lane_speeds(NET, 1.5).unwrap_err().to_string().contains("(0, 1], got 1.5"));
        let bad = NET.replace(r#"speed="11.18" length="80.0" shape="0,3"#, r#"speed="fast" length="80.0" shape="0,3"#);
        let err = scale_lane_speeds(&bad, 0.5).unwrap_err();
        assert!(matches!(&err, FrictionError::Lane { line: 7, message } if message.contains("'fast'")), "{err}");
        assert_eq!(scale_lane_speeds("<net></net>", 0.5), Err(FrictionError::NoLanes));
    }
}
