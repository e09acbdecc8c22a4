//! The run's writes to the store and the bus, queued so that an outage of Postgres or Redis
//! does not end the run: each step appends its writes and delivers what it can, in order;
//! what the outage holds back waits (bounded) and goes out when the service returns. A
//! retried write that had in fact landed answers AlreadyExists — the (run, step) keys make
//! retries idempotent — and counts as delivered; events are delivered at least once, and
//! their sequence numbers let a reader drop duplicates.
use super::run::{LoopError, Sinks};
use star_domain as d;
use star_events::BusError;
use star_storage::StoreError;
use std::collections::VecDeque;
use std::time::{Duration, Instant};

/// One write the run owes the store or the bus.
#[derive(Debug, Clone)]
pub(super) enum Write {
    Transition(Box<d::Transition>),
    Volumes(d::RunId, d::RegionVolumes),
    Event(Box<d::Event>),
    /// The step's events, kept in the store too: a logged run replays from the database.
    StepEvents(d::RunId, u64, Vec<d::Event>),
}

/// Writes held back by an outage, oldest first.
#[derive(Debug, Default)]
pub(super) struct Outbox {
    pending: VecDeque<Write>,
    /// Delivery attempts that failed because a service was unavailable.
    pub(super) failed_attempts: u64,
    /// The most writes an outage held back at once (what a flush could not deliver).
    pub(super) max_pending: usize,
}

/// What the outbox did with one write.
enum Delivery {
    Delivered,
    /// The service is down: keep it (and everything after it) for later.
    Unavailable(String),
}

impl Outbox {
    /// Writes an outage may hold back before the run gives up: about an hour of 100
    /// vehicles' events at Δt = 90 s, a few hundred MB at most.
    pub(super) const CAPACITY: usize = 500_000;
    /// How long the end of a run waits for a store or bus that is still away.
    pub(super) const FINAL_PATIENCE: Duration = Duration::from_secs(60);

    pub(super) fn push(&mut self, write: Write) {
        self.pending.push_back(write);
    }

    /// Delivers in order until a service is unavailable; errors only for a write that can
    /// never succeed, or when the outage has held back more than [`Self::CAPACITY`] writes.
    pub(super) async fn flush(&mut self, sinks: &Sinks) -> Result<(), LoopError> {
        while let Some(write) = self.pending.front() {
            match deliver(sinks, write).await? {
                Delivery::Delivered => {
                    self.pending.pop_front();
                }
                Delivery::Unavailable(why) => {
                    self.failed_attempts += 1;
                    self.max_pending = self.max_pending.max(self.pending.len());
                    if self.pending.len() > Self::CAPACITY {
                        return Err(LoopError::Undelivered(format!(
                            "{} writes held back by an outage ({why}): more than the outbox holds",
                            self.pending.len()
                        )));
                    }
                    tracing::warn!(pending = self.pending.len(), reason = %why, "store or bus unavailable; writes held back");
                    return Ok(());
                }
            }
        }
        Ok(())
    }

    /// At the end of the run: keeps trying for [`Self::FINAL_PATIENCE`]; errors naming what
    /// could not be delivered.
    pub(super) async fn drain(&mut self, sinks: &Sinks) -> Result<(), LoopError> {
        let deadline = Instant::now() + Self::FINAL_PATIENCE;
        loop {
            self.flush(sinks).await?;
            if self.pending.is_empty() {
                return Ok(());
            }
            if Instant::now() >= deadline {
                return Err(LoopError::Undelivered(format!(
                    "{} writes could not be delivered: the store or bus stayed unavailable for {:?} after the run",
                    self.pending.len(),
                    Self::FINAL_PATIENCE
                )));
            }
            tokio::time::sleep(Duration::from_millis(500)).await;
        }
    }
}

async fn deliver(sinks: &Sinks, write: &Write) -> Result<Delivery, LoopError> {
    let stored = match write {
        Write::Transition(t) => sinks.store.log_transition(t).await,
        Write::Volumes(run, h) => sinks.store.log_region_volumes(run, h).await,
        Write::StepEvents(run, step, events) => {
            sinks.store.log_step_events(run, *step, events).await
        }
        Write::Event(e) => {
            return match sinks.bus.publish(e).await {
                Ok(()) => Ok(Delivery::Delivered),
                Err(BusError::Unavailable(why)) => Ok(Delivery::Unavailable(why.to_string())),
                Err(e) => Err(e.into()),
            };
        }
    };
    match stored {
        // A retry of a write that landed before its answer was lost.
        Ok(()) | Err(StoreError::AlreadyExists { .. }) => Ok(Delivery::Delivered),
        Err(StoreError::Unavailable(why)) => Ok(Delivery::Unavailable(why)),
        Err(e) => Err(e.into()),
    }
}
