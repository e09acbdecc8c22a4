//! The paper's evaluation metrics (DESIGN.md §2, paper Table 3), computed from what the
//! simulation measured, and their outputs: `metrics.json`, a printed table and a per-step CSV.
use serde::{Deserialize, Serialize};
use star_domain as d;
use std::fmt::Write as _;
use std::path::Path;

/// One served passenger as measured in SUMO.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServedTrip {
    /// Pickup time − request time, seconds.
    pub wait_s: f64,
    /// The wait the dispatcher planned when it assigned the request.
    pub planned_wait_s: Option<f64>,
    /// Drop-off time − pickup time; `None` while still on board at the end of the run.
    pub ride_s: Option<f64>,
    /// The direct trip's time, the travel delay's reference: SUMO's own route estimate at
    /// request time under the traffic of that moment (the free-flow time where SUMO gave
    /// none, and in bare SUMO runs, which have no TraCI to ask).
    pub direct_s: f64,
    /// The free-flow shortest-path time from pickup to drop-off (the planner's network).
    pub direct_free_flow_s: f64,
    /// That path's length, metres (None where unknown: bare SUMO runs).
    pub direct_m: Option<f64>,
}

/// Everything the metrics are computed from.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Measurements {
    pub requests_received: u64,
    pub requests_rejected: u64,
    pub served: Vec<ServedTrip>,
    /// Total CO2 emitted by the fleet (all fleet vehicles, every simulation step), grams.
    pub fleet_co2_g: f64,
    /// Odometer of each fleet vehicle at the end, metres.
    pub fleet_distance_m: Vec<f64>,
    pub mechanics: MechanicsMeasurements,
    /// The wait limit W the run promised, seconds (pickups later than this are late).
    pub max_wait_s: f64,
    /// The direct (free-flow fastest path) length of every request received and never
    /// picked up, metres; 0 for one with no route. None where unknown (bare SUMO runs).
    pub unserved_direct_m: Option<Vec<f64>>,
}

/// What a fleet vehicle is doing while it emits: where the fleet's CO2 goes.
pub use star_domain::FleetDuty;

/// What shows whether the fleet's mechanics are healthy, as measured during a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MechanicsMeasurements {
    /// Rebalancing trips started (a vehicle sent to a target edge other than its own).
    pub rebalancing_moves: u64,
    /// Distance and CO2 driven while on a rebalancing trip.
    pub rebalancing_distance_m: f64,
    /// Distance driven with a passenger on board, empty to a pickup, and idle (cruising, or
    /// on the way to park).
    pub occupied_distance_m: f64,
    pub to_pickup_distance_m: f64,
    pub idle_distance_m: f64,
    /// Vehicle-seconds stood with no request (parked or at the curb).
    pub idle_standing_s: f64,
    pub rebalancing_co2_g: f64,
    /// CO2 emitted with a passenger on board, empty on the way to a pickup, and idle.
    /// With `rebalancing_co2_g` these sum to the fleet's CO2.
    pub occupied_co2_g: f64,
    pub to_pickup_co2_g: f64,
    pub idle_co2_g: f64,
    /// Served passengers who shared their vehicle with another passenger for part of the
    /// ride (pooled).
    pub pooled_passengers: u64,
    /// Distinct edges holding a fleet vehicle, at each decision step.
    pub distinct_edges_per_step: Vec<usize>,
    /// Most idle fleet vehicles parked at or heading to one edge at any decision step.
    pub max_vehicles_per_target_edge: usize,
    /// Fleet vehicles SUMO teleported (stuck past its time-to-teleport).
    pub teleports: u64,
    /// Seconds fleet vehicles stood still off a stop for more than a minute in a row (the
    /// first minute of each standstill, a long red light, is not counted).
    pub stuck_vehicle_s: f64,
    /// For each request lost to the wait limit: straight-line distance from its pickup to
    /// the nearest fleet vehicle when it was lost, metres.
    pub unserved_nearest_vehicle_m: Vec<f64>,
    /// For each pickup: planned / actual time from assignment to pickup (both ≥ 30 s).
    pub planned_over_actual_pickup: Vec<f64>,
    /// How the fleet used its legal places (`--idle parking` only).
    pub parking: Option<ParkingUse>,
}

