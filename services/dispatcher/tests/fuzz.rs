//! Fuzzing the dispatcher behind its wire decoder, as a hostile caller would: valid requests
//! on the real grid, encoded, then bytes changed; each is decoded, limit-checked, converted
//! and dispatched. Nothing may panic, and a rejection is INVALID_ARGUMENT or
//! RESOURCE_EXHAUSTED — never INTERNAL. `STAR_FUZZ_CASES` sets the cases (default 300).
mod common;

use common::{grid, instance};
use proptest::prelude::*;
use prost::Message as _;
use star_dispatcher::{DispatchError, Dispatcher, SolverConfig};
use star_domain as d;
use star_proto::pb;
use std::sync::Arc;
use std::time::Duration;

/// How the cases ended, printed every 1,000 cases (`-- --nocapture` shows it): proof that
/// the mutations reach every stage, not only the decoder.
static OUTCOMES: [std::sync::atomic::AtomicU64; 5] =
    [const { std::sync::atomic::AtomicU64::new(0) }; 5];
const STAGES: [&str; 5] = [
    "undecodable",
    "over a limit",
    "invalid",
    "rejected by the solver's checks",
    "dispatched",
];

fn note(stage: usize) {
    use std::sync::atomic::Ordering::Relaxed;
    OUTCOMES[stage].fetch_add(1, Relaxed);
    let total: u64 = OUTCOMES.iter().map(|o| o.load(Relaxed)).sum();
    if total % 1_000 == 0 {
        let tally: Vec<String> = STAGES
            .iter()
            .zip(&OUTCOMES)
            .map(|(s, o)| format!("{s} {}", o.load(Relaxed)))
            .collect();
        eprintln!("after {total} cases: {}", tally.join(", "));
    }
}

fn cases() -> u32 {
    std::env::var("STAR_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn mutated_dispatch_calls_are_answered_or_rejected_never_internal(
        seed in 0u64..1_000,
        flips in proptest::collection::vec((any::<usize>(), any::<u8>()), 0..8),
        cut in proptest::option::of(any::<usize>()),
    ) {
        let g = grid();
        let dispatcher = Dispatcher::new(Arc::clone(&g.net), SolverConfig::default(), Duration::from_millis(20));
        let mut problem = instance(g, seed, 4, 6, d::DispatchMethod::Exact);
        problem.time_budget = Some(Duration::from_millis(20));
        let mut bytes = pb::DispatchRequest::from(problem).encode_to_vec();
        for (at, byte) in flips {
            let n = bytes.len();
            bytes[at % n] = byte;
        }
        if let Some(at) = cut {
            let n = bytes.len();
            bytes.truncate(at % n);
        }
        let Ok(wire) = pb::DispatchRequest::decode(bytes.as_slice()) else {
            note(0);
            return Ok(()); // answered INVALID_ARGUMENT by the server stack
        };
        if let Err(status) = star_runtime::CallLimits::default().check_dispatch(&wire) {
            note(1);
            prop_assert_eq!(status.code(), tonic::Code::ResourceExhausted);
            return Ok(());
        }
        let problem = match d::DispatchProblem::try_from(wire) {
            Ok(p) => p,
            Err(e) => {
                note(2);
                prop_assert_eq!(tonic::Status::from(DispatchError::Invalid(e)).code(), tonic::Code::InvalidArgument);
                return Ok(());
            }
        };
        match dispatcher.dispatch(&problem) {
            Ok(_) => note(4),
            Err(e) => {
                note(3);
                let code = tonic::Status::from(e).code();
                prop_assert!(code == tonic::Code::InvalidArgument, "{code:?}");
            }
        }
    }
}
