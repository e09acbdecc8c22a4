//! Decision latency of a running STAR service under load, like wrk2 or ghz for this API
//! (`star loadtest`).
//!
//! - Open loop: calls are released on a fixed schedule by a clock thread accurate to tens of
//!   microseconds ([`schedule`]); each latency counts from when the call was due, not when it
//!   went out, so a slow server cannot hide its queue (coordinated omission). How late the
//!   clock itself released calls is reported beside every result.
//! - Closed loop: C callers, each sending its next call when the last answered.
//! - Calibration: after every load, the same load against the server's health check, a call
//!   that does nothing: the floor that the generator, the transport and the server framework
//!   put under every figure, so a figure can be read as "floor + decision".
//! - Ramp: the rate rises by a factor until p99 passes a bound; the highest rate that stayed
//!   under it is reported.
pub mod load;
pub mod payload;
pub mod report;
pub mod schedule;

pub use load::{Caller, Floor, Recorder, Shape, Summary};
pub use payload::{Payload, PayloadSpec, Rpc};

use std::time::Duration;

/// Raise the open-loop rate until p99 passes a bound.
#[derive(Debug, Clone, Copy)]
pub struct Ramp {
    pub factor: f64,
    pub p99_bound_ms: f64,
    pub max_rate: f64,
}

/// What to run against a connected caller.
#[derive(Debug, Clone, Copy)]
pub struct Plan {
    /// The (first) load; with a ramp, an open loop whose rate rises.
    pub shape: Shape,
    pub ramp: Option<Ramp>,
    /// How long each load runs.
    pub duration: Duration,
    /// How long each calibration load runs; `None`: no calibration.
    pub calibration: Option<Duration>,
}

/// What a plan measured.
#[derive(Debug)]
pub struct Outcome {
    pub summaries: Vec<Summary>,
    /// The last load's recorder (its latency per second).
    pub last: Option<Recorder>,
    /// With a ramp: the highest rate at which every call was OK within the bound.
    pub sustained_rate: Option<f64>,
}

/// Warms the caller up, then runs the plan; `progress` sees each load's summary as it ends.
pub async fn run(caller: &Caller, plan: Plan, mut progress: impl FnMut(&Summary)) -> Outcome {
    // Warm up (connections, caches) before anything is measured.
    for _ in 0..3 {
        caller.call().await;
        caller.health_check().call().await;
    }
    let mut outcome = Outcome {
        summaries: Vec::new(),
        last: None,
        sustained_rate: None,
    };
    let mut shape = plan.shape;
    loop {
        let (mut summary, recorder) = load::run_load(caller, shape, plan.duration).await;
        if let Some(duration) = plan.calibration {
            summary.floor = Some(load::calibrate(caller, shape, duration).await);
        }
        progress(&summary);
        let ramp = plan.ramp.filter(|r| summary.sustained(r.p99_bound_ms));
        outcome.summaries.push(summary);
        outcome.last = Some(recorder);
        let (Some(ramp), Shape::OpenLoop { rate }) = (ramp, shape) else {
            break;
        };
        outcome.sustained_rate = Some(rate);
        let next = rate * ramp.factor;
        if next > ramp.max_rate {
            break;
        }
        shape = Shape::OpenLoop { rate: next };
    }
    outcome
}
