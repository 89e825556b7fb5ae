//! The learned event-triggered sender's actor as an ONNX file, run by tract: the same dense
//! network and tanh/sigmoid head as the segment actor ([`codesign::onnx::actor_to_onnx`]), with its
//! own kind and, in the metadata, the [`EventSpace`] and bound that turn its output into a
//! threshold and copies. A segment actor is refused here, and this one by the segment actor's
//! loader, by their kinds.

use crate::policy::event_trigger::{EventAction, EventSpace, EVENT_STATE_DIM};
use codesign::onnx::{self, DenseLayer, OnnxError};
use std::path::Path;

/// The model kind in the metadata.
pub const EVENT_ACTOR_KIND: &str = "event-triggered-actor";
const KEY: &str = "twinsync.event.";

/// Writes an event actor: `layers` (input first, [`EVENT_STATE_DIM`] inputs, 2 outputs), the
/// space its output decodes in and the bound its state is normalised by.
pub fn export(layers: &[DenseLayer], space: &EventSpace, bound_deg2: f64, path: &Path) -> Result<(), OnnxError> {
    let meta = [
        ("twinsync.kind", EVENT_ACTOR_KIND.to_string()),
        ("twinsync.event.period_slots", space.period_slots.to_string()),
        ("twinsync.event.threshold_min_deg", space.threshold_min_deg.to_string()),
        ("twinsync.event.threshold_max_deg", space.threshold_max_deg.to_string()),
        ("twinsync.event.max_copies", space.max_copies.to_string()),
        ("twinsync.event.heartbeat_slots", space.heartbeat_slots.to_string()),
        ("twinsync.event.bound_deg2", bound_deg2.to_string()),
        (
            "twinsync.convention",
            "state (once a period): the device's mirror error over bound_deg2 (capped at 10), 10 x the \
             measured loss, the arm's speed over 30 deg/s, 10 x the readings sent per slot; action[0] in \
             [-1, 1] is the trigger threshold on a log scale from threshold_min_deg to threshold_max_deg; \
             action[1] in [0, 1] is the copies per trigger, 1 to max_copies; a heartbeat every \
             heartbeat_slots while loss is measured"
                .to_string(),
        ),
    ];
    crate::atomic_file::write(path, onnx::actor_to_onnx(layers, &meta))
        .map_err(|e| OnnxError::Io { path: path.display().to_string(), message: e.to_string() })
}

/// A loaded event actor.
#[derive(Debug, Clone)]
pub struct EventActor {
    runner: onnx::Runner,
    space: EventSpace,
    bound_deg2: f64,
    failures: u64,
}

impl EventActor {
    /// Loads an actor written by [`export`]; any other model is refused with what is missing.
    pub fn load(path: &Path) -> Result<Self, OnnxError> {
        let iface = onnx::interface(path)?;
        let p = path.display().to_string();
        let convention = |message: String| OnnxError::Convention { path: p.clone(), message };
        let get = |k: &str| -> Result<&str, OnnxError> {
            iface
                .metadata
                .iter()
                .find(|(key, _)| key == k)
                .map(|(_, v)| v.as_str())
                .ok_or_else(|| convention(format!("not a twinsync event-triggered actor: no {k}")))
        };
        if get("twinsync.kind")? != EVENT_ACTOR_KIND {
            return Err(convention(format!("twinsync.kind is not {EVENT_ACTOR_KIND}")));
        }
        fn num<T: std::str::FromStr>(v: &str) -> Option<T> {
            v.parse().ok()
        }
        let field = |k: &str| -> Result<&str, OnnxError> { get(&format!("{KEY}{k}")) };
        let bad = |k: &str| convention(format!("{KEY}{k} is malformed"));
        let space = EventSpace {
            period_slots: num(field("period_slots")?).ok_or_else(|| bad("period_slots"))?,
            threshold_min_deg: num(field("threshold_min_deg")?).ok_or_else(|| bad("threshold_min_deg"))?,
            threshold_max_deg: num(field("threshold_max_deg")?).ok_or_else(|| bad("threshold_max_deg"))?,
            max_copies: num(field("max_copies")?).ok_or_else(|| bad("max_copies"))?,
            heartbeat_slots: num(field("heartbeat_slots")?).ok_or_else(|| bad("heartbeat_slots"))?,
        };
        let bound_deg2: f64 = num(field("bound_deg2")?).ok_or_else(|| bad("bound_deg2"))?;
        let positive = |x: f64| x.is_finite() && x > 0.0;
        if iface.input_width != EVENT_STATE_DIM
            || iface.output_width != 2
            || space.period_slots == 0
            || !(1..=16).contains(&space.max_copies)
            || !positive(space.threshold_min_deg)
            || !positive(space.threshold_max_deg)
            || space.threshold_min_deg > space.threshold_max_deg
            || !positive(bound_deg2)
        {
            return Err(convention(format!(
                "not a {EVENT_STATE_DIM}-input, 2-output event actor with a valid space and bound"
            )));
        }
        let plan = onnx::load(path, 1, EVENT_STATE_DIM)?;
        let runner = onnx::Runner::new(&plan, 1, EVENT_STATE_DIM)
            .map_err(|e| OnnxError::Tract { path: p.clone(), message: e.to_string() })?;
        Ok(Self { runner, space, bound_deg2, failures: 0 })
    }

