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
use crate::nets::{PolicyConfig, PolicyNets};
use rand::{Rng as _, SeedableRng as _};
use star_domain as d;
use star_features::agent_input::{agent_input, global_state, relative_forecast};
use std::collections::VecDeque;
use tch::nn::{self, OptimizerConfig as _};
use tch::{Device, Kind, Reduction, Tensor};

/// One decision step: the agents that acted, what they chose, the discounted reward until
/// the next decision step and that step's agents (none and `discount` 0 at the end).
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    pub inputs: Vec<Vec<f32>>,
    pub state: Vec<f32>,
    pub actions: Vec<i64>,
    pub reward: f64,
    pub discount: f64,
    pub next_inputs: Vec<Vec<f32>>,
    pub next_state: Vec<f32>,
    /// The regions each next agent could be sent to (its allowed region ids, in the order of
    /// `next_inputs`); empty: every region.
    pub next_allowed: Vec<Vec<u32>>,
    /// Where its states were logged, for a trainer that recomputes ĥ_t with the encoder.
    pub origin: Option<SampleOrigin>,
}

/// The logged steps behind a sample's two states: the state's forecast was made from the
/// region volumes up to `volumes_step`, the next state's up to `next_volumes_step` (None when
/// the sample ends the run).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SampleOrigin {
    pub run: d::RunId,
    pub volumes_step: u64,
    pub next_volumes_step: Option<u64>,
}

/// Forecasts that replace the logged ĥ of a batch: relative forecasts `[batch, K]` for the
/// states (with gradients, so the RL loss reaches the encoder) and for the next states.
#[derive(Debug)]
pub struct ForecastOverride {
    pub now: Tensor,
    pub next: Tensor,
}

/// Agent inputs and global state of a logged state.
pub fn encode_state(state: &d::GlobalState, observation_dim: usize) -> (Vec<Vec<f32>>, Vec<f32>) {
    let forecast = relative_forecast(&state.forecast);
    let inputs = state
        .observations
        .iter()
        .map(|o| agent_input(&o.features, &forecast))
        .collect();
    let observations: Vec<&[f32]> = state
        .observations
        .iter()
        .map(|o| o.features.as_slice())
        .collect();
    (
        inputs,
        global_state(&forecast, &observations, observation_dim),
    )
}

/// The samples of one run's transitions (any order; they are sorted by step). Transitions
/// whose observations do not have `observation_dim` features, or whose actions name a vehicle
/// the state does not hold, are errors: they come from another configuration.
pub fn samples_from_run(
    transitions: &[d::Transition],
    returns: Returns,
    observation_dim: usize,
) -> Result<Vec<Sample>, String> {
    let sorted = sorted_and_checked(transitions, observation_dim)?;
    let mut samples = Vec::new();
    for (i, t) in sorted.iter().enumerate() {
        if t.actions.is_empty() {
            continue;
        }
        let (all_inputs, state) = encode_state(&t.state, observation_dim);
        let mut inputs = Vec::with_capacity(t.actions.len());
        let mut actions = Vec::with_capacity(t.actions.len());
        for a in &t.actions {
            let at = observation_of(t, a)?;
            inputs.push(all_inputs[at].clone());
            actions.push(i64::from(a.region));
        }
        let (reward, discount, next) = returns.sum(
            &sorted[i..],
            |later| later.reward.total,
            |later| (!later.next_state.observations.is_empty()).then_some(()),
        );
        let next = next.map(|(later, ())| later);
        let (next_inputs, next_state, next_allowed) = match next {
            Some(later) => {
                let (inputs, state) = encode_state(&later.next_state, observation_dim);
                (inputs, state, later.next_state.allowed_regions.clone())
            }
            None => (Vec::new(), state.clone(), Vec::new()),
        };
        let origin = origin_of(t, next);
        samples.push(Sample {
            inputs,
            state,
            actions,
            reward,
            discount,
            next_inputs,
            next_state,
            next_allowed,
            origin,
        });
    }
    Ok(samples)
}

/// How a sample's return is summed: discount γ per 90 s step, over `n_step` decision steps,
/// each step's reward times `scale` (so Q-values stay near unit size whatever the reward's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Returns {
    pub gamma: f64,
    pub n_step: usize,
    pub scale: f64,
}

