//! Centralised training: decision steps built from logged transitions, a bounded replay, and
//! double-DQN on the mixed value Q_tot with a soft-updated target network.
//!
//! A logged transition covers one 90 s step, but agents decide only at steps where some
//! vehicle has idled past N. A [`Sample`] therefore runs from one decision step to the next
//! (a semi-Markov step): the rewards in between are summed with discount, and the target
//! bootstraps from the next step that has agents, discounted by γ^m for the m steps taken.
//! With n-step returns the sample runs on to the n-th decision step after its own. Where the
//! run was logged under a reach mask, the target's best action is taken among the allowed
//! regions only.
use crate::error::NetError;
use crate::nets::{PolicyConfig, PolicyNets};
use rand::{Rng as _, SeedableRng as _};
use std::collections::VecDeque;
use tch::nn::{self, OptimizerConfig as _};
use tch::{Device, Kind, Reduction, Tensor};

pub use crate::acting::{act, act_plain};
pub use crate::samples::{
    ForecastOverride, Returns, Sample, SampleOrigin, encode_state, independent_samples_from_run,
    samples_from_run,
};

/// θ⁻ ← (1 − τ) θ⁻ + τ θ, variable by variable.
pub(crate) fn soft_update(target: &mut nn::VarStore, online: &nn::VarStore, tau: f64) {
    tch::no_grad(|| {
        let online = online.variables();
        for (name, mut t) in target.variables() {
            if let Some(o) = online.get(&name) {
                t.copy_(&(&t * (1.0 - tau) + o * tau));
            }
        }
    });
}

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LearnerSettings {
    /// Discount per 90 s step.
    pub gamma: f64,
    /// Decision steps a sample's return runs over before it bootstraps (1: the next).
    #[serde(default = "one_step")]
    pub n_step: usize,
    /// What every logged reward is multiplied by before the learner sees it.
    #[serde(default = "unscaled")]
    pub reward_scale: f64,
    pub learning_rate: f64,
    pub batch_size: usize,
    pub replay_capacity: usize,
    /// Soft target update: θ⁻ ← (1 − τ) θ⁻ + τ θ after every gradient step.
    pub tau: f64,
    pub grad_clip: f64,
    /// ε-greedy exploration, decayed linearly over `epsilon_decay_episodes`.
    pub epsilon_start: f64,
    pub epsilon_end: f64,
    pub epsilon_decay_episodes: usize,
    pub seed: u64,
}

impl Default for LearnerSettings {
    fn default() -> Self {
        Self {
            gamma: 0.95,
            n_step: 1,
            reward_scale: 1.0,
            learning_rate: 5e-4,
            batch_size: 32,
            replay_capacity: 100_000,
            tau: 0.01,
            grad_clip: 10.0,
            epsilon_start: 1.0,
            epsilon_end: 0.05,
            epsilon_decay_episodes: 20,
            seed: 0,
        }
    }
}

fn one_step() -> usize {
    1
}

fn unscaled() -> f64 {
    1.0
}

impl LearnerSettings {
    pub fn returns(&self) -> Returns {
        Returns {
            gamma: self.gamma,
            n_step: self.n_step,
            scale: self.reward_scale,
        }
    }

    pub fn epsilon(&self, episode: usize) -> f64 {
        let progress = if self.epsilon_decay_episodes == 0 {
            1.0
        } else {
            (episode as f64 / self.epsilon_decay_episodes as f64).min(1.0)
        };
        self.epsilon_start + (self.epsilon_end - self.epsilon_start) * progress
    }
}

/// A bounded replay of samples, oldest dropped first, sampled uniformly with replacement.
#[derive(Debug)]
pub(crate) struct Replay {
    samples: VecDeque<Sample>,
    capacity: usize,
    rng: rand_chacha::ChaCha8Rng,
}

impl Replay {
    pub(crate) fn new(capacity: usize, seed: u64) -> Self {
        Self {
            samples: VecDeque::new(),
            capacity: capacity.max(1),
            rng: rand_chacha::ChaCha8Rng::seed_from_u64(seed),
        }
    }