/// How the fleet used its legal places in a `--idle parking` run.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ParkingUse {
    pub places: usize,
    pub spaces: u64,
    /// Most spaces held at once (a vehicle holds its space from when it is sent to the place
    /// until it is dispatched or sent elsewhere); never above `spaces`.
    pub peak_spaces_held: u64,
    /// Most vehicles holding a space at any one place, as a share of that place's spaces:
    /// never above 1.
    pub peak_place_fill: f64,
    /// Times an idle vehicle found no free place within the search radius and cruised on.
    pub searches_without_space: u64,
}

impl MechanicsMeasurements {
    /// Books `co2_g` emitted by one vehicle on `duty`.
    pub fn add_co2(&mut self, duty: FleetDuty, co2_g: f64) {
        let account = match duty {
            FleetDuty::Occupied => &mut self.occupied_co2_g,
            FleetDuty::ToPickup => &mut self.to_pickup_co2_g,
            FleetDuty::Rebalancing => &mut self.rebalancing_co2_g,
            FleetDuty::Idle => &mut self.idle_co2_g,
        };
        *account += co2_g;
    }

    /// Books `distance_m` driven by one vehicle on `duty`.
    pub fn add_distance(&mut self, duty: FleetDuty, distance_m: f64) {
        let account = match duty {
            FleetDuty::Occupied => &mut self.occupied_distance_m,
            FleetDuty::ToPickup => &mut self.to_pickup_distance_m,
            FleetDuty::Rebalancing => &mut self.rebalancing_distance_m,
            FleetDuty::Idle => &mut self.idle_distance_m,
        };
        *account += distance_m.max(0.0);
    }
}

/// The mechanics figures `metrics.json` carries beside the five metrics.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MechanicsHealth {
    pub rebalancing_moves_per_vehicle: f64,
    pub rebalancing_km_per_vehicle: f64,
    /// Share of the fleet's CO2 emitted on rebalancing trips.
    pub rebalancing_co2_share: f64,
    /// Shares emitted with a passenger on board, empty on the way to a pickup, and idle
    /// (with the rebalancing share they sum to 1). The occupied share times CO2 per
    /// passenger is what the served passengers' own rides cost: no positioning, however
    /// clever, brings CO2 per passenger below it for the same rides.
    #[serde(default)]
    pub occupied_co2_share: f64,
    #[serde(default)]
    pub to_pickup_co2_share: f64,
    #[serde(default)]
    pub idle_co2_share: f64,
    /// Share of the served passengers who shared their vehicle with another passenger for
    /// part of the ride: how much of the occupied CO2 pooling splits.
    #[serde(default)]
    pub pooled_share: f64,
    /// Median over decision steps of the distinct edges holding a fleet vehicle.
    pub distinct_edges_occupied: f64,
    pub max_vehicles_per_target_edge: usize,
    pub teleports: u64,
    pub stuck_vehicle_s: f64,
    /// Median distance from a lost request to the nearest fleet vehicle, metres.
    pub unserved_nearest_vehicle_median_m: Option<f64>,
    pub planned_over_actual_pickup_median: Option<f64>,
    pub planned_over_actual_pickup_p90: Option<f64>,
    /// `--idle parking` runs only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parking: Option<ParkingUse>,
}

/// The `q`-quantile (0–1) by the nearest-rank method; `None` for no values.
pub fn quantile(values: &[f64], q: f64) -> Option<f64> {
    let mut sorted: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    if sorted.is_empty() {
        return None;
    }
    sorted.sort_by(f64::total_cmp);
    let rank = (q.clamp(0.0, 1.0) * sorted.len() as f64).ceil() as usize;
    Some(sorted[rank.clamp(1, sorted.len()) - 1])
}

