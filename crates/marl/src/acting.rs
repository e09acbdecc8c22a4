//! Acting: greedy or ε-random valid actions for one decision step, on the libtorch networks or
//! on the agent network's plain weights.
use crate::error::NetError;
use crate::nets::PolicyNets;
use tch::Tensor;

/// Greedy (or, with probability ε per agent, uniformly random valid) actions for one decision
/// step: `inputs` `[agents, D]`, `valid` `[agents, K]` (1 = allowed; None = all allowed).
/// Returns the actions and the Q-values `[agents, K]`.
pub fn act(
    nets: &PolicyNets,
    inputs: &Tensor,
    valid: Option<&Tensor>,
    epsilon: f64,
    rng: &mut impl rand::Rng,
) -> (Vec<i64>, Tensor) {
    let q = tch::no_grad(|| nets.q_values(&inputs.unsqueeze(0)).squeeze_dim(0));
    let scored = valid.map_or_else(|| q.shallow_clone(), |v| crate::nets::mask_invalid(&q, v));
    let greedy: Vec<i64> = Vec::try_from(scored.argmax(1, false)).unwrap_or_default();
    let allowed: Option<Vec<f32>> = valid.and_then(|v| Vec::try_from(v.reshape([-1])).ok());
    let actions = explore(
        greedy,
        nets.config.regions,
        allowed.as_deref(),
        epsilon,
        rng,
    );
    (actions, q)
}

/// [`act`] on the agent network's plain weights (`inputs` `[agents × D]` row-major, `allowed`
/// `[agents × K]`): the same greedy choice, ties to the lowest region as libtorch's argmax,
/// and the same exploration draws. Returns the actions and the Q-values `[agents × K]`.
pub fn act_plain(
    agent: &crate::nets::PlainMlp,
    inputs: &[f32],
    agents: usize,
    allowed: Option<&[f32]>,
    epsilon: f64,
    rng: &mut impl rand::Rng,
) -> Result<(Vec<i64>, Vec<f32>), NetError> {
    let q = agent.forward(inputs, agents)?;
    let k = agent.output_dim();
    if let Some(allowed) = allowed
        && allowed.len() != agents * k
    {
        return Err(NetError::AllowedRegions {
            values: allowed.len(),
            agents,
            regions: k,
        });
    }
    let greedy = q
        .chunks(k.max(1))
        .enumerate()
        .map(|(i, row)| {
            let mut best = (0usize, f32::NEG_INFINITY);
            for (a, &v) in row.iter().enumerate() {
                let v = match allowed {
                    Some(m) if m[i * k + a] < 0.5 => f32::NEG_INFINITY,
                    _ => v,
                };
                if v > best.1 {
                    best = (a, v);
                }
            }
            best.0 as i64
        })
        .collect();
    Ok((explore(greedy, k as i64, allowed, epsilon, rng), q))
}

/// ε-greedy over the greedy choices: with probability ε an agent takes an allowed region at
/// random instead.
fn explore(
    greedy: Vec<i64>,
    k: i64,
    allowed: Option<&[f32]>,
    epsilon: f64,
    rng: &mut impl rand::Rng,
) -> Vec<i64> {
    greedy
        .into_iter()
        .enumerate()
        .map(|(i, best)| {
            if epsilon > 0.0 && rng.random_bool(epsilon.clamp(0.0, 1.0)) {
                let choices: Vec<i64> = (0..k)
                    .filter(|a| allowed.is_none_or(|m| m[i * k as usize + *a as usize] > 0.5))
                    .collect();
                if choices.is_empty() {
                    best
                } else {
                    choices[rng.random_range(0..choices.len())]
                }
            } else {
                best
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nets::PolicyConfig;
    use rand::SeedableRng as _;
    use tch::{Device, Kind, nn};

    #[test]
    fn acting_on_plain_weights_chooses_what_libtorch_chooses_and_explores_alike() {
        tch::manual_seed(3);
        let vs = nn::VarStore::new(Device::Cpu);
        let config = PolicyConfig::new(6, 5, crate::nets::MixerKind::Star);
        let nets = PolicyNets::new(&vs.root(), config).unwrap();
        let plain = nets.plain_agent().unwrap();
        let agents = 40usize;
        let inputs = Tensor::randn([agents as i64, 11], (Kind::Float, Device::Cpu));
        let flat: Vec<f32> = Vec::try_from(inputs.reshape([-1])).unwrap();
        // Every third region forbidden, and one agent with no region allowed at all.
        let mut allowed: Vec<f32> = (0..agents * 5).map(|i| f32::from(i % 3 != 0)).collect();
        allowed[..5].fill(0.0);
        let valid = Tensor::from_slice(&allowed).reshape([agents as i64, 5]);
        for (epsilon, mask) in [(0.0, false), (0.0, true), (0.3, true), (0.3, false)] {
            let mut torch_rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
            let mut plain_rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
            let (expected, _) = act(
                &nets,
                &inputs,
                mask.then_some(&valid),
                epsilon,
                &mut torch_rng,
            );
            let (got, q) = act_plain(
                &plain,
                &flat,
                agents,
                mask.then_some(allowed.as_slice()),
                epsilon,
                &mut plain_rng,
            )
            .unwrap();
            assert_eq!(got, expected, "ε = {epsilon}, mask {mask}");
            assert_eq!(q.len(), agents * 5);
            if mask && epsilon == 0.0 {
                for (i, &a) in got.iter().enumerate().skip(1) {
                    assert!(
                        allowed[i * 5 + a as usize] > 0.5,
                        "agent {i} sent to forbidden {a}"
                    );
                }
                assert_eq!(
                    got[0], 0,
                    "with nothing allowed, the first region, as libtorch"
                );
            }
        }
        let err = act_plain(
            &plain,
            &flat,
            agents,
            Some(&allowed[..7]),
            0.0,
            &mut rand::rng(),
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("7 values for 40 agents × 5 regions"), "{err}");
    }
}
