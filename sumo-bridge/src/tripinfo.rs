//! The paper's metrics of a bare SUMO run (SUMO's own taxi dispatch, no TraCI), from its
//! `--tripinfo-output` (written with `--tripinfo-output.write-unfinished` and the emissions
//! device on the fleet): fleet CO2 and distance from the taxis' `<tripinfo>`, waits and rides
//! from the persons' `<ride>`. A request counts as served once picked up, as in the bridge;
//! `Metrics::service_rate_within_wait` keeps only pickups within W, the promise SUMO's
//! dispatchers do not make (they also drive to passengers who have waited longer).
use crate::metrics::{Measurements, ServedTrip};
use crate::scenario::ScenarioError;
use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};
use std::collections::{HashMap, HashSet};
use std::path::Path;

/// Attribute `key` of a SUMO output element, unescaped (shared by readers of SUMO's XML outputs).
pub fn attribute(e: &BytesStart<'_>, key: &str) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.as_ref() == key.as_bytes())
        .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
}

/// Attribute `key` as a finite number.
pub fn number(e: &BytesStart<'_>, key: &str) -> Option<f64> {
    attribute(e, key)?
        .parse()
        .ok()
        .filter(|v: &f64| v.is_finite())
}

/// Measurements of the fleet `fleet` and the requests `direct_s` (person id → direct ride
/// time, the bridge's free-flow estimate) from a tripinfo file.
pub fn measurements(
    path: &Path,
    fleet: &[String],
    direct_s: &HashMap<String, f64>,
    max_wait_s: f64,
) -> Result<Measurements, ScenarioError> {
    let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::File {
        file: path.to_owned(),
        message: format!("cannot read: {e}"),
    })?;
    let fleet_set: HashSet<&str> = fleet.iter().map(String::as_str).collect();
    let mut reader = Reader::from_str(&text);
    let mut distance: HashMap<String, f64> = HashMap::new();
    let mut co2_mg = 0.0;
    let mut served = Vec::new();
    let mut received = 0u64;
    // The element being read: a fleet vehicle's tripinfo, or a request's personinfo.
    let mut vehicle: Option<String> = None;
    let mut person: Option<String> = None;
    loop {
        let event = reader.read_event().map_err(|e| ScenarioError::File {
            file: path.to_owned(),
            message: format!("position {}: {e}", reader.error_position()),
        })?;
        match event {
            Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                b"tripinfo" => {
                    vehicle = attribute(&e, "id").filter(|id| fleet_set.contains(id.as_str()));
                    if let Some(id) = &vehicle {
                        distance.insert(id.clone(), number(&e, "routeLength").unwrap_or(0.0));
                    }
                }
                b"emissions" if vehicle.is_some() => co2_mg += number(&e, "CO2_abs").unwrap_or(0.0),
                b"personinfo" => {
                    person = attribute(&e, "id").filter(|id| direct_s.contains_key(id));
                    received += u64::from(person.is_some());
                }
                b"ride" => {
                    let Some(id) = &person else { continue };
                    let picked_up =
                        attribute(&e, "vehicle").is_some_and(|v| fleet_set.contains(v.as_str()));
                    let wait = number(&e, "waitingTime");
                    if let (true, Some(wait_s)) = (picked_up, wait) {
                        let arrived = number(&e, "arrival").is_some_and(|a| a >= 0.0);
                        served.push(ServedTrip {
                            wait_s,
                            planned_wait_s: None,
                            // A ride's duration is from boarding to arrival (its wait is apart).
                            ride_s: arrived.then(|| number(&e, "duration").unwrap_or(0.0)),
                            direct_s: direct_s[id],
                            direct_free_flow_s: direct_s[id],
                            direct_m: None,
                        });
                    }
                    person = None;
                }
                _ => {}
            },
            Event::End(e) if e.name().as_ref() == b"tripinfo" => vehicle = None,
            Event::End(e) if e.name().as_ref() == b"personinfo" => person = None,
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(Measurements {
        requests_received: received,
        requests_rejected: received - served.len() as u64,
        served,
        fleet_co2_g: co2_mg / 1000.0,
        fleet_distance_m: fleet
            .iter()
            .map(|id| distance.get(id).copied().unwrap_or(0.0))
            .collect(),
        mechanics: Default::default(),
        max_wait_s,
        unserved_direct_m: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fleet_co2_rides_and_waits_come_from_tripinfo() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("tripinfo.xml");
        std::fs::write(
            &file,
            r#"<tripinfos>
    <tripinfo id="taxi0" routeLength="1500.0"><emissions CO2_abs="2000000.0"/></tripinfo>
    <tripinfo id="hdv3" routeLength="900.0"><emissions CO2_abs="7000000.0"/></tripinfo>
    <tripinfo id="taxi1" routeLength="500.0"><emissions CO2_abs="1000000.0"/></tripinfo>
    <personinfo id="p0"><ride waitingTime="60.00" vehicle="taxi0" depart="100" arrival="400.00" duration="300.00"/></personinfo>
    <personinfo id="p1"><ride waitingTime="250.00" vehicle="taxi1" depart="300" arrival="-1" duration="-1"/></personinfo>
    <personinfo id="p2"><ride waitingTime="500.00" vehicle="" depart="-1" arrival="-1" duration="-1"/></personinfo>
    <personinfo id="other"><ride waitingTime="1.00" vehicle="taxi0" depart="5" arrival="9" duration="4"/></personinfo>
</tripinfos>"#,
        )
        .unwrap();
        let fleet = vec!["taxi0".to_owned(), "taxi1".to_owned()];
        let direct: HashMap<String, f64> = [("p0", 250.0), ("p1", 100.0), ("p2", 80.0)]
            .into_iter()
            .map(|(k, v)| (k.to_owned(), v))
            .collect();
        let m = measurements(&file, &fleet, &direct, 180.0).unwrap();
        assert_eq!(
            m.requests_received, 3,
            "persons outside the run's requests are not counted"
        );
        assert_eq!(m.served.len(), 2);
        assert_eq!(m.requests_rejected, 1);
        assert_eq!(m.fleet_co2_g, 3000.0, "the fleet's CO2 only, mg → g");
        assert_eq!(m.fleet_distance_m, vec![1500.0, 500.0]);
        assert_eq!(m.served[0].ride_s, Some(300.0));
        assert_eq!(m.served[1].ride_s, None, "still riding at the end");
        let metrics = crate::metrics::Metrics::compute(&m);
        assert_eq!(metrics.late_pickups, 1, "p1 waited 250 s > W");
        assert_eq!(metrics.average_travel_delay_s, Some(50.0));
    }
}
