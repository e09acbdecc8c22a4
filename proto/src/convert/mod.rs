//! `TryFrom<pb::X> for domain::X` (validating) and `From<domain::X> for pb::X`, one module per
//! `.proto` file; the messages of `common.proto` convert here.
use crate::pb;
use crate::validate::{
    Result, each, enum_value, finite, limit_s, non_empty, non_negative, positive, required, seats,
    unique,
};
use star_domain as d;
use star_domain::ValidationError;
use std::time::Duration;

mod dispatcher;
mod events;
mod forecast;
mod policy;

impl TryFrom<pb::Position> for d::Position {
    type Error = ValidationError;
    /// An edge position. A WGS84 `point` alone must have been map-matched onto the
    /// service's network first ([`crate::geo`], which refuses both at once in a request);
    /// beside an edge, as replies carry it, the point is informational.
    fn try_from(p: pb::Position) -> Result<Self> {
        if p.point.is_some() && p.edge_id.is_empty() {
            return Err(ValidationError::new(
                "point",
                "a WGS84 point is not accepted here: give edge_id and offset_m",
            ));
        }
        Ok(Self {
            edge: d::EdgeId(non_empty(p.edge_id, "edge_id")?),
            offset_m: non_negative(p.offset_m, "offset_m")?,
        })
    }
}

impl From<d::Position> for pb::Position {
    fn from(p: d::Position) -> Self {
        Self {
            edge_id: p.edge.0,
            offset_m: p.offset_m,
            point: None,
        }
    }
}

fn position(p: Option<pb::Position>, field: &str) -> Result<d::Position> {
    d::Position::try_from(required(p, field)?).map_err(|e| e.within(field))
}

impl TryFrom<pb::Request> for d::Request {
    type Error = ValidationError;
    fn try_from(r: pb::Request) -> Result<Self> {
        let id = d::RequestId(non_empty(r.id, "id")?);
        let subject = id.0.clone();
        let tag = |e: ValidationError| e.with_subject(subject.clone());
        Ok(Self {
            request_time_s: non_negative(r.request_time_s, "request_time_s").map_err(tag)?,
            pickup: position(r.pickup, "pickup").map_err(tag)?,
            dropoff: position(r.dropoff, "dropoff").map_err(tag)?,
            passengers: match r.passengers {
                None => 1,
                Some(n) => seats(
                    n,
                    d::Request::MAX_PASSENGERS,
                    "passengers",
                    " (leave unset for 1)",
                )
                .map_err(tag)?,
            },
            id,
        })
    }
}

impl From<d::Request> for pb::Request {
    fn from(r: d::Request) -> Self {
        Self {
            id: r.id.0,
            request_time_s: r.request_time_s,
            pickup: Some(r.pickup.into()),
            dropoff: Some(r.dropoff.into()),
            passengers: Some(r.passengers),
        }
    }
}

fn requests(items: Vec<pb::Request>, field: &str) -> Result<Vec<d::Request>> {
    each(items, field, |r| r.id.clone(), d::Request::try_from)
}

impl TryFrom<pb::ServiceLimits> for d::ServiceLimits {
    type Error = ValidationError;
    fn try_from(l: pb::ServiceLimits) -> Result<Self> {
        let defaults = d::ServiceLimits::default();
        let capacity = seats(
            l.capacity.unwrap_or(defaults.capacity),
            d::Vehicle::MAX_CAPACITY,
            "capacity",
            "",
        )?;
        Ok(Self {
            capacity,
            max_wait_s: l
                .max_wait_s
                .map(|w| limit_s(w, "max_wait_s", false))
                .transpose()?
                .unwrap_or(defaults.max_wait_s),
            max_detour_s: l
                .max_detour_s
                .map(|t| limit_s(t, "max_detour_s", false))
                .transpose()?
                .unwrap_or(defaults.max_detour_s),
        })
    }
}

impl From<d::ServiceLimits> for pb::ServiceLimits {
    fn from(l: d::ServiceLimits) -> Self {
        Self {
            capacity: Some(l.capacity),
            max_wait_s: Some(l.max_wait_s),
            max_detour_s: Some(l.max_detour_s),
        }
    }
}

impl TryFrom<pb::Stop> for d::Stop {
    type Error = ValidationError;
    fn try_from(s: pb::Stop) -> Result<Self> {
        let kind = match enum_value::<pb::StopKind>(s.kind, "kind")? {
            pb::StopKind::Pickup => d::StopKind::Pickup,
            pb::StopKind::Dropoff => d::StopKind::Dropoff,
            pb::StopKind::Unspecified => {
                return Err(ValidationError::new("kind", "must be PICKUP or DROPOFF"));
            }
        };
        Ok(Self {
            request: d::RequestId(non_empty(s.request_id, "request_id")?),
            kind,
            position: position(s.position, "position")?,
            planned_arrival_s: s
                .planned_arrival_s
                .map(|t| non_negative(t, "planned_arrival_s"))
                .transpose()?,
        })
    }
}

impl From<d::Stop> for pb::Stop {
    fn from(s: d::Stop) -> Self {
        Self {
            request_id: s.request.0,
            kind: match s.kind {
                d::StopKind::Pickup => pb::StopKind::Pickup,
                d::StopKind::Dropoff => pb::StopKind::Dropoff,
            } as i32,
            position: Some(s.position.into()),
            planned_arrival_s: s.planned_arrival_s,
        }
    }
}

fn stops(items: Vec<pb::Stop>, field: &str) -> Result<Vec<d::Stop>> {
    each(items, field, |s| s.request_id.clone(), d::Stop::try_from)
}

impl TryFrom<pb::RegionVolumes> for d::RegionVolumes {
    type Error = ValidationError;
    fn try_from(v: pb::RegionVolumes) -> Result<Self> {
        let volumes = v
            .volumes
            .into_iter()
            .enumerate()
            .map(|(i, x)| non_negative(x, &format!("volumes[{i}]")))
            .collect::<Result<_>>()?;
        Ok(Self {
            step: v.step,
            time_s: non_negative(v.time_s, "time_s")?,
            volumes,
        })
    }
}

impl From<d::RegionVolumes> for pb::RegionVolumes {
    fn from(v: d::RegionVolumes) -> Self {
        Self {
            step: v.step,
            time_s: v.time_s,
            volumes: v.volumes,
        }
    }
}