impl MechanicsHealth {
    pub fn compute(
        m: &MechanicsMeasurements,
        fleet_size: usize,
        fleet_co2_g: f64,
        served: u64,
    ) -> Self {
        let per_vehicle = |x: f64| {
            if fleet_size == 0 {
                0.0
            } else {
                x / fleet_size as f64
            }
        };
        let share = |co2_g: f64| {
            if fleet_co2_g > 0.0 {
                co2_g / fleet_co2_g
            } else {
                0.0
            }
        };
        let steps: Vec<f64> = m
            .distinct_edges_per_step
            .iter()
            .map(|n| *n as f64)
            .collect();
        Self {
            rebalancing_moves_per_vehicle: per_vehicle(m.rebalancing_moves as f64),
            rebalancing_km_per_vehicle: per_vehicle(m.rebalancing_distance_m / 1000.0),
            rebalancing_co2_share: share(m.rebalancing_co2_g),
            occupied_co2_share: share(m.occupied_co2_g),
            to_pickup_co2_share: share(m.to_pickup_co2_g),
            idle_co2_share: share(m.idle_co2_g),
            pooled_share: if served > 0 {
                m.pooled_passengers as f64 / served as f64
            } else {
                0.0
            },
            distinct_edges_occupied: quantile(&steps, 0.5).unwrap_or(0.0),
            max_vehicles_per_target_edge: m.max_vehicles_per_target_edge,
            teleports: m.teleports,
            stuck_vehicle_s: m.stuck_vehicle_s,
            unserved_nearest_vehicle_median_m: quantile(&m.unserved_nearest_vehicle_m, 0.5),
            planned_over_actual_pickup_median: quantile(&m.planned_over_actual_pickup, 0.5),
            planned_over_actual_pickup_p90: quantile(&m.planned_over_actual_pickup, 0.9),
            parking: m.parking.clone(),
        }
    }
}

/// The five metrics and their counts, with the names `metrics.json` uses.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Fleet CO2 / passengers served, kg (`None` when nobody was served).
    pub co2_per_passenger_kg: Option<f64>,
    /// Requests served / requests received.
    pub service_rate: Option<f64>,
    /// Mean distance driven per fleet vehicle, km.
    pub average_travel_distance_km: f64,
    /// Mean of (ride time − direct time) over delivered passengers, seconds.
    pub average_travel_delay_s: Option<f64>,
    /// Mean of (pickup time − request time) over served passengers, seconds.
    pub average_waiting_time_s: Option<f64>,
    pub requests_received: u64,
    pub requests_served: u64,
    pub requests_rejected: u64,
    /// Served passengers already delivered (the others were on board when the run ended).
    pub passengers_delivered: u64,
    pub fleet_co2_kg: f64,
    pub fleet_size: usize,
    /// Requests picked up within W / requests received: the promise kept. A pickup after W
    /// (the plan was too optimistic about traffic) counts in `service_rate` but not here.
    #[serde(default)]
    pub service_rate_within_wait: Option<f64>,
    /// Pickups later than W.
    #[serde(default)]
    pub late_pickups: u64,
    /// What an operator weighs beside CO2 per served passenger, which rewards serving fewer.
    #[serde(flatten, default)]
    pub operator: OperatorMetrics,
    #[serde(flatten, default)]
    pub mechanics: MechanicsHealth,
}

/// The share of a conventional for-hire car's kilometres driven empty, cruising and to
/// pickups: app-based for-hire vehicles in the Manhattan core spent 41 % of their time
/// without a passenger (NYC TLC and DOT, "Improving Efficiency and Managing Growth in New
/// York's For-Hire Vehicle Sector", 2019); the time share stands in for the distance share.
pub const FOR_HIRE_EMPTY_SHARE: f64 = 0.40;

