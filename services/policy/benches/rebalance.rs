//! `Rebalance` decision latency of the learned STAR policy over loopback gRPC with 100 idle
//! vehicles, at 1 and 16 concurrent clients, against the heuristic `none` (same request,
//! same server, no model) as the same-process baseline; then the paper's Table 5: agent
//! parameters and decision (forward + argmax) time for 5, 10, 100 and 1,000 vehicles, on
//! libtorch (as training runs it) and on the plain weights the service runs.
//!
//! `cargo bench -p star-policy --features torch --bench rebalance [-- REQUESTS_PER_CLIENT]`
use star_domain as d;
use star_features::observation::observation_dim;
use star_marl::{MixerKind, PolicyConfig, PolicyMeta, PolicyNets};
use star_policy::learned::LearnedPolicies;
use star_policy::{PolicyService, Rebalancer, SERVICE_NAME};
use star_proto::pb;
use star_roadnet::{EdgeIdx, Regions};
use star_scenarios::{GridSpec, Scenario};
use star_traci::sumo::SumoInstall;
use std::sync::Arc;
use std::time::{Duration, Instant};

const K: usize = 13;

fn percentiles(mut samples: Vec<Duration>) -> (f64, f64) {
    samples.sort();
    let at =
        |q: f64| samples[((samples.len() - 1) as f64 * q).round() as usize].as_secs_f64() * 1e3;
    (at(0.5), at(0.99))
}

