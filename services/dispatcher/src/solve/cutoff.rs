//! When a solve must stop.
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// When a solve must stop: its budget's end, or the caller gone (the call's deadline passed,
/// the client hung up, the server is draining). Every phase checks it and returns the best
/// it has, so no solve outlives its call.
#[derive(Debug, Clone)]
pub struct Cutoff {
    deadline: Instant,
    cancelled: Arc<AtomicBool>,
}

impl Cutoff {
    pub fn new(deadline: Instant) -> Self {
        Self {
            deadline,
            cancelled: Arc::new(AtomicBool::new(false)),
        }
    }

    /// A guard that cancels this solve when dropped (with the call's future), unless the
    /// solve finished first.
    pub fn cancel_on_drop(&self) -> CancelOnDrop {
        CancelOnDrop(Arc::clone(&self.cancelled))
    }

    pub fn cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }

    pub fn passed(&self) -> bool {
        self.cancelled() || Instant::now() >= self.deadline
    }

    pub fn deadline(&self) -> Instant {
        self.deadline
    }
}

/// Cancels a [`Cutoff`] when dropped.
#[derive(Debug)]
pub struct CancelOnDrop(Arc<AtomicBool>);

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        self.0.store(true, Ordering::Relaxed);
    }
}
