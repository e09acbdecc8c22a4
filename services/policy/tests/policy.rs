//! The heuristic policies on a real generated grid, their validation, and the gRPC service.
use star_domain as d;
use star_policy::{PolicyService, Rebalancer, SERVICE_NAME};
use star_proto::pb;
use star_roadnet::{EdgeIdx, Regions, RoadNetwork};
use star_scenarios::{GridSpec, Scenario};
use star_traci::sumo::SumoInstall;
use std::sync::{Arc, OnceLock};

struct Fixture {
    net: Arc<RoadNetwork>,
    regions: Arc<Regions>,
    _dir: tempfile::TempDir,
}

fn fixture() -> &'static Fixture {
    static F: OnceLock<Fixture> = OnceLock::new();
    F.get_or_init(|| {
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
        let regions = Arc::new(Regions::kmeans(&net, 4, 3).unwrap());
        Fixture {
            net,
            regions,
            _dir: dir,
        }
    })
}

fn rebalancer() -> Rebalancer {
    let f = fixture();
    Rebalancer::new(Arc::clone(&f.net), Arc::clone(&f.regions))
}

fn query(policy: &str, vehicles: usize) -> d::RebalanceQuery {
    let net = &fixture().net;
    d::RebalanceQuery {
        run: d::RunId("run".into()),
        now_s: 900.0,
        policy: Some(policy.into()),
        vehicles: (0..vehicles)
            .map(|i| {
                let e = net.edge(EdgeIdx((i * 7 % net.edges().len()) as u32));
                d::IdleVehicle {
                    vehicle: d::VehicleId(format!("v{i}")),
                    position: d::Position::new(e.id.clone(), e.length_m / 2.0),
                    idle_time_s: 240.0,
                    onboard_count: 0,
                }
            })
            .collect(),
        open_requests: vec![],
        observations: vec![],
        forecast: None,
        explain: false,
        seed: 1,
        recent_volumes: vec![],
        observation_params: None,
    }
}

fn volumes(step: u64, v: [f64; 4]) -> d::RegionVolumes {
    d::RegionVolumes {
        step,
        time_s: step as f64 * 90.0,
        volumes: v.to_vec(),
    }
}

#[test]
fn none_stays_where_it_is() {
    let q = query("none", 5);
    let plan = rebalancer().rebalance(&q).unwrap();
    assert_eq!(plan.policy, "none");
    for (v, decision) in q.vehicles.iter().zip(&plan.decisions) {
        assert_eq!(decision.target_edge, v.position.edge);
        let own = fixture()
            .regions
            .of_edge(fixture().net.edge_idx(v.position.edge.as_str()).unwrap())
            .unwrap();
        assert_eq!(decision.target_region, own.0);
    }
}

fn own_region(position: &d::Position) -> u32 {
    let f = fixture();
    f.regions
        .of_edge(f.net.edge_idx(position.edge.as_str()).unwrap())
        .unwrap()
        .0
}

#[test]
fn ha_moves_vehicles_out_of_congested_regions_to_the_quietest_and_keeps_the_rest() {
    let mut q = query("ha", 40);
    // Region 2 is busiest now but quietest on average over the window.
    q.recent_volumes = vec![
        volumes(1, [5.0, 6.0, 0.0, 4.0]),
        volumes(2, [5.0, 6.0, 1.0, 4.0]),
        volumes(3, [1.0, 1.0, 9.0, 4.0]),
    ];
    let plan = rebalancer().rebalance(&q).unwrap();
    let f = fixture();
    let targets_of_2: Vec<String> = f
        .regions
        .targets(star_roadnet::RegionId(2))
        .iter()
        .map(|e| f.net.edge(*e).id.clone())
        .collect();
    let mut moved = 0;
    for (v, decision) in q.vehicles.iter().zip(&plan.decisions) {
        let own = own_region(&v.position);
        // Averages 3.67, 4.33, 3.33, 4: regions 0, 2, 3 are at or below the median (4).
        if own == 1 {
            moved += 1;
            assert_eq!(decision.target_region, 2, "to the quietest region");
            assert!(
                targets_of_2.contains(&decision.target_edge.0),
                "{decision:?}"
            );
        } else {
            assert_eq!(
                decision.target_region, own,
                "stays: its region is not congested"
            );
            assert_eq!(decision.target_edge, v.position.edge, "stays where it is");
        }
    }
    assert!(moved > 0, "some of 40 vehicles start in region 1");
    // Without history or forecast HA cannot rank regions.
    let status = tonic::Status::from(rebalancer().rebalance(&query("ha", 1)).unwrap_err());
    assert_eq!(status.code(), tonic::Code::FailedPrecondition);
}