    pub(crate) fn push(&mut self, sample: Sample) {
        self.samples.push_back(sample);
        while self.samples.len() > self.capacity {
            self.samples.pop_front();
        }
    }

    pub(crate) fn len(&self) -> usize {
        self.samples.len()
    }

    /// Indices of `size` (at least one) samples; None while the replay is empty.
    pub(crate) fn sample_indices(&mut self, size: usize) -> Option<Vec<usize>> {
        if self.samples.is_empty() {
            return None;
        }
        let len = self.samples.len();
        Some(
            (0..size.max(1))
                .map(|_| self.rng.random_range(0..len))
                .collect(),
        )
    }

    pub(crate) fn get(&self, index: usize) -> &Sample {
        &self.samples[index]
    }
}

/// The online and target networks, the optimiser and the replay.
#[derive(Debug)]
pub struct Learner {
    pub vs: nn::VarStore,
    pub nets: PolicyNets,
    target_vs: nn::VarStore,
    target: PolicyNets,
    opt: nn::Optimizer,
    replay: Replay,
    pub settings: LearnerSettings,
    pub gradient_steps: u64,
}

/// `[batch, agents, D]` inputs and the `[batch, agents]` presence mask, padded to the most
/// agents in the batch (at least one column).
pub(crate) fn pad(rows: &[&Vec<Vec<f32>>], dim: i64) -> (Tensor, Tensor) {
    let n = rows.iter().map(|r| r.len()).max().unwrap_or(0).max(1);
    let mut flat = Vec::with_capacity(rows.len() * n * dim as usize);
    let mut mask = Vec::with_capacity(rows.len() * n);
    for row in rows {
        for i in 0..n {
            match row.get(i) {
                Some(input) => {
                    flat.extend_from_slice(input);
                    mask.push(1.0f32);
                }
                None => {
                    flat.extend(std::iter::repeat_n(0.0f32, dim as usize));
                    mask.push(0.0);
                }
            }
        }
    }
    let b = rows.len() as i64;
    (
        Tensor::from_slice(&flat).reshape([b, n as i64, dim]),
        Tensor::from_slice(&mask).reshape([b, n as i64]),
    )
}

/// `[batch, agents, K]`: 1 where the next agent could be sent to the region (every region
/// for a sample logged without a mask and for the padding).
pub(crate) fn allowed_mask(batch: &[&Sample], agents: i64, regions: i64) -> Tensor {
    let (n, k) = (agents as usize, regions as usize);
    let mut flat = vec![1.0f32; batch.len() * n * k];
    for (b, s) in batch.iter().enumerate() {
        for (i, allowed) in s.next_allowed.iter().enumerate().take(n) {
            let row = &mut flat[(b * n + i) * k..(b * n + i + 1) * k];
            row.fill(0.0);
            for r in allowed.iter().filter(|r| (**r as usize) < k) {
                row[*r as usize] = 1.0;
            }
            if row.iter().all(|a| *a == 0.0) {
                // No allowed region survived (a mask from another region set): no mask.
                row.fill(1.0);
            }
        }
    }
    Tensor::from_slice(&flat).reshape([batch.len() as i64, agents, regions])
}

fn stack(rows: &[&Vec<f32>]) -> Tensor {
    let dim = rows[0].len() as i64;
    let flat: Vec<f32> = rows.iter().flat_map(|r| r.iter().copied()).collect();
    Tensor::from_slice(&flat).reshape([rows.len() as i64, dim])
}

