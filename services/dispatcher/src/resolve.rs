//! Checks a validated problem against the road network and builds the solver's [`Instance`].
//! Everything that needs the network is checked here; field paths match the wire message.
use crate::model::{Instance, Pt, Req, Rq, Travel, Veh};
use star_domain as d;
use star_domain::ValidationError;
use star_roadnet::{EdgeIdx, QueryError, RoadNetwork};

/// Positions must lie on the strongly connected part of the network, so that every stop
/// can reach every other one and a vehicle's commitments always have some schedule.
fn locate(
    net: &RoadNetwork,
    p: &d::Position,
    field: &str,
    subject: &str,
) -> Result<Pt, ValidationError> {
    let err = |reason: String| ValidationError::new(field, reason).with_subject(subject);
    let edge = net
        .locate(p.edge.as_str(), p.offset_m)
        .map_err(|e| match e {
            QueryError::UnknownEdge(_) => err(format!(
                "unknown edge '{}'",
                star_domain::echo_cap(p.edge.as_str())
            )),
            other => err(other.to_string()),
        })?;
    if !net.edge(edge).in_main_component {
        return Err(err(format!(
            "edge '{}' is outside the network's strongly connected part",
            p.edge
        )));
    }
    Ok(Pt {
        edge,
        offset_m: p.offset_m.min(net.edge(edge).length_m),
    })
}

fn request(
    net: &RoadNetwork,
    travel: &Travel<'_>,
    limits: &d::ServiceLimits,
    r: &d::Request,
    field: &str,
    picked_up_at_s: Option<f64>,
) -> Result<Req, ValidationError> {
    let id = r.id.as_str();
    let pickup = locate(net, &r.pickup, &format!("{field}.pickup.edge_id"), id)?;
    let dropoff = locate(net, &r.dropoff, &format!("{field}.dropoff.edge_id"), id)?;
    let direct_s = travel.time(pickup, dropoff).ok_or_else(|| {
        ValidationError::new(
            format!("{field}.dropoff"),
            "cannot be reached from the pickup",
        )
        .with_subject(id)
    })?;
    Ok(Req {
        id: r.id.clone(),
        pickup,
        dropoff,
        passengers: r.passengers.max(1),
        request_time_s: r.request_time_s,
        direct_s,
        latest_pickup_s: r.request_time_s + limits.max_wait_s,
        max_ride_s: direct_s + limits.max_detour_s,
        picked_up_at_s,
    })
}

pub fn resolve(
    problem: &d::DispatchProblem,
    net: &RoadNetwork,
    travel: &Travel<'_>,
) -> Result<Instance, ValidationError> {
    let limits = problem.limits;
    let mut requests = Vec::new();
    let mut vehicles = Vec::with_capacity(problem.vehicles.len());
    for (i, v) in problem.vehicles.iter().enumerate() {
        let field = format!("vehicles[{i}]");
        let position = locate(
            net,
            &v.position,
            &format!("{field}.position.edge_id"),
            v.id.as_str(),
        )?;
        let mut onboard = Vec::new();
        for (j, o) in v.onboard.iter().enumerate() {
            if o.pickup_time_s > problem.now_s {
                return Err(ValidationError::new(
                    format!("{field}.onboard[{j}].pickup_time_s"),
                    "is after now_s",
                )
                .with_subject(o.request.id.as_str()));
            }
            requests.push(request(
                net,
                travel,
                &limits,
                &o.request,
                &format!("{field}.onboard[{j}].request"),
                Some(o.pickup_time_s),
            )?);
            onboard.push(requests.len() - 1);
        }
        let mut assigned = Vec::new();
        for (j, a) in v.assigned.iter().enumerate() {
            requests.push(request(
                net,
                travel,
                &limits,
                a,
                &format!("{field}.assigned[{j}]"),
                None,
            )?);
            assigned.push(requests.len() - 1);
        }
        vehicles.push(Veh {
            id: v.id.clone(),
            position,
            capacity: v.capacity,
            onboard,
            assigned,
        });
    }
    let mut open: Vec<Rq> = Vec::with_capacity(problem.requests.len());
    for (i, r) in problem.requests.iter().enumerate() {
        if r.request_time_s > problem.now_s + 1e-6 {
            return Err(ValidationError::new(
                format!("requests[{i}].request_time_s"),
                "is after now_s",
            )
            .with_subject(r.id.as_str()));
        }
        if r.passengers > limits.capacity {
            return Err(ValidationError::new(
                format!("requests[{i}].passengers"),
                format!(
                    "{} passengers exceed the capacity of {}",
                    r.passengers, limits.capacity
                ),
            )
            .with_subject(r.id.as_str()));
        }
        requests.push(request(
            net,
            travel,
            &limits,
            r,
            &format!("requests[{i}]"),
            None,
        )?);
        open.push(requests.len() - 1);
    }
    Ok(Instance {
        now_s: problem.now_s,
        limits,
        requests,
        vehicles,
        open,
        tie_break: problem.tie_break,
    })
}

/// Live edge times of the wire message, checked against the network.
pub fn live_times(
    problem: &d::DispatchProblem,
    net: &RoadNetwork,
) -> Result<Vec<(EdgeIdx, f64)>, ValidationError> {
    problem
        .edge_travel_times
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let edge = net.edge_idx(e.edge.as_str()).map_err(|_| {
                ValidationError::new(
                    format!("edge_travel_times[{i}].edge_id"),
                    format!("unknown edge '{}'", star_domain::echo_cap(e.edge.as_str())),
                )
                .with_subject(e.edge.as_str())
            })?;
            Ok((edge, e.travel_time_s))
        })
        .collect()
}
