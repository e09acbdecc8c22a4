//! STGCN (Yu et al., IJCAI 2018) in tch: two ST-Conv blocks — gated temporal convolution
//! (GLU) → Chebyshev graph convolution (Ks ≥ 2) → gated temporal convolution → layer norm —
//! and an output layer to N_p steps × K regions.
//!
//! Tensors are channels-last, `[batch, time, region, channel]`: a temporal convolution of
//! width Kt is a linear map over `Kt` consecutive steps (`unfold`), the graph convolution an
//! einsum with the Chebyshev basis. Inputs and outputs are raw volumes; the z-score
//! normalisation lives in the var store (`norm.mean`, `norm.std`), so a checkpoint carries it.
use crate::graph::Matrix;
use tch::nn::{self, Module as _};
use tch::{Kind, Tensor};

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StgcnConfig {
    pub regions: i64,
    /// Steps of history read (N_h).
    pub history: i64,
    /// Steps predicted (N_p).
    pub horizon: i64,
    /// Temporal kernel width.
    pub kt: i64,
    /// Chebyshev order (basis size), at least 2 so the graph matters.
    pub ks: i64,
    /// Channels of each block: (temporal, spatial, output).
    pub channels: [(i64, i64, i64); 2],
}

impl StgcnConfig {
    /// The paper's shape for K regions and N_h = 12, N_p = 1, with CPU-sized channels.
    pub fn new(regions: i64) -> Self {
        Self {
            regions,
            history: 12,
            horizon: 1,
            kt: 3,
            ks: 3,
            channels: [(32, 8, 32), (32, 8, 32)],
        }
    }

    /// Time steps left after the two blocks (each shortens the series by 2(Kt − 1)).
    fn remaining_steps(&self) -> i64 {
        self.history - 4 * (self.kt - 1)
    }

    pub fn validate(&self) -> Result<(), ModelError> {
        if self.ks < 2 {
            return Err(ModelError::Ks(self.ks));
        }
        if self.kt < 1 || self.remaining_steps() < 1 {
            return Err(ModelError::History {
                history: self.history,
                kt: self.kt,
            });
        }
        if self.regions < 2 || self.horizon < 1 {
            return Err(ModelError::Shape {
                regions: self.regions,
                horizon: self.horizon,
            });
        }
        Ok(())
    }
}

/// Why an STGCN cannot be built as configured.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    #[error("ks = {0}: the graph convolution needs Ks >= 2")]
    Ks(i64),
    #[error("history {history} is too short for two blocks of kt = {kt}")]
    History { history: i64, kt: i64 },
    #[error("need >= 2 regions and horizon >= 1, got {regions} and {horizon}")]
    Shape { regions: i64, horizon: i64 },
    #[error("need {ks} basis matrices of {regions} × {regions}")]
    Basis { ks: i64, regions: i64 },
}

/// Gated temporal convolution: (P + residual) ⊙ σ(Q) over windows of `kt` steps.
#[derive(Debug)]
struct TemporalGate {
    kt: i64,
    out: i64,
    conv: nn::Linear,
    residual: Option<nn::Linear>,
}

impl TemporalGate {
    fn new(p: nn::Path<'_>, kt: i64, cin: i64, out: i64) -> Self {
        let conv = nn::linear(&p / "conv", cin * kt, 2 * out, Default::default());
        let residual =
            (cin != out).then(|| nn::linear(&p / "residual", cin, out, Default::default()));
        Self {
            kt,
            out,
            conv,
            residual,
        }
    }

    fn forward(&self, x: &Tensor) -> Tensor {
        let (b, t, k, c) = x.size4().expect("[batch, time, region, channel]");
        let steps = t - self.kt + 1;
        // [b, steps, k, c, kt] → [b, steps, k, kt·c]
        let windows =
            x.unfold(1, self.kt, 1)
                .permute([0, 1, 2, 4, 3])
                .reshape([b, steps, k, self.kt * c]);
        let pq = self.conv.forward(&windows);
        let (p, q) = (pq.narrow(3, 0, self.out), pq.narrow(3, self.out, self.out));
        let aligned = x.narrow(1, self.kt - 1, steps);
        let residual = match &self.residual {
            Some(r) => r.forward(&aligned),
            None => aligned,
        };
        (p + residual) * q.sigmoid()
    }
}

/// Chebyshev graph convolution: Σ_k Θ_k · (T_k x), then ReLU.
#[derive(Debug)]
struct ChebConv {
    basis: Tensor,
    theta: nn::Linear,
}

impl ChebConv {
    fn new(p: nn::Path<'_>, basis: &Tensor, cin: i64, out: i64) -> Self {
        let ks = basis.size()[0];
        Self {
            basis: basis.shallow_clone(),
            theta: nn::linear(&p / "theta", ks * cin, out, Default::default()),
        }
    }

