//! The trained actor as an ONNX file, run by tract for the live agent: the dense network with its
//! tanh/sigmoid action head, and in the model's metadata everything needed to turn its output into
//! a segment plan (action space, the bound the state is normalised by). Written by
//! `agent::rl::actor_export` (feature `train`).

use crate::policy::action::{normalise_state, ActionSpace};
use codesign::onnx::{self, OnnxError};
use codesign::sampling::SegmentPlan;
use std::path::Path;

/// Metadata key prefix of the actor's settings.
const KEY: &str = "twinsync.actor.";

/// An exported actor loaded into tract.
#[derive(Debug, Clone)]
pub struct OnnxActor {
    runner: onnx::Runner,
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
        let runner = onnx::Runner::new(&plan, 1, iface.input_width)
            .map_err(|e| OnnxError::Tract { path: p.clone(), message: e.to_string() })?;
        Ok(Self { runner, space, bound_deg2, state_dim: iface.input_width, failures: 0 })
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
        match self.runner.run(|x| x.copy_from_slice(state), |a| (a.len() == 2).then(|| [a[0], a[1]])) {
            Ok(Some(a)) => self.space.decode(a),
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

    /// The bound the state is normalised by (the constraint it was trained for), deg^2.
    pub fn bound_deg2(&self) -> f64 {
        self.bound_deg2
    }

    /// The action space.
    pub fn space(&self) -> ActionSpace {
        self.space
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_model_without_actor_metadata_is_refused() {
        let tmp = tempfile::tempdir().expect("temp dir");
        let path = tmp.path().join("not-actor.onnx");
        let layers = vec![(vec![vec![1.0f32], vec![2.0]], vec![0.0, 0.0])];
        onnx::write_dense(&path, &layers, "x", "y", &[]).expect("write");
        let err = OnnxActor::load(&path).expect_err("refused");
        assert!(err.to_string().contains("not a twinsync actor"), "{err}");
    }

    /// Fuzz find 10 (onnx_model, CI's smoke on 2026-12-20), the actors' half (the predictor's
    /// is in codesign::onnx): a graph output that no node makes panicked inside tract-onnx's
    /// loader. The shipped actor with its output renamed is refused by both actor loaders.
    #[test]
    fn an_actor_whose_output_no_node_makes_is_refused_not_a_panic() {
        use prost::Message;
        let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/kc-td3-actor-star-bound-1_8.onnx");
        let bytes = std::fs::read(&shipped).expect("the shipped actor");
        let mut model = tract_onnx::pb::ModelProto::decode(bytes.as_slice()).expect("an ONNX model");
        let graph = model.graph.as_mut().expect("a graph");
        graph.output[0].name = "nowhere".into();
        let tmp = tempfile::tempdir().expect("temp dir");
        let path = tmp.path().join("dangling-output.onnx");
        std::fs::write(&path, model.encode_to_vec()).expect("write");
        let err = OnnxActor::load(&path).expect_err("refused");
        assert!(err.to_string().contains("`nowhere` is made by no node"), "{err}");
        assert!(crate::policy::event_actor::EventActor::load(&path).is_err());
    }

    #[test]
    fn the_shipped_actors_load_and_plan_inside_their_space() {
        for name in ["kc-td3-actor-star-bound-1_8.onnx", "kc-td3-actor-star-bound-7_16.onnx"] {
            let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models").join(name);
            let mut actor = OnnxActor::load(&path).expect("shipped actor");
            let s = actor.space();
            for e in [0.0, 0.01, 0.1, 1.0] {
                let p = actor.plan(e);
                assert!((s.w_min..=s.w_max).contains(&p.segment_len_slots), "{name}: {p:?}");
                assert!(p.samples_per_segment >= s.n_min.min(p.segment_len_slots), "{name}: {p:?}");
            }
            assert_eq!(actor.failures(), 0);
        }
    }
}