#[test]
fn rebalanced_vehicles_are_spread_over_target_edges_with_a_cap() {
    let f = fixture();
    // 60 vehicles, all on edges of the most congested region.
    let congested = star_roadnet::RegionId(1);
    let members = f.regions.members(congested);
    let mut q = query("ha", 60);
    for (i, v) in q.vehicles.iter_mut().enumerate() {
        let e = f.net.edge(members[i % members.len()]);
        v.position = d::Position::new(e.id.clone(), e.length_m / 2.0);
    }
    q.recent_volumes = vec![volumes(1, [1.0, 9.0, 2.0, 3.0])];
    let plan = rebalancer().rebalance(&q).unwrap();
    let mut load: std::collections::HashMap<&str, usize> = std::collections::HashMap::new();
    let mut per_region = [0usize; 4];
    for decision in plan
        .decisions
        .iter()
        .filter(|d| d.target_region != congested.0)
    {
        *load.entry(decision.target_edge.as_str()).or_default() += 1;
        per_region[decision.target_region as usize] += 1;
    }
    let cap = Regions::VEHICLES_PER_TARGET_EDGE;
    assert!(
        load.values().all(|n| *n <= cap),
        "no target edge over {cap}: {load:?}"
    );
    // The quietest region fills first, up to what its targets hold, then the next one.
    let room = |r: u32| f.regions.targets(star_roadnet::RegionId(r)).len() * cap;
    assert_eq!(per_region[0], room(0).min(60));
    assert!(
        per_region[2] > 0,
        "the overflow goes to the next quietest region"
    );
    // Random moves are spread the same way (20 vehicles: no region's targets fill up).
    let q = query("random", 20);
    let plan = rebalancer().rebalance(&q).unwrap();
    let mut occupancy: std::collections::HashMap<&str, usize> = std::collections::HashMap::new();
    let mut moved = 0;
    for (v, decision) in q.vehicles.iter().zip(&plan.decisions) {
        moved += usize::from(decision.target_edge != v.position.edge);
        *occupancy.entry(decision.target_edge.as_str()).or_default() += 1;
    }
    assert!(moved > 10);
    assert!(occupancy.values().all(|n| *n <= cap), "{occupancy:?}");
}

#[test]
fn target_edges_are_where_demand_is_and_long_enough_to_stop() {
    let f = fixture();
    let net = &f.net;
    // Pickups: 5 on one edge of region 0, 1 on another.
    let members = f.regions.members(star_roadnet::RegionId(0));
    let long: Vec<EdgeIdx> = members
        .iter()
        .copied()
        .filter(|e| net.edge(*e).length_m >= Regions::MIN_TARGET_EDGE_M)
        .collect();
    let (busy, quiet) = (long[0], long[1]);
    let pickups: Vec<EdgeIdx> = std::iter::repeat_n(busy, 5).chain([quiet]).collect();
    let regions = Regions::kmeans(net, 4, 3)
        .unwrap()
        .with_demand(net, &pickups);
    let targets = regions.targets(star_roadnet::RegionId(0));
    assert_eq!(&targets[..2], &[busy, quiet], "busiest pickup edges first");
    assert_eq!(regions.demand_share(star_roadnet::RegionId(0)), Some(1.0));
    assert!(!regions.has_demand(star_roadnet::RegionId(1)));
    for r in regions.iter() {
        assert!(
            !regions.targets(r).is_empty()
                && regions.targets(r).len() <= Regions::TARGETS_PER_REGION
        );
        for e in regions.targets(r) {
            assert_eq!(regions.of_edge(*e), Some(r));
            assert!(net.edge(*e).length_m >= Regions::MIN_TARGET_EDGE_M);
        }
    }
    // Demand-based regions: k-means over the pickups, so every region has demand.
    let spread: Vec<EdgeIdx> = (0..net.edges().len() as u32)
        .map(EdgeIdx)
        .filter(|e| net.edge(*e).in_main_component)
        .step_by(3)
        .collect();
    let by_demand = Regions::from_demand(net, &spread, 4, 1).unwrap();
    assert!(by_demand.iter().all(|r| by_demand.has_demand(r)));
    assert_eq!(
        by_demand,
        Regions::from_demand(net, &spread, 4, 1).unwrap(),
        "deterministic"
    );
    assert!(
        Regions::from_demand(net, &spread[..2], 4, 1).is_err(),
        "fewer pickups than regions"
    );
}

#[test]
fn random_is_reproducible_from_the_seed() {
    let a = rebalancer().rebalance(&query("random", 20)).unwrap();
    let b = rebalancer().rebalance(&query("random", 20)).unwrap();
    assert_eq!(a, b);
    let other = rebalancer()
        .rebalance(&d::RebalanceQuery {
            seed: 2,
            ..query("random", 20)
        })
        .unwrap();
    assert_ne!(a, other);
    assert!(a.decisions.iter().all(|d| d.target_region < 4));
    let distinct: std::collections::HashSet<u32> =
        a.decisions.iter().map(|d| d.target_region).collect();
    assert!(distinct.len() > 1, "20 random draws over 4 regions");
}

