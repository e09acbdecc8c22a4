//! Learned policies (feature `torch`): STAR, its ablations and DeepPool, served under the
//! checkpoint's kind (`star`, `qmix`, `dqn`, `td3`, `deeppool`). Each vehicle decides alone
//! with the shared agent network — decentralised execution — from o_v and the forecast ĥ_t
//! (argmax of its Q-values; TD3: the region nearest to its actor's point); the mixer is only
//! asked for the attention weights α_v when the caller wants an explanation.
use rand::SeedableRng as _;
use star_features::agent_input::{agent_input, global_state, relative_forecast};
use star_features::observation::observation_dim;
use star_marl::nets::PlainMlp;
use star_marl::{AgentNets, PolicyCheckpoint, ServesOn, learner::act_plain};
use star_roadnet::{Regions, RoadNetwork};
use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex, RwLock};
use tch::Tensor;

/// Why a loaded model could not decide.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DecideError {
    /// The checkpoint's networks are not the kind its decision needs.
    #[error("{model}: {what}")]
    Nets { model: String, what: &'static str },
    /// The network chose an action that is no region index.
    #[error("the network chose action {0}, not a region")]
    Action(i64),
    /// The forward pass failed.
    #[error("inference failed: {0}")]
    Inference(String),
}

thread_local! {
    static ONE_THREAD: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// libtorch's intra-op thread count is per calling thread (OpenMP); a request runs on
/// whichever async worker took it, and for a forward pass this small, fanning out to a
/// thread pool costs more than it saves (the Rebalance bench: p50 0.83 → 0.51 ms), so each worker
/// runs its passes on itself.
fn one_torch_thread() {
    ONE_THREAD.with(|set| {
        if !set.get() {
            tch::set_num_threads(1);
            set.set(true);
        }
    });
}

/// The network and regions a service on `net` with `regions` serves: what a checkpoint
/// trained there records, and what a service checks a checkpoint against.
pub fn serves_on(net: &RoadNetwork, regions: &Regions) -> ServesOn {
    ServesOn {
        network: net.fingerprint(),
        region_centroids: regions
            .iter()
            .map(|r| {
                let c = regions.centroid(r);
                [c.x, c.y]
            })
            .collect(),
    }
}

/// What one learned decision step returns.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnedDecision {
    pub actions: Vec<u32>,
    pub q_values: Vec<Vec<f32>>,
    pub attention: Option<Vec<f32>>,
    pub version: String,
}

struct Loaded {
    // tch tensors are not Sync: the networks are used under a lock, only for what the plain
    // weights do not serve (TD3's actor, the attention weights of an explanation).
    torch: Mutex<TorchNets>,
    /// The agent Q-network's weights outside libtorch (None for TD3): a decision takes no lock.
    plain_agent: Option<PlainMlp>,
    version: String,
    /// The conditions it was trained in (None: its checkpoint predates recording them).
    envelope: Option<star_domain::TrainingEnvelope>,
}

impl Loaded {
    /// The libtorch networks, locked, on a caller thread set to one torch thread.
    fn torch(&self) -> std::sync::MutexGuard<'_, TorchNets> {
        one_torch_thread();
        self.torch
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

struct TorchNets {
    // Keeps the weights alive: the networks' tensors live in this store.
    _vs: tch::nn::VarStore,
    nets: AgentNets,
}

/// Why a checkpoint cannot be served by this service.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error(transparent)]
    Checkpoint(#[from] star_marl::CheckpointError),
    #[error(
        "checkpoint {version} has K = {regions} and o_v of {observation_dim}; this service has K = {service_regions} and o_v of {service_observation_dim}"
    )]
    Shape {
        version: String,
        regions: i64,
        observation_dim: i64,
        service_regions: usize,
        service_observation_dim: usize,
    },
    #[error("checkpoint {version} ({stem}) cannot be served here: {reason}")]
    ElsewhereMade {
        version: String,
        stem: String,
        reason: String,
    },
    #[error("checkpoint {version}: its agent network's weights: {source}")]
    Weights {
        version: String,
        source: star_marl::NetError,
    },
}

/// The loaded learned policies by name, and the exploration rate (0 when serving; the
/// trainer raises it during training episodes).
pub struct LearnedPolicies {
    regions: usize,
    observation_dim: usize,
    /// This service's network and regions, when it knows them: a checkpoint made for others
    /// is refused.
    serves_on: Option<ServesOn>,
    models: RwLock<HashMap<String, Arc<Loaded>>>,
    epsilon_bits: std::sync::atomic::AtomicU64,
    /// (version, reason) pairs already warned about serving outside the envelope: the log
    /// says it once per model version, the metric counts every call.
    warned_outside: Mutex<std::collections::HashSet<(String, &'static str)>>,
}

impl std::fmt::Debug for LearnedPolicies {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LearnedPolicies")
            .field("names", &self.names())
            .finish_non_exhaustive()
    }
}

