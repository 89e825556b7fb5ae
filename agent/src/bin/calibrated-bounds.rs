//! `calibrated-bounds`: the self-calibrating sender on the held-out families, told its bound
//! the two ways a user gives it: as a fraction of the session's Baseline, which it measures as
//! the session goes (`BoundSpec::BaselineFraction`, the live `bound-fraction`), and as one
//! absolute bound in deg² for every session (`BoundSpec::Deg2`). `agent eval --calibrated` tells
//! it the deg² of each session's own Baseline, known only once the session is over; this is the
//! sender as it runs. Its parameters are the defaults `calibration-grid` chose on star seeds 1–10;
//! nothing here chooses any.
//!
//! The sessions are `agent eval`'s held-out ones (star seeds 1001–1010 at each speed, the shared
//! recordings), each on its own seed's channel (50 ms each way, D_max 50), so a row's session and
//! Baseline are those of `docs/data/calibrated-held-out*.json`, whose oracle loads
//! `tools/bench/calibrated_bounds_table.py` joins (and checks the Baselines agree).

use agent::baselines;
use agent::env::EnvConfig;
use agent::policy::calibrate::CalibrationConfig;
use agent::policy::calibrate_bank::BankConfig;
use agent::policy::calibrate_bound::BoundSpec;
use clap::Parser;
use codesign::channel::{ChannelConfig, DelayModel, LossModel};
use codesign::predict::KalmanCa;
use codesign::twin::TwinConfig;

/// Runs the sender on the held-out sessions.
#[derive(Debug, Parser)]
#[command(name = "calibrated-bounds", version, about)]
struct Cli {
    /// First held-out star seed.
    #[arg(long, default_value_t = 1001)]
    first_seed: u64,
    /// Held-out star sessions.
    #[arg(long, default_value_t = 10)]
    seeds: u64,
    /// Session length, s.
    #[arg(long, default_value_t = 10.0)]
    duration_s: f64,
    /// Speeds of the star (1: as tuned; 2: strokes and pauses twice as fast).
    #[arg(long = "speed", value_delimiter = ',', default_values_t = [1.0, 2.0])]
    speeds: Vec<f64>,
    /// Recorded trajectories (PATH or PATH@TIME-SCALE), as `agent eval --held-out-trajectory`.
    #[arg(long = "trajectory")]
    trajectories: Vec<String>,
    /// Bounds as fractions of each session's Baseline.
    #[arg(long = "constraint-ratio", value_delimiter = ',', default_values_t = [0.0625, 0.125, 0.4375])]
    ratios: Vec<f64>,
    /// The one absolute bound, deg² (default: the shipped KC-TD3 actor's, 1/8 of star seed 1's
    /// Baseline).
    #[arg(long, default_value_t = 7.008e-2)]
    absolute_bound_deg2: f64,
    /// Loss probability device to twin.
    #[arg(long, default_value_t = 0.0)]
    loss: f64,
    /// Mean burst length of that loss (Gilbert–Elliott); absent: Bernoulli.
    #[arg(long)]
    burst: Option<f64>,
    /// The threshold's controller: `ratio` (the model `e ≈ r θ²`, `policy::calibrate`) or
    /// `bank` (what the twin would have shown at every threshold, `policy::calibrate_bank`).
    #[arg(long, default_value = "ratio", value_parser = ["ratio", "bank"])]
    controller: String,
    /// The bank controller's quantile of a threshold's recent errors, or `mean` (default:
    /// `BankConfig`'s).
    #[arg(long)]
    bank_quantile: Option<String>,
    /// The bank controller's windows of history.
    #[arg(long)]
    bank_history: Option<usize>,
    /// The bank controller's largest aim, times the target.
    #[arg(long)]
    bank_overspend: Option<f64>,
    /// The bank controller's grid steps of rise a window.
    #[arg(long)]
    bank_rise: Option<usize>,
    /// The bank controller's windows of the loss ratio.
    #[arg(long)]
    bank_loss_windows: Option<usize>,
    /// The bank controller's first grid index.
    #[arg(long)]
    bank_start: Option<usize>,
    /// The bank controller's floor tolerance.
    #[arg(long)]
    bank_floor_tolerance: Option<f64>,
    /// The bank controller's quantile on a lossy channel, or `mean`.
    #[arg(long)]
    bank_lossy_quantile: Option<String>,
    /// The bank controller's senders on a lossless channel, whatever the loss measured.
    #[arg(long)]
    bank_lossless: bool,
    /// The bank controller's expected errors scaled by the reported over the bank's figure
    /// (instead of over the expected).
    #[arg(long)]
    bank_loss_ratio: bool,
    /// The bank controller's margin on a lossy channel.
    #[arg(long)]
    bank_lossy_margin: Option<f64>,
    /// The bank controller's margin.
    #[arg(long)]
    bank_margin: Option<f64>,
    /// The bank controller's horizon, windows.
    #[arg(long)]
    bank_horizon: Option<f64>,
    /// Write the rows here (JSON).
    #[arg(long)]
    json: Option<std::path::PathBuf>,
}

/// The evaluation's window (D_max), slots.
const WINDOW: usize = 50;

/// `agent eval`'s channel for a session of seed `seed`.
fn env(c: &Cli, seed: u64) -> EnvConfig {
    let loss = match c.burst {
        _ if c.loss <= 0.0 => LossModel::None,
        Some(b) if b > 1.0 => LossModel::gilbert(c.loss, b),
        _ => LossModel::Bernoulli { p: c.loss },
    };
    let channel = ChannelConfig {
        forward: DelayModel::Constant { ms: 50.0 },
        feedback: DelayModel::Constant { ms: 50.0 },
        d_max_slots: 50,
        loss,
        feedback_loss: LossModel::None,
    };
    EnvConfig::new(channel, TwinConfig::default(), seed)
}

