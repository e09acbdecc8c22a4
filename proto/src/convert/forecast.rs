//! The congestion-forecast service (`forecast.proto`): queries, forecasts and observed volumes.
use super::*;

impl TryFrom<pb::PredictRequest> for d::PredictQuery {
    type Error = ValidationError;
    fn try_from(r: pb::PredictRequest) -> Result<Self> {
        let history = each(
            r.history,
            "history",
            |_| String::new(),
            d::RegionVolumes::try_from,
        )?;
        if let Some(first) = history.first()
            && let Some((i, _)) = history
                .iter()
                .enumerate()
                .find(|(_, h)| h.volumes.len() != first.volumes.len())
        {
            return Err(ValidationError::new(
                format!("history[{i}].volumes"),
                format!(
                    "has a different region count than history[0] ({})",
                    first.volumes.len()
                ),
            ));
        }
        Ok(Self {
            run: d::RunId(non_empty(r.run_id, "run_id")?),
            history,
            horizon_steps: match r.horizon_steps {
                Some(0) => {
                    return Err(ValidationError::new(
                        "horizon_steps",
                        "must be at least 1 (leave unset for the model's horizon)",
                    ));
                }
                h => h,
            },
        })
    }
}

impl From<d::PredictQuery> for pb::PredictRequest {
    fn from(q: d::PredictQuery) -> Self {
        Self {
            run_id: q.run.0,
            history: q.history.into_iter().map(Into::into).collect(),
            horizon_steps: q.horizon_steps,
        }
    }
}

impl From<d::Forecast> for pb::PredictResponse {
    fn from(f: d::Forecast) -> Self {
        Self {
            forecast: f.steps.into_iter().map(Into::into).collect(),
            model_version: f.model_version,
            source: match f.source {
                d::ForecastSource::Model => pb::ForecastSource::Model,
                d::ForecastSource::HistoricalAverage => pb::ForecastSource::HistoricalAverage,
            } as i32,
            fallback_reason: f.fallback_reason,
        }
    }
}

impl TryFrom<pb::PredictResponse> for d::Forecast {
    type Error = ValidationError;
    fn try_from(r: pb::PredictResponse) -> Result<Self> {
        Ok(Self {
            steps: each(
                r.forecast,
                "forecast",
                |_| String::new(),
                d::RegionVolumes::try_from,
            )?,
            model_version: r.model_version,
            source: match enum_value::<pb::ForecastSource>(r.source, "source")? {
                pb::ForecastSource::Model => d::ForecastSource::Model,
                pb::ForecastSource::HistoricalAverage => d::ForecastSource::HistoricalAverage,
                pb::ForecastSource::Unspecified => {
                    return Err(ValidationError::new("source", "must be set"));
                }
            },
            fallback_reason: r.fallback_reason,
        })
    }
}

impl TryFrom<pb::ObserveVolumesRequest> for d::VolumeObservation {
    type Error = ValidationError;
    fn try_from(r: pb::ObserveVolumesRequest) -> Result<Self> {
        Ok(Self {
            run: d::RunId(non_empty(r.run_id, "run_id")?),
            observed: d::RegionVolumes::try_from(required(r.observed, "observed")?)
                .map_err(|e| e.within("observed"))?,
        })
    }
}

impl From<d::VolumeObservation> for pb::ObserveVolumesRequest {
    fn from(o: d::VolumeObservation) -> Self {
        Self {
            run_id: o.run.0,
            observed: Some(o.observed.into()),
        }
    }
}
