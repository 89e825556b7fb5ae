//! Writes a trained actor (a [`Checkpoint`]) as the ONNX file [`crate::policy::onnx_actor`] runs.

use crate::rl::checkpoint::Checkpoint;
use codesign::onnx::{self, OnnxError};
use std::path::Path;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::policy::action::ActionSpace;
    use crate::policy::onnx_actor::OnnxActor;
    use crate::rl::kctd3::{KcTd3, KcTd3Config};

    #[test]
    fn the_exported_actor_plans_like_the_checkpoint() {
        let cfg = KcTd3Config { hidden: 16, seed: 5, ..KcTd3Config::default() };
        let agent = KcTd3::new(cfg.clone()).expect("networks");
        let space = ActionSpace { w_min: 50, w_max: 100, n_min: 2, interdependent: true };
        let ck = Checkpoint::of(&agent, &cfg, space, 0.06).expect("checkpoint");
        let tmp = tempfile::tempdir().expect("temp dir");
        let path = tmp.path().join("actor.onnx");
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
}
