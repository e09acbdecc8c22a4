//! The `demand` move guard ([`star_domain::MoveGuardRule::Demand`]): a learned move into
//! another region is driven only if the demand left waiting there is enough for one more
//! vehicle.
//!
//! Why not a waiting request: under the `unserved` rule a move is driven toward a passenger
//! no idle vehicle reaches within her wait — the moving vehicle included, or it would be
//! counted as reaching her — so the move cannot serve the very passenger it is justified by.
//! A move pays only through passengers who have not asked yet. This rule asks the run's
//! recent past for them: the service remembers, per run, every request it saw waiting
//! (first sight, region of its pickup) over the last hour, and a move into region b is driven
//! only if that rate brings at least one passenger to b within the next 10 minutes for each
//! vehicle standing idle in b, this one and those sent there earlier in the same call
//! included: `rate_b × 600 s ≥ idle_b + 1`. Requests the dispatcher assigns before a
//! Rebalance call sees them are not counted: the rule measures unmet demand, which is what
//! rebalancing can serve.
use star_roadnet::RegionId;
use std::collections::HashMap;
use std::sync::Mutex;

/// How far back the run's waiting requests are counted.
pub const WINDOW_S: f64 = 3_600.0;
/// The horizon a move must pay within: the passengers expected in it, per vehicle.
pub const HORIZON_S: f64 = 600.0;
/// The shortest span a rate is taken over (a run's first calls have seen little).
pub const MIN_SPAN_S: f64 = 300.0;
/// Runs remembered at once; the least recently called is forgotten first.
pub const MAX_RUNS: usize = 256;

/// The requests each run was seen to leave waiting.
#[derive(Debug, Default)]
pub struct DemandGuard {
    runs: Mutex<HashMap<String, RunDemand>>,
}

#[derive(Debug)]
struct RunDemand {
    first_call_s: f64,
    last_call_s: f64,
    /// Request id → (first seen, its pickup's region).
    seen: HashMap<String, (f64, RegionId)>,
}

impl DemandGuard {
    pub fn new() -> Self {
        Self::default()
    }

    /// Records one call of `run` at `now_s` — its waiting requests `(id, pickup region)` and
    /// the regions its idle vehicles stand in — and returns the call's judge over `regions`.
    pub fn call(
        &self,
        run: &str,
        now_s: f64,
        waiting: &[(&str, RegionId)],
        idle: &[RegionId],
        regions: usize,
    ) -> DemandJudge {
        let mut runs = self
            .runs
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if !runs.contains_key(run) && runs.len() >= MAX_RUNS {
            let oldest = runs
                .iter()
                .min_by(|a, b| a.1.last_call_s.total_cmp(&b.1.last_call_s))
                .map(|(id, _)| id.clone());
            if let Some(oldest) = oldest {
                runs.remove(&oldest);
            }
        }
        let record = runs.entry(run.to_owned()).or_insert_with(|| RunDemand {
            first_call_s: now_s,
            last_call_s: now_s,
            seen: HashMap::new(),
        });
        // A run id called at an earlier time than before is a new run under an old name.
        if now_s < record.last_call_s {
            *record = RunDemand {
                first_call_s: now_s,
                last_call_s: now_s,
                seen: HashMap::new(),
            };
        }
        record.last_call_s = now_s;
        for (id, region) in waiting {
            record
                .seen
                .entry((*id).to_owned())
                .or_insert((now_s, *region));
        }
        record
            .seen
            .retain(|_, (seen_s, _)| *seen_s >= now_s - WINDOW_S);
        let span_s = (now_s - record.first_call_s).clamp(MIN_SPAN_S, WINDOW_S);
        let mut expected = vec![0.0; regions];
        for (_, region) in record.seen.values() {
            if let Some(e) = expected.get_mut(region.0 as usize) {
                *e += HORIZON_S / span_s;
            }
        }
        let mut supply = vec![0u32; regions];
        for region in idle {
            if let Some(s) = supply.get_mut(region.0 as usize) {
                *s += 1;
            }
        }
        DemandJudge { expected, supply }
    }

    /// Runs remembered now.
    pub fn runs(&self) -> usize {
        self.runs
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .len()
    }
}

/// [`DemandGuard`] for one decision step.
#[derive(Debug, Clone, PartialEq)]
pub struct DemandJudge {
    /// Passengers expected per region within [`HORIZON_S`].
    expected: Vec<f64>,
    /// Idle vehicles per region, with the moves driven so far in this call.
    supply: Vec<u32>,
}

