//! The trained actor as an ONNX file for the live agent: the dense network with its tanh/sigmoid
//! action head (`onnx::actor_to_onnx`), and everything needed to turn its output into a segment
//! plan (action space, the bound the state is normalised by) in the model's metadata. Run by tract.

use crate::codesign::sampling::SegmentPlan;
use crate::onnx::{self, OnnxError, Plan};
use crate::rl::checkpoint::Checkpoint;
use crate::rl::kctd3::{normalise_state, ActionSpace};
use std::path::Path;

/// Metadata key prefix of the actor's settings.
const KEY: &str = "twinsync.actor.";

/// Writes `ck`'s actor to `path` as ONNX (input `state [batch, state_dim]`, output
/// `action [batch, 2]`: tanh'd segment length and sigmoid'd share).
pub fn export(ck: &Checkpoint, path: &Path) -> Result<(), OnnxError> {
    let meta = [
        ("twinsync.kind", "kc-td3-actor".to_string()),
        ("twinsync.actor.w_min", ck.w_min.to_string()),
        ("twinsync.actor.w_max", ck.w_max.to_string()),
        ("twinsync.actor.n_min", ck.n_min.to_string()),
        ("twinsync.actor.interdependent", ck.interdependent.to_string()),
        ("twinsync.actor.bound_deg2", ck.bound_deg2.to_string()),
        (
            "twinsync.convention",
            "state: the last segment's error over bound_deg2, capped at 10 (or the full state of the \
             ablation); action[0] in [-1, 1] maps linearly to W in [w_min, w_max]; action[1] in [0, 1] \
             is n/W (interdependent) or n's place in [n_min, w_max]; n is clamped to [min(n_min, W), W]"
                .to_string(),
        ),
    ];
    crate::atomic_file::write(path, onnx::actor_to_onnx(&ck.layers, &meta))
        .map_err(|e| OnnxError::Io { path: path.display().to_string(), message: e.to_string() })
}

/// An exported actor loaded into tract.
#[derive(Debug, Clone)]
pub struct OnnxActor {
    plan: Plan,
    space: ActionSpace,
    bound_deg2: f64,
    state_dim: usize,
    failures: u64,
}

impl OnnxActor {
    /// Loads an actor written by [`export`]; a model without the actor's metadata is refused.
    pub fn load(path: &Path) -> Result<Self, OnnxError> {
        let iface = onnx::interface(path)?;
        let p = path.display().to_string();
        let get = |k: &str| -> Result<String, OnnxError> {
            iface.metadata.iter().find(|(key, _)| key == &format!("{KEY}{k}")).map(|(_, v)| v.clone()).ok_or_else(
                || OnnxError::Convention { path: p.clone(), message: format!("not a twinsync actor: no {KEY}{k}") },
            )
        };
        let bad = |k: &str| OnnxError::Convention { path: p.clone(), message: format!("{KEY}{k} is malformed") };
        let num = |k: &str| get(k)?.parse::<u32>().map_err(|_| bad(k));
        let space = ActionSpace {
            w_min: num("w_min")?,
            w_max: num("w_max")?,
            n_min: num("n_min")?,
            interdependent: get("interdependent")?.parse().map_err(|_| bad("interdependent"))?,
        };
        let bound_deg2: f64 = get("bound_deg2")?.parse().map_err(|_| bad("bound_deg2"))?;
        if iface.output_width != 2 || space.w_min > space.w_max || !bound_deg2.is_finite() || bound_deg2 <= 0.0 {
            return Err(OnnxError::Convention { path: p, message: "not a 2-output actor with a valid space".into() });
        }
        let plan = onnx::load(path, 1, iface.input_width)?;
        Ok(Self { plan, space, bound_deg2, state_dim: iface.input_width, failures: 0 })
    }

    /// The plan after a segment error of `error_deg2` (scalar-state actors).
    pub fn plan(&mut self, error_deg2: f64) -> SegmentPlan {
        self.plan_for_state(&[normalise_state(error_deg2, self.bound_deg2)])
    }

    /// The plan for a state; a state of the wrong size or a failed run gives the safe plan
    /// (shortest segment, every sample) and is counted.
    pub fn plan_for_state(&mut self, state: &[f32]) -> SegmentPlan {
        let safe = self.space.decode([f32::NAN, f32::NAN]);
        if state.len() != self.state_dim {
            self.failures += 1;
            return safe;
        }
        match onnx::run(&self.plan, state.to_vec(), 1, self.state_dim) {
            Ok(a) if a.len() == 2 => self.space.decode([a[0], a[1]]),
            _ => {
                self.failures += 1;
                safe
            }
        }
    }

    /// Runs that failed (and gave the safe plan).
    pub fn failures(&self) -> u64 {
        self.failures
    }

    /// The action space.
    pub fn space(&self) -> ActionSpace {
        self.space
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rl::kctd3::{KcTd3, KcTd3Config};

    #[test]
    fn the_exported_actor_plans_like_the_checkpoint() {
        let cfg = KcTd3Config { hidden: 16, seed: 5, ..KcTd3Config::default() };
        let agent = KcTd3::new(cfg.clone()).expect("networks");
        let space = ActionSpace { w_min: 50, w_max: 100, n_min: 2, interdependent: true };
        let ck = Checkpoint::of(&agent, &cfg, space, 0.06).expect("checkpoint");
        let path = std::env::temp_dir().join(format!("agent-actor-{}.onnx", std::process::id()));
        export(&ck, &path).expect("export");
        let mut actor = OnnxActor::load(&path).expect("load");
        assert_eq!(actor.space(), space);
        let mut distinct = std::collections::HashSet::new();
        for e in [0.0, 0.003, 0.02, 0.06, 0.1, 0.3, 1.0, 10.0] {
            let p = actor.plan(e);
            assert_eq!(p, ck.plan(e), "error {e}");
            distinct.insert((p.segment_len_slots, p.samples_per_segment));
        }
        assert!(distinct.len() > 1, "the head is not constant: {distinct:?}");
        assert_eq!(actor.failures(), 0);
        assert_eq!(actor.plan_for_state(&[0.1, 0.2]), space.decode([f32::NAN, f32::NAN]), "wrong size: safe plan");
        assert_eq!(actor.failures(), 1);
    }

    #[test]
    fn a_model_without_actor_metadata_is_refused() {
        let path = std::env::temp_dir().join(format!("agent-not-actor-{}.onnx", std::process::id()));
        let layers = vec![(vec![vec![1.0f32], vec![2.0]], vec![0.0, 0.0])];
        onnx::write_dense(&path, &layers, "x", "y", &[]).expect("write");
        let err = OnnxActor::load(&path).expect_err("refused");
        assert!(err.to_string().contains("not a twinsync actor"), "{err}");
    }
}