/// CO2 figures that count every request, and the idle fleet's own kilometres and hours.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct OperatorMetrics {
    /// (Fleet CO2 + the CO2 of every unserved request's trip made without this fleet) / all
    /// requests, kg. An unserved request is driven on its direct path by a conventional
    /// for-hire car of the fleet's kind, at the fleet's CO2 per occupied km in this run, with
    /// [`FOR_HIRE_EMPTY_SHARE`] of that car's kilometres empty on top.
    pub system_co2_per_request_kg: Option<f64>,
    /// The CO2 of those unserved trips, kg.
    pub unserved_trips_co2_kg: Option<f64>,
    /// Fleet CO2 / direct km of the served trips, kg.
    pub co2_per_passenger_km_kg: Option<f64>,
    /// The fleet's CO2 per km driven with a passenger on board, g (the conventional car's rate).
    pub occupied_co2_g_per_km: Option<f64>,
    /// Km driven idle (cruising, or on the way to park) per vehicle.
    pub idle_km_per_vehicle: f64,
    /// Hours stood with no request per vehicle.
    pub idle_standing_h_per_vehicle: f64,
}

impl OperatorMetrics {
    pub fn compute(m: &Measurements) -> Self {
        let fleet = m.fleet_distance_m.len().max(1) as f64;
        let km = m.mechanics.occupied_distance_m / 1000.0;
        let occupied_co2_g_per_km = (km > 0.0).then(|| m.mechanics.occupied_co2_g / km);
        let unserved_trips_co2_kg = match (&m.unserved_direct_m, occupied_co2_g_per_km) {
            (Some(direct), Some(rate)) => Some(unserved_trips_co2_kg(
                direct.iter().sum::<f64>() / 1000.0,
                rate,
            )),
            // Nobody was carried, so there is no rate; with nobody unserved either, nothing.
            (Some(direct), None) if direct.is_empty() => Some(0.0),
            _ => None,
        };
        let served_km: Option<f64> = m
            .served
            .iter()
            .map(|t| t.direct_m)
            .sum::<Option<f64>>()
            .map(|m| m / 1000.0);
        Self {
            system_co2_per_request_kg: unserved_trips_co2_kg
                .filter(|_| m.requests_received > 0)
                .map(|u| (m.fleet_co2_g / 1000.0 + u) / m.requests_received as f64),
            unserved_trips_co2_kg,
            co2_per_passenger_km_kg: served_km
                .filter(|&k| k > 0.0)
                .map(|k| m.fleet_co2_g / 1000.0 / k),
            occupied_co2_g_per_km,
            idle_km_per_vehicle: m.mechanics.idle_distance_m / 1000.0 / fleet,
            idle_standing_h_per_vehicle: m.mechanics.idle_standing_s / 3600.0 / fleet,
        }
    }
}

/// What unserved trips of `direct_km` in all cost driven by conventional for-hire cars at
/// `occupied_co2_g_per_km`, with [`FOR_HIRE_EMPTY_SHARE`] of their kilometres empty: kg.
pub fn unserved_trips_co2_kg(direct_km: f64, occupied_co2_g_per_km: f64) -> f64 {
    direct_km * occupied_co2_g_per_km / (1.0 - FOR_HIRE_EMPTY_SHARE) / 1000.0
}

pub(crate) fn mean(values: impl Iterator<Item = f64>) -> Option<f64> {
    let (sum, n) = values.fold((0.0, 0u64), |(s, n), v| (s + v, n + 1));
    (n > 0).then(|| sum / n as f64)
}

