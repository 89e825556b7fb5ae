//! Adam and Polyak averaging as one pass over each parameter, in place.
//!
//! candle's `AdamW::step` builds about a dozen tensors per parameter per step (moments, their
//! corrections, the square root, the quotient, the new value), each a fresh allocation and a pass
//! over memory; for KC-TD3's 64-wide networks that overhead, not arithmetic, is what an update
//! costs. The arithmetic here is the same as candle's with weight decay 0 (bias-corrected moments,
//! `theta -= lr m_hat / (sqrt(v_hat) + eps)`), done element by element in f32 with the moments held
//! beside the variables.

use candle_core::{backprop::GradStore, bail, CpuStorage, InplaceOp1, InplaceOp2, Layout, Result, Tensor, Var};

/// Adam's settings (PyTorch's defaults but the learning rate).
#[derive(Debug, Clone, Copy)]
pub struct AdamParams {
    /// Learning rate.
    pub lr: f64,
    /// First-moment decay.
    pub beta1: f64,
    /// Second-moment decay.
    pub beta2: f64,
    /// Added to the second moment's root.
    pub eps: f64,
}

impl AdamParams {
    /// The defaults with learning rate `lr`.
    pub fn with_lr(lr: f64) -> Self {
        Self { lr, beta1: 0.9, beta2: 0.999, eps: 1e-8 }
    }
}

/// Adam over a fixed set of variables.
#[derive(Debug)]
pub struct Adam {
    vars: Vec<Var>,
    first: Vec<Vec<f32>>,
    second: Vec<Vec<f32>>,
    params: AdamParams,
    steps: i32,
}

impl Adam {
    /// Moments start at zero.
    pub fn new(vars: Vec<Var>, params: AdamParams) -> Self {
        let first = vars.iter().map(|v| vec![0f32; v.elem_count()]).collect::<Vec<_>>();
        let second = first.clone();
        Self { vars, first, second, params, steps: 0 }
    }

    /// Backpropagates `loss` and takes one step on the variables it reaches.
    pub fn backward_step(&mut self, loss: &Tensor) -> Result<()> {
        let grads = loss.backward()?;
        self.step(&grads)
    }

    /// One step with `grads`; a variable without a gradient is left as it is.
    pub fn step(&mut self, grads: &GradStore) -> Result<()> {
        self.steps += 1;
        let p = self.params;
        let scale_m = (1.0 / (1.0 - p.beta1.powi(self.steps))) as f32;
        let scale_v = (1.0 / (1.0 - p.beta2.powi(self.steps))) as f32;
        // each constant rounded to f32 from f64, and each operation in candle's order, so that a
        // step is candle's to the bit
        let (b1, c1) = (p.beta1 as f32, (1.0 - p.beta1) as f32);
        let (b2, c2) = (p.beta2 as f32, (1.0 - p.beta2) as f32);
        let (lr, eps) = (p.lr as f32, p.eps as f32);
        for ((var, m), v) in self.vars.iter().zip(self.first.iter_mut()).zip(self.second.iter_mut()) {
            let Some(g) = grads.get(var) else { continue };
            let g = g.flatten_all()?.to_vec1::<f32>()?;
            if g.len() != m.len() {
                bail!("adam: a gradient of {} values for a variable of {}", g.len(), m.len());
            }
            // the gradient's buffer becomes the step, which the in-place op subtracts
            let mut delta = g;
            for ((d, m), v) in delta.iter_mut().zip(m.iter_mut()).zip(v.iter_mut()) {
                let g = *d;
                *m = flush(*m * b1 + g * c1);
                *v = flush(*v * b2 + (g * g) * c2);
                *d = (*m * scale_m) / ((*v * scale_v).sqrt() + eps) * lr;
            }
            var.as_tensor().inplace_op1(&Subtract(&delta))?;
        }
        Ok(())
    }
}

/// A subnormal moment becomes zero. A unit whose gradient is zero (a ReLU that never fires on the
/// batch) has its second moment decay by beta2 = 0.999 a step, which keeps it subnormal for some
/// 16,000 steps, and arithmetic on subnormals is tens of times slower on x86; flushing them is what
/// the FPU's flush-to-zero mode would do. The step it changes is below 1e-30.
#[inline]
fn flush(x: f32) -> f32 {
    if x.abs() < f32::MIN_POSITIVE {
        0.0
    } else {
        x
    }
}

/// `target <- (1 - tau) target + tau source`, in place (a target network's Polyak average).
pub fn polyak(target: &Var, source: &Var, tau: f64) -> Result<()> {
    // both weights rounded from f64, as candle's `t * (1 - tau) + s * tau` rounds them
    target.as_tensor().inplace_op2(source.as_tensor(), &Mix((1.0 - tau) as f32, tau as f32))
}

/// A contiguous f32 region of a storage (and, below, its mutable twin).
pub(crate) fn region<'a>(storage: &'a CpuStorage, layout: &Layout, op: &str) -> Result<&'a [f32]> {
    let (CpuStorage::F32(values), Some((start, end))) = (storage, layout.contiguous_offsets()) else {
        bail!("{op}: needs a contiguous f32 tensor");
    };
    Ok(&values[start..end])
}

