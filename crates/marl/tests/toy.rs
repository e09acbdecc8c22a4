//! A tiny cooperative problem the decoder must solve: three regions on a line, two vehicles
//! at its ends, two of the three regions have demand (the forecast shows which). The team
//! earns 1 per region with demand that some vehicle covers, minus 0.2 per region driven.
//! The optimal joint action covers both demand regions with the least driving — for demand
//! at {0, 1}: vehicle 0 stays, vehicle 1 drives to 1 — so each vehicle must read the forecast
//! and its own position. Trained off-policy from uniformly random joint actions, the greedy
//! decentralised policy must be the optimum in every configuration.
use rand::{Rng as _, SeedableRng as _};
use star_features::agent_input::{agent_input, global_state, relative_forecast};
use star_marl::learner::act;
use star_marl::{Learner, LearnerSettings, MixerKind, PolicyConfig, Sample};
use tch::Tensor;

const POSITIONS: [i64; 2] = [0, 2];
const DEMANDS: [[f64; 3]; 3] = [[10.0, 10.0, 0.0], [10.0, 0.0, 10.0], [0.0, 10.0, 10.0]];

fn reward(demand: &[f64; 3], actions: &[i64]) -> f64 {
    let covered = (0..3)
        .filter(|r| demand[*r as usize] > 0.0 && actions.contains(r))
        .count() as f64;
    covered
        - 0.2
            * actions
                .iter()
                .zip(POSITIONS)
                .map(|(a, p)| (a - p).abs() as f64)
                .sum::<f64>()
}

fn encode(demand: &[f64; 3]) -> (Vec<Vec<f32>>, Vec<f32>) {
    let forecast = relative_forecast(demand);
    let observations: Vec<Vec<f32>> = POSITIONS
        .iter()
        .map(|p| vec![*p as f32 / 2.0, 1.0])
        .collect();
    let inputs = observations
        .iter()
        .map(|o| agent_input(o, &forecast))
        .collect();
    let refs: Vec<&[f32]> = observations.iter().map(Vec::as_slice).collect();
    (inputs, global_state(&forecast, &refs, 2))
}

fn best_joint(demand: &[f64; 3]) -> (Vec<i64>, f64) {
    let mut best = (vec![], f64::NEG_INFINITY);
    for a0 in 0..3 {
        for a1 in 0..3 {
            let r = reward(demand, &[a0, a1]);
            if r > best.1 {
                best = (vec![a0, a1], r);
            }
        }
    }
    best
}

fn learns_the_optimal_joint_policy(mixer: MixerKind) {
    let settings = LearnerSettings {
        learning_rate: 3e-3,
        batch_size: 64,
        seed: 11,
        ..LearnerSettings::default()
    };
    let mut learner = Learner::new(
        PolicyConfig {
            hidden: 32,
            ..PolicyConfig::new(2, 3, mixer)
        },
        settings,
    )
    .unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let samples: Vec<Sample> = (0..3000)
        .map(|_| {
            let demand = DEMANDS[rng.random_range(0..3)];
            let actions = vec![rng.random_range(0..3), rng.random_range(0..3)];
            let (inputs, state) = encode(&demand);
            let r = reward(&demand, &actions);
            Sample {
                next_state: state.clone(),
                inputs,
                state,
                actions,
                reward: r,
                discount: 0.0,
                next_inputs: vec![],
                next_allowed: vec![],
                origin: None,
            }
        })
        .collect();
    learner.push(samples);
    for _ in 0..1500 {
        learner.train_step().unwrap();
    }
    for demand in DEMANDS {
        let (inputs, _) = encode(&demand);
        let flat: Vec<f32> = inputs.iter().flatten().copied().collect();
        let (actions, _) = act(
            &learner.nets,
            &Tensor::from_slice(&flat).reshape([2, 5]),
            None,
            0.0,
            &mut rng,
        );
        let (optimal, best) = best_joint(&demand);
        assert_eq!(
            actions,
            optimal,
            "{mixer:?}, demand {demand:?}: chose {actions:?} (reward {}) over {optimal:?} ({best})",
            reward(&demand, &actions)
        );
    }
}

#[test]
fn star_learns_the_optimal_joint_policy() {
    learns_the_optimal_joint_policy(MixerKind::Star);
}

#[test]
fn qmix_learns_the_optimal_joint_policy() {
    learns_the_optimal_joint_policy(MixerKind::Qmix);
}

/// TD3's actor chooses a point, not a region: three regions on a line, one vehicle in the
/// middle, demand in one region (the forecast shows which); reaching it earns 1, driving
/// costs 0.2 per region. From uniformly random actions, the actor's point must map to the
/// demand region in every configuration.
#[test]
fn td3_learns_to_point_at_the_demand() {
    use star_marl::td3::Td3Learner;
    let centroids = vec![[0.1f32, 0.5], [0.5, 0.5], [0.9, 0.5]];
    let config = PolicyConfig {
        hidden: 32,
        region_points: centroids,
        ..PolicyConfig::new(2, 3, MixerKind::Uniform)
    };
    let settings = LearnerSettings {
        learning_rate: 3e-3,
        batch_size: 64,
        seed: 3,
        ..LearnerSettings::default()
    };
    let mut learner = Td3Learner::new(config, settings).unwrap();
    let demands = [[10.0, 0.0, 0.0], [0.0, 10.0, 0.0], [0.0, 0.0, 10.0]];
    let input = |demand: &[f64; 3]| agent_input(&[0.5, 1.0], &relative_forecast(demand));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    let samples: Vec<Sample> = (0..3000)
        .map(|_| {
            let d = rng.random_range(0..3);
            let a: i64 = rng.random_range(0..3);
            let reward = f64::from(u8::from(a == d as i64)) - 0.2 * (a - 1).abs() as f64;
            Sample {
                inputs: vec![input(&demands[d])],
                state: vec![0.0; 5],
                actions: vec![a],
                reward,
                discount: 0.0,
                next_inputs: vec![],
                next_allowed: vec![],
                next_state: vec![0.0; 5],
                origin: None,
            }
        })
        .collect();
    learner.push(samples);
    for _ in 0..2000 {
        learner.train_step().unwrap();
    }
    for (d, demand) in demands.iter().enumerate() {
        let (regions, points) = learner.actor.act(
            &Tensor::from_slice(&input(demand)).reshape([1, 5]),
            0.0,
            &mut rng,
        );
        assert_eq!(
            regions,
            [d as i64],
            "demand in region {d}: actor pointed at {points:?}"
        );
    }
}
