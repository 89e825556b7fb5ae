//! Small fully connected networks for KC-TD3 on candle, initialised from a seeded generator (so a
//! training run is reproducible), with Polyak-averaged target copies.

use candle_core::{DType, Device, Result, Tensor, Var};
use candle_nn::{Linear, Module};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// One dense layer's weights `[out][in]` and biases `[out]`.
pub type DenseLayer = (Vec<Vec<f32>>, Vec<f32>);

/// A multilayer perceptron with ReLU between layers; the last layer is linear.
#[derive(Debug)]
pub struct Mlp {
    vars: Vec<Var>,
    layers: Vec<Linear>,
    sizes: Vec<usize>,
}

impl Mlp {
    /// Layers of `sizes` (input first), weights uniform in ±1/sqrt(fan_in) as PyTorch does.
    pub fn new(sizes: &[usize], rng: &mut ChaCha8Rng, device: &Device) -> Result<Self> {
        use rand::Rng;
        let mut vars = Vec::new();
        let mut layers = Vec::new();
        for w in sizes.windows(2) {
            let (fan_in, fan_out) = (w[0], w[1]);
            let bound = 1.0 / (fan_in as f32).sqrt();
            let weights: Vec<f32> = (0..fan_in * fan_out).map(|_| rng.gen_range(-bound..bound)).collect();
            let bias: Vec<f32> = (0..fan_out).map(|_| rng.gen_range(-bound..bound)).collect();
            let wv = Var::from_tensor(&Tensor::from_vec(weights, (fan_out, fan_in), device)?)?;
            let bv = Var::from_tensor(&Tensor::from_vec(bias, fan_out, device)?)?;
            layers.push(Linear::new(wv.as_tensor().clone(), Some(bv.as_tensor().clone())));
            vars.push(wv);
            vars.push(bv);
        }
        Ok(Self { vars, layers, sizes: sizes.to_vec() })
    }

    /// A copy with its own variables (a target network).
    pub fn duplicate(&self) -> Result<Self> {
        let mut vars = Vec::new();
        let mut layers = Vec::new();
        for pair in self.vars.chunks(2) {
            let wv = Var::from_tensor(&pair[0].as_tensor().copy()?)?;
            let bv = Var::from_tensor(&pair[1].as_tensor().copy()?)?;
            layers.push(Linear::new(wv.as_tensor().clone(), Some(bv.as_tensor().clone())));
            vars.push(wv);
            vars.push(bv);
        }
        Ok(Self { vars, layers, sizes: self.sizes.clone() })
    }

    /// The trainable variables.
    pub fn vars(&self) -> Vec<Var> {
        self.vars.clone()
    }

    /// Layer sizes, input first.
    pub fn sizes(&self) -> &[usize] {
        &self.sizes
    }

    /// `self <- (1 - tau) self + tau source` (Polyak averaging of a target network).
    pub fn soft_update(&self, source: &Mlp, tau: f64) -> Result<()> {
        for (t, s) in self.vars.iter().zip(source.vars.iter()) {
            let mixed = ((t.as_tensor() * (1.0 - tau))? + (s.as_tensor() * tau)?)?;
            t.set(&mixed)?;
        }
        Ok(())
    }

    /// Weights and biases as plain arrays, `[out][in]` and `[out]` per layer (for ONNX export).
    pub fn export(&self) -> Result<Vec<DenseLayer>> {
        self.vars
            .chunks(2)
            .map(|p| Ok((p[0].as_tensor().to_vec2::<f32>()?, p[1].as_tensor().to_vec1::<f32>()?)))
            .collect()
    }
}

impl Module for Mlp {
    fn forward(&self, xs: &Tensor) -> Result<Tensor> {
        let mut x = xs.clone();
        for (i, l) in self.layers.iter().enumerate() {
            x = l.forward(&x)?;
            if i + 1 < self.layers.len() {
                x = x.relu()?;
            }
        }
        Ok(x)
    }
}

/// A seeded generator for network initialisation.
pub fn init_rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed ^ 0x6b63_7464_3300_0000)
}

/// A (rows, cols) f32 tensor from rows.
pub fn matrix(rows: &[Vec<f32>], device: &Device) -> Result<Tensor> {
    let cols = rows.first().map_or(0, Vec::len);
    let flat: Vec<f32> = rows.iter().flatten().copied().collect();
    Tensor::from_vec(flat, (rows.len(), cols), device)?.to_dtype(DType::F32)
}
