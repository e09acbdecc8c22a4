//! Learned policies behind `Rebalance`: raw fleet state in, per-vehicle decisions from the
//! shared agent network out, explanations on request, input checked, checkpoints hot-reloaded
//! under concurrent requests without losing one.
use star_domain as d;
use star_features::observation::{ObservationFrame, observation_dim};
use star_marl::td3::Td3Actor;
use star_marl::{PolicyConfig, PolicyKind, PolicyMeta, PolicyNets};
use star_policy::learned::LearnedPolicies;
use star_policy::{PolicyService, Rebalancer, SERVICE_NAME};
use star_proto::pb;
use star_roadnet::{EdgeIdx, Regions, RoadNetwork};
use star_scenarios::{GridSpec, Scenario};
use star_traci::sumo::SumoInstall;
use std::sync::Arc;

const K: usize = 4;

struct Fixture {
    net: Arc<RoadNetwork>,
    regions: Arc<Regions>,
    dir: tempfile::TempDir,
}

fn fixture() -> Fixture {
    let dir = tempfile::tempdir().unwrap();
    let sumo = SumoInstall::from_env().expect("SUMO_HOME (scripts/bootstrap.sh sumo)");
    let s = Scenario::default_grid(
        &sumo,
        &GridSpec {
            avenues: 5,
            streets: 6,
            ..GridSpec::default()
        },
        dir.path(),
    )
    .unwrap();
    let net = Arc::new(s.network);
    let regions = Arc::new(Regions::kmeans(&net, K, 3).unwrap());
    Fixture { net, regions, dir }
}

fn write_policy(stem: &std::path::Path, kind: PolicyKind, seed: i64, version: &str) {
    write_policy_with(stem, kind, seed, version, Vec::new());
}

fn write_policy_with(
    stem: &std::path::Path,
    kind: PolicyKind,
    seed: i64,
    version: &str,
    region_points: Vec<[f32; 2]>,
) {
    write_policy_in(stem, kind, seed, version, region_points, None);
}

fn write_policy_in(
    stem: &std::path::Path,
    kind: PolicyKind,
    seed: i64,
    version: &str,
    region_points: Vec<[f32; 2]>,
    envelope: Option<d::TrainingEnvelope>,
) {
    tch::manual_seed(seed);
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let config = PolicyConfig {
        region_points,
        ..PolicyConfig::new(observation_dim(3) as i64, K as i64, kind.mixer())
    };
    if kind == PolicyKind::Td3 {
        let _actor = Td3Actor::new(&vs.root(), config.clone()).unwrap();
    } else {
        let _nets = PolicyNets::new(&vs.root(), config.clone()).unwrap();
    }
    let meta = PolicyMeta {
        version: version.into(),
        kind: kind.name().into(),
        scenario: "test".into(),
        episodes: 0,
        gradient_steps: 0,
        metrics: serde_json::Value::Null,
        config,
        serves_on: None,
        trained_with: None,
        envelope,
        move_guard: None,
    };
    star_marl::checkpoint::save(&vs, &meta, stem).unwrap();
}

fn query(f: &Fixture, policy: &str, vehicles: usize) -> d::RebalanceQuery {
    let edge = |i: usize| f.net.edge(EdgeIdx((i * 7 % f.net.edges().len()) as u32));
    d::RebalanceQuery {
        run: d::RunId("run".into()),
        now_s: 900.0,
        policy: Some(policy.into()),
        vehicles: (0..vehicles)
            .map(|i| d::IdleVehicle {
                vehicle: d::VehicleId(format!("v{i}")),
                position: d::Position::new(edge(i).id.clone(), edge(i).length_m / 2.0),
                idle_time_s: 200.0 + i as f64,
                onboard_count: 0,
            })
            .collect(),
        open_requests: vec![d::Request {
            id: d::RequestId("r0".into()),
            request_time_s: 850.0,
            pickup: d::Position::new(edge(3).id.clone(), 1.0),
            dropoff: d::Position::new(edge(9).id.clone(), 1.0),
            passengers: 1,
        }],
        observations: vec![],
        forecast: Some(d::RegionVolumes {
            step: 10,
            time_s: 900.0,
            volumes: vec![3.0, 9.0, 1.0, 5.0],
        }),
        explain: true,
        seed: 1,
        recent_volumes: vec![],
        observation_params: None,
    }
}

