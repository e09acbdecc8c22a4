//! The conditions a learned policy was trained and validated in, and whether a run is inside
//! them. A learned policy is only known to work where it was trained: a checkpoint records
//! its envelope, and every run and service call that serves it outside is reported.
use crate::IdleMode;
use serde::{Deserialize, Serialize};

/// Seconds in a day: windows are compared by time of day.
const DAY_S: f64 = 86_400.0;

/// What one training or validation run was: enough to place another run against it.
#[derive(Debug, Clone, PartialEq)]
pub struct RunConditions {
    /// The scenario's name as runs record it (`grid-8x24`, `lower-manhattan-weekday`, …).
    pub scenario: String,
    /// The window, seconds since the scenario's start (any day: compared by time of day).
    pub begin_s: f64,
    pub end_s: f64,
    pub fleet: usize,
    /// Ride requests that appeared in the window.
    pub requests: usize,
    /// What the fleet's idle vehicles did.
    pub idle: IdleMode,
}

impl RunConditions {
    fn hours(&self) -> f64 {
        ((self.end_s - self.begin_s) / 3600.0).max(1e-9)
    }

    /// Ride requests per hour.
    pub fn requests_per_hour(&self) -> f64 {
        self.requests as f64 / self.hours()
    }

    /// Ride requests per vehicle and hour: how much work each vehicle has.
    pub fn requests_per_vehicle_hour(&self) -> f64 {
        self.requests_per_hour() / self.fleet.max(1) as f64
    }

    /// The window as times of day, `[begin, end]` with `end` past `begin` (an overnight
    /// window ends after 86,400).
    fn time_of_day(&self) -> [f64; 2] {
        let begin = self.begin_s.rem_euclid(DAY_S);
        [begin, begin + (self.end_s - self.begin_s).clamp(0.0, DAY_S)]
    }
}

/// The range of a quantity seen in training: lowest and highest.
pub type Range = [f64; 2];

/// The conditions of every run a checkpoint was trained and validated on.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TrainingEnvelope {
    /// The scenarios trained on.
    pub scenarios: Vec<String>,
    /// The windows trained on, as times of day in seconds (`[begin, end]`, merged where they
    /// overlap).
    pub windows_s: Vec<Range>,
    /// Fleet sizes, smallest and largest.
    pub fleet: Range,
    /// Ride requests per hour of a run, lowest and highest.
    pub requests_per_hour: Range,
    /// Ride requests per vehicle and hour, lowest and highest.
    pub requests_per_vehicle_hour: Range,
    /// The idle modes trained in; empty in checkpoints written before idle modes existed,
    /// which were all trained in `park-anywhere`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub idle_modes: Vec<IdleMode>,
}

impl TrainingEnvelope {
    /// How far beyond the trained range a fleet size or demand rate may be and still count as
    /// inside: a factor on either side (0.8× the lowest to 1.25× the highest).
    pub const RATE_MARGIN: f64 = 1.25;
    /// The share of a run's window that must lie in trained windows.
    pub const MIN_WINDOW_OVERLAP: f64 = 0.5;