impl Learner {
    pub fn new(config: PolicyConfig, settings: LearnerSettings) -> Result<Self, NetError> {
        tch::manual_seed(settings.seed as i64);
        let vs = nn::VarStore::new(Device::Cpu);
        let nets = PolicyNets::new(&vs.root(), config.clone())?;
        let mut target_vs = nn::VarStore::new(Device::Cpu);
        let target = PolicyNets::new(&target_vs.root(), config)?;
        target_vs.copy(&vs)?;
        let opt = nn::Adam::default().build(&vs, settings.learning_rate)?;
        Ok(Self {
            vs,
            nets,
            target_vs,
            target,
            opt,
            replay: Replay::new(settings.replay_capacity, settings.seed),
            settings,
            gradient_steps: 0,
        })
    }

    /// Continues from a checkpoint's weights (the target starts equal to them).
    pub fn load_weights(&mut self, vs: &nn::VarStore) -> Result<(), NetError> {
        self.vs.copy(vs)?;
        Ok(self.target_vs.copy(vs)?)
    }

    pub fn replay_len(&self) -> usize {
        self.replay.len()
    }

    /// Adds samples, dropping the oldest beyond the replay's capacity. QMIX keeps at most
    /// `max_agents` agents of a step.
    pub fn push(&mut self, samples: impl IntoIterator<Item = Sample>) {
        let max_agents = self.nets.config.max_agents as usize;
        for mut s in samples {
            s.inputs.truncate(max_agents);
            s.actions.truncate(max_agents);
            s.next_inputs.truncate(max_agents);
            s.next_allowed.truncate(max_agents);
            self.replay.push(s);
        }
    }

    /// The double-DQN loss on `batch`.
    pub fn loss(&self, batch: &[&Sample]) -> Tensor {
        self.loss_with(batch, None)
    }

    /// The double-DQN loss on `batch`, with the forecasts in inputs and states replaced by
    /// `forecast` when given (joint encoder–decoder training).
    pub fn loss_with(&self, batch: &[&Sample], forecast: Option<&ForecastOverride>) -> Tensor {
        let d = self.nets.config.agent_input_dim();
        let (inputs, mask) = pad(&batch.iter().map(|s| &s.inputs).collect::<Vec<_>>(), d);
        let state = stack(&batch.iter().map(|s| &s.state).collect::<Vec<_>>());
        let (inputs, state) = match forecast {
            Some(f) => self.with_forecast(&inputs, &state, &f.now),
            None => (inputs, state),
        };
        let n = inputs.size()[1] as usize;
        let actions: Vec<i64> = batch
            .iter()
            .flat_map(|s| (0..n).map(|i| s.actions.get(i).copied().unwrap_or(0)))
            .collect();
        let actions = Tensor::from_slice(&actions).reshape([batch.len() as i64, n as i64, 1]);
        let chosen = self
            .nets
            .q_values(&inputs)
            .gather(2, &actions, false)
            .squeeze_dim(2);
        let q_tot = self.nets.mix(&chosen, &inputs, &state, &mask);
        q_tot.huber_loss(&self.td_target(batch, forecast), Reduction::Mean, 1.0)
    }

    /// r + γ^m Q_tot⁻(s', a*) per sample, a* the online network's best allowed actions.
    fn td_target(&self, batch: &[&Sample], forecast: Option<&ForecastOverride>) -> Tensor {
        let d = self.nets.config.agent_input_dim();
        tch::no_grad(|| {
            let (next, next_mask) =
                pad(&batch.iter().map(|s| &s.next_inputs).collect::<Vec<_>>(), d);
            let next_state = stack(&batch.iter().map(|s| &s.next_state).collect::<Vec<_>>());
            let (next, next_state) = match forecast {
                Some(f) => self.with_forecast(&next, &next_state, &f.next),
                None => (next, next_state),
            };
            // Double DQN: the online network picks (among the regions the policy could have
            // chosen), the target network evaluates.
            let valid = allowed_mask(batch, next.size()[1], self.nets.config.regions);
            let best =
                crate::nets::mask_invalid(&self.nets.q_values(&next), &valid).argmax(2, true);
            let value = self
                .target
                .q_values(&next)
                .gather(2, &best, false)
                .squeeze_dim(2);
            let has_agents = next_mask
                .sum_dim_intlist(1, false, Kind::Float)
                .clamp_max(1.0);
            let next_tot = self.target.mix(&value, &next, &next_state, &next_mask) * has_agents;
            let reward =
                Tensor::from_slice(&batch.iter().map(|s| s.reward as f32).collect::<Vec<_>>());
            let discount =
                Tensor::from_slice(&batch.iter().map(|s| s.discount as f32).collect::<Vec<_>>());
            reward + discount * next_tot
        })
    }

