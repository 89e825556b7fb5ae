//! Every model shipped in `models/` still does what `models/provenance.json` records of it: each
//! loads in tract, and run in the offline environment on the session it names (the star, its
//! seed, 50 ms each way, D_max 50 ms) it gives the recorded load and average error (the event
//! actor: over its 100 ms periods, errors over 50 ms windows as the deadband's). A changed
//! model, environment or runtime shows here. To re-record after a deliberate change:
//! `TWINSYNC_RECORD_MODELS=1 cargo test -p agent --test shipped_models`.

use agent::codesign::channel::ChannelConfig;
use agent::codesign::onnx_predictor::OnnxPredictor;
use agent::codesign::predict::{KalmanCa, Predictor};
use agent::codesign::twin::TwinConfig;
use agent::env::{CodesignEnv, EnvConfig};
use agent::event_env::{run_event_policy, EventTask};
use agent::policy::event_actor::EventActor;
use agent::policy::onnx_actor::OnnxActor;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

fn models() -> PathBuf {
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
    plan: &mut dyn FnMut(f64) -> agent::codesign::sampling::SegmentPlan,
) -> (f64, f64, usize) {
    let traj = agent::trajectory::star(seed, seconds).expect("the star session");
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

fn figures() -> Value {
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
    let traj = agent::trajectory::star(1, 10.0).expect("the star session");
    let task = EventTask { space: actor.space(), bound_deg2: bound, window: 50 };
    let (o, periods) = run_event_policy(&traj.q, &config(1), &KalmanCa::default(), task, &[], |s| actor.output(s));
    out.insert(
        name.into(),
        json!({"session": "star, seed 1, 10 s, 50 ms each way, no loss, Kalman twin (the default, fed the readings only), 50-slot windows",
               "bound_deg2": bound, "load": o.load, "avg_error_deg2": o.avg_error_deg2, "segments": periods.len()}),
    );
    let mlp = OnnxPredictor::load(&models().join("mlp-predictor.onnx")).expect("the MLP predictor");
    let (load, err, segments) = run(2, 10.0, mlp, &mut |_| agent::codesign::sampling::SegmentPlan {
        segment_len_slots: 100,
        samples_per_segment: 5,
    });
    out.insert(
        "mlp-predictor.onnx".into(),
        json!({"session": "star, seed 2, 10 s, 50 ms each way, no loss, fixed W = 100, n = 5", "load": load,
               "avg_error_deg2": err, "segments": segments}),
    );
    Value::Object(out)
}

#[test]
fn every_shipped_model_reaches_its_recorded_figures() {
    let path = models().join("provenance.json");
    let now = figures();
    if std::env::var_os("TWINSYNC_RECORD_MODELS").is_some() {
        let mut p: Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap_or("{}".into())).unwrap_or(json!({}));
        for (k, v) in now.as_object().into_iter().flatten() {
            p[k]["figures"] = v.clone();
        }
        std::fs::write(&path, serde_json::to_string_pretty(&p).expect("json") + "\n").expect("write provenance");
        return;
    }
    let recorded: Value = serde_json::from_str(&std::fs::read_to_string(&path).expect("models/provenance.json"))
        .expect("provenance is JSON");
    for (name, fig) in now.as_object().into_iter().flatten() {
        let rec = &recorded[name];
        assert!(rec["made_by"].as_str().is_some_and(|c| !c.is_empty()), "{name}: no command recorded");
        assert!(rec["seed"].as_u64().is_some(), "{name}: no seed recorded");
        for k in ["load", "avg_error_deg2"] {
            let (a, b) = (fig[k].as_f64().unwrap_or(f64::NAN), rec["figures"][k].as_f64().unwrap_or(f64::NAN));
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-12), "{name}: {k} {a} now, {b} recorded");
        }
        assert_eq!(fig["segments"], rec["figures"]["segments"], "{name}");
    }
}