fn rebalancer(f: &Fixture, learned: &Arc<LearnedPolicies>) -> Rebalancer {
    Rebalancer::new(Arc::clone(&f.net), Arc::clone(&f.regions)).with_learned(Arc::clone(learned))
}

#[test]
fn star_decides_each_vehicle_by_its_best_q_value_and_explains() {
    let f = fixture();
    let stem = f.dir.path().join("star");
    write_policy(&stem, PolicyKind::Star, 1, "star-v1");
    let learned = Arc::new(LearnedPolicies::new(K, 3));
    assert_eq!(
        learned.load(&stem).unwrap(),
        ("star".to_owned(), "star-v1".to_owned())
    );
    let plan = rebalancer(&f, &learned)
        .rebalance(&query(&f, "star", 6))
        .unwrap();
    assert_eq!(
        (
            plan.policy.as_str(),
            plan.model_version.as_str(),
            plan.decisions.len()
        ),
        ("star", "star-v1", 6)
    );
    let alpha: f32 = plan
        .decisions
        .iter()
        .map(|d| d.attention_weight.unwrap())
        .sum();
    assert!(
        (alpha - 1.0).abs() < 1e-5,
        "attention weights sum to 1, got {alpha}"
    );
    for decision in &plan.decisions {
        assert_eq!(decision.q_values.len(), K);
        let best = decision
            .q_values
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap()
            .0;
        assert_eq!(decision.target_region as usize, best, "greedy with ε = 0");
        let edge = f.net.edge_idx(decision.target_edge.as_str()).unwrap();
        assert_eq!(
            f.regions.of_edge(edge).unwrap().0,
            decision.target_region,
            "the target edge lies in the target region"
        );
    }
    // The observations the service builds are what the bridge would send: same answer.
    let q = query(&f, "star", 6);
    let observations = rebalancer(&f, &learned).observations(&q).unwrap();
    assert_eq!(observations[0].features.len(), observation_dim(3));
    let with_observations = rebalancer(&f, &learned)
        .rebalance(&d::RebalanceQuery { observations, ..q })
        .unwrap();
    assert_eq!(with_observations, plan);
    // Without explain, no Q-values or weights.
    let quiet = rebalancer(&f, &learned)
        .rebalance(&d::RebalanceQuery {
            explain: false,
            ..query(&f, "star", 6)
        })
        .unwrap();
    assert!(
        quiet
            .decisions
            .iter()
            .all(|d| d.q_values.is_empty() && d.attention_weight.is_none())
    );
}

