//! A fleet vehicle as the loop tracks it: its SUMO state, plan, duty and idle time.
use crate::metrics::FleetDuty;
use star_domain as d;
use star_traci::{SubscriptionResult, Value, ids};

use super::*;

#[derive(Debug)]
pub(super) struct Taxi {
    pub(super) id: d::VehicleId,
    pub(super) subscribed: bool,
    pub(super) road: String,
    pub(super) lane_pos_m: f64,
    pub(super) speed_mps: f64,
    pub(super) stop_state: i32,
    pub(super) co2_g: f64,
    pub(super) distance_m: f64,
    /// The remaining plan as last sent to SUMO.
    pub(super) stops: Vec<d::Stop>,
    /// Since when the vehicle has had no request; `None` while serving.
    pub(super) idle_since_s: Option<f64>,
    pub(super) rebalancing_to: Option<String>,
    /// When the vehicle last reached a rebalancing target: it waits N there before the next
    /// rebalancing (else an idle vehicle would be sent on every step, forever).
    pub(super) rebalanced_at_s: Option<f64>,
    /// Passengers picked up since the last decision step (its own reward, for DeepPool).
    pub(super) pickups_this_step: u32,
    /// `Episode::open_version` when the policy last decided for this vehicle.
    pub(super) decided_at_version: Option<u64>,
    /// Seconds stood still off a stop, in a row.
    pub(super) standstill_s: f64,
    /// `co2_g` at the last decision step (the step's emissions are the difference).
    pub(super) co2_at_last_step_g: f64,
}

impl Taxi {
    /// A fleet vehicle not yet in the simulation, idle from `begin_s`.
    pub(super) fn new(id: &str, begin_s: f64) -> Self {
        Self {
            id: d::VehicleId(id.to_owned()),
            subscribed: false,
            road: String::new(),
            lane_pos_m: 0.0,
            speed_mps: 0.0,
            stop_state: 0,
            co2_g: 0.0,
            distance_m: 0.0,
            stops: Vec::new(),
            idle_since_s: Some(begin_s),
            rebalancing_to: None,
            rebalanced_at_s: None,
            pickups_this_step: 0,
            co2_at_last_step_g: 0.0,
            decided_at_version: None,
            standstill_s: 0.0,
        }
    }

    pub(super) fn update(&mut self, r: &SubscriptionResult) {
        for (variable, value) in &r.values {
            match (*variable, value) {
                (ids::VAR_ROAD_ID, Value::String(s)) => self.road.clone_from(s),
                (ids::VAR_LANEPOSITION, v) => {
                    self.lane_pos_m = v.as_f64().unwrap_or(self.lane_pos_m)
                }
                (ids::VAR_SPEED, v) => self.speed_mps = v.as_f64().unwrap_or(0.0),
                // mg/s over one step.
                (ids::VAR_CO2EMISSION, v) => {
                    self.co2_g += v.as_f64().unwrap_or(0.0).max(0.0) * SUMO_STEP_S / 1000.0
                }
                (ids::VAR_DISTANCE, v) => {
                    self.distance_m = v.as_f64().unwrap_or(self.distance_m).max(self.distance_m)
                }
                (ids::VAR_STOPSTATE, Value::Int(s)) => self.stop_state = *s,
                _ => {}
            }
        }
    }

    pub(super) fn is_parked(&self) -> bool {
        self.stop_state & 1 == 1
    }

    /// The requests on board: a request whose pickup has left the plan but whose drop-off
    /// has not.
    pub(super) fn on_board(&self) -> impl Iterator<Item = &d::RequestId> {
        self.stops
            .iter()
            .filter(|drop| {
                drop.kind == d::StopKind::Dropoff
                    && !self
                        .stops
                        .iter()
                        .any(|s| s.kind == d::StopKind::Pickup && s.request == drop.request)
            })
            .map(|drop| &drop.request)
    }