/// The held-out sessions, named as `agent eval` names them: (seed, trajectory, motion family).
fn sessions(c: &Cli) -> anyhow::Result<Vec<(u64, agent::trajectory::Trajectory, String)>> {
    let mut out = Vec::new();
    for seed in c.first_seed..c.first_seed + c.seeds {
        for &speed in &c.speeds {
            let (mut t, motion) = agent::trajectory::star_at_speed(seed, c.duration_s, speed)?;
            t.name = agent::trajectory::at_speed(&t.name, speed);
            out.push((seed, t, motion));
        }
    }
    for spec in &c.trajectories {
        let t = agent::trajectory::from_spec(spec, c.first_seed).map_err(|e| anyhow::anyhow!("--trajectory {e}"))?;
        let path = std::path::Path::new(spec.rsplit_once('@').map_or(spec.as_str(), |(p, _)| p));
        let stem = path.file_stem().map_or_else(|| spec.clone(), |s| s.to_string_lossy().into_owned());
        out.push((c.first_seed, t, format!("recording {stem}")));
    }
    Ok(out)
}

fn main() -> anyhow::Result<()> {
    agent::pipe::end_quietly_when_the_reader_goes();
    let c = Cli::parse();
    anyhow::ensure!((0.0..1.0).contains(&c.loss), "--loss must be within [0, 1)");
    anyhow::ensure!(c.absolute_bound_deg2 > 0.0, "--absolute-bound-deg2 must be positive");
    let cal = CalibrationConfig::default();
    let d = BankConfig::default();
    let bank = BankConfig {
        quantile: match c.bank_quantile.as_deref() {
            None => d.quantile,
            Some("mean") => None,
            Some(q) => Some(q.parse().map_err(|e| anyhow::anyhow!("--bank-quantile {q}: {e}"))?),
        },
        history_windows: c.bank_history.unwrap_or(d.history_windows),
        max_overspend: c.bank_overspend.unwrap_or(d.max_overspend),
        max_rise_steps: c.bank_rise.unwrap_or(d.max_rise_steps),
        horizon_windows: c.bank_horizon.unwrap_or(d.horizon_windows),
        loss_windows: c.bank_loss_windows.unwrap_or(d.loss_windows),
        start_index: c.bank_start.unwrap_or(d.start_index),
        lossy_quantile: match c.bank_lossy_quantile.as_deref() {
            None => d.lossy_quantile,
            Some("mean") => None,
            Some(q) => Some(q.parse().map_err(|e| anyhow::anyhow!("--bank-lossy-quantile {q}: {e}"))?),
        },
        margin: c.bank_margin.unwrap_or(d.margin),
        bank_loses: !c.bank_lossless && d.bank_loses,
        model_ratio: !c.bank_loss_ratio && d.model_ratio,
        lossy_margin: c.bank_lossy_margin.unwrap_or(d.lossy_margin),
        floor_tolerance: c.bank_floor_tolerance.unwrap_or(d.floor_tolerance),
        ..d
    };
    let predictor = KalmanCa::default();
    let mut rows = Vec::new();
    for (seed, t, motion) in sessions(&c)? {
        let env = env(&c, seed);
        let guard = baselines::calibrated_guard(&env);
        let base = baselines::baseline(&t.q, &env, WINDOW as u32).avg_error_deg2;
        let mut run = |mode: &str, spec: BoundSpec, ratio: Option<f64>, bound: f64| {
            let o = if c.controller == "bank" {
                baselines::calibrated_bank(&t.q, &env, &predictor, spec, bank, guard, WINDOW)
            } else {
                baselines::calibrated(&t.q, &env, &predictor, spec, cal, guard, WINDOW)
            };
            let met = o.avg_error_deg2 <= bound;
            println!(
                "{:<40} {mode:<8} bound {bound:.3e}: load {:.3} %, error {:.3e}, {}",
                t.name,
                100.0 * o.load,
                o.avg_error_deg2,
                if met { "met" } else { "NOT met" }
            );
            rows.push(serde_json::json!({
                "session": t.name, "motion": motion, "mode": mode, "constraint_ratio": ratio,
                "bound_deg2": bound, "baseline_error_deg2": base, "load": o.load,
                "avg_error_deg2": o.avg_error_deg2, "constraint_met": met,
                "mean_threshold_deg": o.threshold_deg,
            }));
        };
        for &ratio in &c.ratios {
            // told only the fraction; judged against that fraction of the Baseline on this channel
            run("fraction", BoundSpec::BaselineFraction(ratio), Some(ratio), ratio * base);
        }
        run("absolute", BoundSpec::Deg2(c.absolute_bound_deg2), None, c.absolute_bound_deg2);
    }
    if let Some(path) = &c.json {
        let doc = serde_json::json!({
            "loss": c.loss, "burst": c.burst, "absolute_bound_deg2": c.absolute_bound_deg2,
            "controller": c.controller,
            "calibration": if c.controller == "bank" { serde_json::to_value(bank)? } else { serde_json::to_value(cal)? },
            "rows": rows });
        std::fs::write(path, serde_json::to_string_pretty(&doc)? + "\n")?;
    }
    Ok(())
}