    fn forward(&self, x: &Tensor) -> Tensor {
        let (b, t, k, c) = x.size4().expect("[batch, time, region, channel]");
        let ks = self.basis.size()[0];
        let mixed = Tensor::einsum("sij,btjc->btisc", &[&self.basis, x], None::<i64>).reshape([
            b,
            t,
            k,
            ks * c,
        ]);
        self.theta.forward(&mixed).relu()
    }
}

#[derive(Debug)]
struct StBlock {
    first: TemporalGate,
    graph: ChebConv,
    second: TemporalGate,
    norm: nn::LayerNorm,
}

impl StBlock {
    fn new(
        p: nn::Path<'_>,
        basis: &Tensor,
        cfg: &StgcnConfig,
        cin: i64,
        (ct, cs, co): (i64, i64, i64),
    ) -> Self {
        Self {
            first: TemporalGate::new(&p / "t1", cfg.kt, cin, ct),
            graph: ChebConv::new(&p / "graph", basis, ct, cs),
            second: TemporalGate::new(&p / "t2", cfg.kt, cs, co),
            norm: nn::layer_norm(&p / "norm", vec![cfg.regions, co], Default::default()),
        }
    }

    fn forward(&self, x: &Tensor) -> Tensor {
        self.norm.forward(
            &self
                .second
                .forward(&self.graph.forward(&self.first.forward(x))),
        )
    }
}

/// The model with its normalisation, in one var store.
#[derive(Debug)]
pub struct Stgcn {
    pub config: StgcnConfig,
    blocks: [StBlock; 2],
    collapse: TemporalGate,
    norm: nn::LayerNorm,
    hidden: nn::Linear,
    out: nn::Linear,
    mean: Tensor,
    std: Tensor,
}

impl Stgcn {
    /// Builds the model in `vs` over the Chebyshev basis of the region graph.
    pub fn new(
        vs: &nn::Path<'_>,
        config: StgcnConfig,
        basis: &[Matrix],
    ) -> Result<Self, ModelError> {
        config.validate()?;
        if basis.len() != config.ks as usize || basis.iter().any(|m| m.n as i64 != config.regions) {
            return Err(ModelError::Basis {
                ks: config.ks,
                regions: config.regions,
            });
        }
        let values: Vec<f32> = basis
            .iter()
            .flat_map(|m| m.values.iter().map(|v| *v as f32))
            .collect();
        let basis = Tensor::from_slice(&values)
            .reshape([config.ks, config.regions, config.regions])
            .to_device(vs.device());
        let [c1, c2] = config.channels;
        let blocks = [
            StBlock::new(vs / "block1", &basis, &config, 1, c1),
            StBlock::new(vs / "block2", &basis, &config, c1.2, c2),
        ];
        let co = c2.2;
        let collapse =
            TemporalGate::new(vs / "output" / "collapse", config.remaining_steps(), co, co);
        let norm = nn::layer_norm(
            vs / "output" / "norm",
            vec![config.regions, co],
            Default::default(),
        );
        let hidden = nn::linear(vs / "output" / "hidden", co, co, Default::default());
        let out = nn::linear(
            vs / "output" / "out",
            co,
            config.horizon,
            Default::default(),
        );
        let mean = (vs / "norm").zeros_no_train("mean", &[1]);
        let std = (vs / "norm").ones_no_train("std", &[1]);
        Ok(Self {
            config,
            blocks,
            collapse,
            norm,
            hidden,
            out,
            mean,
            std,
        })
    }

    /// Sets the z-score statistics (from the training data).
    pub fn set_normalisation(&mut self, mean: f64, std: f64) {
        tch::no_grad(|| {
            let _ = self.mean.fill_(mean);
            let _ = self.std.fill_(std.max(1e-6));
        });
    }

    pub fn normalisation(&self) -> (f64, f64) {
        (self.mean.double_value(&[0]), self.std.double_value(&[0]))
    }

    /// Normalised `[batch, history, regions]` → normalised `[batch, horizon, regions]`.
    pub fn forward_normalised(&self, x: &Tensor) -> Tensor {
        let mut h = x.unsqueeze(-1);
        for block in &self.blocks {
            h = block.forward(&h);
        }
        let h = self.norm.forward(&self.collapse.forward(&h)); // [b, 1, k, c]
        let y = self.out.forward(&self.hidden.forward(&h).relu()); // [b, 1, k, horizon]
        y.squeeze_dim(1).permute([0, 2, 1])
    }

