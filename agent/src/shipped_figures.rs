//! The figures every model shipped in `models/` is recorded with in `models/provenance.json`:
//! each loaded in tract and run in the offline environment on the session it names (the star,
//! its seed, 50 ms each way, D_max 50 ms): its load and average error (the event actor: over its
//! 100 ms periods, errors over 50 ms windows as the deadband's). The test `shipped_models` holds
//! the models to the committed figures; only `cargo run -p agent --example record_model_figures`
//! writes them, after a deliberate change (CI never runs it).

use crate::env::{CodesignEnv, EnvConfig};
use crate::event_env::{run_event_policy, EventTask};
use crate::policy::event_actor::EventActor;
use crate::policy::onnx_actor::OnnxActor;
use codesign::channel::ChannelConfig;
use codesign::onnx_predictor::OnnxPredictor;
use codesign::predict::{KalmanCa, Predictor};
use codesign::twin::TwinConfig;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// The shipped models' folder.
pub fn models() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../models")
}

fn config(seed: u64) -> EnvConfig {
    let channel = ChannelConfig::table2();
    EnvConfig::new(channel, TwinConfig::default(), seed)
}

/// (load, average error deg^2, segments) of `plan` on the star session `seed`, `seconds` long.
fn run<P: Predictor>(
    seed: u64,
    seconds: f64,
    predictor: P,
    plan: &mut dyn FnMut(f64) -> codesign::sampling::SegmentPlan,
) -> (f64, f64, usize) {
    let traj = crate::trajectory::star(seed, seconds).expect("the star session");
    let mut env = CodesignEnv::new(traj.q.clone(), config(seed), predictor);
    let (mut load, mut err, mut n, mut obs) = (0.0, 0.0, 0usize, 0.0);
    while !env.done() {
        let r = env.step(plan(obs));
        obs = r.observation;
        load += r.segment.plan.load();
        if r.cost.is_finite() {
            err += r.cost;
            n += 1;
        }
    }
    (load / n.max(1) as f64, err / n.max(1) as f64, n)
}

/// Every shipped model's figures now, by file name.
pub fn figures() -> Value {
    let mut out = serde_json::Map::new();
    for name in ["kc-td3-actor-star-bound-1_8.onnx", "kc-td3-actor-star-bound-7_16.onnx"] {
        let mut actor = OnnxActor::load(&models().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let bound = actor.bound_deg2();
        let (load, err, segments) = run(1, 10.0, KalmanCa::default(), &mut |e| actor.plan(e));
        out.insert(
            name.into(),
            json!({"session": "star, seed 1, 10 s, 50 ms each way, no loss, Kalman twin (the default, fed the readings only)", "bound_deg2": bound,
                   "load": load, "avg_error_deg2": err, "segments": segments}),
        );
    }
    let name = "event-triggered-actor-star-bound-1_8.onnx";
    let mut actor = EventActor::load(&models().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    let bound = actor.bound_deg2();
    let traj = crate::trajectory::star(1, 10.0).expect("the star session");
    let task = EventTask { space: actor.space(), bound_deg2: bound, window: 50 };
    let (o, periods) = run_event_policy(&traj.q, &config(1), &KalmanCa::default(), task, &[], |s| actor.output(s));
    out.insert(
        name.into(),
        json!({"session": "star, seed 1, 10 s, 50 ms each way, no loss, Kalman twin (the default, fed the readings only), 50-slot windows",
               "bound_deg2": bound, "load": o.load, "avg_error_deg2": o.avg_error_deg2, "segments": periods.len()}),
    );
    let mlp = OnnxPredictor::load(&models().join("mlp-predictor.onnx")).expect("the MLP predictor");
    let (load, err, segments) =
        run(2, 10.0, mlp, &mut |_| codesign::sampling::SegmentPlan { segment_len_slots: 100, samples_per_segment: 5 });
    out.insert(
        "mlp-predictor.onnx".into(),
        json!({"session": "star, seed 2, 10 s, 50 ms each way, no loss, fixed W = 100, n = 5", "load": load,
               "avg_error_deg2": err, "segments": segments}),
    );
    Value::Object(out)
}