impl LearnedPolicies {
    pub fn new(regions: usize, nearest_requests: usize) -> Self {
        Self {
            regions,
            observation_dim: observation_dim(nearest_requests),
            serves_on: None,
            models: RwLock::new(HashMap::new()),
            epsilon_bits: 0f64.to_bits().into(),
            warned_outside: Mutex::new(std::collections::HashSet::new()),
        }
    }

    /// Checks every checkpoint against this network and these regions (its `serves_on`).
    pub fn on(mut self, net: &RoadNetwork, regions: &Regions) -> Self {
        self.serves_on = Some(serves_on(net, regions));
        self
    }

    pub fn names(&self) -> Vec<String> {
        let mut names: Vec<String> = self
            .models
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .keys()
            .cloned()
            .collect();
        names.sort();
        names
    }

    pub fn contains(&self, name: &str) -> bool {
        self.models
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .contains_key(name)
    }

    pub fn version(&self, name: &str) -> Option<String> {
        let models = self
            .models
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        models.get(name).map(|m| m.version.clone())
    }

    /// Reports a call to `name` at `now_s` for `vehicles` idle vehicles outside the
    /// conditions its checkpoint was trained in (`star_policy_outside_envelope_total` by
    /// reason, and a warning once per version and reason); returns the reasons.
    pub fn check_envelope(&self, name: &str, now_s: f64, vehicles: usize) -> Vec<&'static str> {
        let Some(model) = self
            .models
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .get(name)
            .cloned()
        else {
            return Vec::new();
        };
        let version = model.version.clone();
        let reasons = model
            .envelope
            .as_ref()
            .map(|e| e.call_outside(now_s, vehicles))
            .unwrap_or_default();
        for reason in &reasons {
            metrics::counter!("star_policy_outside_envelope_total", "kind" => name.to_owned(), "reason" => *reason)
                .increment(1);
            let first = self
                .warned_outside
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .insert((version.clone(), *reason));
            if first {
                tracing::warn!(policy = name, %version, reason, now_s, vehicles, "served outside its training envelope");
            }
        }
        reasons
    }

    pub fn set_epsilon(&self, epsilon: f64) {
        self.epsilon_bits.store(
            epsilon.clamp(0.0, 1.0).to_bits(),
            std::sync::atomic::Ordering::Relaxed,
        );
    }

    pub fn epsilon(&self) -> f64 {
        f64::from_bits(self.epsilon_bits.load(std::sync::atomic::Ordering::Relaxed))
    }

    /// Loads a checkpoint and serves it under its kind, replacing that kind's model; requests
    /// already deciding finish on the old one. Returns (kind, version).
    pub fn load(&self, stem: &Path) -> Result<(String, String), LoadError> {
        let checkpoint = PolicyCheckpoint::load(stem)?;
        let config = checkpoint.nets.config();
        if config.regions as usize != self.regions
            || config.observation_dim as usize != self.observation_dim
        {
            return Err(LoadError::Shape {
                version: checkpoint.meta.version,
                regions: config.regions,
                observation_dim: config.observation_dim,
                service_regions: self.regions,
                service_observation_dim: self.observation_dim,
            });
        }
        match (&checkpoint.meta.serves_on, &self.serves_on) {
            (Some(made_for), Some(here)) => {
                if let Some(reason) = made_for.mismatch(here) {
                    return Err(LoadError::ElsewhereMade {
                        version: checkpoint.meta.version.clone(),
                        stem: stem.display().to_string(),
                        reason,
                    });
                }
            }
            (None, Some(_)) => tracing::warn!(
                version = %checkpoint.meta.version,
                "the checkpoint does not record its network and regions; serving it on this service's"
            ),
            (_, None) => {}
        }
        let kind = checkpoint.meta.kind.clone();
        let version = checkpoint.meta.version.clone();
        if checkpoint.meta.envelope.is_none() {
            tracing::warn!(%version, "the checkpoint records no training envelope: calls outside the conditions it was trained in cannot be reported");
        }
        let plain_agent = match &checkpoint.nets {
            AgentNets::Q(nets) => {
                Some(nets.plain_agent().map_err(|source| LoadError::Weights {
                    version: version.clone(),
                    source,
                })?)
            }
            AgentNets::Td3(_) => None,
        };
        let loaded = Arc::new(Loaded {
            torch: Mutex::new(TorchNets {
                _vs: checkpoint.vs,
                nets: checkpoint.nets,
            }),
            plain_agent,
            version: version.clone(),
            envelope: checkpoint.meta.envelope.clone(),
        });
        let replaced = self
            .models
            .write()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .insert(kind.clone(), loaded);
        // The version served per kind, as an info-style gauge (1 = served now, 0 = replaced).
        if let Some(old) = replaced {
            let old = old.version.clone();
            metrics::gauge!("star_policy_model_info", "kind" => kind.clone(), "version" => old)
                .set(0.0);
        }
        metrics::counter!("star_policy_model_loads_total", "kind" => kind.clone()).increment(1);
        metrics::gauge!("star_policy_model_info", "kind" => kind.clone(), "version" => version.clone())
            .set(1.0);
        Ok((kind, version))
    }

    /// Decides for the agents with observations `observations` under forecast `forecast`;
    /// None if no model is loaded under `name`. `allowed` (`[agents × K]`, 1 = allowed) keeps
    /// the Q-learners' argmax and exploration to the allowed regions; TD3's actor has no
    /// per-region values, so the caller filters its choices.
    pub fn decide(
        &self,
        name: &str,
        observations: &[&[f32]],
        forecast: &[f64],
        allowed: Option<&[f32]>,
        explain: bool,
        seed: u64,
    ) -> Option<Result<LearnedDecision, DecideError>> {
        let model = self
            .models
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .get(name)
            .cloned()?;
        let relative = relative_forecast(forecast);
        let inputs: Vec<f32> = observations
            .iter()
            .flat_map(|o| agent_input(o, &relative))
            .collect();
        let n = observations.len();
        let epsilon = self.epsilon();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let to_u32 = |actions: Vec<i64>| {
            actions
                .into_iter()
                .map(|a| u32::try_from(a).map_err(|_| DecideError::Action(a)))
                .collect::<Result<Vec<_>, _>>()
        };
        let Some(agent) = &model.plain_agent else {
            // TD3 has no per-region values to explain; its critics stay with the trainer.
            let torch = model.torch();
            let AgentNets::Td3(actor) = &torch.nets else {
                return Some(Err(DecideError::Nets {
                    model: name.to_owned(),
                    what: "a Q-network without its plain weights",
                }));
            };
            let d = actor.config.agent_input_dim();
            let inputs = Tensor::from_slice(&inputs).reshape([n as i64, d]);
            let (actions, _points) = actor.act(&inputs, epsilon, &mut rng);
            return Some(to_u32(actions).map(|actions| LearnedDecision {
                actions,
                q_values: Vec::new(),
                attention: None,
                version: model.version.clone(),
            }));
        };
        let result = (|| {
            let (actions, q) = act_plain(agent, &inputs, n, allowed, epsilon, &mut rng)
                .map_err(|e| DecideError::Inference(e.to_string()))?;
            let actions = to_u32(actions)?;
            if !explain {
                return Ok(LearnedDecision {
                    actions,
                    q_values: Vec::new(),
                    attention: None,
                    version: model.version.clone(),
                });
            }
            let q_values = q.chunks(self.regions).map(<[f32]>::to_vec).collect();
            // The attention weights α_v are the mixer's, asked of libtorch.
            let torch = model.torch();
            let AgentNets::Q(nets) = &torch.nets else {
                return Err(DecideError::Nets {
                    model: name.to_owned(),
                    what: "plain weights for a TD3 actor",
                });
            };
            let d = nets.config.agent_input_dim();
            let inputs = Tensor::from_slice(&inputs).reshape([n as i64, d]);
            let state = global_state(&relative, observations, self.observation_dim);
            let state = Tensor::from_slice(&state).reshape([1, -1]);
            let mask = Tensor::ones([1, n as i64], (tch::Kind::Float, tch::Device::Cpu));
            let attention = tch::no_grad(|| nets.weights(&inputs.unsqueeze(0), &state, &mask))
                .map(|w| {
                    Vec::<f32>::try_from(w.reshape([-1]))
                        .map_err(|e| DecideError::Inference(e.to_string()))
                })
                .transpose()?;
            Ok(LearnedDecision {
                actions,
                q_values,
                attention,
                version: model.version.clone(),
            })
        })();
        Some(result)
    }
}
