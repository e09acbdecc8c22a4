//! The networks. Tensors are `[batch, agents, …]` with a presence mask `[batch, agents]`
//! (1 for an agent, 0 for padding), so a batch mixes decision steps with different numbers of
//! idle vehicles.
//!
//! - Agent: Q_v(o_v, ·) = MLP(o_v ++ ĥ_t) over the K regions, one set of parameters for every
//!   vehicle. Its size does not depend on the fleet (the paper's per-vehicle networks grow
//!   linearly with it).
//! - STAR mixer: e_v = MLP([s_t, o_v]) (two layers, ReLU), α = softmax of e over the agents
//!   present, Q_tot = Σ_v α_v Q_v(o_v, a_v). α > 0 does not depend on the Q-values, so Q_tot
//!   is monotone in each Q_v and decentralised argmax is consistent with the joint argmax.
//! - QMIX: a monotonic mixing network whose non-negative weights come from hypernetworks of
//!   s_t (Rashid et al. 2018); it needs a fixed maximum number of agents. Both layers'
//!   weights are normalised to sum to 1 (over the agents present, over the hidden units), so
//!   raising every Q_v by c raises Q_tot by at most c: with QMIX's free positive weights the
//!   gain was about 30 at fleet 100, each bootstrap multiplied the values by γ × gain, and
//!   training diverged (experiments/larger-training-budget/README.md, experiments/oracle-yardsticks/README.md).
//! - Uniform ("DQN", no mixer): α_v = 1 / n.
use crate::error::NetError;
use tch::nn::{self, Module as _};
use tch::{Kind, Tensor};

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MixerKind {
    Star,
    Qmix,
    Uniform,
}

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PolicyConfig {
    /// Length of o_v.
    pub observation_dim: i64,
    /// K: regions, the actions.
    pub regions: i64,
    pub hidden: i64,
    pub mixer: MixerKind,
    pub mixer_hidden: i64,
    /// QMIX only: most agents in one decision step.
    pub max_agents: i64,
    /// TD3 only: each region's centroid in the normalised frame of o_v's coordinates, the
    /// points the actor's target is mapped to.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub region_points: Vec<[f32; 2]>,
}

impl PolicyConfig {
    pub fn new(observation_dim: i64, regions: i64, mixer: MixerKind) -> Self {
        Self {
            observation_dim,
            regions,
            hidden: 64,
            mixer,
            mixer_hidden: 32,
            max_agents: 128,
            region_points: Vec::new(),
        }
    }

    pub fn agent_input_dim(&self) -> i64 {
        self.observation_dim + self.regions
    }

    pub fn state_dim(&self) -> i64 {
        self.regions + self.observation_dim
    }

    pub fn validate(&self) -> Result<(), NetError> {
        if self.observation_dim < 1
            || self.regions < 2
            || self.hidden < 1
            || self.mixer_hidden < 1
            || self.max_agents < 1
        {
            return Err(NetError::InvalidConfig(Box::new(self.clone())));
        }
        Ok(())
    }
}

/// Linear layers with ReLU between them (none after the last).
#[derive(Debug)]
pub(crate) struct Mlp {
    layers: Vec<nn::Linear>,
}

impl Mlp {
    pub(crate) fn new(p: nn::Path<'_>, sizes: &[i64]) -> Self {
        let layers = sizes
            .windows(2)
            .enumerate()
            .map(|(i, w)| nn::linear(&p / format!("l{i}"), w[0], w[1], Default::default()))
            .collect();
        Self { layers }
    }

    pub(crate) fn forward(&self, x: &Tensor) -> Tensor {
        let mut h = x.shallow_clone();
        for (i, layer) in self.layers.iter().enumerate() {
            h = layer.forward(&h);
            if i + 1 < self.layers.len() {
                h = h.relu();
            }
        }
        h
    }