fn main() {
    let per_client: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(300);
    tch::set_num_threads(1);
    let dir = tempfile::tempdir().unwrap();
    let sumo = SumoInstall::from_env().expect("SUMO_HOME (scripts/bootstrap.sh sumo)");
    let scenario = Scenario::default_grid(&sumo, &GridSpec::default(), dir.path()).unwrap();
    let net = Arc::new(scenario.network);
    let regions = Arc::new(Regions::kmeans(&net, K, 0).unwrap());

    let config = PolicyConfig::new(observation_dim(3) as i64, K as i64, MixerKind::Star);
    let vs = tch::nn::VarStore::new(tch::Device::Cpu);
    let nets = PolicyNets::new(&vs.root(), config.clone()).unwrap();
    let stem = dir.path().join("star");
    let meta = PolicyMeta {
        version: "bench".into(),
        kind: "star".into(),
        scenario: "bench".into(),
        episodes: 0,
        gradient_steps: 0,
        metrics: serde_json::Value::Null,
        config: config.clone(),
        serves_on: None,
        trained_with: None,
        envelope: None,
        move_guard: None,
    };
    star_marl::checkpoint::save(&vs, &meta, &stem).unwrap();
    let learned = Arc::new(LearnedPolicies::new(K, 3));
    learned.load(&stem).unwrap();

    println!(
        "agent network: {} parameters, whatever the fleet size",
        PolicyNets::agent_parameter_count(&vs)
    );
    // The agent network on libtorch (what training runs) and on its plain weights (what
    // serving runs), on the same inputs: the ratio is the figure, not the milliseconds.
    let plain = nets.plain_agent().unwrap();
    for vehicles in [5i64, 10, 100, 1000] {
        let inputs = tch::Tensor::randn(
            [vehicles, config.agent_input_dim()],
            (tch::Kind::Float, tch::Device::Cpu),
        );
        let flat: Vec<f32> = Vec::try_from(inputs.reshape([-1])).unwrap();
        let time = |decide: &dyn Fn()| {
            let samples: Vec<Duration> = (0..500)
                .map(|_| {
                    let t = Instant::now();
                    decide();
                    t.elapsed()
                })
                .collect();
            percentiles(samples)
        };
        let (torch50, torch99) = time(&|| {
            let _ = star_marl::learner::act(&nets, &inputs, None, 0.0, &mut rand::rng());
        });
        let (plain50, plain99) = time(&|| {
            let _ = star_marl::learner::act_plain(
                &plain,
                &flat,
                vehicles as usize,
                None,
                0.0,
                &mut rand::rng(),
            );
        });
        println!(
            "{:<34} libtorch p50 {torch50:>7.3} ms  p99 {torch99:>7.3} ms | plain p50 {plain50:>7.3} ms  p99 {plain99:>7.3} ms ({:.2}× libtorch's p50)",
            format!("decision for {vehicles} vehicles"),
            plain50 / torch50
        );
    }

    let edge = |i: usize| net.edge(EdgeIdx((i * 7 % net.edges().len()) as u32));
    let query = |policy: &str| d::RebalanceQuery {
        run: d::RunId("bench".into()),
        now_s: 900.0,
        policy: Some(policy.into()),
        vehicles: (0..100)
            .map(|i| d::IdleVehicle {
                vehicle: d::VehicleId(format!("v{i}")),
                position: d::Position::new(edge(i).id.clone(), 1.0),
                idle_time_s: 240.0,
                onboard_count: 0,
            })
            .collect(),
        open_requests: (0..20)
            .map(|i| d::Request {
                id: d::RequestId(format!("r{i}")),
                request_time_s: 850.0,
                pickup: d::Position::new(edge(3 * i + 1).id.clone(), 1.0),
                dropoff: d::Position::new(edge(5 * i + 2).id.clone(), 1.0),
                passengers: 1,
            })
            .collect(),
        observations: vec![],
        forecast: Some(d::RegionVolumes {
            step: 1,
            time_s: 900.0,
            volumes: (0..K).map(|r| r as f64).collect(),
        }),
        explain: false,
        seed: 1,
        recent_volumes: vec![],
        observation_params: None,
    };
    // In process, without gRPC: where a learned decision's time goes.
    let in_process =
        Rebalancer::new(Arc::clone(&net), Arc::clone(&regions)).with_learned(Arc::clone(&learned));
    for policy in ["none", "star"] {
        let q = query(policy);
        let samples: Vec<Duration> = (0..500)
            .map(|_| {
                let t = Instant::now();
                let _ = in_process.rebalance(&q).unwrap();
                t.elapsed()
            })
            .collect();
        let (p50, p99) = percentiles(samples);
        println!(
            "{:<34} p50 {p50:>7.3} ms  p99 {p99:>7.3} ms",
            format!("in process {policy}, 100 vehicles")
        );
    }
    let q = query("star");
    let samples: Vec<Duration> = (0..500)
        .map(|_| {
            let t = Instant::now();
            let _ = in_process.observations(&q).unwrap();
            t.elapsed()
        })
        .collect();
    let (p50, p99) = percentiles(samples);
    println!(
        "{:<34} p50 {p50:>7.3} ms  p99 {p99:>7.3} ms",
        "  of which observations"
    );

    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .unwrap();
    rt.block_on(async {
        let rebalancer = Rebalancer::new(Arc::clone(&net), Arc::clone(&regions))
            .with_learned(Arc::clone(&learned));
        let routes =
            tonic::service::Routes::new(PolicyService::new(Arc::new(rebalancer)).into_server());
        let settings = star_runtime::ServerSettings {
            max_concurrent_requests: 1024,
            ..star_runtime::ServerSettings::default()
        };
        let server = star_runtime::spawn_test_server(routes, &[SERVICE_NAME], settings)
            .await
            .unwrap();
        let channel = server.channel().await.unwrap();
        for clients in [1usize, 16] {
            for policy in ["none", "star"] {
                let request = pb::RebalanceRequest::from(query(policy));
                let tasks: Vec<_> = (0..clients)
                    .map(|_| {
                        let (mut client, request) = (
                            pb::rebalancing_policy_client::RebalancingPolicyClient::new(
                                channel.clone(),
                            ),
                            request.clone(),
                        );
                        tokio::spawn(async move {
                            let mut samples = Vec::with_capacity(per_client);
                            for _ in 0..per_client {
                                let t = Instant::now();
                                let plan = client
                                    .rebalance(request.clone())
                                    .await
                                    .unwrap()
                                    .into_inner();
                                assert_eq!(plan.decisions.len(), 100);
                                samples.push(t.elapsed());
                            }
                            samples
                        })
                    })
                    .collect();
                let mut all = Vec::new();
                for t in tasks {
                    all.extend(t.await.unwrap());
                }
                let (p50, p99) = percentiles(all);
                println!(
                    "{:<34} p50 {p50:>7.3} ms  p99 {p99:>7.3} ms",
                    format!("Rebalance {policy}, 100 vehicles, {clients} client(s)")
                );
            }
        }
    });
}
