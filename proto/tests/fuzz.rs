//! Fuzzing every decoder and conversion of the wire contract: valid messages, encoded, then
//! bytes flipped, inserted, cut and appended, decoded with prost and converted to domain
//! types. Nothing may panic, and every rejection is a `ValidationError` (INVALID_ARGUMENT).
//!
//! `STAR_FUZZ_CASES` sets the cases per target (default 1,000 in the test suite; the figures
//! in docs/results/reliability.md were made with 10,000).
use proptest::prelude::*;
use prost::Message as _;
use star_domain as d;
use star_proto::{IntoStatus, pb};
use std::time::Duration;

fn cases() -> u32 {
    std::env::var("STAR_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1_000)
}

fn request(id: &str, t: f64) -> d::Request {
    d::Request {
        id: d::RequestId(id.into()),
        request_time_s: t,
        pickup: d::Position::new("e1", 3.5),
        dropoff: d::Position::new("e9", 10.0),
        passengers: 1,
    }
}

fn volumes(step: u64) -> d::RegionVolumes {
    d::RegionVolumes {
        step,
        time_s: step as f64 * 90.0,
        volumes: vec![1.0, 0.0, 7.5],
    }
}

fn dispatch_seed() -> Vec<u8> {
    let vehicle = d::Vehicle {
        id: d::VehicleId("v1".into()),
        position: d::Position::new("e4", 1.0),
        capacity: 3,
        onboard: vec![d::OnboardRequest {
            request: request("on", 5.0),
            pickup_time_s: 20.0,
        }],
        assigned: vec![request("as", 30.0)],
        planned_stops: vec![d::Stop {
            request: d::RequestId("as".into()),
            kind: d::StopKind::Pickup,
            position: d::Position::new("e1", 3.5),
            planned_arrival_s: Some(95.0),
        }],
    };
    let problem = d::DispatchProblem {
        now_s: 90.0,
        vehicles: vec![vehicle],
        requests: vec![request("r1", 80.0), request("r2", 85.0)],
        limits: d::ServiceLimits::relaxed(),
        time_budget: Some(Duration::from_millis(250)),
        method: d::DispatchMethod::Greedy,
        tie_break: d::TieBreak::TravelTime,
        edge_travel_times: vec![d::EdgeTravelTime {
            edge: d::EdgeId("e1".into()),
            travel_time_s: 12.5,
        }],
        travel_time_version: Some("step-7".into()),
    };
    pb::DispatchRequest::from(problem).encode_to_vec()
}

fn rebalance_seed() -> Vec<u8> {
    let query = d::RebalanceQuery {
        run: d::RunId("run".into()),
        now_s: 900.0,
        policy: Some("ha".into()),
        vehicles: vec![d::IdleVehicle {
            vehicle: d::VehicleId("v1".into()),
            position: d::Position::new("e4", 0.0),
            idle_time_s: 240.0,
            onboard_count: 0,
        }],
        open_requests: vec![request("r1", 880.0)],
        observations: vec![d::Observation {
            vehicle: d::VehicleId("v1".into()),
            features: vec![0.5, 1.0],
        }],
        forecast: Some(volumes(10)),
        explain: true,
        seed: 7,
        recent_volumes: vec![volumes(9)],
        observation_params: Some(d::ObservationParams {
            idle_threshold_s: 120.0,
            max_wait_s: 300.0,
            nearest_requests: 4,
        }),
    };
    pb::RebalanceRequest::from(query).encode_to_vec()
}

fn predict_seed() -> Vec<u8> {
    pb::PredictRequest::from(d::PredictQuery {
        run: d::RunId("run".into()),
        history: vec![volumes(1), volumes(2)],
        horizon_steps: Some(1),
    })
    .encode_to_vec()
}

fn observe_seed() -> Vec<u8> {
    pb::ObserveVolumesRequest::from(d::VolumeObservation {
        run: d::RunId("run".into()),
        observed: volumes(4),
    })
    .encode_to_vec()
}

fn event_seed() -> Vec<u8> {
    pb::Event::from(d::Event {
        run: d::RunId("run".into()),
        sequence: 3,
        sim_time_s: 120.0,
        payload: d::EventPayload::RequestAssigned {
            request: d::RequestId("r1".into()),
            vehicle: d::VehicleId("v1".into()),
            planned_pickup_s: 60.0,
        },
    })
    .encode_to_vec()
}

/// One edit of an encoded message.
#[derive(Debug, Clone)]
enum Edit {
    Flip { at: usize, byte: u8 },
    Insert { at: usize, byte: u8 },
    Cut { at: usize },
    Append(Vec<u8>),
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    let edit = prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(at, byte)| Edit::Flip { at, byte }),
        (any::<usize>(), any::<u8>()).prop_map(|(at, byte)| Edit::Insert { at, byte }),
        any::<usize>().prop_map(|at| Edit::Cut { at }),
        proptest::collection::vec(any::<u8>(), 1..24).prop_map(Edit::Append),
    ];
    proptest::collection::vec(edit, 1..6)
}