    /// A copy of the current weights as plain matrices.
    pub(crate) fn plain(&self) -> Result<PlainMlp, NetError> {
        let layers = self
            .layers
            .iter()
            .map(|layer| {
                let size = layer.ws.size();
                let [outputs, inputs] = size[..] else {
                    return Err(NetError::LayerShape(size.clone()));
                };
                let values = |t: &Tensor| {
                    Vec::<f32>::try_from(t.detach().to_kind(Kind::Float).contiguous().reshape([-1]))
                };
                let weights = ndarray::Array2::from_shape_vec(
                    (outputs as usize, inputs as usize),
                    values(&layer.ws)?,
                )?;
                let bias = match &layer.bs {
                    Some(bs) => ndarray::Array1::from_vec(values(bs)?),
                    None => ndarray::Array1::zeros(outputs as usize),
                };
                Ok(PlainLayer { weights, bias })
            })
            .collect::<Result<_, NetError>>()?;
        Ok(PlainMlp { layers })
    }
}

/// An MLP's weights outside libtorch, for serving: a decision for 100 vehicles is under a
/// million multiply-adds, and libtorch's per-operation cost was most of its time
/// (docs/results/loadtest.md). Same layers and ReLUs as [`Mlp::forward`].
#[derive(Debug, Clone)]
pub struct PlainMlp {
    layers: Vec<PlainLayer>,
}

#[derive(Debug, Clone)]
struct PlainLayer {
    /// `[outputs × inputs]`, libtorch's layout of a linear layer.
    weights: ndarray::Array2<f32>,
    bias: ndarray::Array1<f32>,
}

impl PlainMlp {
    pub fn input_dim(&self) -> usize {
        self.layers.first().map_or(0, |l| l.weights.ncols())
    }

    pub fn output_dim(&self) -> usize {
        self.layers.last().map_or(0, |l| l.weights.nrows())
    }

    /// `inputs` (`[rows × input_dim]`, row-major) → `[rows × output_dim]`, row-major.
    pub fn forward(&self, inputs: &[f32], rows: usize) -> Result<Vec<f32>, NetError> {
        if inputs.len() != rows * self.input_dim() {
            return Err(NetError::Inputs {
                inputs: inputs.len(),
                rows,
                input_dim: self.input_dim(),
            });
        }
        let mut h = ndarray::ArrayView2::from_shape((rows, self.input_dim()), inputs)?.to_owned();
        for (i, layer) in self.layers.iter().enumerate() {
            h = h.dot(&layer.weights.t()) + &layer.bias;
            if i + 1 < self.layers.len() {
                h.mapv_inplace(|v| v.max(0.0));
            }
        }
        // Standard layout: the products above are row-major already.
        Ok(h.as_standard_layout().iter().copied().collect())
    }
}

#[derive(Debug)]
enum Mixer {
    Star(Mlp),
    Qmix {
        w1: nn::Linear,
        b1: nn::Linear,
        w2: nn::Linear,
        b2: Mlp,
        embed: i64,
        max_agents: i64,
    },
    Uniform,
}

/// The agent network and the mixer of one policy, in one var store.
#[derive(Debug)]
pub struct PolicyNets {
    pub config: PolicyConfig,
    agent: Mlp,
    mixer: Mixer,
}

/// Softmax over the agents present; rows without agents get all-zero weights.
fn masked_softmax(scores: &Tensor, mask: &Tensor) -> Tensor {
    let present = mask.gt(0.5);
    let scores = scores.masked_fill(&present.logical_not(), f64::NEG_INFINITY);
    scores
        .softmax(1, Kind::Float)
        .nan_to_num(0.0, None::<f64>, None::<f64>)
        * mask
}

