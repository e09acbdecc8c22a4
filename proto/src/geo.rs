//! WGS84 positions on the wire: an operator backend knows its vehicles by GPS, so every
//! `Position` of a request may be a `GeoPoint` instead of an edge. The services map-match
//! those points onto the network they serve before converting the request (the matcher is
//! theirs: this crate does not know the network), and fill the WGS84 point of every position
//! they answer with.
use crate::pb;
use star_domain::ValidationError;

/// Maps (lat, lon, heading) to (edge id, offset along it), or says why not (too far from
/// every edge, network not geo-referenced): the matcher's error, whose sentence the field's
/// INVALID_ARGUMENT carries.
pub type Matcher<'a> =
    dyn FnMut(f64, f64, Option<f64>) -> Result<(String, f64), MatchFailure> + 'a;

/// Why the matcher refused a point (its `Display` is the message).
pub type MatchFailure = Box<dyn std::error::Error + Send + Sync>;

/// Gives the WGS84 point `offset` metres along an edge (its midpoint for `None`), when the
/// network is geo-referenced.
pub type Locator<'a> = dyn Fn(&str, Option<f64>) -> Option<pb::GeoPoint> + 'a;

/// Checks a point's coordinates: finite, latitude within ±90°, longitude within ±180°,
/// heading within [0, 360).
fn checked(p: &pb::GeoPoint) -> Result<(), String> {
    if !(p.lat.is_finite() && (-90.0..=90.0).contains(&p.lat)) {
        return Err(format!("lat must be within -90..90 degrees, got {}", p.lat));
    }
    if !(p.lon.is_finite() && (-180.0..=180.0).contains(&p.lon)) {
        return Err(format!(
            "lon must be within -180..180 degrees, got {}",
            p.lon
        ));
    }
    if let Some(h) = p.heading_deg
        && !(h.is_finite() && (0.0..360.0).contains(&h))
    {
        return Err(format!("heading_deg must be within 0..360, got {h}"));
    }
    Ok(())
}

/// A field path, built only when an error names it: most calls carry no point at all, and a
/// call of thousands of vehicles should not format thousands of paths to find that out.
type Field<'a> = &'a dyn Fn() -> String;

/// Replaces `position`'s point by the edge it lies on (the field path names it in errors).
fn match_one(
    position: &mut Option<pb::Position>,
    field: Field<'_>,
    matcher: &mut Matcher<'_>,
) -> Result<usize, ValidationError> {
    let Some(p) = position.as_mut() else {
        return Ok(0);
    };
    let Some(point) = p.point.take() else {
        return Ok(0);
    };
    let invalid = |why: String| ValidationError::new(format!("{}.point", field()), why);
    if !p.edge_id.is_empty() {
        return Err(invalid("set edge_id or point, not both".into()));
    }
    checked(&point).map_err(invalid)?;
    let (edge, offset) = matcher(point.lat, point.lon, point.heading_deg)
        .map_err(|e| invalid(e.to_string()))?;
    p.edge_id = edge;
    p.offset_m = offset;
    Ok(1)
}

fn match_request(
    r: &mut pb::Request,
    field: Field<'_>,
    matcher: &mut Matcher<'_>,
) -> Result<usize, ValidationError> {
    Ok(
        match_one(&mut r.pickup, &|| format!("{}.pickup", field()), matcher)?
            + match_one(&mut r.dropoff, &|| format!("{}.dropoff", field()), matcher)?,
    )
}

/// Map-matches every WGS84 point of a Dispatch call; returns how many there were.
pub fn match_dispatch_points(
    request: &mut pb::DispatchRequest,
    matcher: &mut Matcher<'_>,
) -> Result<usize, ValidationError> {
    let mut matched = 0;
    for (i, v) in request.vehicles.iter_mut().enumerate() {
        let vehicle = || format!("vehicles[{i}]");
        matched += match_one(
            &mut v.position,
            &|| format!("{}.position", vehicle()),
            matcher,
        )?;
        for (j, o) in v.onboard.iter_mut().enumerate() {
            if let Some(r) = o.request.as_mut() {
                let field = || format!("{}.onboard[{j}].request", vehicle());
                matched += match_request(r, &field, matcher)?;
            }
        }
        for (j, r) in v.assigned.iter_mut().enumerate() {
            matched += match_request(r, &|| format!("{}.assigned[{j}]", vehicle()), matcher)?;
        }
        for (j, s) in v.planned_stops.iter_mut().enumerate() {
            let field = || format!("{}.planned_stops[{j}].position", vehicle());
            matched += match_one(&mut s.position, &field, matcher)?;
        }
    }
    for (i, r) in request.requests.iter_mut().enumerate() {
        matched += match_request(r, &|| format!("requests[{i}]"), matcher)?;
    }
    Ok(matched)
}

