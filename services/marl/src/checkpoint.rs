//! Versioned policy checkpoints: `NAME.safetensors` (weights) and `NAME.json`
//! ([`PolicyMeta`]: version, policy kind, scenario, training step, metrics, configuration),
//! each written beside its place and renamed into it, the JSON last, so a watching service
//! never reads a half-written one.
use crate::nets::{PolicyConfig, PolicyNets};
use std::path::Path;

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PolicyMeta {
    pub version: String,
    /// The policy name it serves: star, qmix or dqn.
    pub kind: String,
    pub scenario: String,
    pub episodes: u64,
    pub gradient_steps: u64,
    /// Whatever the trainer measured (reward, service rate, CO2 per passenger, …).
    pub metrics: serde_json::Value,
    pub config: PolicyConfig,
}

#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    #[error("{file}: {message}")]
    File { file: String, message: String },
    #[error("checkpoint {version}: {message}")]
    Invalid { version: String, message: String },
}

/// A loaded checkpoint: the networks with their weights.
#[derive(Debug)]
pub struct PolicyCheckpoint {
    pub vs: tch::nn::VarStore,
    pub nets: PolicyNets,
    pub meta: PolicyMeta,
}

fn partial(stem: &Path, extension: &str) -> std::path::PathBuf {
    let name = stem.file_name().map_or_else(|| "policy".into(), |n| n.to_string_lossy().into_owned());
    stem.with_file_name(format!(".{name}.partial.{extension}"))
}

fn file_error(file: &Path, e: &dyn std::fmt::Display) -> CheckpointError {
    CheckpointError::File { file: file.display().to_string(), message: e.to_string() }
}

pub fn save(vs: &tch::nn::VarStore, meta: &PolicyMeta, stem: &Path) -> Result<(), CheckpointError> {
    if let Some(parent) = stem.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| file_error(parent, &e))?;
    }
    let weights = stem.with_extension("safetensors");
    let weights_partial = partial(stem, "safetensors");
    vs.save(&weights_partial).map_err(|e| file_error(&weights_partial, &e))?;
    std::fs::rename(&weights_partial, &weights).map_err(|e| file_error(&weights, &e))?;
    let json = serde_json::to_string_pretty(meta).expect("plain data");
    let meta_file = stem.with_extension("json");
    let meta_partial = partial(stem, "json");
    std::fs::write(&meta_partial, json + "\n").map_err(|e| file_error(&meta_partial, &e))?;
    std::fs::rename(&meta_partial, &meta_file).map_err(|e| file_error(&meta_file, &e))
}

impl PolicyCheckpoint {
    pub fn load(stem: &Path) -> Result<Self, CheckpointError> {
        let meta_file = stem.with_extension("json");
        let text = std::fs::read_to_string(&meta_file).map_err(|e| file_error(&meta_file, &e))?;
        let meta: PolicyMeta = serde_json::from_str(&text).map_err(|e| file_error(&meta_file, &e))?;
        let mut vs = tch::nn::VarStore::new(tch::Device::Cpu);
        let nets = PolicyNets::new(&vs.root(), meta.config.clone()).map_err(|message| CheckpointError::Invalid { version: meta.version.clone(), message })?;
        let weights = stem.with_extension("safetensors");
        vs.load(&weights).map_err(|e| file_error(&weights, &e))?;
        Ok(Self { vs, nets, meta })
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
        };
        let dir = tempfile::tempdir().unwrap();
        let stem = dir.path().join("sub").join("policy");
        save(&vs, &meta, &stem).unwrap();
        let loaded = PolicyCheckpoint::load(&stem).unwrap();
        assert_eq!(loaded.meta, meta);
        let inputs = Tensor::randn([2, 3, 11], (Kind::Float, Device::Cpu));
        let state = Tensor::randn([2, 11], (Kind::Float, Device::Cpu));
        let mask = Tensor::ones([2, 3], (Kind::Float, Device::Cpu));
        assert!(nets.q_values(&inputs).equal(&loaded.nets.q_values(&inputs)));
        assert!(nets.weights(&inputs, &state, &mask).unwrap().equal(&loaded.nets.weights(&inputs, &state, &mask).unwrap()));
        assert!(PolicyCheckpoint::load(&dir.path().join("missing")).unwrap_err().to_string().contains("missing.json"));
    }
}
