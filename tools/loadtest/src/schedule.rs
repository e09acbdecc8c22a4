//! The open loop's clock: calls released at their due instants to within tens of
//! microseconds.
//!
//! tokio's timer wheel has millisecond resolution: a call due at 10.2 ms wakes at 11 ms or
//! later, and since open-loop latency counts from the due instant (so a slow server cannot
//! hide its queue), that lateness was booked as service time — a 0.65 ms Rebalance read as
//! 1.84 ms at 100 calls/s. Here a dedicated thread sleeps to just before each due instant and
//! spins the rest, as wrk2 does, and the lateness that remains is measured and reported.
use std::time::{Duration, Instant};

/// How long before a due instant the clock stops sleeping and spins: above the kernel's
/// usual timer slack (50 µs) and wake-up latency, small enough that spinning costs a few
/// per cent of a core at 100 calls/s.
pub const SPIN_WINDOW: Duration = Duration::from_micros(200);

/// Calls at a fixed rate from `start`: call `i` is due at `start + i / rate`.
#[derive(Debug, Clone, Copy)]
pub struct Schedule {
    pub start: Instant,
    pub interval: Duration,
    pub calls: u64,
}

impl Schedule {
    /// `rate` calls per second for `duration`, starting now.
    pub fn at_rate(rate: f64, duration: Duration) -> Self {
        Self {
            start: Instant::now(),
            interval: Duration::from_secs_f64(1.0 / rate),
            calls: (duration.as_secs_f64() * rate).round() as u64,
        }
    }

    pub fn due(&self, call: u64) -> Instant {
        self.start + self.interval.mul_f64(call as f64)
    }

    /// Runs on the calling thread until every call is released: `release(i, due)` is called
    /// for each call in order, never before its due instant. Meant for a thread of its own
    /// (it blocks and spins); `release` should only hand the call off (spawn it).
    pub fn run(&self, mut release: impl FnMut(u64, Instant)) {
        for call in 0..self.calls {
            let due = self.due(call);
            wait_until(due);
            release(call, due);
        }
    }
}

/// Sleeps until shortly before `due`, then spins to it. Returns at or after `due`.
pub fn wait_until(due: Instant) {
    loop {
        let now = Instant::now();
        if now >= due {
            return;
        }
        let left = due - now;
        if left > SPIN_WINDOW {
            std::thread::sleep(left - SPIN_WINDOW);
        } else {
            std::hint::spin_loop();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_call_is_released_once_in_order_and_never_before_it_is_due() {
        let schedule = Schedule::at_rate(2_000.0, Duration::from_millis(100));
        assert_eq!(schedule.calls, 200);
        let mut released = Vec::new();
        schedule.run(|call, due| {
            released.push((call, due, Instant::now()));
        });
        assert_eq!(released.len(), 200);
        for (i, (call, due, at)) in released.iter().enumerate() {
            assert_eq!(*call, i as u64);
            assert_eq!(*due, schedule.due(i as u64));
            assert!(at >= due, "call {i} released before it was due");
        }
        // Due instants are the rate's: 0.5 ms apart.
        assert_eq!(schedule.due(2) - schedule.due(0), Duration::from_millis(1));
    }

    #[test]
    fn a_due_instant_in_the_past_returns_at_once() {
        let past = Instant::now();
        std::thread::sleep(Duration::from_millis(1));
        wait_until(past);
        assert!(Instant::now() >= past);
    }
}
