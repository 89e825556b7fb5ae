//! Small fully connected networks for KC-TD3 on candle, initialised from a seeded generator (so a
//! training run is reproducible), with Polyak-averaged target copies.

use candle_core::{DType, Device, Result, Tensor, Var};
use candle_nn::Module;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

pub use codesign::onnx::DenseLayer;

/// A multilayer perceptron with ReLU between layers; the last layer is linear.
#[derive(Debug)]
pub struct Mlp {
    vars: Vec<Var>,
    sizes: Vec<usize>,
}

impl Mlp {
    /// Layers of `sizes` (input first), weights uniform in ±1/sqrt(fan_in) as PyTorch does.
    pub fn new(sizes: &[usize], rng: &mut ChaCha8Rng, device: &Device) -> Result<Self> {
        use rand::Rng;
        let mut vars = Vec::new();
        for w in sizes.windows(2) {
            let (fan_in, fan_out) = (w[0], w[1]);
            let bound = 1.0 / (fan_in as f32).sqrt();
            let weights: Vec<f32> = (0..fan_in * fan_out).map(|_| rng.gen_range(-bound..bound)).collect();
            let bias: Vec<f32> = (0..fan_out).map(|_| rng.gen_range(-bound..bound)).collect();
            let wv = Var::from_tensor(&Tensor::from_vec(weights, (fan_out, fan_in), device)?)?;
            let bv = Var::from_tensor(&Tensor::from_vec(bias, fan_out, device)?)?;
            vars.push(wv);
            vars.push(bv);
        }
        Ok(Self { vars, sizes: sizes.to_vec() })
    }

    /// A copy with its own variables (a target network).
    pub fn duplicate(&self) -> Result<Self> {
        let vars = self.vars.iter().map(|v| Var::from_tensor(&v.as_tensor().copy()?)).collect::<Result<_>>()?;
        Ok(Self { vars, sizes: self.sizes.clone() })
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
            crate::rl::optim::polyak(t, s, tau)?;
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
        let layers = self.vars.len() / 2;
        for (i, pair) in self.vars.chunks(2).enumerate() {
            let (w, b) = (pair[0].as_tensor(), pair[1].as_tensor());
            x = affine_layer(&x, &w.t()?, &b.unsqueeze(0)?)?;
            if i + 1 < layers {
                x = crate::rl::relu::relu(&x)?;
            }
        }
        Ok(x)
    }
}

