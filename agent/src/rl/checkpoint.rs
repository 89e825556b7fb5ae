//! Trained policies on disk: the actor's layers, the action space and the bound it was trained for,
//! as JSON. Read back, the actor runs without candle (a plain dense forward pass), so a checkpoint
//! can be inspected, compared and run anywhere.

use crate::policy::action::{normalise_state, ActionSpace};
use crate::rl::kctd3::{KcTd3, KcTd3Config};
use crate::rl::nets::DenseLayer;
use codesign::sampling::SegmentPlan;
use std::path::Path;

/// A saved actor.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Checkpoint {
    /// Format version.
    pub version: u32,
    /// Inputs of the actor: 1 (the scalar error) or the full state of the ablation.
    #[serde(default = "one")]
    pub state_dim: usize,
    /// Layers, input first: weights `[out][in]`, biases `[out]`; ReLU between, then tanh on output 0
    /// and a sigmoid on output 1.
    pub layers: Vec<DenseLayer>,
    /// Shortest and longest segment, fewest samples, and whether n is a share of W.
    pub w_min: u32,
    /// Longest segment.
    pub w_max: u32,
    /// Fewest samples.
    pub n_min: u32,
    /// Interdependent action normalisation.
    pub interdependent: bool,
    /// The bound the state is normalised by, deg^2.
    pub bound_deg2: f64,
    /// The training settings, for the record.
    pub trained_with: serde_json::Value,
}

fn one() -> usize {
    1
}

/// Why a checkpoint could not be used.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// Reading or writing.
    #[error("checkpoint {path}: {message}")]
    Io {
        /// File.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// The layers do not chain (1 input, 2 outputs, matching widths).
    #[error("checkpoint layers do not form a 1-input, 2-output network: {0}")]
    Shape(String),
}

impl Checkpoint {
    /// The actor of `agent`.
    pub fn of(agent: &KcTd3, cfg: &KcTd3Config, space: ActionSpace, bound_deg2: f64) -> candle_core::Result<Self> {
        Ok(Self {
            version: 1,
            state_dim: cfg.state_dim(),
            layers: agent.actor_layers()?,
            w_min: space.w_min,
            w_max: space.w_max,
            n_min: space.n_min,
            interdependent: space.interdependent,
            bound_deg2,
            trained_with: serde_json::to_value(cfg).unwrap_or_default(),
        })
    }

    /// Writes JSON, through a temporary file renamed into place, so a run stopped mid-write keeps
    /// the previous checkpoint whole.
    pub fn save(&self, path: &Path) -> Result<(), CheckpointError> {
        let io = |e: String| CheckpointError::Io { path: path.display().to_string(), message: e };
        let text = serde_json::to_string(self).map_err(|e| io(e.to_string()))?;
        crate::atomic_file::write(path, text).map_err(|e| io(e.to_string()))
    }

    /// Reads and checks JSON.
    pub fn load(path: &Path) -> Result<Self, CheckpointError> {
        let io = |e: String| CheckpointError::Io { path: path.display().to_string(), message: e };
        let text = std::fs::read_to_string(path).map_err(|e| io(e.to_string()))?;
        let c: Checkpoint = serde_json::from_str(&text).map_err(|e| io(e.to_string()))?;
        c.check()?;
        Ok(c)
    }

    fn check(&self) -> Result<(), CheckpointError> {
        let mut width = self.state_dim;
        for (i, (w, b)) in self.layers.iter().enumerate() {
            if w.len() != b.len() || w.iter().any(|row| row.len() != width) {
                return Err(CheckpointError::Shape(format!("layer {i} does not take {width} inputs")));
            }
            width = b.len();
        }
        if width != 2 || self.layers.is_empty() {
            return Err(CheckpointError::Shape(format!("{width} outputs")));
        }
        Ok(())
    }

    /// The action space.
    pub fn space(&self) -> ActionSpace {
        ActionSpace { w_min: self.w_min, w_max: self.w_max, n_min: self.n_min, interdependent: self.interdependent }
    }

    /// The plan for the next segment after a segment error of `error_deg2` (scalar-state actors;
    /// a full-state actor needs [`Checkpoint::plan_for_state`]).
    pub fn plan(&self, error_deg2: f64) -> SegmentPlan {
        self.plan_for_state(&[normalise_state(error_deg2, self.bound_deg2)])
    }

    /// The plan for a state of `state_dim` numbers; a state of the wrong size gets the safe plan
    /// (shortest segment, every sample).
    pub fn plan_for_state(&self, state: &[f32]) -> SegmentPlan {
        if state.len() != self.state_dim {
            return self.space().decode([f32::NAN, f32::NAN]);
        }
        let mut x = state.to_vec();
        for (i, (w, b)) in self.layers.iter().enumerate() {
            let mut y: Vec<f32> =
                w.iter().zip(b).map(|(row, bias)| row.iter().zip(&x).map(|(a, v)| a * v).sum::<f32>() + bias).collect();
            if i + 1 < self.layers.len() {
                y.iter_mut().for_each(|v| *v = v.max(0.0));
            }
            x = y;
        }
        self.space().decode([x[0].tanh(), 1.0 / (1.0 + (-x[1]).exp())])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_saved_actor_plans_like_the_trained_one() {
        let cfg = KcTd3Config { hidden: 8, ..KcTd3Config::default() };
        let agent = KcTd3::new(cfg.clone()).expect("networks");
        let space = ActionSpace { w_min: 50, w_max: 100, n_min: 2, interdependent: true };
        let c = Checkpoint::of(&agent, &cfg, space, 0.05).expect("export");
        let tmp = tempfile::tempdir().expect("temp dir");
        let path = tmp.path().join("ckpt.json");
        c.save(&path).expect("save");
        let back = Checkpoint::load(&path).expect("load");
        for e in [0.0, 0.01, 0.05, 0.3, 5.0] {
            let by_candle = space.decode(agent.act(&[normalise_state(e, 0.05)]).expect("act"));
            assert_eq!(back.plan(e), by_candle, "error {e}");
        }
    }

    #[test]
    fn a_broken_checkpoint_is_refused() {
        let tmp = tempfile::tempdir().expect("temp dir");
        let path = tmp.path().join("bad-ckpt.json");
        std::fs::write(&path, r#"{"version":1,"layers":[[[[1.0,2.0]],[0.0]]],"w_min":50,"w_max":100,"n_min":2,"interdependent":true,"bound_deg2":1.0,"trained_with":null}"#).expect("write");
        assert!(matches!(Checkpoint::load(&path), Err(CheckpointError::Shape(_))));
        std::fs::write(&path, "not json").expect("write");
        assert!(matches!(Checkpoint::load(&path), Err(CheckpointError::Io { .. })));
    }
}
