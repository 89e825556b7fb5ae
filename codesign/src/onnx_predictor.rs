//! A predictor that is an ONNX model, run by tract.
//!
//! Convention (what a PyTorch export must follow to drop in): one input `[batch, L_in]` float, one
//! output `[batch, H]` float; each row is one joint. Input row: the last `L_in` rebuilt angles of
//! the joint, oldest first, minus the newest one, times `scale`; output row: the next `H` angles
//! minus the newest one, times `scale`. `scale` is the metadata property `twinsync.scale`
//! (default 10: units of 0.1 rad). The twin runs all seven joints as one batch.
//!
//! A model whose metadata says `twinsync.residual_over = kalman-ca` predicts the correction to
//! the constant-acceleration Kalman filter's extrapolation of the same history: the predictor runs
//! the filter and adds the model's output to it.

use crate::onnx::{self, OnnxError, Runner};
use crate::predict::{KalmanCa, Predictor};
use crate::JOINTS;
use std::path::Path;

/// Scale when the model's metadata does not say.
pub const DEFAULT_SCALE: f64 = 10.0;

/// An ONNX predictor.
#[derive(Clone)]
pub struct OnnxPredictor {
    runner: Runner,
    input_len: usize,
    horizon: usize,
    scale: f64,
    failures: u64,
    /// The filter a residual model corrects, and its scratch extrapolation.
    base: Option<(KalmanCa, Vec<[f64; JOINTS]>)>,
}

impl core::fmt::Debug for OnnxPredictor {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("OnnxPredictor")
            .field("input_len", &self.input_len)
            .field("horizon", &self.horizon)
            .field("scale", &self.scale)
            .finish()
    }
}

impl OnnxPredictor {
    /// Loads a model that follows the convention.
    pub fn load(path: &Path) -> Result<Self, OnnxError> {
        let iface = onnx::interface(path)?;
        let scale = match iface.metadata.iter().find(|(k, _)| k == "twinsync.scale") {
            Some((_, v)) => {
                v.parse::<f64>().ok().filter(|s| s.is_finite() && *s > 0.0).ok_or_else(|| OnnxError::Convention {
                    path: path.display().to_string(),
                    message: format!("twinsync.scale `{v}` is not a positive number"),
                })?
            }
            None => DEFAULT_SCALE,
        };
        let base = match iface.metadata.iter().find(|(k, _)| k == "twinsync.residual_over") {
            None => None,
            Some((_, v)) if v == "kalman-ca" => Some((KalmanCa::every_slot(), Vec::new())),
            Some((_, v)) => {
                return Err(OnnxError::Convention {
                    path: path.display().to_string(),
                    message: format!("twinsync.residual_over `{v}` is not a predictor this twin has (kalman-ca)"),
                })
            }
        };
        let rows = onnx::padded_rows(JOINTS);
        let plan = onnx::load(path, rows, iface.input_width)?;
        let runner = Runner::padded(&plan, JOINTS, rows, iface.input_width)
            .map_err(|e| OnnxError::Tract { path: path.display().to_string(), message: e.to_string() })?;
        Ok(Self { runner, input_len: iface.input_width, horizon: iface.output_width, scale, failures: 0, base })
    }

    /// Whether the model corrects the Kalman filter rather than predicting on its own.
    pub fn is_residual(&self) -> bool {
        self.base.is_some()
    }

    /// Slots the model predicts.
    pub fn horizon(&self) -> usize {
        self.horizon
    }

    /// Runs that failed (the prediction then holds the last value).
    pub fn failures(&self) -> u64 {
        self.failures
    }
}

impl Predictor for OnnxPredictor {
    fn name(&self) -> &'static str {
        if self.base.is_some() {
            "kalman+mlp-residual"
        } else {
            "mlp-onnx"
        }
    }
    fn input_len(&self) -> usize {
        self.input_len
    }
    fn predict(&mut self, history: &[[f64; JOINTS]], horizon: usize, out: &mut Vec<[f64; JOINTS]>) {
        out.clear();
        let last = history[history.len() - 1];
        let (l, h, scale) = (self.input_len, self.horizon, self.scale);
        // a residual model's prediction starts from the filter's; a plain one's from the newest sample
        let mut base = self.base.take();
        if let Some((filter, extrapolated)) = base.as_mut() {
            filter.predict(history, h, extrapolated);
        }
        let start = |s: usize, j: usize| match &base {
            Some((_, e)) => e.get(s).map_or(last[j], |q| q[j]),
            None => last[j],
        };
        let fill = |x: &mut [f32]| {
            for j in 0..JOINTS {
                for i in 0..l {
                    // pad on the left with the oldest sample when the history is short
                    let k = (history.len() + i).saturating_sub(l);
                    x[j * l + i] = ((history[k.min(history.len() - 1)][j] - last[j]) * scale) as f32;
                }
            }
        };
        let read = |y: &[f32]| {
            if y.len() != JOINTS * h {
                return false;
            }
            for s in 0..horizon {
                let s = s.min(h - 1);
                out.push(core::array::from_fn(|j| start(s, j) + f64::from(y[j * h + s]) / scale));
            }
            true
        };
        match self.runner.run(fill, read) {
            Ok(true) => {}
            _ => {
                self.failures += 1;
                out.clear();
                out.extend(std::iter::repeat_n(last, horizon));
            }
        }
        self.base = base;
    }
}
