//! Every model shipped in `models/` still does what `models/provenance.json` records of it
//! (`agent::shipped_figures`): each loads in tract, and run in the offline environment on the
//! session it names it gives the committed load and average error. A changed model,
//! environment or runtime shows here. The figures are committed with the models and only
//! `cargo run -p agent --example record_model_figures` re-records them, after a deliberate
//! change: nothing in the test writes them.

use agent::shipped_figures::{figures, models};
use serde_json::Value;

#[test]
fn every_shipped_model_reaches_its_recorded_figures() {
    let path = models().join("provenance.json");
    let now = figures();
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
    // and no model is shipped without being checked
    for e in std::fs::read_dir(models()).expect("models/").flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        if name.ends_with(".onnx") {
            assert!(now.get(&name).is_some(), "{name} is shipped and has no figures checked");
        }
    }
}