impl Returns {
    /// The discounted reward over `later` (from the sample's own step on) up to the
    /// `n_step`-th step where `decides` finds the next decision, the discount γ^m of the m
    /// steps summed, and that step with what `decides` found. A run that ends first
    /// bootstraps from the last decision it has; with none, the return runs to the end and
    /// the discount is 0.
    fn sum<'t, F>(
        &self,
        later: &[&'t d::Transition],
        reward_of: impl Fn(&d::Transition) -> f64,
        decides: impl Fn(&d::Transition) -> Option<F>,
    ) -> (f64, f64, Option<(&'t d::Transition, F)>) {
        let (mut reward, mut factor) = (0.0, 1.0);
        let mut last = None;
        let mut decisions = 0;
        for t in later {
            reward += factor * self.scale * reward_of(t);
            factor *= self.gamma;
            if let Some(found) = decides(t) {
                decisions += 1;
                last = Some((reward, factor, (*t, found)));
                if decisions >= self.n_step.max(1) {
                    break;
                }
            }
        }
        match last {
            Some((reward, factor, next)) => (reward, factor, Some(next)),
            None => (reward, 0.0, None),
        }
    }
}

/// DeepPool's samples: one per acting vehicle, from its decision to its own next decision
/// (the steps in between, when it serves or drives, summed with discount), rewarded with its
/// own reward r_v (`Transition::vehicle_rewards`) instead of the team's. A vehicle that never
/// decides again ends the sample at the end of the run. Runs logged without per-vehicle
/// rewards are refused.
pub fn independent_samples_from_run(
    transitions: &[d::Transition],
    returns: Returns,
    observation_dim: usize,
) -> Result<Vec<Sample>, String> {
    let sorted = sorted_and_checked(transitions, observation_dim)?;
    if sorted.iter().any(|t| !t.actions.is_empty())
        && sorted.iter().all(|t| t.vehicle_rewards.is_empty())
    {
        let run = &sorted[0].run;
        return Err(format!(
            "run {run} has no per-vehicle rewards (logged before they were recorded); independent learners need them"
        ));
    }
    let own_reward = |t: &d::Transition, v: &d::VehicleId| {
        t.vehicle_rewards
            .iter()
            .find(|r| &r.vehicle == v)
            .map_or(0.0, |r| r.total)
    };
    let mut samples = Vec::new();
    for (i, t) in sorted.iter().enumerate() {
        let (all_inputs, state) = encode_state(&t.state, observation_dim);
        for a in &t.actions {
            let at = observation_of(t, a)?;
            let (reward, discount, next) = returns.sum(
                &sorted[i..],
                |later| own_reward(later, &a.vehicle),
                |later| {
                    later
                        .next_state
                        .observations
                        .iter()
                        .position(|o| o.vehicle == a.vehicle)
                },
            );
            let (next_inputs, next_state, next_allowed) = match next {
                Some((later, o)) => {
                    let (mut inputs, state) = encode_state(&later.next_state, observation_dim);
                    let allowed = later.next_state.allowed_regions.get(o).cloned();
                    (
                        vec![inputs.swap_remove(o)],
                        state,
                        allowed.into_iter().collect(),
                    )
                }
                None => (Vec::new(), state.clone(), Vec::new()),
            };
            samples.push(Sample {
                inputs: vec![all_inputs[at].clone()],
                state: state.clone(),
                actions: vec![i64::from(a.region)],
                reward,
                discount,
                next_inputs,
                next_state,
                next_allowed,
                origin: origin_of(t, next.map(|(later, _)| later)),
            });
        }
    }
    Ok(samples)
}

/// Where the acting vehicle's observation is in the transition's state.
fn observation_of(t: &d::Transition, a: &d::AgentAction) -> Result<usize, String> {
    t.state
        .observations
        .iter()
        .position(|o| o.vehicle == a.vehicle)
        .ok_or_else(|| {
            format!(
                "run {} step {}: action for {} without its observation",
                t.run, t.step, a.vehicle
            )
        })
}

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

/// The transitions in step order, if every observation has `observation_dim` features.
fn sorted_and_checked(
    transitions: &[d::Transition],
    observation_dim: usize,
) -> Result<Vec<&d::Transition>, String> {
    let mut sorted: Vec<&d::Transition> = transitions.iter().collect();
    sorted.sort_by_key(|t| t.step);
    for t in &sorted {
        for o in t
            .state
            .observations
            .iter()
            .chain(&t.next_state.observations)
        {
            if o.features.len() != observation_dim {
                return Err(format!(
                    "run {} step {}: observation of {} has {} features, the policy {observation_dim}",
                    t.run,
                    t.step,
                    o.vehicle,
                    o.features.len()
                ));
            }
        }
    }
    Ok(sorted)
}

/// A transition logged at step t holds s_{t−1} (made from the volumes up to t − 1) and s_t.
fn origin_of(t: &d::Transition, next: Option<&d::Transition>) -> Option<SampleOrigin> {
    Some(SampleOrigin {
        run: t.run.clone(),
        volumes_step: t.step.checked_sub(1)?,
        next_volumes_step: next.map(|later| later.step),
    })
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
    pub fn new(config: PolicyConfig, settings: LearnerSettings) -> Result<Self, String> {
        tch::manual_seed(settings.seed as i64);
        let vs = nn::VarStore::new(Device::Cpu);
        let nets = PolicyNets::new(&vs.root(), config.clone())?;
        let mut target_vs = nn::VarStore::new(Device::Cpu);
        let target = PolicyNets::new(&target_vs.root(), config)?;
        target_vs.copy(&vs).map_err(|e| e.to_string())?;
        let opt = nn::Adam::default()
            .build(&vs, settings.learning_rate)
            .map_err(|e| e.to_string())?;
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
    pub fn load_weights(&mut self, vs: &nn::VarStore) -> Result<(), String> {
        self.vs.copy(vs).map_err(|e| e.to_string())?;
        self.target_vs.copy(vs).map_err(|e| e.to_string())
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
) -> Result<(Vec<i64>, Vec<f32>), String> {
    let q = agent.forward(inputs, agents)?;
    let k = agent.output_dim();
    if let Some(allowed) = allowed
        && allowed.len() != agents * k
    {
        return Err(format!(
            "allowed regions: {} values for {agents} agents × {k} regions",
            allowed.len()
        ));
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

    fn one_step_returns(gamma: f64) -> Returns {
        Returns {
            gamma,
            n_step: 1,
            scale: 1.0,
        }
    }

    fn obs(vehicle: &str, f: f32) -> d::Observation {
        d::Observation {
            vehicle: d::VehicleId(vehicle.into()),
            features: vec![f, 0.0],
        }
    }

    fn transition(step: u64, acting: &[&str], next: &[&str], reward: f64) -> d::Transition {
        let state = |vs: &[&str]| d::GlobalState {
            forecast: vec![1.0, 2.0],
            observations: vs.iter().map(|v| obs(v, 0.5)).collect(),
            fleet_per_km: Vec::new(),
            allowed_regions: Vec::new(),
        };
        d::Transition {
            run: d::RunId("r".into()),
            step,
            state: state(acting),
            actions: acting
                .iter()
                .map(|v| d::AgentAction {
                    vehicle: d::VehicleId((*v).into()),
                    region: 1,
                })
                .collect(),
            reward: d::Reward {
                total: reward,
                idle: reward,
                service_rate: 0.0,
            },
            vehicle_rewards: Vec::new(),
            next_state: state(next),
        }
    }

    #[test]
    fn samples_span_from_one_decision_step_to_the_next() {
        // Step 1: a and b act; steps 2-3 have no agents; step 4: c; then the run ends.
        let run = [
            transition(3, &[], &["c"], -3.0),
            transition(1, &["a", "b"], &[], -1.0),
            transition(2, &[], &[], -2.0),
            transition(4, &["c"], &[], -4.0),
        ];
        let samples = samples_from_run(&run, one_step_returns(0.5), 2).unwrap();
        assert_eq!(samples.len(), 2);
        let first = &samples[0];
        assert_eq!(
            (first.inputs.len(), first.actions.as_slice()),
            (2, &[1i64, 1][..])
        );
        assert_eq!(first.reward, -1.0 - 0.5 * 2.0 - 0.25 * 3.0);
        assert_eq!(first.discount, 0.125, "bootstraps three steps later");
        assert_eq!(first.next_inputs.len(), 1);
        assert_eq!(first.inputs[0].len(), 4, "o_v ++ relative forecast");
        let origin = first.origin.as_ref().unwrap();
        assert_eq!(
            (origin.volumes_step, origin.next_volumes_step),
            (0, Some(3)),
            "s_0 from volumes up to step 0, bootstrap from step 3's"
        );
        let last = &samples[1];
        assert_eq!(
            (last.reward, last.discount, last.next_inputs.len()),
            (-4.0, 0.0, 0),
            "the end of the run is terminal"
        );
        assert_eq!(last.origin.as_ref().unwrap().next_volumes_step, None);

        let mut bad = transition(1, &["a"], &[], 0.0);
        bad.state.observations[0].features.push(1.0);
        assert!(
            samples_from_run(&[bad], one_step_returns(0.5), 2)
                .unwrap_err()
                .contains("3 features")
        );
        let mut orphan = transition(1, &["a"], &[], 0.0);
        orphan.actions[0].vehicle = d::VehicleId("zz".into());
        assert!(
            samples_from_run(&[orphan], one_step_returns(0.5), 2)
                .unwrap_err()
                .contains("zz")
        );
    }

    #[test]
    fn independent_samples_follow_each_vehicle_to_its_own_next_decision() {
        let own = |v: &str, total: f64| d::VehicleReward {
            vehicle: d::VehicleId(v.into()),
            total,
            idle: 0.0,
            pickups: 0,
        };
        // Step 1: a and b act; step 2: only b acts again; then a acts at step 3.
        let mut run = [
            transition(1, &["a", "b"], &["b"], -1.0),
            transition(2, &["b"], &["a"], -2.0),
            transition(3, &["a"], &[], -3.0),
        ];
        run[0].vehicle_rewards = vec![own("a", 1.0), own("b", 2.0)];
        run[1].vehicle_rewards = vec![own("a", 4.0)];
        run[2].vehicle_rewards = vec![own("a", 8.0), own("b", 16.0)];
        let samples = independent_samples_from_run(&run, one_step_returns(0.5), 2).unwrap();
        assert_eq!(samples.len(), 4, "one per acting vehicle and step");
        let (a1, b1) = (&samples[0], &samples[1]);
        assert_eq!((a1.inputs.len(), a1.next_inputs.len()), (1, 1));
        assert_eq!(
            (a1.reward, a1.discount),
            (1.0 + 0.5 * 4.0, 0.25),
            "a's own rewards until it decides again at step 3"
        );
        assert_eq!(
            (b1.reward, b1.discount),
            (2.0, 0.5),
            "b decides again at once; never the team's -1"
        );
        let (b2, a3) = (&samples[2], &samples[3]);
        assert_eq!(
            (b2.reward, b2.discount, b2.next_inputs.len()),
            (0.0 + 0.5 * 16.0, 0.0, 0),
            "b never decides again: terminal"
        );
        assert_eq!((a3.reward, a3.discount), (8.0, 0.0));

        let old: Vec<d::Transition> = run
            .iter()
            .cloned()
            .map(|t| d::Transition {
                vehicle_rewards: vec![],
                ..t
            })
            .collect();
        assert!(
            independent_samples_from_run(&old, one_step_returns(0.5), 2)
                .unwrap_err()
                .contains("no per-vehicle rewards")
        );
    }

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
    fn n_step_samples_run_to_the_nth_decision_step_or_the_last_one_the_run_has() {
        // Decisions at steps 1, 2 and 4; step 3 has none.
        let run = vec![
            transition(1, &["a"], &["b"], 1.0),
            transition(2, &["b"], &[], 2.0),
            transition(3, &[], &["c"], 4.0),
            transition(4, &["c"], &[], 8.0),
        ];
        let returns = Returns {
            gamma: 0.5,
            n_step: 2,
            scale: 1.0,
        };
        let samples = samples_from_run(&run, returns, 2).unwrap();
        assert_eq!(samples.len(), 3);
        // Step 1 runs past step 2's decision (b) to step 3's (c): 1 + 0.5·2 + 0.25·4.
        assert_eq!(samples[0].reward, 3.0);
        assert_eq!(samples[0].discount, 0.125);
        // Step 2 finds one decision (c) before the run ends: it bootstraps from it.
        assert_eq!((samples[1].reward, samples[1].discount), (4.0, 0.25));
        assert_eq!(samples[1].next_inputs.len(), 1);
        // Step 4 has no later decision: the return runs to the end, no bootstrap.
        assert_eq!((samples[2].reward, samples[2].discount), (8.0, 0.0));
        // One step is the semi-Markov sample of before.
        assert_eq!(
            samples_from_run(&run, one_step_returns(0.5), 2).unwrap()[0].reward,
            1.0
        );
        // A reward scale scales the return, not the discount.
        let scaled = Returns {
            scale: 0.1,
            ..returns
        };
        let first = &samples_from_run(&run, scaled, 2).unwrap()[0];
        assert!((first.reward - 0.3).abs() < 1e-12 && first.discount == 0.125);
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
        .unwrap_err();
        assert!(err.contains("7 values for 40 agents × 5 regions"), "{err}");
    }
}