impl Metrics {
    /// A passenger counts as served once picked up: the fleet committed to and began the
    /// ride within the wait limit, and every CO2 gram of that ride is in `fleet_co2_g`.
    pub fn compute(m: &Measurements) -> Self {
        let served = m.served.len() as u64;
        let fleet_co2_kg = m.fleet_co2_g / 1000.0;
        Self {
            co2_per_passenger_kg: (served > 0).then(|| fleet_co2_kg / served as f64),
            service_rate: d::service_rate(served, m.requests_received),
            average_travel_distance_km: mean(m.fleet_distance_m.iter().copied()).unwrap_or(0.0)
                / 1000.0,
            average_travel_delay_s: mean(
                m.served
                    .iter()
                    .filter_map(|t| t.ride_s.map(|r| r - t.direct_s)),
            ),
            average_waiting_time_s: mean(m.served.iter().map(|t| t.wait_s)),
            requests_received: m.requests_received,
            requests_served: served,
            requests_rejected: m.requests_rejected,
            passengers_delivered: m.served.iter().filter(|t| t.ride_s.is_some()).count() as u64,
            fleet_co2_kg,
            fleet_size: m.fleet_distance_m.len(),
            service_rate_within_wait: (m.requests_received > 0).then(|| {
                m.served.iter().filter(|t| t.wait_s <= m.max_wait_s).count() as f64
                    / m.requests_received as f64
            }),
            late_pickups: m.served.iter().filter(|t| t.wait_s > m.max_wait_s).count() as u64,
            operator: OperatorMetrics::compute(m),
            mechanics: MechanicsHealth::compute(
                &m.mechanics,
                m.fleet_distance_m.len(),
                m.fleet_co2_g,
                served,
            ),
        }
    }

    /// The metrics as a table for the terminal.
    pub fn table(&self) -> String {
        let rows = self.rows();
        let width = rows.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
        let mut out = String::new();
        for (k, v) in rows {
            let _ = writeln!(out, "{k:<width$}  {v:>10}");
        }
        out
    }