#[test]
fn td3_and_deeppool_are_served_beside_star() {
    let f = fixture();
    let frame = ObservationFrame::new(Arc::clone(&f.net));
    let centroids = frame.region_points(&f.regions);
    write_policy_with(
        &f.dir.path().join("td3"),
        PolicyKind::Td3,
        3,
        "td3-v1",
        centroids.clone(),
    );
    write_policy(
        &f.dir.path().join("deeppool"),
        PolicyKind::DeepPool,
        4,
        "deeppool-v1",
    );
    let learned = Arc::new(LearnedPolicies::new(K, 3));
    assert_eq!(learned.load(&f.dir.path().join("td3")).unwrap().0, "td3");
    assert_eq!(
        learned.load(&f.dir.path().join("deeppool")).unwrap().0,
        "deeppool"
    );
    assert_eq!(learned.names(), ["deeppool", "td3"]);
    let r = rebalancer(&f, &learned);

    // TD3: each vehicle goes to the region whose centroid is nearest its actor's point.
    let q = query(&f, "td3", 8);
    let plan = r.rebalance(&q).unwrap();
    assert_eq!(
        (
            plan.policy.as_str(),
            plan.model_version.as_str(),
            plan.decisions.len()
        ),
        ("td3", "td3-v1", 8)
    );
    let checkpoint = star_marl::PolicyCheckpoint::load(&f.dir.path().join("td3")).unwrap();
    let star_marl::AgentNets::Td3(actor) = &checkpoint.nets else {
        panic!("td3 checkpoint")
    };
    let observations = r.observations(&q).unwrap();
    let relative =
        star_features::agent_input::relative_forecast(&q.forecast.as_ref().unwrap().volumes);
    for (decision, o) in plan.decisions.iter().zip(&observations) {
        let input = star_features::agent_input::agent_input(&o.features, &relative);
        let point: Vec<f32> =
            Vec::try_from(actor.points(&tch::Tensor::from_slice(&input))).unwrap();
        let distance = |c: &[f32; 2]| (c[0] - point[0]).powi(2) + (c[1] - point[1]).powi(2);
        let nearest = (0..K)
            .min_by(|a, b| distance(&centroids[*a]).total_cmp(&distance(&centroids[*b])))
            .unwrap();
        assert_eq!(
            decision.target_region as usize, nearest,
            "{} pointed at {point:?}",
            decision.vehicle
        );
        assert!(
            decision.q_values.is_empty() && decision.attention_weight.is_none(),
            "td3 has no values to explain"
        );
    }

    // DeepPool: the argmax of its independently trained Q-network; no mixer, no attention.
    let plan = r.rebalance(&query(&f, "deeppool", 5)).unwrap();
    assert_eq!(plan.model_version, "deeppool-v1");
    for decision in &plan.decisions {
        let best = decision
            .q_values
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap()
            .0;
        assert_eq!(decision.target_region as usize, best);
        assert_eq!(
            decision.attention_weight,
            Some(1.0 / 5.0),
            "uniform weights"
        );
    }
}

#[test]
fn learned_requests_are_validated_like_the_others() {
    let f = fixture();
    let stem = f.dir.path().join("dqn");
    write_policy(&stem, PolicyKind::Dqn, 2, "dqn-v1");
    let learned = Arc::new(LearnedPolicies::new(K, 3));
    learned.load(&stem).unwrap();
    let r = rebalancer(&f, &learned);
    let status = tonic::Status::from(r.rebalance(&query(&f, "star", 2)).unwrap_err());
    assert!(
        status.code() == tonic::Code::InvalidArgument && status.message().contains("dqn"),
        "{status:?}"
    );
    let mut q = query(&f, "dqn", 2);
    q.observations = vec![d::Observation {
        vehicle: d::VehicleId("v0".into()),
        features: vec![0.0; 3],
    }];
    let status = tonic::Status::from(r.rebalance(&q).unwrap_err());
    assert!(
        status.code() == tonic::Code::InvalidArgument && status.message().contains("observations"),
        "{status:?}"
    );
    q.observations = (0..2)
        .map(|i| d::Observation {
            vehicle: d::VehicleId(format!("v{i}")),
            features: vec![0.0; 3],
        })
        .collect();
    let status = tonic::Status::from(r.rebalance(&q).unwrap_err());
    assert!(
        status.message().contains("observations[0].features"),
        "{status:?}"
    );
    let status: tonic::Status = r
        .rebalance(&d::RebalanceQuery {
            forecast: None,
            ..query(&f, "dqn", 2)
        })
        .unwrap_err()
        .into();
    assert_eq!(
        status.code(),
        tonic::Code::FailedPrecondition,
        "no forecast and no volumes"
    );
    let other = LearnedPolicies::new(K + 1, 3);
    assert!(
        other.load(&stem).unwrap_err().to_string().contains("K = 4"),
        "a checkpoint for another region count is refused"
    );
}

