//! The TD3 ablation of the decoder (Fujimoto et al. 2018): each vehicle's deterministic actor
//! π(o_v ++ ĥ_t) picks a target point in the network's normalised frame ([0, 1]², the frame of
//! o_v's coordinates), which is mapped to the region whose centroid is nearest. Twin critics
//! Q_i(o_v ++ ĥ_t, point) are trained on the team reward with the agents' values averaged
//! (no mixer, like the `dqn` ablation), from the minimum of the two target critics at the
//! target actor's smoothed action; the actor follows Q_1 every `policy_delay` critic steps.
//!
//! The critics see the centroid of the region a vehicle was sent to, not the raw point: the
//! environment only ever sees the region, and logged transitions record only that.
//! Actor and critics live in two var stores with their own optimisers; a checkpoint holds the
//! actor in `NAME.safetensors` (all that serving needs) and the critics in
//! `NAME.critic.safetensors` (for resuming training).
use crate::error::NetError;
use crate::learner::{LearnerSettings, Replay, Sample, pad, soft_update};
use crate::nets::{Mlp, PolicyConfig};
use tch::nn::{self, OptimizerConfig as _};
use tch::{Device, Kind, Reduction, Tensor};

/// Target policy smoothing: N(0, σ) clipped to ±c, in units of the frame (TD3's 0.2 / 0.5 on
/// [−1, 1], halved for [0, 1]).
const TARGET_NOISE: f64 = 0.1;
const TARGET_NOISE_CLIP: f64 = 0.25;
/// Exploration noise on the actor's point while ε > 0.
pub const EXPLORATION_NOISE: f64 = 0.1;
/// Critic steps per actor (and target) update.
const POLICY_DELAY: u64 = 2;

/// The actor alone: what serving runs.
#[derive(Debug)]
pub struct Td3Actor {
    pub config: PolicyConfig,
    actor: Mlp,
}

impl Td3Actor {
    pub fn new(p: &nn::Path<'_>, config: PolicyConfig) -> Result<Self, NetError> {
        config.validate()?;
        if config.region_points.len() != config.regions as usize {
            return Err(NetError::Td3Centroids {
                centroids: config.region_points.len(),
                regions: config.regions,
            });
        }
        let h = config.hidden;
        let actor = Mlp::new(p / "actor", &[config.agent_input_dim(), h, h, 2]);
        Ok(Self { config, actor })
    }

    /// `[…, D]` → points `[…, 2]` in [0, 1]².
    pub fn points(&self, inputs: &Tensor) -> Tensor {
        self.actor.forward(inputs).sigmoid()
    }

    /// The region nearest to each point `[n, 2]` → `[n]`.
    pub fn nearest_regions(&self, points: &Tensor) -> Vec<i64> {
        let centroids = self.centroids();
        let distances = (points.unsqueeze(1) - centroids.unsqueeze(0))
            .square()
            .sum_dim_intlist(2, false, Kind::Float);
        Vec::try_from(distances.argmin(1, false)).unwrap_or_default()
    }

    /// The region centroids `[K, 2]`.
    pub fn centroids(&self) -> Tensor {
        let flat: Vec<f32> = self
            .config
            .region_points
            .iter()
            .flatten()
            .copied()
            .collect();
        Tensor::from_slice(&flat).reshape([self.config.regions, 2])
    }

    /// Regions for one decision step, `inputs` `[agents, D]`: the actor's points, with
    /// probability ε per agent a uniformly random region and otherwise, while ε > 0, the
    /// point moved by N(0, EXPLORATION_NOISE). Returns the regions and the points.
    pub fn act(
        &self,
        inputs: &Tensor,
        epsilon: f64,
        rng: &mut impl rand::Rng,
    ) -> (Vec<i64>, Tensor) {
        let points = tch::no_grad(|| self.points(inputs));
        let executed = if epsilon > 0.0 {
            let noise: Vec<f32> = (0..points.numel())
                .map(|_| (gaussian(rng) * EXPLORATION_NOISE) as f32)
                .collect();
            (&points + Tensor::from_slice(&noise).reshape(points.size())).clamp(0.0, 1.0)
        } else {
            points.shallow_clone()
        };
        let mut regions = self.nearest_regions(&executed);
        for r in &mut regions {
            if epsilon > 0.0 && rng.random_bool(epsilon.clamp(0.0, 1.0)) {
                *r = rng.random_range(0..self.config.regions);
            }
        }
        (regions, points)
    }
}