#[test]
fn bad_input_names_the_field() {
    let status = tonic::Status::from(rebalancer().rebalance(&query("teleport", 1)).unwrap_err());
    assert_eq!(status.code(), tonic::Code::InvalidArgument);
    assert!(
        status.message().contains("`policy`") && status.message().contains("teleport"),
        "{}",
        status.message()
    );

    let mut q = query("none", 2);
    q.vehicles[1].position.edge = d::EdgeId("nowhere".into());
    let status = tonic::Status::from(rebalancer().rebalance(&q).unwrap_err());
    assert!(
        status
            .message()
            .contains("`vehicles[1].position.edge_id` (id 'v1')"),
        "{}",
        status.message()
    );

    let mut q = query("ha", 1);
    q.recent_volumes = vec![d::RegionVolumes {
        step: 1,
        time_s: 0.0,
        volumes: vec![1.0; 3],
    }];
    let status = tonic::Status::from(rebalancer().rebalance(&q).unwrap_err());
    assert!(
        status.message().contains("`recent_volumes[0].volumes`")
            && status.message().contains("3 values for 4 regions")
    );
}

/// Observations built by the service are normalised by the call's W, N and k, so a run with
/// `--max-wait 300` and the service agree (they used the service's defaults before).
#[test]
fn observations_follow_the_calls_parameters() {
    let net = &fixture().net;
    let e = net.edge(EdgeIdx(3));
    let mut q = query("none", 1);
    q.open_requests = vec![d::Request {
        id: d::RequestId("r".into()),
        request_time_s: 840.0,
        pickup: d::Position::new(e.id.clone(), 1.0),
        dropoff: d::Position::new(net.edge(EdgeIdx(5)).id.clone(), 1.0),
        passengers: 1,
    }];
    let defaults = rebalancer().observations(&q).unwrap();
    let dim = |k: usize| star_features::observation::observation_dim(k);
    assert_eq!(defaults[0].features.len(), dim(3));
    // τ_v / N and the request's age / W: 240 / 180 and 60 / 180 by default.
    let vehicle = star_features::observation::VEHICLE_FEATURES;
    assert!((defaults[0].features[2] - 240.0 / 180.0).abs() < 1e-6);
    assert!((defaults[0].features[vehicle] - 60.0 / 180.0).abs() < 1e-6);
    q.observation_params = Some(d::ObservationParams {
        idle_threshold_s: 120.0,
        max_wait_s: 300.0,
        nearest_requests: 5,
    });
    let given = rebalancer().observations(&q).unwrap();
    assert_eq!(given[0].features.len(), dim(5));
    assert!((given[0].features[2] - 240.0 / 120.0).abs() < 1e-6);
    assert!((given[0].features[vehicle] - 60.0 / 300.0).abs() < 1e-6);
    // Observations the caller built are checked against the call's k, not the service's.
    q.observations = given;
    assert_eq!(rebalancer().observations(&q).unwrap(), q.observations);
    q.observation_params = None;
    let status = tonic::Status::from(rebalancer().observations(&q).unwrap_err());
    assert!(
        status
            .message()
            .contains(&format!("need {} finite values", dim(3))),
        "{}",
        status.message()
    );
}

#[tokio::test]
async fn grpc_rebalance_end_to_end() {
    let service = PolicyService::new(Arc::new(rebalancer()));
    let server = star_runtime::spawn_test_server(
        tonic::service::Routes::new(service.into_server()),
        &[SERVICE_NAME],
        star_runtime::ServerSettings::default(),
    )
    .await
    .unwrap();
    let mut client = pb::rebalancing_policy_client::RebalancingPolicyClient::new(
        server.channel().await.unwrap(),
    );
    let mut q = query("ha", 3);
    q.forecast = Some(volumes(4, [2.0, 0.5, 3.0, 1.0]));
    let reply = client
        .rebalance(pb::RebalanceRequest::from(q))
        .await
        .unwrap()
        .into_inner();
    let plan = d::RebalancePlan::try_from(reply).unwrap();
    assert_eq!(plan.decisions.len(), 3);
    assert!(
        plan.decisions.iter().all(|d| d.target_region == 1),
        "the forecast ranks region 1 lowest"
    );
    let mut bad: pb::RebalanceRequest = query("none", 1).into();
    bad.vehicles[0].idle_time_s = -1.0;
    let status = client.rebalance(bad).await.unwrap_err();
    assert_eq!(status.code(), tonic::Code::InvalidArgument);
    assert!(status.message().contains("vehicles[0].idle_time_s"));
    server.stop().await.unwrap();
}

#[test]
fn every_heuristic_name_is_served() {
    for h in star_domain::HeuristicPolicy::ALL {
        let name = h.name();
        let mut q = query(name, 1);
        q.recent_volumes = vec![volumes(1, [1.0, 2.0, 3.0, 4.0])]; // ha ranks regions by them
        assert!(rebalancer().rebalance(&q).is_ok(), "{name}");
    }
}
