//! `n-sweep`: does the twin gain from more data? At fixed W, every predictor's per-segment error
//! for each n, with the paired change against every smaller n (`agent::more_data`), on star
//! sessions that no predictor was tuned or trained on (the MLP was trained on seeds 101 and up).
//! `tools/bench/n-sweep.sh` runs it for docs/results.md.

use agent::env::EnvConfig;
use agent::more_data::{sweep_n, NPoint};
use clap::Parser;
use codesign::channel::{ChannelConfig, DelayModel, LossModel};
use codesign::onnx_predictor::OnnxPredictor;
use codesign::predict::{Hold, KalmanCa, LinearExtrapolation};
use codesign::twin::TwinConfig;
use codesign::JOINTS;
use std::path::PathBuf;
use std::sync::Arc;

/// Error against samples per segment, per predictor.
#[derive(Debug, Parser)]
#[command(name = "n-sweep", version, about)]
struct Cli {
    /// Star sessions (seeds), comma-separated; `none` for the recordings alone.
    #[arg(long, default_value = "1,2,3")]
    seeds: String,
    /// Recordings too (`PATH` or `PATH@SCALE`, as `agent eval --held-out-trajectory`).
    #[arg(long)]
    trajectory: Vec<String>,
    /// Length of each session, s.
    #[arg(long, default_value_t = 10.0)]
    duration_s: f64,
    /// Segment lengths, slots.
    #[arg(long, value_delimiter = ',', default_value = "50,75,100")]
    w: Vec<u32>,
    /// Samples per segment, `w` for W itself (every reading); those above W are left out.
    #[arg(long, value_delimiter = ',', default_value = "2,3,5,10,25,w")]
    n: Vec<String>,
    /// One-way delay each way, ms (D_max equals it).
    #[arg(long, default_value_t = 50.0)]
    delay_ms: f64,
    /// The ONNX predictor (the `mlp` rows).
    #[arg(long, default_value = "models/mlp-predictor.onnx")]
    model: PathBuf,
    /// Start the Kalman filter from `KalmanCa::every_slot` (the twin's default before 2026-12-21)
    /// instead of the twin's default (the `--kalman-*` settings below override either).
    #[arg(long)]
    kalman_every_slot: bool,
    /// The Kalman filter's white-jerk spectral density, rad^2/s^5 (default: the twin's).
    #[arg(long)]
    kalman_jerk_psd: Option<f64>,
    /// The Kalman filter's measurement noise, rad (default: the twin's).
    #[arg(long)]
    kalman_r_rad: Option<f64>,
    /// The Kalman filter's extrapolated acceleration fade, 1/s (default: the twin's).
    #[arg(long)]
    kalman_fade: Option<f64>,
    /// The Kalman filter's window, slots (default: the twin's).
    #[arg(long)]
    kalman_window: Option<usize>,
    /// The Kalman filter takes only the received readings as measurements (true) or every
    /// rebuilt slot (false) (default: the twin's).
    #[arg(long)]
    kalman_readings_only: Option<bool>,
    /// Only these predictors (hold, linear, kalman, mlp), comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "hold,linear,kalman,mlp")]
    only: Vec<String>,
    /// Write the sweep as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
}

fn main() -> anyhow::Result<()> {
    agent::pipe::end_quietly_when_the_reader_goes();
    let cli = Cli::parse();
    let seeds: Vec<u64> = if cli.seeds == "none" {
        Vec::new()
    } else {
        cli.seeds
            .split(',')
            .map(|s| s.trim().parse().map_err(|_| anyhow::anyhow!("--seeds: {s:?} is not a seed")))
            .collect::<Result<_, _>>()?
    };
    anyhow::ensure!(!seeds.is_empty() || !cli.trajectory.is_empty(), "no sessions: give --seeds or --trajectory");
    let mut sessions: Vec<Arc<[[f64; JOINTS]]>> =
        seeds.iter().map(|&s| agent::trajectory::star(s, cli.duration_s).map(|t| t.q)).collect::<Result<_, _>>()?;
    for spec in &cli.trajectory {
        sessions.push(agent::trajectory::from_spec(spec, 1)?.q);
    }
    let d_max = cli.delay_ms.ceil().max(1.0) as u32;
    let channel = ChannelConfig {
        forward: DelayModel::Constant { ms: cli.delay_ms },
        feedback: DelayModel::Constant { ms: cli.delay_ms },
        d_max_slots: d_max,
        loss: LossModel::None,
        feedback_loss: LossModel::None,
    };
    let env = EnvConfig::new(channel, TwinConfig::default(), seeds.first().copied().unwrap_or(1));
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
    let d = if cli.kalman_every_slot { KalmanCa::every_slot() } else { KalmanCa::default() };
    let kalman = KalmanCa {
        window: cli.kalman_window.unwrap_or(d.window),
        jerk_psd: cli.kalman_jerk_psd.unwrap_or(d.jerk_psd),
        r_rad: cli.kalman_r_rad.unwrap_or(d.r_rad),
        accel_fade_per_s: cli.kalman_fade.unwrap_or(d.accel_fade_per_s),
        readings_only: cli.kalman_readings_only.unwrap_or(d.readings_only),
    };
    // each n a count, or None for W itself
    let n_or_w: Vec<Option<u32>> = cli
        .n
        .iter()
        .map(|n| match n.as_str() {
            "w" => Ok(None),
            _ => n.parse().map(Some).map_err(|_| anyhow::anyhow!("--n: {n:?} is neither a count nor w")),
        })
        .collect::<Result<_, _>>()?;
    let ns = |w: u32| -> Vec<u32> { n_or_w.iter().map(|n| n.unwrap_or(w)).collect() };
    let wanted = |name: &str| cli.only.iter().any(|o| o == name);
    if wanted("hold") {
        run("hold", &|w| sweep_n(&sessions, &env, &Hold, w, &ns(w)));
    }
    if wanted("linear") {
        run("linear", &|w| sweep_n(&sessions, &env, &LinearExtrapolation::default(), w, &ns(w)));
    }
    if wanted("kalman") {
        run("kalman", &|w| sweep_n(&sessions, &env, &kalman, w, &ns(w)));
    }
    if wanted("mlp") {
        run("mlp", &|w| sweep_n(&sessions, &env, &mlp, w, &ns(w)));
    }
    println!(
        "(↑: larger than at a smaller n by more than {} standard errors, paired over segments)",
        agent::stats::GROWTH_Z
    );
    if let Some(path) = &cli.json {
        let doc = serde_json::json!({
            "seeds": seeds,
            "trajectories": cli.trajectory,
            "duration_s": cli.duration_s,
            "delay_ms": cli.delay_ms,
            "model": cli.model,
            "kalman": { "window": kalman.window, "jerk_psd": kalman.jerk_psd, "r_rad": kalman.r_rad,
                        "accel_fade_per_s": kalman.accel_fade_per_s, "readings_only": kalman.readings_only },
            "growth_z": agent::stats::GROWTH_Z,
            "sweeps": rows,
        });
        std::fs::write(path, serde_json::to_string_pretty(&doc)?)?;
    }
    Ok(())
}
