//! ReLU as one custom op with a one-pass backward.
//!
//! candle's `relu` is cheap forward, but its gradient is built from three tensors (a comparison
//! into a u8 mask, the mask converted to f32, the product with the incoming gradient); at KC-TD3's
//! sizes those allocations cost more than the arithmetic. This op gives the same values (max(x, 0))
//! and the same gradient as candle's (the incoming gradient where x >= 0, else 0) in one pass each.

use crate::rl::optim::region;
use candle_core::{bail, CpuStorage, CustomOp1, CustomOp2, Layout, Result, Shape, Tensor};

/// `max(x, 0)` for an f32 tensor.
pub fn relu(x: &Tensor) -> Result<Tensor> {
    if x.is_contiguous() {
        x.apply_op1(Relu)
    } else {
        x.contiguous()?.apply_op1(Relu)
    }
}

struct Relu;

impl CustomOp1 for Relu {
    fn name(&self) -> &'static str {
        "relu-one-pass"
    }

    fn cpu_fwd(&self, storage: &CpuStorage, layout: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = region(storage, layout, self.name())?;
        Ok((CpuStorage::F32(x.iter().map(|v| v.max(0.0)).collect()), layout.shape().clone()))
    }

    fn bwd(&self, arg: &Tensor, _res: &Tensor, grad_res: &Tensor) -> Result<Option<Tensor>> {
        let arg = arg.contiguous()?;
        let grad = grad_res.contiguous()?;
        Ok(Some(arg.apply_op2_no_bwd(&grad, &ReluGrad)?))
    }
}

/// The gradient where the input was at least 0.
struct ReluGrad;

impl CustomOp2 for ReluGrad {
    fn name(&self) -> &'static str {
        "relu-gradient"
    }

    fn cpu_fwd(&self, s1: &CpuStorage, l1: &Layout, s2: &CpuStorage, l2: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = region(s1, l1, self.name())?;
        let g = region(s2, l2, self.name())?;
        if x.len() != g.len() {
            bail!("relu-gradient: {} inputs against {} gradients", x.len(), g.len());
        }
        let out = x.iter().zip(g).map(|(x, g)| if *x >= 0.0 { *g } else { 0.0 }).collect();
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Var};

    #[test]
    fn values_and_gradients_are_candles() {
        let data = [[-1.5f32, 0.0, 0.25], [2.0, -0.1, 3.5]];
        let weights = Tensor::new(&[[1.0f32, -2.0, 0.5], [4.0, 0.3, -1.0]], &Device::Cpu).expect("weights");
        let ours = Var::new(&data, &Device::Cpu).expect("var");
        let theirs = Var::new(&data, &Device::Cpu).expect("var");
        let a = relu(ours.as_tensor()).expect("relu");
        let b = theirs.as_tensor().relu().expect("relu");
        assert_eq!(a.to_vec2::<f32>().expect("values"), b.to_vec2::<f32>().expect("values"));
        let ga = a.mul(&weights).expect("mul").sum_all().expect("sum").backward().expect("backward");
        let gb = b.mul(&weights).expect("mul").sum_all().expect("sum").backward().expect("backward");
        let ga = ga.get(ours.as_tensor()).expect("gradient").to_vec2::<f32>().expect("values");
        let gb = gb.get(theirs.as_tensor()).expect("gradient").to_vec2::<f32>().expect("values");
        assert_eq!(ga, gb);
        assert_eq!(ga, vec![vec![0.0, -2.0, 0.5], vec![4.0, 0.0, -1.0]], "the gradient passes where x >= 0");
    }

    #[test]
    fn a_transposed_input_is_made_contiguous_first() {
        let x = Tensor::new(&[[-1.0f32, 2.0], [3.0, -4.0]], &Device::Cpu).expect("tensor").t().expect("t");
        assert_eq!(relu(&x).expect("relu").to_vec2::<f32>().expect("values"), vec![vec![0.0, 3.0], vec![2.0, 0.0]]);
    }
}
