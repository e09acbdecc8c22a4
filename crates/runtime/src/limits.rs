//! The work one call may ask for. Bounded here, before any conversion or solve, so a call's
//! memory and time follow from these numbers and not from what a caller chose to send.
use star_proto::pb;

/// Limits on one call's size, the same flags (and environment variables) for every service.
/// A call over a limit is answered RESOURCE_EXHAUSTED naming the field, the count and the
/// flag that raises it.
#[derive(Debug, Clone, PartialEq, Eq, clap::Args)]
pub struct CallLimits {
    /// Vehicles in one Dispatch or Rebalance call.
    #[arg(long, env = "STAR_MAX_VEHICLES", default_value_t = CallLimits::DEFAULT_MAX_VEHICLES)]
    pub max_vehicles: usize,
    /// Open requests in one Dispatch or Rebalance call.
    #[arg(long, env = "STAR_MAX_REQUESTS", default_value_t = CallLimits::DEFAULT_MAX_REQUESTS)]
    pub max_requests: usize,
    /// Requests on board, assigned, or planned stops of one vehicle.
    #[arg(long, env = "STAR_MAX_STOPS_PER_VEHICLE", default_value_t = CallLimits::DEFAULT_MAX_STOPS_PER_VEHICLE)]
    pub max_stops_per_vehicle: usize,
    /// Regions (K) of one Rebalance or Predict call, and volumes per observation.
    #[arg(long, env = "STAR_MAX_REGIONS", default_value_t = CallLimits::DEFAULT_MAX_REGIONS)]
    pub max_regions: usize,
    /// Steps of history in one Predict call, and recent volumes in one Rebalance call.
    #[arg(long, env = "STAR_MAX_HISTORY_STEPS", default_value_t = CallLimits::DEFAULT_MAX_HISTORY_STEPS)]
    pub max_history_steps: usize,
    /// Largest request message, bytes (larger ones are refused before they are decoded).
    #[arg(long, env = "STAR_MAX_MESSAGE_BYTES", default_value_t = CallLimits::DEFAULT_MAX_MESSAGE_BYTES)]
    pub max_message_bytes: usize,
    /// How far a WGS84 point may lie from the nearest drivable edge and still be matched to
    /// it, metres (farther is INVALID_ARGUMENT naming the field and the distance).
    #[arg(long, env = "STAR_MAX_MATCH_DISTANCE_M", default_value_t = CallLimits::DEFAULT_MAX_MATCH_DISTANCE_M)]
    pub max_match_distance_m: u32,
}

impl CallLimits {
    /// Five times Lower Manhattan's busiest hour at the paper's largest fleet.
    pub const DEFAULT_MAX_VEHICLES: usize = 5_000;
    pub const DEFAULT_MAX_REQUESTS: usize = 5_000;
    /// A vehicle holds at most a few seats; 64 stops is far past any real plan.
    pub const DEFAULT_MAX_STOPS_PER_VEHICLE: usize = 64;
    pub const DEFAULT_MAX_REGIONS: usize = 1_024;
    /// A day of 90 s steps.
    pub const DEFAULT_MAX_HISTORY_STEPS: usize = 960;
    /// tonic's own default (4 MiB).
    pub const DEFAULT_MAX_MESSAGE_BYTES: usize = 4 * 1024 * 1024;
    /// A consumer GPS fix is good to a few metres in the open and tens between high-rises.
    pub const DEFAULT_MAX_MATCH_DISTANCE_M: u32 = 50;

    /// RESOURCE_EXHAUSTED when `count` of `field` is over `limit` (whose flag is `flag`).
    pub fn check(field: &str, count: usize, limit: usize, flag: &str) -> Result<(), tonic::Status> {
        if count <= limit {
            return Ok(());
        }
        Err(tonic::Status::resource_exhausted(format!(
            "{field}: {count} exceed this server's limit of {limit} per call ({flag})"
        )))
    }

    pub fn vehicles(&self, field: &str, count: usize) -> Result<(), tonic::Status> {
        Self::check(field, count, self.max_vehicles, "--max-vehicles")
    }

    pub fn requests(&self, field: &str, count: usize) -> Result<(), tonic::Status> {
        Self::check(field, count, self.max_requests, "--max-requests")
    }

    pub fn stops(&self, field: &str, count: usize) -> Result<(), tonic::Status> {
        Self::check(
            field,
            count,
            self.max_stops_per_vehicle,
            "--max-stops-per-vehicle",
        )
    }

    pub fn regions(&self, field: &str, count: usize) -> Result<(), tonic::Status> {
        Self::check(field, count, self.max_regions, "--max-regions")
    }

    pub fn history(&self, field: &str, count: usize) -> Result<(), tonic::Status> {
        Self::check(field, count, self.max_history_steps, "--max-history-steps")
    }