    /// Inputs `[batch, agents, o ++ K]` and states `[batch, K ++ o]` with their relative
    /// forecast replaced by `relative` `[batch, K]`.
    fn with_forecast(
        &self,
        inputs: &Tensor,
        state: &Tensor,
        relative: &Tensor,
    ) -> (Tensor, Tensor) {
        let (o, k) = (self.nets.config.observation_dim, self.nets.config.regions);
        let n = inputs.size()[1];
        let inputs = Tensor::cat(
            &[
                inputs.narrow(2, 0, o),
                relative.unsqueeze(1).expand([-1, n, k], false),
            ],
            2,
        );
        let state = Tensor::cat(&[relative.shallow_clone(), state.narrow(1, k, o)], 1);
        (inputs, state)
    }

    /// Indices of a uniformly sampled batch of the replay; None while it is empty.
    pub fn sample_batch(&mut self) -> Option<Vec<usize>> {
        self.replay.sample_indices(self.settings.batch_size)
    }

    pub fn replay_sample(&self, index: usize) -> &Sample {
        self.replay.get(index)
    }

    pub fn zero_grad(&mut self) {
        self.opt.zero_grad();
    }

    /// Clips and applies the gradients already computed, then soft-updates the target.
    pub fn apply_gradients(&mut self) {
        self.opt.clip_grad_norm(self.settings.grad_clip);
        self.opt.step();
        soft_update(&mut self.target_vs, &self.vs, self.settings.tau);
        self.gradient_steps += 1;
    }

    /// One gradient step on a uniformly sampled batch; None while the replay is empty.
    pub fn train_step(&mut self) -> Option<f64> {
        let picks = self.sample_batch()?;
        let batch: Vec<&Sample> = picks.iter().map(|i| self.replay.get(*i)).collect();
        let loss = self.loss(&batch);
        let value = loss.double_value(&[]);
        self.zero_grad();
        loss.backward();
        self.apply_gradients();
        Some(value)
    }
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::samples::test_fixtures::*;

    #[test]
    fn a_forecast_override_replaces_the_logged_one_and_carries_the_gradient() {
        let config = PolicyConfig::new(2, 2, crate::MixerKind::Star);
        let learner = Learner::new(config, LearnerSettings::default()).unwrap();
        let run = [
            transition(1, &["a", "b"], &["c"], -1.0),
            transition(2, &["c"], &[], 2.0),
        ];
        let samples = samples_from_run(&run, one_step_returns(0.9), 2).unwrap();
        let batch: Vec<&Sample> = samples.iter().collect();
        let logged: Vec<f32> = batch.iter().flat_map(|s| s.state[..2].to_vec()).collect();
        let logged = Tensor::from_slice(&logged).reshape([2, 2]);
        let next: Vec<f32> = batch
            .iter()
            .flat_map(|s| s.next_state[..2].to_vec())
            .collect();
        let next = Tensor::from_slice(&next).reshape([2, 2]);
        let same = learner.loss_with(
            &batch,
            Some(&ForecastOverride {
                now: logged.shallow_clone(),
                next: next.shallow_clone(),
            }),
        );
        assert!(
            (same.double_value(&[]) - learner.loss(&batch).double_value(&[])).abs() < 1e-6,
            "the logged forecast is what the override replaces"
        );
        let now = Tensor::from_slice(&[3.0f32, 0.0, 0.0, 3.0])
            .reshape([2, 2])
            .set_requires_grad(true);
        let loss = learner.loss_with(
            &batch,
            Some(&ForecastOverride {
                now: now.shallow_clone(),
                next,
            }),
        );
        loss.backward();
        assert!(
            now.grad().abs().sum(Kind::Float).double_value(&[]) > 0.0,
            "the RL loss reaches the forecast"
        );
    }

