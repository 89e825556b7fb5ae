//! Training the MLP predictor in Rust (candle) on what the twin sees — histories rebuilt by linear
//! interpolation from samples some milliseconds apart — against the true future; then writing it as
//! ONNX in the convention of [`codesign::onnx_predictor`].

use crate::rl::nets::{init_rng, DenseLayer, Mlp};
use candle_core::{Device, Result, Tensor};
use candle_nn::{AdamW, Module, Optimizer, ParamsAdamW};
use codesign::onnx_predictor::DEFAULT_SCALE;
use codesign::JOINTS;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::sync::Arc;

/// Settings of the predictor's training.
#[derive(Debug, Clone, serde::Serialize)]
pub struct MlpTrainConfig {
    /// Input slots (L_in).
    pub input_len: usize,
    /// Output slots (H).
    pub horizon: usize,
    /// Hidden width (two hidden layers).
    pub hidden: usize,
    /// Adam steps.
    pub steps: usize,
    /// Batch.
    pub batch: usize,
    /// Learning rate.
    pub lr: f64,
    /// Spacing of the samples the history is rebuilt from, slots (uniform in the range).
    pub spacing: (usize, usize),
    /// Seed.
    pub seed: u64,
    /// Learn the correction to the constant-acceleration Kalman filter's extrapolation of the same
    /// history instead of the future itself (the model then runs beside the filter:
    /// [`codesign::onnx_predictor`]'s `twinsync.residual_over`).
    pub residual: bool,
}

impl Default for MlpTrainConfig {
    fn default() -> Self {
        Self {
            input_len: 64,
            horizon: 250,
            hidden: 128,
            steps: 3000,
            batch: 256,
            lr: 1e-3,
            spacing: (5, 50),
            seed: 1,
            residual: false,
        }
    }
}

/// `target` (scaled, relative to the newest sample) less what the Kalman filter extrapolates from
/// `input` (the same history, scaled and relative): the residual a residual model learns (over
/// the filter fed every slot, [`codesign::predict::KalmanCa::every_slot`], as the committed residual models were). The
/// filter is per joint and moves with a constant offset, so one joint's relative history is
/// enough.
pub fn residual_target(input: &[f32], target: &[f32]) -> Vec<f32> {
    use codesign::predict::{KalmanCa, Predictor};
    let history: Vec<[f64; JOINTS]> = input.iter().map(|v| [f64::from(*v) / DEFAULT_SCALE; JOINTS]).collect();
    let mut base = Vec::with_capacity(target.len());
    KalmanCa::every_slot().predict(&history, target.len(), &mut base);
    target.iter().zip(&base).map(|(y, b)| y - (b[0] * DEFAULT_SCALE) as f32).collect()
}

/// One example: the input row and the target row, both scaled relative to the newest sample.
pub fn example(
    traj: &[[f64; JOINTS]],
    joint: usize,
    t: usize,
    spacing: usize,
    input_len: usize,
    horizon: usize,
) -> (Vec<f32>, Vec<f32>) {
    let anchor = traj[t][joint];
    let mut input = Vec::with_capacity(input_len);
    for i in 0..input_len {
        let slot = (t + i + 1).saturating_sub(input_len) as f64;
        // samples at t, t - spacing, ...; linear between them
        let back = (t as f64 - slot) / spacing as f64;
        let k = back.floor();
        let (s1, s0) = (t as f64 - k * spacing as f64, t as f64 - (k + 1.0) * spacing as f64);
        let (v1, v0) = (traj[s1.max(0.0) as usize][joint], traj[s0.max(0.0) as usize][joint]);
        let w = (s1 - slot) / spacing as f64;
        input.push(((v1 + (v0 - v1) * w - anchor) * DEFAULT_SCALE) as f32);
    }
    let target = (1..=horizon).map(|s| ((traj[t + s][joint] - anchor) * DEFAULT_SCALE) as f32).collect();
    (input, target)
}