    /// A Dispatch call's vehicles, requests, each vehicle's stops and the live times.
    pub fn check_dispatch(&self, r: &pb::DispatchRequest) -> Result<(), tonic::Status> {
        self.vehicles("vehicles", r.vehicles.len())?;
        self.requests("requests", r.requests.len())?;
        for (i, v) in r.vehicles.iter().enumerate() {
            self.stops(&format!("vehicles[{i}].onboard"), v.onboard.len())?;
            self.stops(&format!("vehicles[{i}].assigned"), v.assigned.len())?;
            self.stops(
                &format!("vehicles[{i}].planned_stops"),
                v.planned_stops.len(),
            )?;
        }
        Ok(())
    }

    /// A Rebalance call's vehicles, requests, regions and history.
    pub fn check_rebalance(&self, r: &pb::RebalanceRequest) -> Result<(), tonic::Status> {
        self.vehicles("vehicles", r.vehicles.len())?;
        self.vehicles("observations", r.observations.len())?;
        self.requests("open_requests", r.open_requests.len())?;
        if let Some(f) = &r.forecast {
            self.regions("forecast.volumes", f.volumes.len())?;
        }
        self.history("recent_volumes", r.recent_volumes.len())?;
        for (i, v) in r.recent_volumes.iter().enumerate() {
            self.regions(&format!("recent_volumes[{i}].volumes"), v.volumes.len())?;
        }
        Ok(())
    }

    /// A Predict call's history and regions.
    pub fn check_predict(&self, r: &pb::PredictRequest) -> Result<(), tonic::Status> {
        self.history("history", r.history.len())?;
        for (i, h) in r.history.iter().enumerate() {
            self.regions(&format!("history[{i}].volumes"), h.volumes.len())?;
        }
        Ok(())
    }

    /// An ObserveVolumes call's regions.
    pub fn check_observe(&self, r: &pb::ObserveVolumesRequest) -> Result<(), tonic::Status> {
        if let Some(o) = &r.observed {
            self.regions("observed.volumes", o.volumes.len())?;
        }
        Ok(())
    }

    pub fn validate(&self) -> anyhow::Result<()> {
        for (flag, v) in [
            ("--max-vehicles", self.max_vehicles),
            ("--max-requests", self.max_requests),
            ("--max-stops-per-vehicle", self.max_stops_per_vehicle),
            ("--max-regions", self.max_regions),
            ("--max-history-steps", self.max_history_steps),
            ("--max-message-bytes", self.max_message_bytes),
        ] {
            anyhow::ensure!(v > 0, "{flag} must be > 0");
        }
        Ok(())
    }
}

impl Default for CallLimits {
    fn default() -> Self {
        Self {
            max_vehicles: Self::DEFAULT_MAX_VEHICLES,
            max_requests: Self::DEFAULT_MAX_REQUESTS,
            max_stops_per_vehicle: Self::DEFAULT_MAX_STOPS_PER_VEHICLE,
            max_regions: Self::DEFAULT_MAX_REGIONS,
            max_history_steps: Self::DEFAULT_MAX_HISTORY_STEPS,
            max_message_bytes: Self::DEFAULT_MAX_MESSAGE_BYTES,
            max_match_distance_m: Self::DEFAULT_MAX_MATCH_DISTANCE_M,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn over_a_limit_is_resource_exhausted_naming_field_count_and_flag() {
        let limits = CallLimits::default();
        assert!(limits.vehicles("vehicles", 5_000).is_ok());
        let e = limits.vehicles("vehicles", 100_000).unwrap_err();
        assert_eq!(e.code(), tonic::Code::ResourceExhausted);
        assert_eq!(
            e.message(),
            "vehicles: 100000 exceed this server's limit of 5000 per call (--max-vehicles)"
        );
        let e = limits.stops("vehicles[3].planned_stops", 65).unwrap_err();
        assert!(
            e.message().starts_with("vehicles[3].planned_stops: 65"),
            "{}",
            e.message()
        );
        assert!(
            CallLimits {
                max_regions: 0,
                ..limits.clone()
            }
            .validate()
            .is_err()
        );
        let many = pb::DispatchRequest {
            vehicles: vec![pb::Vehicle::default(); 3],
            ..Default::default()
        };
        let small = CallLimits {
            max_vehicles: 2,
            ..limits.clone()
        };
        let e = small.check_dispatch(&many).unwrap_err();
        assert!(
            e.message().starts_with("vehicles: 3 exceed"),
            "{}",
            e.message()
        );
        let stops = pb::DispatchRequest {
            vehicles: vec![pb::Vehicle {
                planned_stops: vec![pb::Stop::default(); 65],
                ..Default::default()
            }],
            ..Default::default()
        };
        let e = limits.check_dispatch(&stops).unwrap_err();
        assert!(
            e.message().starts_with("vehicles[0].planned_stops: 65"),
            "{}",
            e.message()
        );
        let history = pb::PredictRequest {
            history: vec![pb::RegionVolumes {
                volumes: vec![0.0; 2_000],
                ..Default::default()
            }],
            ..Default::default()
        };
        let e = limits.check_predict(&history).unwrap_err();
        assert!(
            e.message().starts_with("history[0].volumes: 2000"),
            "{}",
            e.message()
        );
    }
}