    #[test]
    fn the_target_bootstraps_from_the_best_allowed_region_only() {
        let config = PolicyConfig {
            observation_dim: 2,
            regions: 3,
            hidden: 8,
            mixer: crate::nets::MixerKind::Uniform,
            mixer_hidden: 4,
            max_agents: 4,
            region_points: Vec::new(),
        };
        let learner = Learner::new(config, LearnerSettings::default()).unwrap();
        let next_input = vec![0.3f32, -0.7, 0.2, 0.5, 0.1];
        let sample = |allowed: Vec<Vec<u32>>| Sample {
            inputs: vec![next_input.clone()],
            state: vec![0.0; 5],
            actions: vec![0],
            reward: 1.0,
            discount: 0.5,
            next_inputs: vec![next_input.clone()],
            next_state: vec![0.0; 5],
            next_allowed: allowed,
            origin: None,
        };
        let q: Vec<f32> = Vec::try_from(
            learner
                .nets
                .q_values(&Tensor::from_slice(&next_input).reshape([1, 1, 5]))
                .reshape([-1]),
        )
        .unwrap();
        let by = |f: fn(&f32, &f32) -> bool| {
            (0..3u32)
                .reduce(|a, b| {
                    if f(&q[b as usize], &q[a as usize]) {
                        b
                    } else {
                        a
                    }
                })
                .unwrap()
        };
        let (best, worst) = (by(|x, y| x > y), by(|x, y| x < y));
        assert!(q[best as usize] > q[worst as usize], "{q:?}");
        let target = |allowed| {
            learner
                .td_target(&[&sample(allowed)], None)
                .double_value(&[0])
        };
        let unmasked = target(vec![]);
        assert_eq!(target(vec![vec![best, worst]]), unmasked);
        assert!(
            target(vec![vec![worst]]) < unmasked,
            "masking the best region lowers the target"
        );
        let ids_out_of_range = target(vec![vec![7]]);
        assert_eq!(
            ids_out_of_range, unmasked,
            "a mask naming no region of the policy is ignored"
        );
    }

    #[test]
    fn epsilon_decays_linearly_then_stays() {
        let s = LearnerSettings {
            epsilon_start: 1.0,
            epsilon_end: 0.1,
            epsilon_decay_episodes: 10,
            ..LearnerSettings::default()
        };
        assert_eq!(s.epsilon(0), 1.0);
        assert!((s.epsilon(5) - 0.55).abs() < 1e-12);
        assert!((s.epsilon(10) - 0.1).abs() < 1e-12 && (s.epsilon(50) - 0.1).abs() < 1e-12);
    }

    #[test]
    fn replay_is_bounded_and_keeps_the_newest() {
        let config = PolicyConfig::new(2, 2, crate::MixerKind::Star);
        let mut learner = Learner::new(
            config,
            LearnerSettings {
                replay_capacity: 3,
                ..LearnerSettings::default()
            },
        )
        .unwrap();
        let sample = |r: f64| Sample {
            inputs: vec![vec![0.0; 4]],
            state: vec![0.0; 4],
            actions: vec![0],
            reward: r,
            discount: 0.0,
            next_inputs: vec![],
            next_state: vec![0.0; 4],
            next_allowed: vec![],
            origin: None,
        };
        learner.push((0..5).map(|i| sample(f64::from(i))));
        assert_eq!(learner.replay_len(), 3);
        assert_eq!(
            learner
                .replay
                .samples
                .iter()
                .map(|s| s.reward)
                .collect::<Vec<_>>(),
            [2.0, 3.0, 4.0]
        );
        assert!(learner.train_step().unwrap().is_finite());
    }
}