    /// The envelope of these runs (None: no run).
    pub fn of<'a>(runs: impl IntoIterator<Item = &'a RunConditions>) -> Option<Self> {
        let mut runs = runs.into_iter();
        let first = runs.next()?;
        let point = |v: f64| [v, v];
        let mut envelope = Self {
            scenarios: vec![first.scenario.clone()],
            windows_s: vec![first.time_of_day()],
            fleet: point(first.fleet as f64),
            requests_per_hour: point(first.requests_per_hour()),
            requests_per_vehicle_hour: point(first.requests_per_vehicle_hour()),
            idle_modes: vec![first.idle],
        };
        for run in runs {
            envelope.include(run);
        }
        Some(envelope)
    }

    /// Widens the envelope to hold `run`.
    pub fn include(&mut self, run: &RunConditions) {
        if !self.scenarios.contains(&run.scenario) {
            self.scenarios.push(run.scenario.clone());
        }
        if !self.idle_modes.contains(&run.idle) {
            self.idle_modes.push(run.idle);
        }
        let widen = |range: &mut Range, v: f64| {
            range[0] = range[0].min(v);
            range[1] = range[1].max(v);
        };
        widen(&mut self.fleet, run.fleet as f64);
        widen(&mut self.requests_per_hour, run.requests_per_hour());
        widen(&mut self.requests_per_vehicle_hour, run.requests_per_vehicle_hour());
        self.windows_s.push(run.time_of_day());
        self.windows_s.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let mut merged: Vec<Range> = Vec::with_capacity(self.windows_s.len());
        for w in self.windows_s.drain(..) {
            match merged.last_mut() {
                Some(last) if w[0] <= last[1] => last[1] = last[1].max(w[1]),
                _ => merged.push(w),
            }
        }
        self.windows_s = merged;
    }

    /// The idle modes the policy was trained in.
    pub fn trained_idle_modes(&self) -> Vec<IdleMode> {
        if self.idle_modes.is_empty() {
            vec![IdleMode::ParkAnywhere]
        } else {
            self.idle_modes.clone()
        }
    }

    /// Why a run in idle mode `idle` is in another world than the policy was trained in
    /// (None: a mode it was trained in). What a move is worth depends on what the vehicle
    /// would otherwise do, so a policy is refused there unless the caller allows it.
    pub fn idle_mismatch(&self, idle: IdleMode) -> Option<String> {
        let trained = self.trained_idle_modes();
        (!trained.contains(&idle)).then(|| {
            format!(
                "idle mode {idle} (trained in {})",
                trained.iter().map(|m| m.name()).collect::<Vec<_>>().join(", ")
            )
        })
    }

    /// Why `run` is outside the envelope, one reason per condition it breaks (empty: inside).
    pub fn outside(&self, run: &RunConditions) -> Vec<String> {
        let mut reasons = Vec::new();
        reasons.extend(self.idle_mismatch(run.idle));
        if !self.scenarios.contains(&run.scenario) {
            reasons.push(format!(
                "scenario {} (trained on {})",
                run.scenario,
                self.scenarios.join(", ")
            ));
        }
        let window = run.time_of_day();
        let overlap = self.window_overlap_s(window) / (window[1] - window[0]).max(1e-9);
        if overlap < Self::MIN_WINDOW_OVERLAP {
            reasons.push(format!(
                "window {}–{} ({:.0} % of it in the trained windows {})",
                clock(window[0]),
                clock(window[1]),
                100.0 * overlap,
                self.windows_s
                    .iter()
                    .map(|w| format!("{}–{}", clock(w[0]), clock(w[1])))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        for (name, value, range, digits) in [
            ("fleet", run.fleet as f64, self.fleet, 0),
            (
                "requests per hour",
                run.requests_per_hour(),
                self.requests_per_hour,
                0,
            ),
            (
                "requests per vehicle and hour",
                run.requests_per_vehicle_hour(),
                self.requests_per_vehicle_hour,
                2,
            ),
        ] {
            if value < range[0] / Self::RATE_MARGIN || value > range[1] * Self::RATE_MARGIN {
                reasons.push(format!(
                    "{name} {value:.digits$} (trained {:.digits$}–{:.digits$})",
                    range[0], range[1]
                ));
            }
        }
        reasons
    }

    /// Whether a decision at `now_s` for `vehicles` idle vehicles is inside the envelope's
    /// times of day and fleet sizes (a policy service sees no more of a run than one call).
    pub fn call_outside(&self, now_s: f64, vehicles: usize) -> Vec<&'static str> {
        let mut reasons = Vec::new();
        let t = now_s.rem_euclid(DAY_S);
        let inside_window = self
            .windows_s
            .iter()
            .any(|w| (w[0]..=w[1]).contains(&t) || (w[0]..=w[1]).contains(&(t + DAY_S)));
        if !inside_window {
            reasons.push("time_of_day");
        }
        if vehicles as f64 > self.fleet[1] * Self::RATE_MARGIN {
            reasons.push("vehicles");
        }
        reasons
    }

    /// Seconds of `window` inside the trained windows (also a day later, for windows that
    /// cross midnight).
    fn window_overlap_s(&self, window: Range) -> f64 {
        self.windows_s
            .iter()
            .flat_map(|w| [*w, [w[0] + DAY_S, w[1] + DAY_S], [w[0] - DAY_S, w[1] - DAY_S]])
            .map(|w| (window[1].min(w[1]) - window[0].max(w[0])).max(0.0))
            .sum()
    }
}

/// A run checked against the envelope of the learned policy it serves, as metrics.json
/// records it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnvelopeCheck {
    /// Inside every condition; None when the checkpoint records no envelope.
    pub inside: Option<bool>,
    /// Why it is outside ([`TrainingEnvelope::outside`]).
    pub outside: Vec<String>,
    pub envelope: Option<TrainingEnvelope>,
}

impl EnvelopeCheck {
    pub fn of(envelope: Option<&TrainingEnvelope>, run: &RunConditions) -> Self {
        let outside = envelope.map(|e| e.outside(run)).unwrap_or_default();
        Self {
            inside: envelope.map(|_| outside.is_empty()),
            outside,
            envelope: envelope.cloned(),
        }
    }
}