pub(crate) fn region_mut<'a>(storage: &'a mut CpuStorage, layout: &Layout, op: &str) -> Result<&'a mut [f32]> {
    let (CpuStorage::F32(values), Some((start, end))) = (storage, layout.contiguous_offsets()) else {
        bail!("{op}: needs a contiguous f32 tensor");
    };
    Ok(&mut values[start..end])
}

struct Subtract<'a>(&'a [f32]);

impl InplaceOp1 for Subtract<'_> {
    fn name(&self) -> &'static str {
        "adam-subtract"
    }
    fn cpu_fwd(&self, storage: &mut CpuStorage, layout: &Layout) -> Result<()> {
        let values = region_mut(storage, layout, self.name())?;
        if values.len() != self.0.len() {
            bail!("adam-subtract: {} values against {}", values.len(), self.0.len());
        }
        for (x, d) in values.iter_mut().zip(self.0) {
            *x -= d;
        }
        Ok(())
    }
}

struct Mix(f32, f32);

impl InplaceOp2 for Mix {
    fn name(&self) -> &'static str {
        "polyak"
    }
    fn cpu_fwd(&self, s1: &mut CpuStorage, l1: &Layout, s2: &CpuStorage, l2: &Layout) -> Result<()> {
        let source = region(s2, l2, self.name())?;
        let target = region_mut(s1, l1, self.name())?;
        if target.len() != source.len() {
            bail!("polyak: {} values against {}", target.len(), source.len());
        }
        let (keep, take) = (self.0, self.1);
        for (t, s) in target.iter_mut().zip(source) {
            *t = *t * keep + *s * take;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::Device;
    use candle_nn::{AdamW, Optimizer, ParamsAdamW};

    /// A loss with a gradient that changes from step to step: sum((x * c)^2) + sum(x^3).
    fn loss(x: &Var) -> Tensor {
        let c = Tensor::new(&[0.5f32, -2.0, 3.0, 0.1], &Device::Cpu).expect("constant");
        let sq = x.as_tensor().mul(&c).expect("mul").sqr().expect("sqr").sum_all().expect("sum");
        let cube = x.as_tensor().powf(3.0).expect("cube").sum_all().expect("sum");
        (sq + cube).expect("add")
    }

    #[test]
    fn it_takes_the_steps_candles_adam_takes() {
        let start = [0.3f32, -0.7, 1.2, 0.05];
        let ours = Var::new(&start, &Device::Cpu).expect("var");
        let theirs = Var::new(&start, &Device::Cpu).expect("var");
        let mut a = Adam::new(vec![ours.clone()], AdamParams::with_lr(0.05));
        let mut b = AdamW::new(vec![theirs.clone()], ParamsAdamW { lr: 0.05, weight_decay: 0.0, ..Default::default() })
            .expect("adamw");
        for step in 0..50 {
            a.backward_step(&loss(&ours)).expect("step");
            b.backward_step(&loss(&theirs)).expect("step");
            let x = ours.as_tensor().to_vec1::<f32>().expect("values");
            let y = theirs.as_tensor().to_vec1::<f32>().expect("values");
            assert_eq!(x, y, "step {step}: the same values to the bit");
        }
        let moved = ours.as_tensor().to_vec1::<f32>().expect("values");
        assert!(moved.iter().zip(&start).all(|(p, q)| (p - q).abs() > 1e-3), "every value moved: {moved:?}");
    }

    #[test]
    fn polyak_mixes_in_place_and_refuses_a_shape_it_does_not_match() {
        let t = Var::new(&[1.0f32, 2.0, 4.0], &Device::Cpu).expect("var");
        let s = Var::new(&[3.0f32, 2.0, 0.0], &Device::Cpu).expect("var");
        polyak(&t, &s, 0.25).expect("mix");
        assert_eq!(t.as_tensor().to_vec1::<f32>().expect("values"), vec![1.5, 2.0, 3.0]);
        assert_eq!(s.as_tensor().to_vec1::<f32>().expect("values"), vec![3.0, 2.0, 0.0], "the source stays");
        // candle's own expression, to the bit, at KC-TD3's tau
        let a = Var::new(&[0.123f32, -4.56, 7.89e-3], &Device::Cpu).expect("var");
        let b = Var::new(&[-0.3f32, 2.5, 1.0e-4], &Device::Cpu).expect("var");
        let expected = ((a.as_tensor() * (1.0 - 0.005)).expect("mul") + (b.as_tensor() * 0.005).expect("mul"))
            .expect("add")
            .to_vec1::<f32>()
            .expect("values");
        polyak(&a, &b, 0.005).expect("mix");
        assert_eq!(a.as_tensor().to_vec1::<f32>().expect("values"), expected);
        let other = Var::new(&[1.0f32, 2.0], &Device::Cpu).expect("var");
        assert!(polyak(&t, &other, 0.5).is_err());
    }
}
