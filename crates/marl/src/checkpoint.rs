//! Versioned policy checkpoints: `NAME.safetensors` (weights) and `NAME.json`
//! ([`PolicyMeta`]: version, policy kind, scenario, training step, metrics, configuration),
//! each written beside its place and renamed into it, the JSON last, so a watching service
//! never reads a half-written one. TD3 also writes its critics to `NAME.critic.safetensors`
//! (before the JSON), which only resuming training reads.
use crate::kind::PolicyKind;
use crate::nets::{PolicyConfig, PolicyNets};
use crate::td3::{Td3Actor, Td3Learner};
use std::path::Path;

/// What a checkpoint's actions mean: the network it was trained on (its
/// `RoadNetwork::fingerprint`) and the centroids of its K regions (network coordinates; each
/// edge belongs to the nearest). A service refuses the checkpoint on another network or
/// other regions, and a simulation that serves it rebuilds these regions on whatever demand
/// it runs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ServesOn {
    pub network: String,
    pub region_centroids: Vec<[f64; 2]>,
}

impl ServesOn {
    /// Centroids further apart than this (metres) are other regions.
    pub const CENTROID_TOLERANCE_M: f64 = 0.01;

    /// Why a service on `other` cannot serve a checkpoint made for `self` (None: it can).
    pub fn mismatch(&self, other: &ServesOn) -> Option<String> {
        if self.network != other.network {
            return Some(format!(
                "it was trained on network {}, this service runs network {}",
                self.network, other.network
            ));
        }
        if self.region_centroids.len() != other.region_centroids.len() {
            return Some(format!(
                "it has K = {} regions, this service K = {}",
                self.region_centroids.len(),
                other.region_centroids.len()
            ));
        }
        let moved = self
            .region_centroids
            .iter()
            .zip(&other.region_centroids)
            .position(|(a, b)| (a[0] - b[0]).hypot(a[1] - b[1]) > Self::CENTROID_TOLERANCE_M)?;
        Some(format!(
            "its region {moved} is centred at ({:.1}, {:.1}), this service's at ({:.1}, {:.1}): \
             the regions were derived from other demand, seed or K",
            self.region_centroids[moved][0],
            self.region_centroids[moved][1],
            other.region_centroids[moved][0],
            other.region_centroids[moved][1]
        ))
    }
}

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PolicyMeta {
    pub version: String,
    /// The policy name it serves: star, qmix, dqn, deeppool or td3 ([`PolicyKind`]).
    pub kind: String,
    pub scenario: String,
    pub episodes: u64,
    pub gradient_steps: u64,
    /// Whatever the trainer measured (reward, service rate, CO2 per passenger, …).
    pub metrics: serde_json::Value,
    pub config: PolicyConfig,
    /// The network and regions it was trained on (absent in checkpoints written before it
    /// was recorded: those are served anywhere their shape fits, with a warning).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub serves_on: Option<ServesOn>,
    /// How it was trained (absent in checkpoints written before it was recorded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trained_with: Option<TrainedWith>,
    /// The conditions of its training and validation runs, against which every run serving
    /// it is checked (absent in checkpoints written before it was recorded, and in those of
    /// `star trainer policy`, which learns from runs it did not simulate).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub envelope: Option<star_domain::TrainingEnvelope>,
    /// The move guard it is served with unless the caller chooses (`--move-guard=RULE|off`):
    /// set when a checkpoint is shipped, from evaluations of it outside its envelope, never by
    /// training (a trainer's runs drive every move they learn from).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub move_guard: Option<star_domain::MoveGuardRule>,
}

/// What a checkpoint's JSON says about its training, so a reader can reproduce it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TrainedWith {
    /// `paper` or `eco (w3 = … per kg CO2)` ([`star_domain::StarParameters::reward_name`]).
    pub reward: String,
    /// The command line that trained it.
    pub command: String,
    /// The trainer's package version.
    pub software: String,
    /// The reach mask its episodes ran under, seconds (`star train --reach-mask`): it never
    /// learned the value of a region beyond it, so it is served under the same mask.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reach_mask_s: Option<f64>,
    /// With the mask, whether a masked choice stayed (`--reach-mask-stays`).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub reach_mask_stays: bool,
}

#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    #[error("{file}: {message}")]
    File { file: String, message: String },
    #[error("checkpoint {version}: {message}")]
    Invalid { version: String, message: String },
}

/// What decentralised execution runs: an agent Q-network, or TD3's actor.
#[derive(Debug)]
pub enum AgentNets {
    Q(PolicyNets),
    Td3(Td3Actor),
}

impl AgentNets {
    pub fn config(&self) -> &PolicyConfig {
        match self {
            Self::Q(nets) => &nets.config,
            Self::Td3(actor) => &actor.config,
        }
    }
}