    /// Raw volumes `[batch, history, regions]` → forecast `[batch, horizon, regions]`.
    pub fn forward(&self, volumes: &Tensor) -> Tensor {
        let normalised = (volumes - &self.mean) / &self.std;
        self.forward_normalised(&normalised) * &self.std + &self.mean
    }

    /// Mean absolute error on the normalised scale (the training loss).
    pub fn loss(&self, volumes: &Tensor, targets: &Tensor) -> Tensor {
        let x = (volumes - &self.mean) / &self.std;
        let y = (targets - &self.mean) / &self.std;
        (self.forward_normalised(&x) - y).abs().mean(Kind::Float)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::{Matrix, chebyshev_basis, scaled_laplacian};
    use tch::{Device, nn::OptimizerConfig as _};

    fn ring(k: usize) -> Vec<Matrix> {
        chebyshev_basis(&scaled_laplacian(&Matrix::ring(k)).unwrap(), 3).unwrap()
    }

    /// Windows of a sine wave per region, phase-shifted along the ring.
    fn sine_windows(k: i64, n: i64, history: i64) -> (Tensor, Tensor) {
        let series = Tensor::arange(n + history + 1, (Kind::Float, Device::Cpu)).unsqueeze(1);
        let phase = Tensor::arange(k, (Kind::Float, Device::Cpu)).unsqueeze(0) * 0.7;
        let volumes = ((series * (2.0 * std::f64::consts::PI / 16.0)) + phase).sin() * 10.0 + 20.0; // [n+h+1, k]
        let x = Tensor::stack(
            &(0..n)
                .map(|i| volumes.narrow(0, i, history))
                .collect::<Vec<_>>(),
            0,
        );
        let y = Tensor::stack(
            &(0..n)
                .map(|i| volumes.narrow(0, i + history, 1))
                .collect::<Vec<_>>(),
            0,
        );
        (x, y)
    }

    #[test]
    fn shapes_follow_the_configuration() {
        tch::manual_seed(0);
        let vs = nn::VarStore::new(Device::Cpu);
        let config = StgcnConfig {
            horizon: 2,
            ..StgcnConfig::new(5)
        };
        let model = Stgcn::new(&vs.root(), config, &ring(5)).unwrap();
        let out = model.forward(&Tensor::ones([4, 12, 5], (Kind::Float, Device::Cpu)));
        assert_eq!(out.size(), [4, 2, 5]);
        assert!(
            Stgcn::new(
                &vs.root(),
                StgcnConfig {
                    ks: 1,
                    ..StgcnConfig::new(5)
                },
                &ring(5)[..1]
            )
            .is_err(),
            "Ks = 1 is refused"
        );
        assert!(
            Stgcn::new(
                &vs.root(),
                StgcnConfig {
                    history: 8,
                    ..StgcnConfig::new(5)
                },
                &ring(5)
            )
            .is_err()
        );
    }

    #[test]
    fn a_tiny_model_overfits_a_sine_wave() {
        tch::manual_seed(1);
        let vs = nn::VarStore::new(Device::Cpu);
        let mut model = Stgcn::new(&vs.root(), StgcnConfig::new(4), &ring(4)).unwrap();
        let (x, y) = sine_windows(4, 64, 12);
        model.set_normalisation(20.0, 10.0);
        let mut opt = nn::Adam::default().build(&vs, 3e-3).unwrap();
        let first = model.loss(&x, &y).double_value(&[]);
        for _ in 0..300 {
            opt.backward_step(&model.loss(&x, &y));
        }
        let last = model.loss(&x, &y).double_value(&[]);
        // MAE below 0.05 on the normalised scale = 0.5 volume units on an amplitude of 10.
        assert!(
            last < 0.05 && last < first / 5.0,
            "MAE went from {first} to {last}"
        );
    }

    #[test]
    fn save_then_load_reproduces_outputs_exactly() {
        tch::manual_seed(2);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("stgcn.safetensors");
        let vs = nn::VarStore::new(Device::Cpu);
        let mut model = Stgcn::new(&vs.root(), StgcnConfig::new(4), &ring(4)).unwrap();
        model.set_normalisation(12.5, 3.0);
        let (x, _) = sine_windows(4, 8, 12);
        let before = model.forward(&x);
        vs.save(&path).unwrap();

        tch::manual_seed(99);
        let mut vs2 = nn::VarStore::new(Device::Cpu);
        let loaded = Stgcn::new(&vs2.root(), StgcnConfig::new(4), &ring(4)).unwrap();
        vs2.load(&path).unwrap();
        assert_eq!(
            loaded.normalisation(),
            (12.5, 3.0),
            "normalisation travels with the checkpoint"
        );
        let after = loaded.forward(&x);
        assert!(before.equal(&after), "outputs differ after a reload");
    }
}
