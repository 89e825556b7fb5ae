//! An ONNX file as the live agent (its actor, the segment policy's or the learned
//! event-triggered sender's) and the twin (its MLP predictor) load it: any
//! bytes, written to a file in the temporary folder as the loaders read files, removed after
//! each input. Nothing may panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = std::env::temp_dir().join(format!("twinsync-fuzz-{}.onnx", std::process::id()));
    if std::fs::write(&path, data).is_err() {
        return;
    }
    let _ = agent::policy::onnx_actor::OnnxActor::load(&path);
    if let Ok(mut actor) = agent::policy::event_actor::EventActor::load(&path) {
        let _ = actor.act(&[0.5; agent::policy::event_trigger::EVENT_STATE_DIM]);
    }
    let _ = codesign::onnx_predictor::OnnxPredictor::load(&path);
    let _ = std::fs::remove_file(&path);
});
