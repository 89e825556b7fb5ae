//! Re-records every shipped model's figures into `models/provenance.json`
//! (`agent::shipped_figures`), after a deliberate change of a model, the environment or the
//! runtime; the `shipped_models` test then holds the models to them. Run by
//! `tools/bench/shipped-actors.sh`, never by CI.

use serde_json::{json, Value};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = agent::shipped_figures::models().join("provenance.json");
    let mut p: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap_or("{}".into()))?;
    if !p.is_object() {
        p = json!({});
    }
    for (k, v) in agent::shipped_figures::figures().as_object().into_iter().flatten() {
        p[k]["figures"] = v.clone();
        println!("{k}: {v}");
    }
    std::fs::write(&path, serde_json::to_string_pretty(&p)? + "\n")?;
    println!("written: {}", path.display());
    Ok(())
}