impl PolicyNets {
    pub fn new(p: &nn::Path<'_>, config: PolicyConfig) -> Result<Self, NetError> {
        config.validate()?;
        let (d, s, h) = (config.agent_input_dim(), config.state_dim(), config.hidden);
        let agent = Mlp::new(p / "agent", &[d, h, h, config.regions]);
        let e = config.mixer_hidden;
        let mixer = match config.mixer {
            MixerKind::Star => Mixer::Star(Mlp::new(p / "mixer" / "attention", &[s + d, e, 1])),
            MixerKind::Qmix => Mixer::Qmix {
                w1: nn::linear(
                    p / "mixer" / "hyper_w1",
                    s,
                    config.max_agents * e,
                    Default::default(),
                ),
                b1: nn::linear(p / "mixer" / "hyper_b1", s, e, Default::default()),
                w2: nn::linear(p / "mixer" / "hyper_w2", s, e, Default::default()),
                b2: Mlp::new(p / "mixer" / "hyper_b2", &[s, e, 1]),
                embed: e,
                max_agents: config.max_agents,
            },
            MixerKind::Uniform => Mixer::Uniform,
        };
        Ok(Self {
            config,
            agent,
            mixer,
        })
    }

    /// `[batch, agents, D]` → Q-values `[batch, agents, K]`.
    pub fn q_values(&self, inputs: &Tensor) -> Tensor {
        self.agent.forward(inputs)
    }

    /// The agent network's current weights outside libtorch (what serving runs).
    pub fn plain_agent(&self) -> Result<PlainMlp, NetError> {
        self.agent.plain()
    }

    /// The mixing weights α `[batch, agents]` (None for QMIX, whose mixing is not a weighting).
    pub fn weights(&self, inputs: &Tensor, state: &Tensor, mask: &Tensor) -> Option<Tensor> {
        match &self.mixer {
            Mixer::Star(attention) => {
                let n = inputs.size()[1];
                let expanded = state.unsqueeze(1).expand([-1, n, -1], false);
                let scores = attention
                    .forward(&Tensor::cat(&[expanded, inputs.shallow_clone()], 2))
                    .squeeze_dim(2);
                Some(masked_softmax(&scores, mask))
            }
            Mixer::Uniform => {
                let count = mask.sum_dim_intlist(1, true, Kind::Float).clamp_min(1.0);
                Some(mask / count)
            }
            Mixer::Qmix { .. } => None,
        }
    }

    /// Q_tot `[batch]` from the chosen actions' values `[batch, agents]`.
    pub fn mix(&self, chosen: &Tensor, inputs: &Tensor, state: &Tensor, mask: &Tensor) -> Tensor {
        match &self.mixer {
            Mixer::Qmix {
                w1,
                b1,
                w2,
                b2,
                embed,
                max_agents,
            } => {
                let (b, n) = (chosen.size()[0], chosen.size()[1]);
                assert!(
                    n <= *max_agents,
                    "{n} agents exceed QMIX's max_agents {max_agents}"
                );
                let padded_mask = mask.constant_pad_nd([0, max_agents - n]).unsqueeze(2);
                let padded = (chosen * mask).constant_pad_nd([0, max_agents - n]);
                let w1 = w1.forward(state).abs().reshape([b, *max_agents, *embed]) * padded_mask;
                let w1 = &w1 / w1.sum_dim_intlist(1, true, Kind::Float).clamp_min(1e-8);
                let hidden =
                    (padded.unsqueeze(1).bmm(&w1).squeeze_dim(1) + b1.forward(state)).elu();
                let w2 = w2.forward(state).abs();
                let w2 = &w2 / w2.sum_dim_intlist(1, true, Kind::Float).clamp_min(1e-8);
                (hidden * w2).sum_dim_intlist(1, false, Kind::Float)
                    + b2.forward(state).squeeze_dim(1)
            }
            _ => {
                let alpha = self.weights(inputs, state, mask).expect("weighting mixer");
                (alpha * chosen).sum_dim_intlist(1, false, Kind::Float)
            }
        }
    }

    /// Parameters of the agent network alone (what decentralised execution runs).
    pub fn agent_parameter_count(vs: &nn::VarStore) -> i64 {
        vs.variables()
            .iter()
            .filter(|(name, _)| name.starts_with("agent"))
            .map(|(_, t)| t.numel() as i64)
            .sum()
    }
}