    /// Several runs' metrics in one table, a column each under its name (e.g. the policy),
    /// so that runs on the same scenario and seed read side by side.
    pub fn side_by_side(columns: &[(&str, &Metrics)]) -> String {
        let tables: Vec<Vec<(&'static str, String)>> =
            columns.iter().map(|(_, m)| m.rows()).collect();
        let Some(first) = tables.first() else {
            return String::new();
        };
        let width = first.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
        let column = |i: usize| {
            tables[i]
                .iter()
                .map(|(_, v)| v.len())
                .chain([columns[i].0.len()])
                .max()
                .unwrap_or(0)
                .max(10)
        };
        let mut out = format!("{:<width$}", "");
        for (i, (name, _)) in columns.iter().enumerate() {
            let _ = write!(out, "  {name:>w$}", w = column(i));
        }
        out.push('\n');
        for (row, (key, _)) in first.iter().enumerate() {
            let _ = write!(out, "{key:<width$}");
            for (i, table) in tables.iter().enumerate() {
                let _ = write!(out, "  {:>w$}", table[row].1, w = column(i));
            }
            out.push('\n');
        }
        out
    }

    /// The terminal table's rows: label and formatted value.
    fn rows(&self) -> Vec<(&'static str, String)> {
        let opt =
            |v: Option<f64>, digits: usize| v.map_or("-".to_owned(), |v| format!("{v:.digits$}"));
        vec![
            ("CO2 per passenger (kg)", opt(self.co2_per_passenger_kg, 3)),
            ("service rate", opt(self.service_rate, 3)),
            (
                "service rate within W",
                opt(self.service_rate_within_wait, 3),
            ),
            (
                "average travel distance (km)",
                format!("{:.2}", self.average_travel_distance_km),
            ),
            (
                "average travel delay (s)",
                opt(self.average_travel_delay_s, 1),
            ),
            (
                "average waiting time (s)",
                opt(self.average_waiting_time_s, 1),
            ),
            ("requests received", self.requests_received.to_string()),
            ("requests served", self.requests_served.to_string()),
            ("requests rejected", self.requests_rejected.to_string()),
            ("fleet CO2 (kg)", format!("{:.3}", self.fleet_co2_kg)),
            (
                "system CO2 per request (kg)",
                opt(self.operator.system_co2_per_request_kg, 3),
            ),
            (
                "CO2 per passenger-km (kg)",
                opt(self.operator.co2_per_passenger_km_kg, 4),
            ),
            (
                "idle km per vehicle",
                format!("{:.2}", self.operator.idle_km_per_vehicle),
            ),
            (
                "idle standing h per vehicle",
                format!("{:.2}", self.operator.idle_standing_h_per_vehicle),
            ),
            (
                "rebalancing moves / km per vehicle",
                format!(
                    "{:.1} / {:.2}",
                    self.mechanics.rebalancing_moves_per_vehicle,
                    self.mechanics.rebalancing_km_per_vehicle
                ),
            ),
            (
                "CO2 occupied / to pickup / rebalancing / idle (%)",
                format!(
                    "{:.0} / {:.0} / {:.0} / {:.0}",
                    100.0 * self.mechanics.occupied_co2_share,
                    100.0 * self.mechanics.to_pickup_co2_share,
                    100.0 * self.mechanics.rebalancing_co2_share,
                    100.0 * self.mechanics.idle_co2_share
                ),
            ),
            (
                "parking: peak spaces held / no free place",
                self.mechanics.parking.as_ref().map_or("-".to_owned(), |p| {
                    format!(
                        "{}/{} / {}",
                        p.peak_spaces_held, p.spaces, p.searches_without_space
                    )
                }),
            ),
            (
                "passengers pooled (%)",
                format!("{:.1}", 100.0 * self.mechanics.pooled_share),
            ),
            (
                "planned/actual pickup (median)",
                opt(self.mechanics.planned_over_actual_pickup_median, 3),
            ),
        ]
    }
}

/// One decision step of the per-step time series.
pub use star_domain::StepRecord;

/// Writes `steps.csv` into `dir`.
pub fn write_steps_csv(dir: &Path, steps: &[StepRecord]) -> std::io::Result<()> {
    let mut text = String::from(StepRecord::CSV_HEADER);
    text.push('\n');
    for s in steps {
        text.push_str(&s.csv_row());
        text.push('\n');
    }
    std::fs::write(dir.join("steps.csv"), text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mechanics_figures_are_per_vehicle_shares_and_nearest_rank_quantiles() {
        let m = MechanicsMeasurements {
            rebalancing_moves: 6,
            rebalancing_distance_m: 3_000.0,
            rebalancing_co2_g: 250.0,
            occupied_co2_g: 500.0,
            to_pickup_co2_g: 150.0,
            idle_co2_g: 100.0,
            pooled_passengers: 3,
            distinct_edges_per_step: vec![4, 1, 3, 2, 5],
            max_vehicles_per_target_edge: 2,
            teleports: 1,
            stuck_vehicle_s: 12.0,
            unserved_nearest_vehicle_m: vec![100.0, 300.0],
            planned_over_actual_pickup: (1..=10).map(|i| f64::from(i) / 10.0).collect(),
            ..Default::default()
        };
        let h = MechanicsHealth::compute(&m, 3, 1_000.0, 12);
        assert_eq!(h.rebalancing_moves_per_vehicle, 2.0);
        assert_eq!(h.pooled_share, 0.25);
        assert_eq!(h.rebalancing_km_per_vehicle, 1.0);
        assert_eq!(h.rebalancing_co2_share, 0.25);
        assert_eq!(
            (
                h.occupied_co2_share,
                h.to_pickup_co2_share,
                h.idle_co2_share
            ),
            (0.5, 0.15, 0.1)
        );
        assert_eq!(h.distinct_edges_occupied, 3.0);
        assert_eq!(h.unserved_nearest_vehicle_median_m, Some(100.0));
        assert_eq!(h.planned_over_actual_pickup_median, Some(0.5));
        assert_eq!(h.planned_over_actual_pickup_p90, Some(0.9));
        assert_eq!((h.teleports, h.max_vehicles_per_target_edge), (1, 2));
        assert_eq!(quantile(&[], 0.5), None);
        assert_eq!(quantile(&[f64::NAN, 2.0], 0.5), Some(2.0));
        let empty = MechanicsHealth::compute(&MechanicsMeasurements::default(), 0, 0.0, 0);
        assert_eq!(empty.rebalancing_co2_share, 0.0);
        assert_eq!(empty.occupied_co2_share, 0.0);
        assert_eq!(empty.pooled_share, 0.0);
    }

    #[test]
    fn co2_is_booked_to_the_duty_that_emitted_it() {
        let mut m = MechanicsMeasurements::default();
        for (duty, g) in [
            (FleetDuty::Occupied, 3.0),
            (FleetDuty::ToPickup, 2.0),
            (FleetDuty::Rebalancing, 1.5),
            (FleetDuty::Idle, 0.5),
            (FleetDuty::Occupied, 1.0),
        ] {
            m.add_co2(duty, g);
        }
        assert_eq!(
            (
                m.occupied_co2_g,
                m.to_pickup_co2_g,
                m.rebalancing_co2_g,
                m.idle_co2_g
            ),
            (4.0, 2.0, 1.5, 0.5)
        );
        let h = MechanicsHealth::compute(&m, 2, 8.0, 0);
        let total = h.occupied_co2_share
            + h.to_pickup_co2_share
            + h.rebalancing_co2_share
            + h.idle_co2_share;
        assert!((total - 1.0).abs() < 1e-12, "shares sum to {total}");
        assert_eq!(h.occupied_co2_share, 0.5);
    }

    #[test]
    fn metrics_follow_the_papers_definitions() {
        let m = Measurements {
            requests_received: 4,
            requests_rejected: 1,
            served: vec![
                ServedTrip {
                    wait_s: 60.0,
                    planned_wait_s: None,
                    ride_s: Some(400.0),
                    direct_s: 300.0,
                    direct_free_flow_s: 300.0,
                    direct_m: None,
                },
                ServedTrip {
                    wait_s: 120.0,
                    planned_wait_s: None,
                    ride_s: Some(250.0),
                    direct_s: 250.0,
                    direct_free_flow_s: 250.0,
                    direct_m: None,
                },
                ServedTrip {
                    wait_s: 30.0,
                    planned_wait_s: None,
                    ride_s: None,
                    direct_s: 100.0,
                    direct_free_flow_s: 100.0,
                    direct_m: None,
                },
            ],
            fleet_co2_g: 1500.0,
            fleet_distance_m: vec![10_000.0, 20_000.0],
            mechanics: MechanicsMeasurements::default(),
            max_wait_s: 100.0,
            unserved_direct_m: None,
        };
        let metrics = Metrics::compute(&m);
        // The 120 s wait broke the 100 s limit: served, but not within W.
        assert_eq!(metrics.late_pickups, 1);
        assert_eq!(metrics.service_rate_within_wait, Some(0.5));
        assert_eq!(metrics.co2_per_passenger_kg, Some(0.5));
        assert_eq!(metrics.service_rate, Some(0.75));
        assert_eq!(metrics.average_travel_distance_km, 15.0);
        // Delay over delivered passengers only: (100 + 0) / 2.
        assert_eq!(metrics.average_travel_delay_s, Some(50.0));
        assert_eq!(metrics.average_waiting_time_s, Some(70.0));
        assert_eq!(
            (metrics.requests_served, metrics.passengers_delivered),
            (3, 2)
        );
        let json = serde_json::to_value(&metrics).unwrap();
        for key in [
            "co2_per_passenger_kg",
            "service_rate",
            "average_travel_distance_km",
            "average_travel_delay_s",
            "average_waiting_time_s",
        ] {
            assert!(json.get(key).is_some(), "metrics.json lacks {key}");
        }
    }

    /// The rule on a hand-checked example: 2 served trips of 3 and 5 km, 2 unserved of 2 and
    /// 4 km, a fleet that emitted 4 kg, 1.8 kg of it over 12 occupied km (150 g/km).
    #[test]
    fn system_co2_charges_every_unserved_trip_to_a_conventional_car() {
        let trip = |km: f64| ServedTrip {
            wait_s: 60.0,
            planned_wait_s: None,
            ride_s: Some(600.0),
            direct_s: 500.0,
            direct_free_flow_s: 450.0,
            direct_m: Some(km * 1000.0),
        };
        let m = Measurements {
            requests_received: 4,
            served: vec![trip(3.0), trip(5.0)],
            fleet_co2_g: 4_000.0,
            fleet_distance_m: vec![10_000.0, 10_000.0],
            mechanics: MechanicsMeasurements {
                occupied_co2_g: 1_800.0,
                occupied_distance_m: 12_000.0,
                idle_distance_m: 3_000.0,
                idle_standing_s: 7_200.0,
                ..Default::default()
            },
            max_wait_s: 180.0,
            unserved_direct_m: Some(vec![2_000.0, 4_000.0]),
            ..Measurements::default()
        };
        let o = Metrics::compute(&m).operator;
        let close = |a: Option<f64>, b: f64| assert!((a.unwrap() - b).abs() < 1e-9, "{a:?} vs {b}");
        close(o.occupied_co2_g_per_km, 150.0);
        // 6 km at 150 g/km with 40 % of the car's km empty: 0.9 kg / 0.6 = 1.5 kg.
        close(o.unserved_trips_co2_kg, 1.5);
        // (4 + 1.5) kg over 4 requests.
        close(o.system_co2_per_request_kg, 1.375);
        // 4 kg over 8 passenger-km.
        close(o.co2_per_passenger_km_kg, 0.5);
        assert_eq!(o.idle_km_per_vehicle, 1.5);
        assert_eq!(o.idle_standing_h_per_vehicle, 1.0);
        // Bare SUMO runs know no direct lengths: no figure rather than a wrong one.
        let bare = Metrics::compute(&Measurements {
            unserved_direct_m: None,
            served: vec![ServedTrip {
                direct_m: None,
                ..trip(3.0)
            }],
            ..m
        })
        .operator;
        assert_eq!(
            (bare.system_co2_per_request_kg, bare.co2_per_passenger_km_kg),
            (None, None)
        );
    }

    #[test]
    fn nothing_served_gives_no_ratio_rather_than_a_division_by_zero() {
        let metrics = Metrics::compute(&Measurements {
            fleet_distance_m: vec![0.0],
            ..Measurements::default()
        });
        assert_eq!(
            (
                metrics.co2_per_passenger_kg,
                metrics.service_rate,
                metrics.average_waiting_time_s
            ),
            (None, None, None)
        );
        assert!(metrics.table().contains("service rate"));
    }

    #[test]
    fn runs_side_by_side_keep_each_column_under_its_name_and_each_row_under_its_label() {
        let served = |co2_g: f64| {
            Metrics::compute(&Measurements {
                requests_received: 2,
                served: vec![ServedTrip {
                    wait_s: 60.0,
                    planned_wait_s: None,
                    ride_s: Some(300.0),
                    direct_s: 300.0,
                    direct_free_flow_s: 300.0,
                    direct_m: None,
                }],
                fleet_co2_g: co2_g,
                fleet_distance_m: vec![1_000.0],
                max_wait_s: 180.0,
                ..Measurements::default()
            })
        };
        let (star, none) = (served(800.0), served(1_200.0));
        let table = Metrics::side_by_side(&[("star", &star), ("none", &none)]);
        let lines: Vec<&str> = table.lines().collect();
        assert_eq!(lines.len(), star.rows().len() + 1, "{table}");
        let header: Vec<&str> = lines[0].split_whitespace().collect();
        assert_eq!(header, ["star", "none"]);
        let co2 = lines
            .iter()
            .find(|l| l.starts_with("CO2 per passenger (kg)"))
            .unwrap();
        let values: Vec<&str> = co2.split_whitespace().rev().take(2).collect();
        assert_eq!(values, ["1.200", "0.800"], "{co2}");
        assert_eq!(Metrics::side_by_side(&[]), "");
    }
}