    /// What the vehicle is doing.
    pub(super) fn duty(&self) -> FleetDuty {
        if self.rebalancing_to.is_some() {
            FleetDuty::Rebalancing
        } else if self.on_board().next().is_some() {
            FleetDuty::Occupied
        } else if !self.stops.is_empty() {
            FleetDuty::ToPickup
        } else {
            FleetDuty::Idle
        }
    }

    pub(super) fn idle_time_s(&self, now_s: f64) -> f64 {
        self.idle_since_s.map_or(0.0, |t| now_s - t)
    }

    /// Idle, not on its way anywhere, waiting at least N since it last became idle or its
    /// last rebalancing decision took effect, and the open requests changed since then.
    pub(super) fn due_for_rebalancing(
        &self,
        now_s: f64,
        threshold_s: f64,
        open_version: u64,
    ) -> bool {
        let Some(idle_since) = self.idle_since_s else {
            return false;
        };
        if self.decided_at_version == Some(open_version) {
            return false;
        }
        let waiting_since = self
            .rebalanced_at_s
            .map_or(idle_since, |t| t.max(idle_since));
        self.stops.is_empty()
            && self.rebalancing_to.is_none()
            && now_s - waiting_since >= threshold_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn idle_taxi(idle_since_s: f64) -> Taxi {
        let mut t = Taxi::new("taxi0", idle_since_s);
        t.subscribed = true;
        t
    }

    #[test]
    fn a_vehicle_is_offered_after_n_idle_and_not_again_until_something_changes() {
        let n = 180.0;
        let t = idle_taxi(0.0);
        assert!(!t.due_for_rebalancing(179.0, n, 0), "idle less than N");
        assert!(t.due_for_rebalancing(180.0, n, 0));

        // Told to stay (or arrived) at 200 s with the open requests at version 7.
        let mut t = idle_taxi(0.0);
        t.decided_at_version = Some(7);
        t.rebalanced_at_s = Some(200.0);
        assert!(
            !t.due_for_rebalancing(379.0, n, 8),
            "N must pass after the decision took effect"
        );
        assert!(
            !t.due_for_rebalancing(1_000.0, n, 7),
            "nothing changed since the decision"
        );
        assert!(
            t.due_for_rebalancing(380.0, n, 8),
            "N passed and the open requests changed"
        );

        let mut t = idle_taxi(0.0);
        t.rebalancing_to = Some("E1".into());
        assert!(!t.due_for_rebalancing(1_000.0, n, 1), "on its way");
        let mut t = idle_taxi(0.0);
        t.idle_since_s = None;
        assert!(!t.due_for_rebalancing(1_000.0, n, 1), "serving");
    }

    #[test]
    fn a_vehicles_duty_follows_its_plan() {
        let stop = |request: &str, kind| d::Stop {
            request: d::RequestId(request.into()),
            kind,
            position: d::Position::new("E1", 0.0),
            planned_arrival_s: None,
        };
        let mut t = idle_taxi(0.0);
        assert_eq!(t.duty(), FleetDuty::Idle);
        t.stops = vec![
            stop("a", d::StopKind::Pickup),
            stop("a", d::StopKind::Dropoff),
        ];
        assert_eq!(t.duty(), FleetDuty::ToPickup, "a is not picked up yet");
        t.stops.remove(0);
        assert_eq!(t.duty(), FleetDuty::Occupied, "a's pickup left the plan");
        t.stops.extend([
            stop("b", d::StopKind::Pickup),
            stop("b", d::StopKind::Dropoff),
        ]);
        assert_eq!(t.duty(), FleetDuty::Occupied, "a still on board");
        let on_board: Vec<&str> = t.on_board().map(|r| r.as_str()).collect();
        assert_eq!(on_board, ["a"], "b is still to be picked up");
        t.stops.remove(1);
        let on_board: Vec<&str> = t.on_board().map(|r| r.as_str()).collect();
        assert_eq!(on_board, ["a", "b"], "b rides along with a");
        t.stops.clear();
        t.rebalancing_to = Some("E2".into());
        assert_eq!(t.duty(), FleetDuty::Rebalancing);
    }
}