/// `x w + b` for `x` `[.., batch, in]`, `w` `[.., in, out]` and `b` `[.., 1, out]`, with the bias
/// added as the product of a column of ones and `b` rather than by broadcasting. The forward values
/// are the same to the bit (each bias term is `1 * b`); the point is the backward pass: a broadcast
/// add's gradient is a sum over the batch axis, which candle's CPU backend reduces element by
/// element through a strided index (13 % of a KC-TD3 run in a profile), while the product's is a
/// matrix product (gemm).
fn affine_layer(x: &Tensor, w: &Tensor, b: &Tensor) -> Result<Tensor> {
    let mut ones_shape = x.dims().to_vec();
    if let Some(last) = ones_shape.last_mut() {
        *last = 1;
    }
    let ones = Tensor::ones(ones_shape, x.dtype(), x.device())?;
    x.matmul(w)? + ones.matmul(b)?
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

/// `k` networks of the same shape evaluated as one: every layer is a batched matrix product over a
/// leading member axis, so KC-TD3's four critics cost one forward, one backward and one optimiser
/// step instead of four (candle's per-op overhead dominates at these sizes). Member `m` starts with
/// exactly the weights `Mlp::new` would give it when members are built one after another from the
/// same generator.
#[derive(Debug)]
pub struct Ensemble {
    members: usize,
    /// Per layer: weights `[k, in, out]`, biases `[k, 1, out]`.
    vars: Vec<Var>,
}

impl Ensemble {
    /// `members` networks with layers of `sizes` (input first), initialised as [`Mlp::new`].
    pub fn new(members: usize, sizes: &[usize], rng: &mut ChaCha8Rng, device: &Device) -> Result<Self> {
        use rand::Rng;
        let layers = sizes.len() - 1;
        let mut weights: Vec<Vec<f32>> = vec![Vec::new(); layers];
        let mut biases: Vec<Vec<f32>> = vec![Vec::new(); layers];
        for _ in 0..members {
            for (l, w) in sizes.windows(2).enumerate() {
                let (fan_in, fan_out) = (w[0], w[1]);
                let bound = 1.0 / (fan_in as f32).sqrt();
                // drawn `[out][in]` as Mlp::new does, stored transposed
                let drawn: Vec<f32> = (0..fan_in * fan_out).map(|_| rng.gen_range(-bound..bound)).collect();
                weights[l].extend((0..fan_in * fan_out).map(|i| drawn[(i % fan_out) * fan_in + i / fan_out]));
                biases[l].extend((0..fan_out).map(|_| rng.gen_range(-bound..bound)));
            }
        }
        let mut vars = Vec::with_capacity(2 * layers);
        for (l, w) in sizes.windows(2).enumerate() {
            let (fan_in, fan_out) = (w[0], w[1]);
            vars.push(Var::from_vec(std::mem::take(&mut weights[l]), (members, fan_in, fan_out), device)?);
            vars.push(Var::from_vec(std::mem::take(&mut biases[l]), (members, 1, fan_out), device)?);
        }
        Ok(Self { members, vars })
    }

    /// Members.
    pub fn members(&self) -> usize {
        self.members
    }

    /// A copy with its own variables (the targets).
    pub fn duplicate(&self) -> Result<Self> {
        let vars = self.vars.iter().map(|v| Var::from_tensor(&v.as_tensor().copy()?)).collect::<Result<_>>()?;
        Ok(Self { members: self.members, vars })
    }

    /// The trainable variables.
    pub fn vars(&self) -> Vec<Var> {
        self.vars.clone()
    }

    /// Every member on the same input `[batch, in]`: `[k, batch, out]`.
    pub fn forward(&self, xs: &Tensor) -> Result<Tensor> {
        let (batch, width) = xs.dims2()?;
        let mut x = xs.unsqueeze(0)?.broadcast_as((self.members, batch, width))?.contiguous()?;
        let layers = self.vars.len() / 2;
        for (l, pair) in self.vars.chunks(2).enumerate() {
            x = affine_layer(&x, pair[0].as_tensor(), pair[1].as_tensor())?;
            if l + 1 < layers {
                x = crate::rl::relu::relu(&x)?;
            }
        }
        Ok(x)
    }

    /// The chosen members on the same input `[batch, in]`, `[members.len(), batch, out]`, as
    /// constants: gradients flow to the input (the actor's loss), not to the members' weights, and
    /// the members not chosen cost nothing.
    pub fn forward_frozen(&self, xs: &Tensor, members: &[u32]) -> Result<Tensor> {
        let (batch, width) = xs.dims2()?;
        let chosen = Tensor::new(members, xs.device())?;
        let mut x = xs.unsqueeze(0)?.broadcast_as((members.len(), batch, width))?.contiguous()?;
        let layers = self.vars.len() / 2;
        for (l, pair) in self.vars.chunks(2).enumerate() {
            let w = pair[0].as_tensor().detach().index_select(&chosen, 0)?;
            let b = pair[1].as_tensor().detach().index_select(&chosen, 0)?;
            x = affine_layer(&x, &w, &b)?;
            if l + 1 < layers {
                x = crate::rl::relu::relu(&x)?;
            }
        }
        Ok(x)
    }

    /// `self <- (1 - tau) self + tau source`.
    pub fn soft_update(&self, source: &Ensemble, tau: f64) -> Result<()> {
        for (t, s) in self.vars.iter().zip(source.vars.iter()) {
            crate::rl::optim::polyak(t, s, tau)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frozen_members_give_their_values_and_pass_gradients_to_the_input_only() {
        let device = Device::Cpu;
        let ens = Ensemble::new(4, &[3, 5, 4, 1], &mut init_rng(9), &device).expect("ensemble");
        let x = Var::new(&[[0.1f32, -0.4, 0.7], [1.2, 0.0, -0.3]], &device).expect("input");
        let all = ens.forward(x.as_tensor()).expect("forward").to_vec3::<f32>().expect("values");
        let frozen = ens.forward_frozen(x.as_tensor(), &[0, 2]).expect("forward");
        let some = frozen.to_vec3::<f32>().expect("values");
        assert_eq!(some[0], all[0]);
        assert_eq!(some[1], all[2]);
        let grads = frozen.sum_all().expect("sum").backward().expect("backward");
        assert!(grads.get(x.as_tensor()).is_some(), "the input gets a gradient");
        assert!(ens.vars().iter().all(|v| grads.get(v.as_tensor()).is_none()), "the members' weights do not");
    }

    #[test]
    fn an_ensemble_member_is_the_mlp_built_from_the_same_draws() {
        let device = Device::Cpu;
        let sizes = [3, 5, 4, 1];
        let ens = Ensemble::new(2, &sizes, &mut init_rng(7), &device).expect("ensemble");
        let mut rng = init_rng(7);
        let first = Mlp::new(&sizes, &mut rng, &device).expect("mlp");
        let second = Mlp::new(&sizes, &mut rng, &device).expect("mlp");
        let x = Tensor::from_vec(vec![0.1f32, -0.4, 0.7, 1.2, 0.0, -0.3], (2, 3), &device).expect("input");
        let both = ens.forward(&x).expect("forward").to_vec3::<f32>().expect("values");
        for (m, net) in [first, second].iter().enumerate() {
            let one = net.forward(&x).expect("forward").to_vec2::<f32>().expect("values");
            for (a, b) in both[m].iter().zip(&one) {
                assert!((a[0] - b[0]).abs() < 1e-6, "member {m}: {} vs {}", a[0], b[0]);
            }
        }
    }
}
