//! `n-sweep`: does the twin gain from more data? At fixed W, every predictor's per-segment error
//! for each n, with the paired change against every smaller n (`agent::more_data`), on star
//! sessions that no predictor was tuned or trained on (the MLP was trained on seeds 101 and up).
//! `tools/bench/n-sweep.sh` runs it for docs/results.md.

use agent::codesign::channel::{ChannelConfig, DelayModel, LossModel};
use agent::codesign::onnx_predictor::OnnxPredictor;
use agent::codesign::predict::{Hold, KalmanCa, LinearExtrapolation};
use agent::codesign::twin::TwinConfig;
use agent::codesign::JOINTS;
use agent::env::EnvConfig;
use agent::more_data::{sweep_n, NPoint};
use clap::Parser;
use std::path::PathBuf;
use std::sync::Arc;

/// Error against samples per segment, per predictor.
#[derive(Debug, Parser)]
#[command(name = "n-sweep", version, about)]
struct Cli {
    /// Star sessions (seeds), comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "1,2,3")]
    seeds: Vec<u64>,
    /// Length of each session, s.
    #[arg(long, default_value_t = 10.0)]
    duration_s: f64,
    /// Segment lengths, slots.
    #[arg(long, value_delimiter = ',', default_value = "50,75,100")]
    w: Vec<u32>,
    /// Samples per segment (those above W are left out).
    #[arg(long, value_delimiter = ',', default_value = "2,3,5,10,25,50,75,100")]
    n: Vec<u32>,
    /// One-way delay each way, ms (D_max equals it).
    #[arg(long, default_value_t = 50.0)]
    delay_ms: f64,
    /// The ONNX predictor (the `mlp` rows).
    #[arg(long, default_value = "models/mlp-predictor.onnx")]
    model: PathBuf,
    /// Write the sweep as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
}

fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    let sessions: Vec<Arc<[[f64; JOINTS]]>> =
        cli.seeds.iter().map(|&s| agent::trajectory::star(s, cli.duration_s).map(|t| t.q)).collect::<Result<_, _>>()?;
    let d_max = cli.delay_ms.ceil().max(1.0) as u32;
    let channel = ChannelConfig {
        forward: DelayModel::Constant { ms: cli.delay_ms },
        feedback: DelayModel::Constant { ms: cli.delay_ms },
        d_max_slots: d_max,
        loss: LossModel::None,
        feedback_loss: LossModel::None,
    };
    let env = EnvConfig::new(channel, TwinConfig::default(), cli.seeds.first().copied().unwrap_or(1));
    let mlp = OnnxPredictor::load(&cli.model)?;
    let mut rows = Vec::new();
    let mut run = |name: &str, f: &dyn Fn(u32) -> Vec<NPoint>| {
        for &w in &cli.w {
            let points = f(w);
            let line: Vec<String> = points
                .iter()
                .map(|p| format!("n{}:{:.4}{}", p.n, p.avg_error_deg2, if p.grows { "↑" } else { "" }))
                .collect();
            println!("{name:<8} W = {w:>3}: {}", line.join(" "));
            rows.push(serde_json::json!({ "predictor": name, "w": w, "points": points }));
        }
    };
    run("hold", &|w| sweep_n(&sessions, &env, &Hold, w, &cli.n));
    run("linear", &|w| sweep_n(&sessions, &env, &LinearExtrapolation::default(), w, &cli.n));
    run("kalman", &|w| sweep_n(&sessions, &env, &KalmanCa::default(), w, &cli.n));
    run("mlp", &|w| sweep_n(&sessions, &env, &mlp, w, &cli.n));
    println!(
        "(↑: larger than at a smaller n by more than {} standard errors, paired over segments)",
        agent::stats::GROWTH_Z
    );
    if let Some(path) = &cli.json {
        let doc = serde_json::json!({
            "seeds": cli.seeds,
            "duration_s": cli.duration_s,
            "delay_ms": cli.delay_ms,
            "model": cli.model,
            "growth_z": agent::stats::GROWTH_Z,
            "sweeps": rows,
        });
        std::fs::write(path, serde_json::to_string_pretty(&doc)?)?;
    }
    Ok(())
}