/// `seconds` since midnight as HH:MM.
fn clock(seconds: f64) -> String {
    let minutes = (seconds / 60.0).round() as i64;
    format!("{:02}:{:02}", minutes / 60, minutes % 60)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(begin_h: f64, hours: f64, fleet: usize, requests: usize) -> RunConditions {
        RunConditions {
            scenario: "lower-manhattan-weekday".into(),
            begin_s: 9.0 * DAY_S + begin_h * 3600.0,
            end_s: 9.0 * DAY_S + (begin_h + hours) * 3600.0,
            fleet,
            requests,
            idle: IdleMode::ParkAnywhere,
        }
    }

    #[test]
    fn a_run_like_the_training_runs_is_inside() {
        let morning = TrainingEnvelope::of(&[run(8.0, 0.5, 100, 365), run(8.0, 0.5, 100, 380)])
            .unwrap();
        assert_eq!(morning.windows_s, vec![[28_800.0, 30_600.0]]);
        assert_eq!(morning.fleet, [100.0, 100.0]);
        assert_eq!(morning.requests_per_hour, [730.0, 760.0]);
        assert!(morning.outside(&run(8.0, 0.5, 90, 370)).is_empty());
        assert!(morning.call_outside(29_000.0, 40).is_empty());
    }

    /// The held-out evening window the shipped STAR failed on: another time of day, a
    /// thirtieth of the demand, a tenth of the fleet. Each is reported.
    #[test]
    fn the_evening_window_with_a_tenth_of_the_fleet_is_outside_on_every_count() {
        let morning = TrainingEnvelope::of(&[run(8.0, 0.5, 100, 365)]).unwrap();
        let evening = run(17.0, 3.0, 10, 72);
        let reasons = morning.outside(&evening);
        assert_eq!(reasons.len(), 4, "{reasons:?}");
        assert!(reasons[0].starts_with("window 17:00–20:00 (0 %"), "{reasons:?}");
        assert!(reasons[1].starts_with("fleet 10 (trained 100–100)"), "{reasons:?}");
        assert!(reasons[2].starts_with("requests per hour 24"), "{reasons:?}");
        assert!(
            reasons[3].starts_with("requests per vehicle and hour 2.40"),
            "{reasons:?}"
        );
        assert_eq!(
            morning.call_outside(9.0 * DAY_S + 18.0 * 3600.0, 8),
            ["time_of_day"]
        );
        assert_eq!(morning.call_outside(29_000.0, 200), ["vehicles"]);
    }

    #[test]
    fn windows_merge_where_they_overlap_and_a_half_covered_run_is_inside() {
        let mut envelope = TrainingEnvelope::of(&[run(8.0, 1.0, 10, 100)]).unwrap();
        envelope.include(&run(8.5, 1.0, 10, 100));
        envelope.include(&run(17.0, 1.0, 10, 100));
        assert_eq!(
            envelope.windows_s,
            vec![[28_800.0, 34_200.0], [61_200.0, 64_800.0]]
        );
        // 09:00–11:00: half of it in 08:00–09:30… only a quarter: outside.
        assert_eq!(envelope.outside(&run(9.0, 2.0, 10, 200)).len(), 1);
        // 09:00–10:00: half in.
        assert!(envelope.outside(&run(9.0, 1.0, 10, 100)).is_empty());
        let other = RunConditions {
            scenario: "grid-8x24".into(),
            ..run(8.0, 1.0, 10, 100)
        };
        assert_eq!(
            envelope.outside(&other),
            ["scenario grid-8x24 (trained on lower-manhattan-weekday)"]
        );
    }

    #[test]
    fn a_policy_trained_in_one_idle_mode_is_outside_in_another() {
        let parked = TrainingEnvelope::of(&[run(8.0, 0.5, 100, 365)]).unwrap();
        assert_eq!(parked.idle_modes, [IdleMode::ParkAnywhere]);
        let cruising = RunConditions {
            idle: IdleMode::Cruise,
            ..run(8.0, 0.5, 100, 365)
        };
        assert_eq!(
            parked.idle_mismatch(IdleMode::Cruise).as_deref(),
            Some("idle mode cruise (trained in park-anywhere)")
        );
        assert_eq!(
            parked.outside(&cruising),
            ["idle mode cruise (trained in park-anywhere)"]
        );
        // A checkpoint written before idle modes existed was trained parked anywhere.
        let legacy = TrainingEnvelope {
            idle_modes: Vec::new(),
            ..parked.clone()
        };
        assert_eq!(legacy.idle_mismatch(IdleMode::ParkAnywhere), None);
        assert!(legacy.idle_mismatch(IdleMode::CurbIdling).is_some());
        let mut both = parked;
        both.include(&cruising);
        assert_eq!(both.idle_mismatch(IdleMode::Cruise), None);
    }

    #[test]
    fn an_overnight_window_counts_across_midnight() {
        let night = TrainingEnvelope::of(&[run(23.0, 2.0, 10, 20)]).unwrap();
        assert_eq!(night.windows_s, vec![[82_800.0, 90_000.0]]);
        assert!(night.outside(&run(23.5, 1.0, 10, 10)).is_empty());
        assert!(night.call_outside(9.0 * DAY_S + 0.5 * 3600.0, 5).is_empty());
        assert_eq!(night.call_outside(9.0 * DAY_S + 2.5 * 3600.0, 5), ["time_of_day"]);
    }
}