impl DemandJudge {
    /// Passengers expected in `region` within the horizon.
    pub fn expected(&self, region: RegionId) -> f64 {
        self.expected.get(region.0 as usize).copied().unwrap_or(0.0)
    }

    /// Whether a vehicle in `own` may move to `target` (staying always may); a move driven
    /// counts toward `target`'s vehicles for the rest of the call.
    pub fn pays(&mut self, own: RegionId, target: RegionId) -> bool {
        if own == target {
            return true;
        }
        let (o, t) = (own.0 as usize, target.0 as usize);
        let vehicles_after = self.supply.get(t).copied().unwrap_or(0) + 1;
        if self.expected(target) < f64::from(vehicles_after) {
            return false;
        }
        if let Some(s) = self.supply.get_mut(t) {
            *s += 1;
        }
        if let Some(s) = self.supply.get_mut(o) {
            *s = s.saturating_sub(1);
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: RegionId = RegionId(0);
    const B: RegionId = RegionId(1);

    #[test]
    fn a_move_needs_a_passenger_expected_for_every_vehicle_at_its_target() {
        let guard = DemandGuard::new();
        // Nothing seen yet: no move pays, staying does.
        let mut first = guard.call("run", 0.0, &[], &[A, A, A], 2);
        assert!(!first.pays(A, B));
        assert!(first.pays(A, A));
        // Two requests waiting in B, seen 600 s into the run (and one of them again later):
        // 2 per 600 s, so 2 passengers expected in the next 600 s.
        guard.call("run", 600.0, &[("r1", B), ("r2", B)], &[A, A, A], 2);
        let mut judge = guard.call("run", 600.0, &[("r1", B)], &[A, A, A], 2);
        assert!((judge.expected(B) - 2.0).abs() < 1e-9, "{judge:?}");
        assert_eq!(judge.expected(A), 0.0);
        // Two vehicles may go; a third would be one vehicle too many.
        assert!(judge.pays(A, B));
        assert!(judge.pays(A, B));
        assert!(!judge.pays(A, B));
        // A vehicle already idle in B counts: only one may join it.
        let mut judge = guard.call("run", 600.0, &[], &[A, A, B], 2);
        assert!(judge.pays(A, B));
        assert!(!judge.pays(A, B));
        // Nothing in A: a vehicle in B may not go there.
        assert!(!judge.pays(B, A));
    }

    #[test]
    fn demand_is_counted_per_run_over_the_last_hour_at_the_rate_seen() {
        let guard = DemandGuard::new();
        // Early in a run the rate is taken over at least MIN_SPAN_S.
        let judge = guard.call("early", 60.0, &[("r1", B)], &[A], 2);
        assert!((judge.expected(B) - HORIZON_S / MIN_SPAN_S).abs() < 1e-9);
        // Another run saw nothing.
        let mut other = guard.call("other", 60.0, &[], &[A], 2);
        assert!(!other.pays(A, B));
        // An hour and more later, the request seen at 60 s no longer counts, and the rate is
        // over the hour: 6 requests in the last hour → 1 in 10 minutes.
        let waiting: Vec<(String, RegionId)> = (0..6).map(|i| (format!("late{i}"), B)).collect();
        let waiting: Vec<(&str, RegionId)> =
            waiting.iter().map(|(id, r)| (id.as_str(), *r)).collect();
        let judge = guard.call("early", 4_000.0, &waiting, &[A], 2);
        assert!((judge.expected(B) - 1.0).abs() < 1e-9, "{judge:?}");
        // A run called at an earlier time than before starts again.
        let judge = guard.call("early", 10.0, &[], &[A], 2);
        assert_eq!(judge.expected(B), 0.0);
        assert_eq!(guard.runs(), 2);
    }

    #[test]
    fn the_least_recently_called_run_is_forgotten_first() {
        let guard = DemandGuard::new();
        for i in 0..MAX_RUNS {
            guard.call(&format!("run{i}"), i as f64, &[("r", B)], &[], 2);
        }
        assert_eq!(guard.runs(), MAX_RUNS);
        guard.call("run0", 1_000.0, &[], &[], 2);
        guard.call("new", 1_000.0, &[], &[], 2);
        assert_eq!(guard.runs(), MAX_RUNS);
        // run1 was the least recently called: forgotten; run0 kept its demand.
        assert!(guard.call("run0", 1_000.0, &[], &[], 2).expected(B) > 0.0);
        assert_eq!(guard.call("run1", 1_000.0, &[], &[], 2).expected(B), 0.0);
    }
}