/// Trains on `trajs`; returns the layers and the final training loss.
pub fn train_mlp(trajs: &[Arc<[[f64; JOINTS]]>], cfg: &MlpTrainConfig) -> Result<(Vec<DenseLayer>, f32)> {
    crate::rl::kctd3::single_threaded_kernels();
    let device = Device::Cpu;
    let mut init = init_rng(cfg.seed);
    let net = Mlp::new(&[cfg.input_len, cfg.hidden, cfg.hidden, cfg.horizon], &mut init, &device)?;
    let mut opt = AdamW::new(net.vars(), ParamsAdamW { lr: cfg.lr, weight_decay: 0.0, ..ParamsAdamW::default() })?;
    let mut rng: ChaCha8Rng = rand::SeedableRng::seed_from_u64(cfg.seed);
    let mut last = f32::NAN;
    let usable: Vec<&Arc<[[f64; JOINTS]]>> =
        trajs.iter().filter(|t| t.len() > cfg.input_len + cfg.spacing.1 + cfg.horizon + 2).collect();
    if usable.is_empty() {
        return Err(candle_core::Error::Msg("no trajectory is long enough to train on".into()));
    }
    for _ in 0..cfg.steps {
        let (mut xs, mut ys) =
            (Vec::with_capacity(cfg.batch * cfg.input_len), Vec::with_capacity(cfg.batch * cfg.horizon));
        for _ in 0..cfg.batch {
            let traj = usable[rng.gen_range(0..usable.len())];
            let t = rng.gen_range(cfg.spacing.1..traj.len() - cfg.horizon - 1);
            let (x, y) = example(
                traj,
                rng.gen_range(0..JOINTS),
                t,
                rng.gen_range(cfg.spacing.0..=cfg.spacing.1),
                cfg.input_len,
                cfg.horizon,
            );
            let y = if cfg.residual { residual_target(&x, &y) } else { y };
            xs.extend(x);
            ys.extend(y);
        }
        let x = Tensor::from_vec(xs, (cfg.batch, cfg.input_len), &device)?;
        let y = Tensor::from_vec(ys, (cfg.batch, cfg.horizon), &device)?;
        let loss = net.forward(&x)?.sub(&y)?.sqr()?.mean_all()?;
        opt.backward_step(&loss)?;
        last = loss.to_scalar::<f32>()?;
    }
    Ok((net.export()?, last))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn examples_rebuild_linearly_and_are_relative_to_the_newest_sample() {
        // a parabola sampled every 4 slots: the input is the chord line, the target the truth
        let traj: Vec<[f64; JOINTS]> = (0..200).map(|i| [(i as f64 * 0.01).powi(2); JOINTS]).collect();
        let (x, y) = example(&traj, 0, 100, 4, 9, 3);
        assert_eq!(x.len(), 9);
        assert!(x[8].abs() < 1e-9, "the newest input is the anchor");
        let chord =
            |s: f64| ((traj[96][0] + (traj[100][0] - traj[96][0]) * (s - 96.0) / 4.0) - traj[100][0]) * DEFAULT_SCALE;
        assert!((f64::from(x[6]) - chord(98.0)).abs() < 1e-6, "{} vs {}", x[6], chord(98.0));
        assert!((f64::from(y[0]) - (traj[101][0] - traj[100][0]) * DEFAULT_SCALE).abs() < 1e-6);
    }

    #[test]
    fn a_residual_is_what_the_kalman_filter_misses() {
        // on a straight line the filter extrapolates the line: nothing is left to learn
        let line: Vec<[f64; JOINTS]> = (0..400).map(|i| [i as f64 * 1e-3; JOINTS]).collect();
        let (x, y) = example(&line, 0, 200, 10, 64, 50);
        let r = residual_target(&x, &y);
        assert_eq!(r.len(), 50);
        assert!(r.iter().all(|v| v.abs() < 1e-3 * y[49].abs()), "{r:?}");
        // on a parabola sampled 10 slots apart the rebuilt history is a chord line, and the residual
        // is the curvature the filter did not see: it grows with the horizon
        let curve: Vec<[f64; JOINTS]> = (0..400).map(|i| [(i as f64 * 1e-2).powi(2); JOINTS]).collect();
        let (x, y) = example(&curve, 0, 200, 10, 64, 50);
        let r = residual_target(&x, &y);
        assert!(r[49].abs() > r[9].abs() && r[9].abs() > 0.0, "{} {}", r[9], r[49]);
    }
}

/// A held-out case: the rebuilt history (oldest first) and the true future.
pub type Case = (Vec<[f64; JOINTS]>, Vec<[f64; JOINTS]>);

/// Prediction error of one predictor at given horizons, deg^2 (mean over joints and examples).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct HorizonError {
    /// Predictor.
    pub predictor: String,
    /// (horizon in slots, MSE deg^2).
    pub by_horizon: Vec<(usize, f64)>,
}

/// Rebuilt histories (all joints) and true futures from `traj` at `count` random instants, with
/// samples `spacing` slots apart: what the twin would hold.
pub fn held_out_cases(
    traj: &[[f64; JOINTS]],
    count: usize,
    spacing: usize,
    input_len: usize,
    horizon: usize,
    seed: u64,
) -> Vec<Case> {
    let mut rng: ChaCha8Rng = rand::SeedableRng::seed_from_u64(seed);
    let lo = input_len + spacing;
    if traj.len() <= lo + horizon + 1 {
        return Vec::new();
    }
    (0..count)
        .map(|_| {
            let t = rng.gen_range(lo..traj.len() - horizon - 1);
            let mut hist = vec![[0.0; JOINTS]; input_len];
            let mut fut = vec![[0.0; JOINTS]; horizon];
            for j in 0..JOINTS {
                let (x, y) = example(traj, j, t, spacing, input_len, horizon);
                let anchor = traj[t][j];
                for (i, v) in x.iter().enumerate() {
                    hist[i][j] = anchor + f64::from(*v) / DEFAULT_SCALE;
                }
                for (i, v) in y.iter().enumerate() {
                    fut[i][j] = anchor + f64::from(*v) / DEFAULT_SCALE;
                }
            }
            (hist, fut)
        })
        .collect()
}

/// Mean squared prediction error of `p` over `cases` at `horizons` (slots ahead, 1-based), deg^2.
pub fn horizon_errors(p: &mut dyn codesign::predict::Predictor, cases: &[Case], horizons: &[usize]) -> HorizonError {
    let h_max = horizons.iter().copied().max().unwrap_or(1);
    let mut sums = vec![0.0; horizons.len()];
    let mut out = Vec::new();
    for (hist, fut) in cases {
        let n = p.input_len().max(1).min(hist.len());
        p.predict(&hist[hist.len() - n..], h_max, &mut out);
        for (k, h) in horizons.iter().enumerate() {
            let e: f64 =
                (0..JOINTS).map(|j| (out[h - 1][j] - fut[h - 1][j]).to_degrees().powi(2)).sum::<f64>() / JOINTS as f64;
            sums[k] += e;
        }
    }
    let n = cases.len().max(1) as f64;
    HorizonError {
        predictor: p.name().to_string(),
        by_horizon: horizons.iter().zip(sums).map(|(h, s)| (*h, s / n)).collect(),
    }
}