    /// The normalised output for `state`; a failed run gives NaNs, which decode to the safe end
    /// (finest threshold, most copies), and is counted.
    pub fn output(&mut self, state: &[f32; EVENT_STATE_DIM]) -> [f32; 2] {
        match self.runner.run(|x| x.copy_from_slice(state), |a| (a.len() == 2).then(|| [a[0], a[1]])) {
            Ok(Some(a)) => a,
            _ => {
                self.failures += 1;
                [f32::NAN, f32::NAN]
            }
        }
    }

    /// The next period's knobs for `state`.
    pub fn act(&mut self, state: &[f32; EVENT_STATE_DIM]) -> EventAction {
        let a = self.output(state);
        self.space.decode(a)
    }

    /// Runs that failed.
    pub fn failures(&self) -> u64 {
        self.failures
    }

    /// The space its output decodes in.
    pub fn space(&self) -> EventSpace {
        self.space
    }

    /// The bound its state is normalised by (the constraint it was trained for), deg^2.
    pub fn bound_deg2(&self) -> f64 {
        self.bound_deg2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layers() -> Vec<DenseLayer> {
        // 4 -> 3 -> 2, weights that make the two outputs depend on the state
        let w1 = vec![vec![1.0, -0.5, 0.2, 0.0], vec![0.0, 1.0, 0.0, 0.3], vec![-1.0, 0.0, 0.5, 0.1]];
        let w2 = vec![vec![0.7, -0.2, 0.4], vec![-0.3, 0.9, 0.1]];
        vec![(w1, vec![0.1, 0.0, -0.1]), (w2, vec![0.0, 0.2])]
    }

    fn by_hand(state: &[f32; EVENT_STATE_DIM]) -> [f32; 2] {
        let mut x = state.to_vec();
        let l = layers();
        for (i, (w, b)) in l.iter().enumerate() {
            let mut y: Vec<f32> =
                w.iter().zip(b).map(|(r, bias)| r.iter().zip(&x).map(|(a, v)| a * v).sum::<f32>() + bias).collect();
            if i + 1 < l.len() {
                y.iter_mut().for_each(|v| *v = v.max(0.0));
            }
            x = y;
        }
        [x[0].tanh(), 1.0 / (1.0 + (-x[1]).exp())]
    }

    #[test]
    fn an_exported_actor_runs_in_tract_as_written() {
        let dir = std::env::temp_dir().join(format!("event-actor-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let path = dir.join("a.onnx");
        let space = EventSpace { max_copies: 3, ..EventSpace::default() };
        export(&layers(), &space, 0.02, &path).expect("export");
        let mut actor = EventActor::load(&path).expect("loads");
        assert_eq!(actor.space(), space);
        assert_eq!(actor.bound_deg2(), 0.02);
        for s in [[0.0, 0.0, 0.0, 0.0], [1.0, 0.5, 2.0, 0.1], [10.0, 10.0, 0.3, 3.0]] {
            let (got, want) = (actor.output(&s), by_hand(&s));
            assert!((got[0] - want[0]).abs() < 1e-5 && (got[1] - want[1]).abs() < 1e-5, "{got:?} vs {want:?}");
            assert_eq!(actor.act(&s), space.decode(actor.output(&s)));
        }
        assert_eq!(actor.failures(), 0);
        // a segment actor is not an event actor, and the other way round
        assert!(crate::policy::onnx_actor::OnnxActor::load(&path).is_err());
        let seg = dir.join("seg.onnx");
        std::fs::write(&seg, onnx::actor_to_onnx(&layers(), &[("twinsync.kind", "kc-td3-actor".into())]))
            .expect("write");
        let err = EventActor::load(&seg).expect_err("refused");
        assert!(err.to_string().contains("event-triggered-actor"), "{err}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