/// A loaded checkpoint: the networks with their weights.
#[derive(Debug)]
pub struct PolicyCheckpoint {
    pub vs: tch::nn::VarStore,
    pub nets: AgentNets,
    pub kind: PolicyKind,
    pub meta: PolicyMeta,
}

fn file_error(file: &Path, e: &dyn std::fmt::Display) -> CheckpointError {
    CheckpointError::File {
        file: file.display().to_string(),
        message: e.to_string(),
    }
}

impl From<star_files::WriteError> for CheckpointError {
    fn from(e: star_files::WriteError) -> Self {
        Self::File {
            file: e.file.display().to_string(),
            message: e.message,
        }
    }
}

fn write_weights(
    vs: &tch::nn::VarStore,
    stem: &Path,
    extension: &str,
) -> Result<(), CheckpointError> {
    star_files::write_by_rename(&star_files::stem_file(stem, extension), |p| {
        vs.save(p).map_err(|e| file_error(p, &e))
    })
}

/// TD3's critics, `NAME.critic.safetensors`; written before [`save`] so the JSON stays last.
pub fn save_critics(vs: &tch::nn::VarStore, stem: &Path) -> Result<(), CheckpointError> {
    write_weights(vs, stem, "critic.safetensors")
}

pub fn save(vs: &tch::nn::VarStore, meta: &PolicyMeta, stem: &Path) -> Result<(), CheckpointError> {
    write_weights(vs, stem, "safetensors")?;
    let json = serde_json::to_string_pretty(meta).expect("plain data");
    star_files::write_by_rename(&star_files::stem_file(stem, "json"), |p| {
        std::fs::write(p, json + "\n").map_err(|e| file_error(p, &e))
    })
}

impl PolicyMeta {
    /// Reads `NAME.json` alone (no weights).
    pub fn read(stem: &Path) -> Result<Self, CheckpointError> {
        let file = star_files::stem_file(stem, "json");
        let text = std::fs::read_to_string(&file).map_err(|e| file_error(&file, &e))?;
        serde_json::from_str(&text).map_err(|e| file_error(&file, &e))
    }
}

impl PolicyCheckpoint {
    pub fn load(stem: &Path) -> Result<Self, CheckpointError> {
        let meta_file = star_files::stem_file(stem, "json");
        let text = std::fs::read_to_string(&meta_file).map_err(|e| file_error(&meta_file, &e))?;
        let meta: PolicyMeta =
            serde_json::from_str(&text).map_err(|e| file_error(&meta_file, &e))?;
        let invalid = |message: String| CheckpointError::Invalid {
            version: meta.version.clone(),
            message,
        };
        let kind = PolicyKind::parse(&meta.kind)
            .ok_or_else(|| invalid(format!("unknown policy kind '{}'", meta.kind)))?;
        let mut vs = tch::nn::VarStore::new(tch::Device::Cpu);
        let nets = match kind {
            PolicyKind::Td3 => AgentNets::Td3(
                Td3Actor::new(&vs.root(), meta.config.clone())
                    .map_err(|e| invalid(e.to_string()))?,
            ),
            _ => AgentNets::Q(
                PolicyNets::new(&vs.root(), meta.config.clone())
                    .map_err(|e| invalid(e.to_string()))?,
            ),
        };
        let weights = star_files::stem_file(stem, "safetensors");
        vs.load(&weights).map_err(|e| file_error(&weights, &e))?;
        Ok(Self {
            vs,
            nets,
            kind,
            meta,
        })
    }