/// Q-values with invalid actions (`valid` 0) pushed to −∞ for the argmax.
pub fn mask_invalid(q: &Tensor, valid: &Tensor) -> Tensor {
    q.masked_fill(&valid.lt(0.5), f64::NEG_INFINITY)
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::Device;

    fn nets(kind: MixerKind) -> (nn::VarStore, PolicyNets) {
        tch::manual_seed(0);
        let vs = nn::VarStore::new(Device::Cpu);
        let nets = PolicyNets::new(
            &vs.root(),
            PolicyConfig {
                max_agents: 8,
                ..PolicyConfig::new(5, 4, kind)
            },
        )
        .unwrap();
        (vs, nets)
    }

    fn batch(b: i64, n: i64, present: &[i64]) -> (Tensor, Tensor, Tensor) {
        let inputs = Tensor::randn([b, n, 9], (Kind::Float, Device::Cpu));
        let state = Tensor::randn([b, 9], (Kind::Float, Device::Cpu));
        let mask = Tensor::from_slice(&present.iter().map(|p| *p as f32).collect::<Vec<_>>())
            .reshape([b, n]);
        (inputs, state, mask)
    }

    #[test]
    fn the_plain_agent_network_computes_what_libtorch_computes() {
        let (_vs, nets) = nets(MixerKind::Star);
        let plain = nets.plain_agent().unwrap();
        assert_eq!((plain.input_dim(), plain.output_dim()), (9, 4));
        for rows in [0usize, 1, 7, 100] {
            let inputs = Tensor::randn([rows as i64, 9], (Kind::Float, Device::Cpu));
            let expected: Vec<f32> =
                Vec::try_from(nets.q_values(&inputs.unsqueeze(0)).reshape([-1])).unwrap();
            let flat: Vec<f32> = Vec::try_from(inputs.reshape([-1])).unwrap();
            let got = plain.forward(&flat, rows).unwrap();
            assert_eq!(got.len(), rows * 4);
            for (g, e) in got.iter().zip(&expected) {
                assert!(
                    (g - e).abs() <= 1e-5 * (1.0 + e.abs()),
                    "{g} against libtorch's {e}"
                );
            }
        }
        let err = plain.forward(&[0.0; 10], 1).unwrap_err().to_string();
        assert!(err.contains("10 inputs for 1 rows of 9"), "{err}");
    }

    #[test]
    fn star_weights_are_positive_and_sum_to_one_for_any_agent_count() {
        let (_vs, nets) = nets(MixerKind::Star);
        for n in [1i64, 2, 5, 8] {
            // Row 0 has all n agents, row 1 only the first, row 2 none.
            let mut present = vec![1; n as usize];
            present.extend((0..n).map(|i| i64::from(i == 0)));
            present.extend(vec![0; n as usize]);
            let (inputs, state, mask) = batch(3, n, &present);
            let alpha = nets.weights(&inputs, &state, &mask).unwrap();
            let rows: Vec<f32> =
                Vec::try_from(alpha.sum_dim_intlist(1, false, Kind::Float)).unwrap();
            assert!(
                (rows[0] - 1.0).abs() < 1e-5 && (rows[1] - 1.0).abs() < 1e-5 && rows[2] == 0.0,
                "n = {n}: {rows:?}"
            );
            let values: Vec<f32> = Vec::try_from(alpha.reshape([-1])).unwrap();
            for (w, p) in values.iter().zip(&present) {
                assert!(
                    if *p == 1 { *w > 0.0 } else { *w == 0.0 },
                    "n = {n}: weight {w} for presence {p}"
                );
            }
        }
    }

    #[test]
    fn q_tot_is_monotone_in_each_agent_value_for_every_mixer() {
        for kind in [MixerKind::Star, MixerKind::Qmix, MixerKind::Uniform] {
            let (_vs, nets) = nets(kind);
            let (inputs, state, mask) = batch(1, 4, &[1, 1, 1, 1]);
            let chosen = Tensor::randn([1, 4], (Kind::Float, Device::Cpu));
            let base = nets.mix(&chosen, &inputs, &state, &mask).double_value(&[0]);
            for v in 0..4 {
                for delta in [0.01, 0.5, 3.0] {
                    let bumped = chosen.copy();
                    let _ = bumped.get(0).get(v).g_add_scalar_(delta);
                    let up = nets.mix(&bumped, &inputs, &state, &mask).double_value(&[0]);
                    assert!(
                        up >= base - 1e-6,
                        "{kind:?}: raising Q_{v} by {delta} lowered Q_tot {base} -> {up}"
                    );
                }
            }
        }
    }

    #[test]
    fn qmix_gain_is_at_most_one_for_any_number_of_agents() {
        // Every agent worth 1 more: with free positive weights Q_tot rises by their product
        // (n times more for n agents); normalised, by at most 1 for any n.
        let (_vs, nets) = nets(MixerKind::Qmix);
        let (inputs, state, _) = batch(1, 8, &[1; 8]);
        let rise = |n: usize| {
            let present: Vec<f32> = (0..8).map(|i| if i < n { 1.0 } else { 0.0 }).collect();
            let mask = Tensor::from_slice(&present).reshape([1, 8]);
            let zero = Tensor::zeros([1, 8], (Kind::Float, Device::Cpu));
            let one = Tensor::ones([1, 8], (Kind::Float, Device::Cpu));
            nets.mix(&one, &inputs, &state, &mask).double_value(&[0])
                - nets.mix(&zero, &inputs, &state, &mask).double_value(&[0])
        };
        let (one, eight) = (rise(1), rise(8));
        assert!(one > 0.0 && eight > 0.0, "monotone: {one}, {eight}");
        // Gain at most 1: the Bellman backup through the mixer contracts with γ < 1.
        assert!(
            one <= 1.0 + 1e-5 && eight <= 1.0 + 1e-5,
            "gain: {one}, {eight}"
        );
    }

    #[test]
    fn mixing_is_invariant_to_the_order_of_agents() {
        for kind in [MixerKind::Star, MixerKind::Uniform] {
            let (_vs, nets) = nets(kind);
            let (inputs, state, mask) = batch(1, 5, &[1, 1, 1, 1, 0]);
            let chosen = Tensor::randn([1, 5], (Kind::Float, Device::Cpu));
            let permutation = Tensor::from_slice(&[3i64, 0, 2, 1, 4]);
            let q = nets.mix(&chosen, &inputs, &state, &mask).double_value(&[0]);
            let permuted = nets
                .mix(
                    &chosen.index_select(1, &permutation),
                    &inputs.index_select(1, &permutation),
                    &state,
                    &mask.index_select(1, &permutation),
                )
                .double_value(&[0]);
            assert!((q - permuted).abs() < 1e-5, "{kind:?}: {q} vs {permuted}");
            let alpha = nets.weights(&inputs, &state, &mask).unwrap();
            let alpha_permuted = nets
                .weights(
                    &inputs.index_select(1, &permutation),
                    &state,
                    &mask.index_select(1, &permutation),
                )
                .unwrap();
            assert!(
                alpha
                    .index_select(1, &permutation)
                    .allclose(&alpha_permuted, 1e-5, 1e-6, false),
                "{kind:?}: weights follow their agents"
            );
        }
    }

    #[test]
    fn the_agent_network_does_not_grow_with_the_fleet_and_masks_invalid_actions() {
        let (vs, nets) = nets(MixerKind::Star);
        let params = PolicyNets::agent_parameter_count(&vs);
        assert_eq!(params, 9 * 64 + 64 + 64 * 64 + 64 + 64 * 4 + 4);
        for n in [1i64, 10, 100, 1000] {
            let q = nets.q_values(&Tensor::randn([1, n, 9], (Kind::Float, Device::Cpu)));
            assert_eq!(q.size(), [1, n, 4]);
        }
        let q = Tensor::from_slice(&[5.0f32, 1.0, 3.0, 4.0]).reshape([1, 1, 4]);
        let valid = Tensor::from_slice(&[0.0f32, 1.0, 1.0, 0.0]).reshape([1, 1, 4]);
        assert_eq!(
            mask_invalid(&q, &valid)
                .argmax(2, false)
                .int64_value(&[0, 0]),
            2,
            "best valid action"
        );
    }
}