/// A standard normal draw (Box–Muller; rand's distributions crate is not a dependency).
fn gaussian(rng: &mut impl rand::Rng) -> f64 {
    let (u, v): (f64, f64) = (rng.random_range(f64::EPSILON..1.0), rng.random());
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

#[derive(Debug)]
struct Critics {
    q1: Mlp,
    q2: Mlp,
}

impl Critics {
    fn new(p: &nn::Path<'_>, config: &PolicyConfig) -> Self {
        let (d, h) = (config.agent_input_dim() + 2, config.hidden);
        Self {
            q1: Mlp::new(p / "critic1", &[d, h, h, 1]),
            q2: Mlp::new(p / "critic2", &[d, h, h, 1]),
        }
    }

    /// Both critics at `[batch, agents, D]` inputs and `[batch, agents, 2]` points → `[batch, agents]` each.
    fn values(&self, inputs: &Tensor, points: &Tensor) -> (Tensor, Tensor) {
        let x = Tensor::cat(&[inputs.shallow_clone(), points.shallow_clone()], 2);
        (
            self.q1.forward(&x).squeeze_dim(2),
            self.q2.forward(&x).squeeze_dim(2),
        )
    }
}

/// Mean over the agents present, `[batch, agents]` → `[batch]` (0 without agents).
fn agent_mean(values: &Tensor, mask: &Tensor) -> Tensor {
    (values * mask).sum_dim_intlist(1, false, Kind::Float)
        / mask.sum_dim_intlist(1, false, Kind::Float).clamp_min(1.0)
}

/// The TD3 learner: actor, twin critics, their targets, two optimisers and the replay.
#[derive(Debug)]
pub struct Td3Learner {
    pub actor_vs: nn::VarStore,
    pub actor: Td3Actor,
    pub critic_vs: nn::VarStore,
    critics: Critics,
    target_actor_vs: nn::VarStore,
    target_actor: Td3Actor,
    target_critic_vs: nn::VarStore,
    target_critics: Critics,
    actor_opt: nn::Optimizer,
    critic_opt: nn::Optimizer,
    replay: Replay,
    pub settings: LearnerSettings,
    pub gradient_steps: u64,
}

impl Td3Learner {
    pub fn new(config: PolicyConfig, settings: LearnerSettings) -> Result<Self, NetError> {
        tch::manual_seed(settings.seed as i64);
        let actor_vs = nn::VarStore::new(Device::Cpu);
        let actor = Td3Actor::new(&actor_vs.root(), config.clone())?;
        let critic_vs = nn::VarStore::new(Device::Cpu);
        let critics = Critics::new(&critic_vs.root(), &config);
        let mut target_actor_vs = nn::VarStore::new(Device::Cpu);
        let target_actor = Td3Actor::new(&target_actor_vs.root(), config.clone())?;
        let mut target_critic_vs = nn::VarStore::new(Device::Cpu);
        let target_critics = Critics::new(&target_critic_vs.root(), &config);
        target_actor_vs.copy(&actor_vs)?;
        target_critic_vs.copy(&critic_vs)?;
        let actor_opt = nn::Adam::default().build(&actor_vs, settings.learning_rate)?;
        let critic_opt = nn::Adam::default().build(&critic_vs, settings.learning_rate)?;
        Ok(Self {
            actor_vs,
            actor,
            critic_vs,
            critics,
            target_actor_vs,
            target_actor,
            target_critic_vs,
            target_critics,
            actor_opt,
            critic_opt,
            replay: Replay::new(settings.replay_capacity, settings.seed),
            settings,
            gradient_steps: 0,
        })
    }

    /// Continues from a checkpoint's actor and critics (the targets start equal to them).
    pub fn load_weights(
        &mut self,
        actor: &nn::VarStore,
        critics: &nn::VarStore,
    ) -> Result<(), NetError> {
        self.actor_vs.copy(actor)?;
        self.critic_vs.copy(critics)?;
        self.target_actor_vs.copy(actor)?;
        Ok(self.target_critic_vs.copy(critics)?)
    }

    /// A var store shaped like the critics (to load a checkpoint's critic file into).
    pub fn critic_store(config: &PolicyConfig) -> nn::VarStore {
        let vs = nn::VarStore::new(Device::Cpu);
        let _ = Critics::new(&vs.root(), config);
        vs
    }

    pub fn push(&mut self, samples: impl IntoIterator<Item = Sample>) {
        for s in samples {
            self.replay.push(s);
        }
    }

    /// The executed actions' centroids `[batch, agents, 2]`.
    fn action_points(&self, batch: &[&Sample], agents: usize) -> Tensor {
        let points = &self.actor.config.region_points;
        let flat: Vec<f32> = batch
            .iter()
            .flat_map(|s| {
                (0..agents)
                    .flat_map(|i| s.actions.get(i).map_or([0.0, 0.0], |a| points[*a as usize]))
            })
            .collect();
        Tensor::from_slice(&flat).reshape([batch.len() as i64, agents as i64, 2])
    }

    /// The critics' loss on `batch` (sum of both critics' Huber losses).
    fn critic_loss(&self, batch: &[&Sample]) -> Tensor {
        let d = self.actor.config.agent_input_dim();
        let (inputs, mask) = pad(&batch.iter().map(|s| &s.inputs).collect::<Vec<_>>(), d);
        let points = self.action_points(batch, inputs.size()[1] as usize);
        let (q1, q2) = self.critics.values(&inputs, &points);
        let target = tch::no_grad(|| {
            let (next, next_mask) =
                pad(&batch.iter().map(|s| &s.next_inputs).collect::<Vec<_>>(), d);
            let noise = (Tensor::randn(
                next.size()[..2]
                    .iter()
                    .copied()
                    .chain([2])
                    .collect::<Vec<_>>(),
                (Kind::Float, Device::Cpu),
            ) * TARGET_NOISE)
                .clamp(-TARGET_NOISE_CLIP, TARGET_NOISE_CLIP);
            let next_points = (self.target_actor.points(&next) + noise).clamp(0.0, 1.0);
            let (t1, t2) = self.target_critics.values(&next, &next_points);
            let next_value = agent_mean(&t1.minimum(&t2), &next_mask);
            let reward =
                Tensor::from_slice(&batch.iter().map(|s| s.reward as f32).collect::<Vec<_>>());
            let discount =
                Tensor::from_slice(&batch.iter().map(|s| s.discount as f32).collect::<Vec<_>>());
            reward + discount * next_value
        });
        agent_mean(&q1, &mask).huber_loss(&target, Reduction::Mean, 1.0)
            + agent_mean(&q2, &mask).huber_loss(&target, Reduction::Mean, 1.0)
    }

    /// −Q_1 at the actor's points, averaged over the agents present.
    fn actor_loss(&self, batch: &[&Sample]) -> Tensor {
        let (inputs, mask) = pad(
            &batch.iter().map(|s| &s.inputs).collect::<Vec<_>>(),
            self.actor.config.agent_input_dim(),
        );
        let (q1, _) = self.critics.values(&inputs, &self.actor.points(&inputs));
        -agent_mean(&q1, &mask).mean(Kind::Float)
    }

    /// One critic step on a uniformly sampled batch (and, every `POLICY_DELAY` steps, one
    /// actor step and the soft target updates); returns the critic loss, None while the
    /// replay is empty.
    pub fn train_step(&mut self) -> Option<f64> {
        let picks = self.replay.sample_indices(self.settings.batch_size)?;
        let batch: Vec<&Sample> = picks.iter().map(|i| self.replay.get(*i)).collect();
        let loss = self.critic_loss(&batch);
        let value = loss.double_value(&[]);
        self.critic_opt.zero_grad();
        loss.backward();
        self.critic_opt.clip_grad_norm(self.settings.grad_clip);
        self.critic_opt.step();
        self.gradient_steps += 1;
        if self.gradient_steps.is_multiple_of(POLICY_DELAY) {
            let loss = self.actor_loss(&batch);
            self.actor_opt.zero_grad();
            loss.backward();
            self.actor_opt.clip_grad_norm(self.settings.grad_clip);
            self.actor_opt.step();
            let tau = self.settings.tau;
            soft_update(&mut self.target_actor_vs, &self.actor_vs, tau);
            soft_update(&mut self.target_critic_vs, &self.critic_vs, tau);
        }
        Some(value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng as _;

    fn config() -> PolicyConfig {
        PolicyConfig {
            region_points: vec![[0.1, 0.1], [0.9, 0.1], [0.5, 0.9]],
            ..PolicyConfig::new(2, 3, crate::MixerKind::Uniform)
        }
    }

    #[test]
    fn points_are_in_the_frame_and_map_to_the_nearest_centroid() {
        let vs = nn::VarStore::new(Device::Cpu);
        let actor = Td3Actor::new(&vs.root(), config()).unwrap();
        let points = actor.points(&(Tensor::randn([7, 5], (Kind::Float, Device::Cpu)) * 10.0));
        assert!(points.min().double_value(&[]) >= 0.0 && points.max().double_value(&[]) <= 1.0);
        let probe =
            Tensor::from_slice(&[0.0f32, 0.0, 1.0, 0.0, 0.45, 0.8, 0.55, 0.6]).reshape([4, 2]);
        assert_eq!(actor.nearest_regions(&probe), [0, 1, 2, 2]);
        let bad = PolicyConfig {
            region_points: vec![[0.0, 0.0]],
            ..config()
        };
        assert!(
            Td3Actor::new(&vs.root(), bad)
                .unwrap_err()
                .to_string()
                .contains("one centroid per region")
        );
    }

    #[test]
    fn exploration_stays_valid_and_greedy_is_deterministic() {
        let vs = nn::VarStore::new(Device::Cpu);
        let actor = Td3Actor::new(&vs.root(), config()).unwrap();
        let inputs = Tensor::randn([50, 5], (Kind::Float, Device::Cpu));
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let (explored, _) = actor.act(&inputs, 1.0, &mut rng);
        assert!(explored.iter().all(|r| (0..3).contains(r)));
        assert!(
            explored
                .iter()
                .collect::<std::collections::HashSet<_>>()
                .len()
                > 1,
            "ε = 1 explores"
        );
        let (a, _) = actor.act(&inputs, 0.0, &mut rng);
        let (b, _) = actor.act(&inputs, 0.0, &mut rng);
        assert_eq!(a, b);
    }
}