/// Map-matches every WGS84 point of a Rebalance call; returns how many there were.
pub fn match_rebalance_points(
    request: &mut pb::RebalanceRequest,
    matcher: &mut Matcher<'_>,
) -> Result<usize, ValidationError> {
    let mut matched = 0;
    for (i, v) in request.vehicles.iter_mut().enumerate() {
        matched += match_one(
            &mut v.position,
            &|| format!("vehicles[{i}].position"),
            matcher,
        )?;
    }
    for (i, r) in request.open_requests.iter_mut().enumerate() {
        matched += match_request(r, &|| format!("open_requests[{i}]"), matcher)?;
    }
    Ok(matched)
}

/// A reply's WGS84 point from (lat, lon) (no heading: it names a place, not a vehicle).
pub fn point((lat, lon): (f64, f64)) -> pb::GeoPoint {
    pb::GeoPoint {
        lat,
        lon,
        heading_deg: None,
    }
}

/// Adds the WGS84 point of every stop of a Dispatch reply.
pub fn locate_dispatch_reply(reply: &mut pb::DispatchResponse, locate: &Locator<'_>) {
    for plan in &mut reply.plans {
        for stop in &mut plan.stops {
            if let Some(p) = stop.position.as_mut() {
                p.point = locate(&p.edge_id, Some(p.offset_m));
            }
        }
    }
}

/// Adds the WGS84 point of every decision's target edge (its midpoint) to a Rebalance reply.
pub fn locate_rebalance_reply(reply: &mut pb::RebalanceResponse, locate: &Locator<'_>) {
    for d in &mut reply.decisions {
        d.target_point = locate(&d.target_edge_id, None);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gps(lat: f64, lon: f64) -> Option<pb::Position> {
        Some(pb::Position {
            point: Some(pb::GeoPoint {
                lat,
                lon,
                heading_deg: None,
            }),
            ..pb::Position::default()
        })
    }

    fn rebalance() -> pb::RebalanceRequest {
        pb::RebalanceRequest {
            vehicles: vec![
                pb::IdleVehicle {
                    vehicle_id: "v0".into(),
                    position: Some(pb::Position {
                        edge_id: "e0".into(),
                        offset_m: 3.0,
                        point: None,
                    }),
                    ..pb::IdleVehicle::default()
                },
                pb::IdleVehicle {
                    vehicle_id: "v1".into(),
                    position: gps(40.7, -74.0),
                    ..pb::IdleVehicle::default()
                },
            ],
            open_requests: vec![pb::Request {
                id: "r".into(),
                pickup: gps(40.71, -74.01),
                dropoff: gps(91.0, -74.01),
                ..pb::Request::default()
            }],
            ..pb::RebalanceRequest::default()
        }
    }

    #[test]
    fn points_become_edges_and_bad_ones_name_their_field() {
        let mut request = rebalance();
        request.open_requests[0].dropoff = gps(40.72, -74.0);
        let mut seen = Vec::new();
        let mut matcher = |lat: f64, lon: f64, _heading: Option<f64>| {
            seen.push((lat, lon));
            Ok((format!("edge-{lat}"), 1.5))
        };
        let matched = match_rebalance_points(&mut request, &mut matcher).unwrap();
        assert_eq!(matched, 3);
        assert_eq!(seen, [(40.7, -74.0), (40.71, -74.01), (40.72, -74.0)]);
        let v1 = request.vehicles[1].position.as_ref().unwrap();
        assert_eq!(
            (v1.edge_id.as_str(), v1.offset_m, v1.point),
            ("edge-40.7", 1.5, None)
        );
        assert_eq!(request.vehicles[0].position.as_ref().unwrap().edge_id, "e0");

        let mut bad = rebalance();
        let mut any = |_: f64, _: f64, _: Option<f64>| Ok(("e".to_owned(), 0.0));
        let err = match_rebalance_points(&mut bad, &mut any).unwrap_err();
        assert_eq!(err.field, "open_requests[0].dropoff.point");
        assert!(
            err.to_string().contains("lat must be within -90..90"),
            "{err}"
        );

        let mut far = rebalance();
        let mut too_far =
            |_: f64, _: f64, _: Option<f64>| Err("212 m from the nearest drivable edge".into());
        let err = match_rebalance_points(&mut far, &mut too_far).unwrap_err();
        assert_eq!(err.field, "vehicles[1].position.point");
        assert!(err.to_string().contains("212 m"), "{err}");

        let mut both = rebalance();
        both.vehicles[0].position.as_mut().unwrap().point = Some(pb::GeoPoint::default());
        let err = match_rebalance_points(&mut both, &mut any).unwrap_err();
        assert!(err.to_string().contains("not both"), "{err}");
    }

    #[test]
    fn a_point_left_unmatched_is_refused_by_the_conversion() {
        let err = star_domain::Position::try_from(gps(40.7, -74.0).unwrap()).unwrap_err();
        assert_eq!(err.field, "point");
    }
}