fn mutate(seed: &[u8], edits: &[Edit]) -> Vec<u8> {
    let mut bytes = seed.to_vec();
    for edit in edits {
        let n = bytes.len().max(1);
        match edit {
            Edit::Flip { at, byte } if !bytes.is_empty() => bytes[at % n] = *byte,
            Edit::Insert { at, byte } => bytes.insert(at % (bytes.len() + 1), *byte),
            Edit::Cut { at } => bytes.truncate(at % n),
            Edit::Append(tail) => bytes.extend_from_slice(tail),
            Edit::Flip { .. } => {}
        }
    }
    bytes
}

/// Decodes and converts `bytes`: a decode failure is the server's INVALID_ARGUMENT (see
/// star-runtime's GrpcErrorLayer); a conversion failure must be a ValidationError.
fn check<P, D>(bytes: &[u8]) -> Result<(), TestCaseError>
where
    P: prost::Message + Default,
    D: TryFrom<P, Error = d::ValidationError>,
{
    let Ok(message) = P::decode(bytes) else {
        return Ok(());
    };
    if let Err(e) = D::try_from(message) {
        prop_assert_eq!(e.into_status().code(), tonic::Code::InvalidArgument);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn dispatch_requests(edits in edits()) {
        check::<pb::DispatchRequest, d::DispatchProblem>(&mutate(&dispatch_seed(), &edits))?;
    }

    #[test]
    fn rebalance_requests(edits in edits()) {
        check::<pb::RebalanceRequest, d::RebalanceQuery>(&mutate(&rebalance_seed(), &edits))?;
    }

    #[test]
    fn predict_requests(edits in edits()) {
        check::<pb::PredictRequest, d::PredictQuery>(&mutate(&predict_seed(), &edits))?;
    }

    #[test]
    fn observe_requests(edits in edits()) {
        check::<pb::ObserveVolumesRequest, d::VolumeObservation>(&mutate(&observe_seed(), &edits))?;
    }

    #[test]
    fn events(edits in edits()) {
        check::<pb::Event, d::Event>(&mutate(&event_seed(), &edits))?;
    }

    /// Random bytes, not near any valid message.
    #[test]
    fn arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..256)) {
        check::<pb::DispatchRequest, d::DispatchProblem>(&bytes)?;
        check::<pb::RebalanceRequest, d::RebalanceQuery>(&bytes)?;
        check::<pb::PredictRequest, d::PredictQuery>(&bytes)?;
        check::<pb::DispatchResponse, d::DispatchOutcome>(&bytes)?;
        check::<pb::RebalanceResponse, d::RebalancePlan>(&bytes)?;
        check::<pb::PredictResponse, d::Forecast>(&bytes)?;
    }
}