    /// TD3's critics from `NAME.critic.safetensors` (to resume training).
    pub fn load_critics(&self, stem: &Path) -> Result<tch::nn::VarStore, CheckpointError> {
        let mut vs = Td3Learner::critic_store(&self.meta.config);
        let file = star_files::stem_file(stem, "critic.safetensors");
        vs.load(&file).map_err(|e| file_error(&file, &e))?;
        Ok(vs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nets::MixerKind;
    use tch::{Device, Kind, Tensor};

    #[test]
    fn save_then_load_gives_the_same_values_and_metadata() {
        tch::manual_seed(4);
        let vs = tch::nn::VarStore::new(Device::Cpu);
        let config = PolicyConfig::new(6, 5, MixerKind::Star);
        let nets = PolicyNets::new(&vs.root(), config.clone()).unwrap();
        let meta = PolicyMeta {
            version: "star-test-s7".into(),
            kind: "star".into(),
            scenario: "grid".into(),
            episodes: 2,
            gradient_steps: 7,
            metrics: serde_json::json!({ "reward": -1.5 }),
            config,
            serves_on: Some(ServesOn {
                network: "sha256:0123456789abcdef".into(),
                region_centroids: vec![[1.0, 2.0]; 5],
            }),
            trained_with: Some(TrainedWith {
                reward: "paper".into(),
                command: "star train --episodes 2".into(),
                software: "0.1.0".into(),
                reach_mask_s: Some(300.0),
                reach_mask_stays: false,
            }),
            envelope: star_domain::TrainingEnvelope::of(&[star_domain::RunConditions {
                scenario: "grid".into(),
                begin_s: 28_800.0,
                end_s: 30_600.0,
                fleet: 10,
                requests: 42,
                idle: star_domain::IdleMode::Cruise,
            }]),
            move_guard: Some(star_domain::MoveGuardRule::Demand),
        };
        // The rule it ships with is written by name, and a JSON without it (every checkpoint
        // written before it was recorded) reads as unguarded.
        let json = serde_json::to_value(&meta).unwrap();
        assert_eq!(json["move_guard"], "demand");
        let mut older = json.clone();
        older.as_object_mut().unwrap().remove("move_guard");
        let older: PolicyMeta = serde_json::from_value(older).unwrap();
        assert_eq!(older.move_guard, None);
        let dir = tempfile::tempdir().unwrap();
        let stem = dir.path().join("sub").join("policy");
        save(&vs, &meta, &stem).unwrap();
        let loaded = PolicyCheckpoint::load(&stem).unwrap();
        assert_eq!(loaded.meta, meta);
        let inputs = Tensor::randn([2, 3, 11], (Kind::Float, Device::Cpu));
        let state = Tensor::randn([2, 11], (Kind::Float, Device::Cpu));
        let mask = Tensor::ones([2, 3], (Kind::Float, Device::Cpu));
        let AgentNets::Q(loaded_nets) = &loaded.nets else {
            panic!("a star checkpoint holds Q-networks")
        };
        assert!(nets.q_values(&inputs).equal(&loaded_nets.q_values(&inputs)));
        assert!(
            nets.weights(&inputs, &state, &mask)
                .unwrap()
                .equal(&loaded_nets.weights(&inputs, &state, &mask).unwrap())
        );
        assert!(
            PolicyCheckpoint::load(&dir.path().join("missing"))
                .unwrap_err()
                .to_string()
                .contains("missing.json")
        );
        let unknown = PolicyMeta {
            kind: "deepish".into(),
            ..meta
        };
        save(&vs, &unknown, &stem).unwrap();
        assert!(
            PolicyCheckpoint::load(&stem)
                .unwrap_err()
                .to_string()
                .contains("unknown policy kind 'deepish'")
        );
    }

    #[test]
    fn another_network_or_other_regions_are_named() {
        let own = ServesOn {
            network: "sha256:aaaa".into(),
            region_centroids: vec![[0.0, 0.0], [100.0, 0.0]],
        };
        assert_eq!(own.mismatch(&own.clone()), None);
        let other_net = ServesOn {
            network: "sha256:bbbb".into(),
            ..own.clone()
        };
        assert!(own.mismatch(&other_net).unwrap().contains("sha256:bbbb"));
        let fewer = ServesOn {
            region_centroids: vec![[0.0, 0.0]],
            ..own.clone()
        };
        assert!(own.mismatch(&fewer).unwrap().contains("K = 2"));
        let moved = ServesOn {
            region_centroids: vec![[0.0, 0.0], [100.0, 5.0]],
            ..own.clone()
        };
        assert!(own.mismatch(&moved).unwrap().contains("region 1"));
    }

    #[test]
    fn td3_checkpoints_keep_actor_and_critics() {
        let config = PolicyConfig {
            region_points: vec![[0.0, 0.0], [1.0, 1.0]],
            ..PolicyConfig::new(3, 2, MixerKind::Uniform)
        };
        let learner = Td3Learner::new(config.clone(), crate::LearnerSettings::default()).unwrap();
        let meta = PolicyMeta {
            version: "td3-test".into(),
            kind: "td3".into(),
            scenario: "grid".into(),
            episodes: 1,
            gradient_steps: 0,
            metrics: serde_json::Value::Null,
            config,
            serves_on: None,
            trained_with: None,
            envelope: None,
            move_guard: None,
        };
        let dir = tempfile::tempdir().unwrap();
        let stem = dir.path().join("td3");
        save_critics(&learner.critic_vs, &stem).unwrap();
        save(&learner.actor_vs, &meta, &stem).unwrap();
        let loaded = PolicyCheckpoint::load(&stem).unwrap();
        let AgentNets::Td3(actor) = &loaded.nets else {
            panic!("a td3 checkpoint holds the actor")
        };
        let inputs = Tensor::randn([4, 5], (Kind::Float, Device::Cpu));
        assert!(actor.points(&inputs).equal(&learner.actor.points(&inputs)));
        let critics = loaded.load_critics(&stem).unwrap();
        let original = learner.critic_vs.variables();
        for (name, t) in critics.variables() {
            assert!(t.equal(&original[&name]), "critic variable {name}");
        }
    }
}
