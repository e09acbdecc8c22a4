//! The rebalancing-policy service (`policy.proto`): queries, observation parameters and plans.
use super::*;

impl TryFrom<pb::RebalanceRequest> for d::RebalanceQuery {
    type Error = ValidationError;
    fn try_from(r: pb::RebalanceRequest) -> Result<Self> {
        let vehicles = each(
            r.vehicles,
            "vehicles",
            |v| v.vehicle_id.clone(),
            |v| {
                Ok(d::IdleVehicle {
                    vehicle: d::VehicleId(non_empty(v.vehicle_id, "vehicle_id")?),
                    position: position(v.position, "position")?,
                    idle_time_s: non_negative(v.idle_time_s, "idle_time_s")?,
                    onboard_count: v.onboard_count,
                })
            },
        )?;
        unique(
            vehicles
                .iter()
                .enumerate()
                .map(|(i, v)| (v.vehicle.as_str(), format!("vehicles[{i}].vehicle_id"))),
        )?;
        let open_requests = requests(r.open_requests, "open_requests")?;
        unique(
            open_requests
                .iter()
                .enumerate()
                .map(|(i, q)| (q.id.as_str(), format!("open_requests[{i}].id"))),
        )?;
        let observations = each(
            r.observations,
            "observations",
            |o| o.vehicle_id.clone(),
            |o| {
                if let Some(i) = o.features.iter().position(|x| !x.is_finite()) {
                    return Err(ValidationError::new(
                        format!("features[{i}]"),
                        "must be finite",
                    ));
                }
                Ok(d::Observation {
                    vehicle: d::VehicleId(non_empty(o.vehicle_id, "vehicle_id")?),
                    features: o.features,
                })
            },
        )?;
        if !observations.is_empty() {
            if observations.len() != vehicles.len() {
                return Err(ValidationError::new(
                    "observations",
                    format!(
                        "has {} entries for {} vehicles",
                        observations.len(),
                        vehicles.len()
                    ),
                ));
            }
            if let Some(i) = observations
                .iter()
                .zip(&vehicles)
                .position(|(o, v)| o.vehicle != v.vehicle)
            {
                return Err(ValidationError::new(
                    format!("observations[{i}].vehicle_id"),
                    "does not match vehicles[i]",
                )
                .with_subject(observations[i].vehicle.0.clone()));
            }
        }
        Ok(Self {
            run: d::RunId(non_empty(r.run_id, "run_id")?),
            now_s: non_negative(r.now_s, "now_s")?,
            policy: r.policy.map(|p| non_empty(p, "policy")).transpose()?,
            vehicles,
            open_requests,
            observations,
            forecast: r
                .forecast
                .map(d::RegionVolumes::try_from)
                .transpose()
                .map_err(|e| e.within("forecast"))?,
            explain: r.explain,
            seed: r.seed,
            recent_volumes: each(
                r.recent_volumes,
                "recent_volumes",
                |_| String::new(),
                d::RegionVolumes::try_from,
            )?,
            observation_params: r
                .observation_params
                .map(d::ObservationParams::try_from)
                .transpose()
                .map_err(|e| e.within("observation_params"))?,
        })
    }
}

impl TryFrom<pb::ObservationParams> for d::ObservationParams {
    type Error = ValidationError;
    fn try_from(p: pb::ObservationParams) -> Result<Self> {
        let k = p.nearest_requests as usize;
        if !(1..=d::ObservationParams::MAX_NEAREST_REQUESTS).contains(&k) {
            return Err(ValidationError::new(
                "nearest_requests",
                format!(
                    "must be 1..={}, got {k}",
                    d::ObservationParams::MAX_NEAREST_REQUESTS
                ),
            ));
        }
        Ok(Self {
            idle_threshold_s: limit_s(p.idle_threshold_s, "idle_threshold_s", true)?,
            max_wait_s: limit_s(p.max_wait_s, "max_wait_s", true)?,
            nearest_requests: k,
        })
    }
}

impl From<d::ObservationParams> for pb::ObservationParams {
    fn from(p: d::ObservationParams) -> Self {
        Self {
            idle_threshold_s: p.idle_threshold_s,
            max_wait_s: p.max_wait_s,
            nearest_requests: p.nearest_requests as u32,
        }
    }
}

impl From<d::RebalanceQuery> for pb::RebalanceRequest {
    fn from(q: d::RebalanceQuery) -> Self {
        Self {
            run_id: q.run.0,
            now_s: q.now_s,
            policy: q.policy,
            vehicles: q
                .vehicles
                .into_iter()
                .map(|v| pb::IdleVehicle {
                    vehicle_id: v.vehicle.0,
                    position: Some(v.position.into()),
                    idle_time_s: v.idle_time_s,
                    onboard_count: v.onboard_count,
                })
                .collect(),
            open_requests: q.open_requests.into_iter().map(Into::into).collect(),
            observations: q
                .observations
                .into_iter()
                .map(|o| pb::Observation {
                    vehicle_id: o.vehicle.0,
                    features: o.features,
                })
                .collect(),
            forecast: q.forecast.map(Into::into),
            explain: q.explain,
            seed: q.seed,
            recent_volumes: q.recent_volumes.into_iter().map(Into::into).collect(),
            observation_params: q.observation_params.map(Into::into),
        }
    }
}

impl From<d::RebalancePlan> for pb::RebalanceResponse {
    fn from(p: d::RebalancePlan) -> Self {
        Self {
            decisions: p
                .decisions
                .into_iter()
                .map(|d| pb::RebalanceDecision {
                    vehicle_id: d.vehicle.0,
                    target_region: d.target_region,
                    target_edge_id: d.target_edge.0,
                    q_values: d.q_values,
                    attention_weight: d.attention_weight,
                    target_point: None,
                })
                .collect(),
            policy: p.policy,
            model_version: p.model_version,
        }
    }
}

impl TryFrom<pb::RebalanceResponse> for d::RebalancePlan {
    type Error = ValidationError;
    fn try_from(r: pb::RebalanceResponse) -> Result<Self> {
        Ok(Self {
            decisions: each(
                r.decisions,
                "decisions",
                |d| d.vehicle_id.clone(),
                |x| {
                    Ok(d::RebalanceDecision {
                        vehicle: d::VehicleId(non_empty(x.vehicle_id, "vehicle_id")?),
                        target_region: x.target_region,
                        target_edge: d::EdgeId(non_empty(x.target_edge_id, "target_edge_id")?),
                        q_values: x.q_values,
                        // The mixer's weights are strictly positive, so 0 means "not reported".
                        attention_weight: x.attention_weight,
                    })
                },
            )?,
            policy: r.policy,
            model_version: r.model_version,
        })
    }
}