/// A checkpoint records the network and regions it was trained on; a service on another
/// network or with other regions refuses it with a message saying which, and a checkpoint
/// that records none is still served (older checkpoints).
#[test]
fn a_checkpoint_is_refused_on_another_network_or_other_regions() {
    let f = fixture();
    let stem = f.dir.path().join("dqn");
    write_policy(&stem, PolicyKind::Dqn, 2, "dqn-v1");
    let mut meta: PolicyMeta =
        serde_json::from_str(&std::fs::read_to_string(stem.with_extension("json")).unwrap())
            .unwrap();
    let here = star_policy::learned::serves_on(&f.net, &f.regions);
    let on_this_service = || LearnedPolicies::new(K, 3).on(&f.net, &f.regions);
    on_this_service()
        .load(&stem)
        .expect("a checkpoint without serves_on is served");

    let rewrite = |meta: &PolicyMeta| {
        std::fs::write(
            stem.with_extension("json"),
            serde_json::to_string(meta).unwrap(),
        )
        .unwrap()
    };
    meta.serves_on = Some(here.clone());
    rewrite(&meta);
    on_this_service()
        .load(&stem)
        .expect("its own network and regions");

    let mut moved = here.clone();
    moved.region_centroids[1][0] += 50.0;
    meta.serves_on = Some(moved);
    rewrite(&meta);
    let refused = on_this_service().load(&stem).unwrap_err().to_string();
    assert!(
        refused.contains("cannot be served here") && refused.contains("region 1"),
        "{refused}"
    );

    meta.serves_on = Some(star_marl::ServesOn {
        network: "sha256:0000000000000000".into(),
        ..here
    });
    rewrite(&meta);
    let refused = on_this_service().load(&stem).unwrap_err().to_string();
    assert!(refused.contains("sha256:0000000000000000"), "{refused}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_new_checkpoint_is_served_under_load_without_losing_a_request() {
    // The process's /metrics: the served version is visible there.
    let metrics = star_runtime::serve_metrics("127.0.0.1:0".parse().unwrap())
        .await
        .unwrap();
    let f = fixture();
    let stem = f.dir.path().join("policy");
    write_policy(&stem, PolicyKind::Star, 1, "reload-v1");
    let learned = Arc::new(LearnedPolicies::new(K, 3));
    learned.load(&stem).unwrap();
    let routes = tonic::service::Routes::new(
        PolicyService::new(Arc::new(rebalancer(&f, &learned))).into_server(),
    );
    // Eight callers at once: room for all of them (the default limit is twice the cores).
    let settings = star_runtime::ServerSettings {
        max_concurrent_requests: 16,
        ..star_runtime::ServerSettings::default()
    };
    let server = star_runtime::spawn_test_server(routes, &[SERVICE_NAME], settings)
        .await
        .unwrap();
    let channel = server.channel().await.unwrap();
    let reload = Arc::new(tokio::sync::Notify::new());
    let watched = Arc::clone(&learned);
    let watch_stem = stem.clone();
    let watcher = tokio::spawn(star_runtime::watch_and_reload(
        stem.with_extension("json"),
        std::time::Duration::from_millis(50),
        reload,
        move || watched.load(&watch_stem).map(|(_, v)| v),
    ));
    let stop = Arc::new(std::sync::atomic::AtomicBool::new(false));
    let request = pb::RebalanceRequest::from(query(&f, "star", 20));
    let clients: Vec<_> = (0..8)
        .map(|_| {
            let (mut client, stop, request) = (
                pb::rebalancing_policy_client::RebalancingPolicyClient::new(channel.clone()),
                Arc::clone(&stop),
                request.clone(),
            );
            tokio::spawn(async move {
                let mut versions = Vec::new();
                while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                    let plan = client
                        .rebalance(request.clone())
                        .await
                        .expect("no request fails during a reload")
                        .into_inner();
                    assert_eq!(plan.decisions.len(), 20);
                    versions.push(plan.model_version);
                }
                versions
            })
        })
        .collect();
    tokio::time::sleep(std::time::Duration::from_millis(150)).await;
    write_policy(&stem, PolicyKind::Star, 2, "reload-v2");
    let deadline = tokio::time::Instant::now() + std::time::Duration::from_secs(10);
    while learned.version("star").as_deref() != Some("reload-v2") {
        assert!(tokio::time::Instant::now() < deadline, "not reloaded");
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
    tokio::time::sleep(std::time::Duration::from_millis(150)).await;
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    for client in clients {
        let versions = client.await.unwrap();
        let switch = versions
            .iter()
            .position(|v| v == "reload-v2")
            .expect("every client ends on v2");
        assert!(
            versions[..switch].iter().all(|v| v == "reload-v1")
                && versions[switch..].iter().all(|v| v == "reload-v2"),
            "{versions:?}"
        );
    }
    let scraped = scrape(metrics.addr).await;
    for (version, served) in [("reload-v1", 0), ("reload-v2", 1)] {
        let series =
            format!("star_policy_model_info{{kind=\"star\",version=\"{version}\"}} {served}");
        assert!(scraped.contains(&series), "{series} in {scraped}");
    }
    watcher.abort();
}

/// GET /metrics from `addr`; the whole response.
async fn scrape(addr: std::net::SocketAddr) -> String {
    use tokio::io::{AsyncReadExt as _, AsyncWriteExt as _};
    let mut stream = tokio::net::TcpStream::connect(addr).await.unwrap();
    stream
        .write_all(b"GET /metrics HTTP/1.1\r\nHost: test\r\nConnection: close\r\n\r\n")
        .await
        .unwrap();
    let mut response = String::new();
    stream.read_to_string(&mut response).await.unwrap();
    response
}

/// `--reach-mask`: a learned policy sends a vehicle only to its own region or to one whose
/// nearest target edge it reaches in time at free flow; Q-learners pick their best allowed
/// region, TD3's masked choices stay, and with `--reach-mask-stays` every masked choice does.
#[test]
fn the_reach_mask_keeps_learned_vehicles_to_regions_they_reach_in_time() {
    let f = fixture();
    let frame = ObservationFrame::new(Arc::clone(&f.net));
    write_policy(&f.dir.path().join("star"), PolicyKind::Star, 1, "star-v1");
    write_policy_with(
        &f.dir.path().join("td3"),
        PolicyKind::Td3,
        3,
        "td3-v1",
        frame.region_points(&f.regions),
    );
    let learned = Arc::new(LearnedPolicies::new(K, 3));
    learned.load(&f.dir.path().join("star")).unwrap();
    learned.load(&f.dir.path().join("td3")).unwrap();
    let masked_as = |reach_s: Option<f64>, masked_stays: bool| {
        rebalancer(&f, &learned).with_reach_mask(reach_s.map(|reach_s| star_policy::ReachMask {
            reach_s,
            masked_stays,
        }))
    };
    let masked = |reach_s: Option<f64>| masked_as(reach_s, false);
    let q = query(&f, "star", 12);
    let here: Vec<(EdgeIdx, star_roadnet::RegionId)> = q
        .vehicles
        .iter()
        .map(|v| {
            let e = f.net.edge_idx(v.position.edge.as_str()).unwrap();
            (e, f.regions.of_edge(e).unwrap())
        })
        .collect();
    assert_eq!(masked(None).allowed_regions(&here), None);

    // The mask, checked against routes planned edge by edge.
    let weights = f.net.free_flow();
    let reach_s = 60.0;
    let allowed = masked(Some(reach_s)).allowed_regions(&here).unwrap();
    let (mut kept, mut dropped) = (0, 0);
    for (i, (edge, own)) in here.iter().enumerate() {
        for r in f.regions.iter() {
            let nearest = f
                .regions
                .targets(r)
                .iter()
                .map(|t| {
                    if t == edge {
                        0.0
                    } else {
                        f.net
                            .route(&weights, *edge, *t)
                            .map_or(f64::INFINITY, |r| r.time_s)
                    }
                })
                .fold(f64::INFINITY, f64::min);
            let expected = r == *own || nearest <= reach_s + 1e-3;
            assert_eq!(
                allowed[i * K + r.0 as usize] > 0.5,
                expected,
                "vehicle {i} on region {} → region {}: nearest target {nearest:.1} s",
                own.0,
                r.0
            );
            if r != *own {
                if expected { kept += 1 } else { dropped += 1 }
            }
        }
    }
    assert!(
        kept > 0 && dropped > 0,
        "60 s keeps some regions and drops others: {kept}, {dropped}"
    );

    for policy in ["star", "td3"] {
        let q = query(&f, policy, 12);
        // Nothing within a millisecond: every vehicle stays in its region.
        let plan = masked(Some(1e-3)).rebalance(&q).unwrap();
        for (decision, (_, own)) in plan.decisions.iter().zip(&here) {
            assert_eq!(
                decision.target_region, own.0,
                "{policy}: {}",
                decision.vehicle
            );
        }
        // A mask everything passes changes nothing.
        assert_eq!(
            masked(Some(1e9)).rebalance(&q).unwrap(),
            masked(None).rebalance(&q).unwrap(),
            "{policy}"
        );
        // As a veto: the unmasked choice where it is allowed, else the vehicle stays.
        let free = masked(None).rebalance(&q).unwrap();
        let vetoed = masked_as(Some(reach_s), true).rebalance(&q).unwrap();
        let mut stayed = 0;
        for (i, (v, f)) in vetoed.decisions.iter().zip(&free.decisions).enumerate() {
            let own = here[i].1.0;
            if allowed[i * K + f.target_region as usize] > 0.5 {
                assert_eq!(v.target_region, f.target_region, "{policy}: {i}");
            } else {
                assert_eq!(v.target_region, own, "{policy}: {i}");
                stayed += 1;
            }
        }
        assert!(
            stayed > 0,
            "{policy}: the veto changed nothing at {reach_s} s"
        );
        // In between, every target is allowed; STAR takes its best allowed Q-value.
        let plan = masked(Some(reach_s)).rebalance(&q).unwrap();
        for (i, decision) in plan.decisions.iter().enumerate() {
            assert!(
                allowed[i * K + decision.target_region as usize] > 0.5,
                "{policy}: {i}"
            );
            if policy == "star" {
                let best = (0..K)
                    .filter(|r| allowed[i * K + r] > 0.5)
                    .max_by(|a, b| decision.q_values[*a].total_cmp(&decision.q_values[*b]))
                    .unwrap();
                assert_eq!(decision.target_region as usize, best, "{i}");
            }
        }
    }
}

/// A call outside the conditions the checkpoint was trained in is served, and reported: the
/// service sees the time of day and the vehicles of one call.
#[test]
fn a_call_outside_the_training_envelope_is_reported_and_still_served() {
    let f = fixture();
    let stem = f.dir.path().join("star-morning");
    // Trained 08:00–08:30 with 4 vehicles.
    let morning = d::TrainingEnvelope::of(&[d::RunConditions {
        scenario: "test".into(),
        begin_s: 28_800.0,
        end_s: 30_600.0,
        fleet: 4,
        requests: 30,
        idle: d::IdleMode::ParkAnywhere,
    }]);
    write_policy_in(
        &stem,
        PolicyKind::Star,
        1,
        "star-morning",
        Vec::new(),
        morning,
    );
    let learned = Arc::new(LearnedPolicies::new(K, 3));
    learned.load(&stem).unwrap();
    assert!(learned.check_envelope("star", 29_000.0, 3).is_empty());
    assert_eq!(learned.check_envelope("star", 64_800.0, 3), ["time_of_day"]);
    assert_eq!(
        learned.check_envelope("star", 64_800.0, 40),
        ["time_of_day", "vehicles"]
    );
    // The evening call is still answered: reporting is not refusing.
    let r = rebalancer(&f, &learned);
    let mut evening = query(&f, "star", 3);
    evening.now_s = 64_800.0;
    assert_eq!(r.rebalance(&evening).unwrap().decisions.len(), 3);
    // A checkpoint without an envelope has nothing to report against.
    let old = f.dir.path().join("star-old");
    write_policy(&old, PolicyKind::Star, 2, "star-old");
    learned.load(&old).unwrap();
    assert!(learned.check_envelope("star", 64_800.0, 40).is_empty());
}

/// The move guard: a learned move is driven only if some open request's pickup is nearer the
/// move's target than where the vehicle stands.
#[test]
fn the_move_guard_keeps_a_vehicle_in_place_where_its_move_cannot_pay() {
    let f = fixture();
    let stem = f.dir.path().join("star");
    write_policy(&stem, PolicyKind::Star, 1, "star-v1");
    let learned = Arc::new(LearnedPolicies::new(K, 3));
    learned.load(&stem).unwrap();
    let moves = |plan: &d::RebalancePlan, q: &d::RebalanceQuery| -> Vec<(EdgeIdx, EdgeIdx)> {
        plan.decisions
            .iter()
            .zip(&q.vehicles)
            .map(|(d, v)| {
                (
                    f.net.edge_idx(v.position.edge.as_str()).unwrap(),
                    f.net.edge_idx(d.target_edge.as_str()).unwrap(),
                )
            })
            .filter(|(from, to)| from != to)
            .collect()
    };
    // The one open request waits where the first vehicle stands: no move of any vehicle
    // brings it nearer than that vehicle already is… but others may be nearer it after a
    // move; the first vehicle can only lose by moving.
    let mut q = query(&f, "star", 6);
    q.open_requests[0].pickup = q.vehicles[0].position.clone();
    let free = rebalancer(&f, &learned).rebalance(&q).unwrap();
    assert!(
        !moves(&free, &q).is_empty(),
        "the policy moves some vehicles unguarded (else this test shows nothing)"
    );
    let guarded = rebalancer(&f, &learned)
        .with_move_guard(Some(d::MoveGuardRule::Nearer))
        .rebalance(&q)
        .unwrap();
    assert_eq!(
        guarded.decisions[0].target_edge, q.vehicles[0].position.edge,
        "the vehicle at the pickup stays"
    );
    // Every move kept brings its vehicle nearer the pickup; every move dropped did not.
    let guard =
        star_policy::move_guard::MoveGuard::new(Arc::clone(&f.net), d::MoveGuardRule::Nearer);
    let pickup = [star_policy::move_guard::OpenPickup {
        edge: f
            .net
            .edge_idx(q.open_requests[0].pickup.edge.as_str())
            .unwrap(),
        wait_left_s: 300.0,
    }];
    let idle: Vec<EdgeIdx> = q
        .vehicles
        .iter()
        .map(|v| f.net.edge_idx(v.position.edge.as_str()).unwrap())
        .collect();
    let mut judge = guard.judge(&pickup, &idle);
    let kept = moves(&guarded, &q);
    for (from, to) in &kept {
        assert!(judge.pays(*from, *to), "{from:?} → {to:?} was kept");
    }
    for (from, to) in moves(&free, &q) {
        if !judge.pays(from, to) {
            assert!(!kept.contains(&(from, to)), "{from:?} → {to:?} was driven");
        }
    }
    // Under the `unserved` rule the first vehicle, standing at the pickup, already serves
    // the only passenger: no move can pay, and every vehicle stays.
    let unserved = rebalancer(&f, &learned)
        .with_move_guard(Some(d::MoveGuardRule::Unserved))
        .rebalance(&q)
        .unwrap();
    assert!(moves(&unserved, &q).is_empty(), "{unserved:?}");
    // A passenger on an edge no vehicle stands on, with half a second of her wait (W, the
    // service's default) left:
    // nobody reaches her, so `unserved` counts her and drives the moves `nearer` drives.
    let mut lonely = query(&f, "star", 6);
    let edge7 = f.net.edge(EdgeIdx((7 * 7 % f.net.edges().len()) as u32));
    lonely.open_requests[0].pickup = d::Position::new(edge7.id.clone(), 1.0);
    let max_wait_s = d::ObservationParams::default().max_wait_s;
    lonely.open_requests[0].request_time_s = lonely.now_s - max_wait_s + 0.5;
    let counted =
        star_policy::move_guard::MoveGuard::new(Arc::clone(&f.net), d::MoveGuardRule::Unserved)
            .judge(
                &[star_policy::move_guard::OpenPickup {
                    edge: f.net.edge_idx(edge7.id.as_str()).unwrap(),
                    wait_left_s: 0.5,
                }],
                &idle,
            )
            .counted();
    assert_eq!(counted, 1, "nobody reaches her in half a second");
    let plan = |rule| {
        rebalancer(&f, &learned)
            .with_move_guard(Some(rule))
            .rebalance(&lonely)
            .unwrap()
    };
    assert_eq!(
        moves(&plan(d::MoveGuardRule::Unserved), &lonely),
        moves(&plan(d::MoveGuardRule::Nearer), &lonely)
    );
    // With no open request, nothing can pay: every vehicle stays.
    q.open_requests.clear();
    let empty = rebalancer(&f, &learned)
        .with_move_guard(Some(d::MoveGuardRule::Nearer))
        .rebalance(&q)
        .unwrap();
    assert!(moves(&empty, &q).is_empty(), "{empty:?}");
}

/// The `demand` rule: with no unmet demand seen in the run, no learned move is driven; once
/// the run has left many requests waiting in every region, every move the policy chooses is;
/// another run's demand is not this run's.
#[test]
fn the_demand_guard_moves_only_where_the_run_left_demand_waiting() {
    let f = fixture();
    let stem = f.dir.path().join("star");
    write_policy(&stem, PolicyKind::Star, 1, "star-v1");
    let learned = Arc::new(LearnedPolicies::new(K, 3));
    learned.load(&stem).unwrap();
    let moved = |plan: &d::RebalancePlan, q: &d::RebalanceQuery| -> Vec<String> {
        plan.decisions
            .iter()
            .zip(&q.vehicles)
            .filter(|(d, v)| d.target_edge != v.position.edge)
            .map(|(d, _)| d.vehicle.0.clone())
            .collect()
    };
    let q = query(&f, "star", 6);
    let free = rebalancer(&f, &learned).rebalance(&q).unwrap();
    assert!(
        !moved(&free, &q).is_empty(),
        "the policy moves some vehicles unguarded (else this test shows nothing)"
    );
    let guarded = rebalancer(&f, &learned).with_move_guard(Some(d::MoveGuardRule::Demand));
    // The run's first call has seen one waiting request: a rate of 1 per 300 s brings 2 in
    // the next 600 s to one region at most, and every other region has none.
    let first = guarded.rebalance(&q).unwrap();
    let region_of = |edge: &d::EdgeId| {
        f.regions
            .of_edge(f.net.edge_idx(edge.as_str()).unwrap())
            .unwrap()
    };
    let pickup_region = region_of(&q.open_requests[0].pickup.edge);
    for (d, v) in first.decisions.iter().zip(&q.vehicles) {
        if d.target_edge != v.position.edge {
            assert_eq!(
                star_roadnet::RegionId(d.target_region),
                pickup_region,
                "{} moved where no demand was seen",
                v.vehicle.0
            );
        }
    }
    // Forty requests waiting on every edge's region, in a later call of the same run: then
    // every region expects far more passengers than it has vehicles.
    let mut busy = q.clone();
    busy.now_s += 60.0;
    busy.open_requests = (0..f.net.edges().len())
        .filter(|i| i % 3 == 0)
        .flat_map(|i| {
            let edge = f.net.edge(EdgeIdx(i as u32)).id.clone();
            (0..4).map(move |j| d::Request {
                id: d::RequestId(format!("busy-{i}-{j}")),
                request_time_s: 940.0,
                pickup: d::Position::new(edge.clone(), 1.0),
                dropoff: d::Position::new(edge.clone(), 1.0),
                passengers: 1,
            })
        })
        .collect();
    let mut later = q.clone();
    later.now_s += 120.0;
    guarded.rebalance(&busy).unwrap();
    let after = guarded.rebalance(&later).unwrap();
    let unguarded = rebalancer(&f, &learned).rebalance(&later).unwrap();
    assert_eq!(moved(&after, &later), moved(&unguarded, &later));
    // Another run of the same service has seen nothing in the regions the policy picks
    // (only its own single request).
    let mut other = later.clone();
    other.run = d::RunId("other".into());
    let other_plan = guarded.rebalance(&other).unwrap();
    assert!(
        other_plan
            .decisions
            .iter()
            .zip(&other.vehicles)
            .all(|(d, v)| d.target_edge == v.position.edge
                || star_roadnet::RegionId(d.target_region) == pickup_region),
        "{other_plan:?}"
    );
}
