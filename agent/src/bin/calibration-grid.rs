//! `calibration-grid`: chooses the self-calibrating sender's parameters on the tuning sessions
//! alone (star seeds 1–10 by default, without loss and at 10 % Bernoulli loss; no held-out
//! family is read). For every (margin, quantile, horizon, rise) of the grid it runs the sender at
//! each bound on each session and reports the share of (session, bound) pairs that met their
//! bound, the worst error over its bound, the mean load and the load over that of the plain
//! deadband tuned on the session itself. The rule, fixed before any held-out run: the least mean
//! load over every loss among the points that meet every pair with a worst error of at most 0.95
//! of the bound (a 5 % reserve for motion it has not seen).

use agent::baselines;
use agent::env::EnvConfig;
use agent::policy::calibrate::CalibrationConfig;
use agent::policy::calibrate_bound::BoundSpec;
use agent::policy::deadband::DeadbandGuard;
use clap::Parser;
use codesign::channel::{ChannelConfig, DelayModel, LossModel};
use codesign::predict::KalmanCa;
use codesign::twin::TwinConfig;

/// Runs the grid.
#[derive(Debug, Parser)]
#[command(name = "calibration-grid", version, about)]
struct Cli {
    /// First star seed.
    #[arg(long, default_value_t = 1)]
    first_seed: u64,
    /// Star sessions.
    #[arg(long, default_value_t = 10)]
    seeds: u64,
    /// Session length, s.
    #[arg(long, default_value_t = 10.0)]
    duration_s: f64,
    /// Bounds, as fractions of each session's Baseline error.
    #[arg(long = "constraint-ratio", default_values_t = [0.0625, 0.125, 0.4375])]
    ratios: Vec<f64>,
    /// Margins tried.
    #[arg(long = "margin", value_delimiter = ',', default_values_t = [0.05, 0.1, 0.15])]
    margins: Vec<f64>,
    /// Quantiles tried.
    #[arg(long = "quantile", value_delimiter = ',', default_values_t = [0.5, 0.8, 0.95])]
    quantiles: Vec<f64>,
    /// Horizons tried, windows.
    #[arg(long = "horizon", value_delimiter = ',', default_values_t = [10.0, 20.0, 40.0])]
    horizons: Vec<f64>,
    /// The threshold's largest rise a window, a factor.
    #[arg(long = "max-rise", value_delimiter = ',', default_values_t = [1.02, 1.05])]
    max_rises: Vec<f64>,
    /// The threshold's largest falls a window, factors (0.01: as far as the model says).
    #[arg(long = "max-fall", value_delimiter = ',', default_values_t = [0.8, 0.01])]
    max_falls: Vec<f64>,
    /// The heartbeat: a reading at least every this many slots (0: none; default: the twin's
    /// horizon less the delay, as the evaluation's sender has it).
    #[arg(long)]
    heartbeat_slots: Option<u64>,
    /// Loss probabilities of the channel (Bernoulli), each a run of the grid.
    #[arg(long = "loss", value_delimiter = ',', default_values_t = [0.0, 0.1])]
    losses: Vec<f64>,
    /// Write the grid here (JSON).
    #[arg(long)]
    json: Option<std::path::PathBuf>,
}

/// The evaluation's channel (50 ms each way, D_max 50 slots; `loss` Bernoulli) and twin.
fn env(seed: u64, loss: f64) -> EnvConfig {
    let channel = ChannelConfig {
        forward: DelayModel::Constant { ms: 50.0 },
        feedback: DelayModel::Constant { ms: 50.0 },
        d_max_slots: 50,
        loss: if loss > 0.0 { LossModel::Bernoulli { p: loss } } else { LossModel::None },
        feedback_loss: LossModel::None,
    };
    EnvConfig::new(channel, TwinConfig::default(), seed)
}

/// The evaluation's window (D_max), slots.
const WINDOW: usize = 50;

/// A tuning session: its trajectory, channel, Baseline error and the load of the plain deadband
/// tuned on it at each bound (the reference).
struct Session {
    t: agent::trajectory::Trajectory,
    env: EnvConfig,
    base: f64,
    tuned_load: Vec<f64>,
}

fn sessions(c: &Cli, loss: f64) -> anyhow::Result<Vec<Session>> {
    let mut out = Vec::new();
    for seed in c.first_seed..c.first_seed + c.seeds {
        let t = agent::trajectory::star(seed, c.duration_s)?;
        let env = env(seed, loss);
        let base = baselines::baseline(&t.q, &env, WINDOW as u32).avg_error_deg2;
        let tuned_load = c
            .ratios
            .iter()
            .map(|r| {
                baselines::tune_deadband(&t.q, &env, &KalmanCa::default(), r * base, WINDOW)
                    .map_or(f64::NAN, |o| o.load)
            })
            .collect();
        out.push(Session { t, env, base, tuned_load });
    }
    Ok(out)
}

/// One point of the grid over one loss's sessions.
fn score(c: &Cli, cal: CalibrationConfig, sessions: &[Session]) -> serde_json::Value {
    let (mut met, mut pairs, mut worst, mut load) = (0usize, 0usize, 0.0f64, 0.0);
    let mut over_tuned = vec![0.0; c.ratios.len()];
    for s in sessions {
        for (i, &ratio) in c.ratios.iter().enumerate() {
            let bound = ratio * s.base;
            let guard = match c.heartbeat_slots {
                Some(0) => DeadbandGuard { max_silence_slots: None, ..DeadbandGuard::resynced(1) },
                Some(h) => DeadbandGuard::resynced(h),
                None => baselines::calibrated_guard(&s.env),
            };
            let o =
                baselines::calibrated(&s.t.q, &s.env, &KalmanCa::default(), BoundSpec::Deg2(bound), cal, guard, WINDOW);
            pairs += 1;
            met += usize::from(o.avg_error_deg2 <= bound);
            worst = worst.max(o.avg_error_deg2 / bound);
            load += o.load;
            over_tuned[i] += o.load / s.tuned_load[i] / sessions.len() as f64;
        }
    }
    serde_json::json!({ "met": met, "pairs": pairs, "worst_error_over_bound": worst, "mean_load": load / pairs as f64,
        "load_over_tuned_deadband": over_tuned })
}

fn main() -> anyhow::Result<()> {
    agent::pipe::end_quietly_when_the_reader_goes();
    let c = Cli::parse();
    let runs: Vec<(f64, Vec<Session>)> =
        c.losses.iter().map(|&l| sessions(&c, l).map(|s| (l, s))).collect::<anyhow::Result<_>>()?;
    let mut points = Vec::new();
    for &margin in &c.margins {
        for &quantile in &c.quantiles {
            for &horizon_windows in &c.horizons {
                for (max_rise, max_fall) in c.max_rises.iter().flat_map(|&r| c.max_falls.iter().map(move |&f| (r, f))) {
                    let cal = CalibrationConfig {
                        margin,
                        quantile,
                        horizon_windows,
                        max_rise,
                        max_fall,
                        ..CalibrationConfig::default()
                    };
                    let mut by_loss = Vec::new();
                    for (loss, sessions) in &runs {
                        let r = score(&c, cal, sessions);
                        println!(
                            "margin {margin:<5} quantile {quantile:<5} horizon {horizon_windows:<5} rise {max_rise:<5} fall {max_fall:<5} loss {loss:<4} met {:>3}/{}  worst {:.3} x bound  load {:.3} %  over the tuned deadband {}",
                            r["met"], r["pairs"], r["worst_error_over_bound"].as_f64().unwrap_or(f64::NAN),
                            100.0 * r["mean_load"].as_f64().unwrap_or(f64::NAN), r["load_over_tuned_deadband"]
                        );
                        by_loss.push(serde_json::json!({ "loss": loss, "score": r }));
                    }
                    points.push(serde_json::json!({ "calibration": cal, "by_loss": by_loss }));
                }
            }
        }
    }
    let fits = |p: &serde_json::Value| {
        p["by_loss"].as_array().is_some_and(|b| {
            b.iter().all(|l| {
                l["score"]["met"] == l["score"]["pairs"]
                    && l["score"]["worst_error_over_bound"].as_f64().is_some_and(|w| w <= 0.95)
            })
        })
    };
    let cost = |p: &serde_json::Value| -> f64 {
        p["by_loss"]
            .as_array()
            .map_or(f64::INFINITY, |b| b.iter().filter_map(|l| l["score"]["mean_load"].as_f64()).sum())
    };
    let chosen = points.iter().filter(|p| fits(p)).min_by(|a, b| cost(a).total_cmp(&cost(b)));
    match chosen {
        Some(p) => println!("chosen: {}", p["calibration"]),
        None => println!("no point of the grid meets every pair within 0.95 of its bound"),
    }
    if let Some(path) = &c.json {
        let doc = serde_json::json!({
            "sessions": format!("star seeds {}..={}, {} s", c.first_seed, c.first_seed + c.seeds - 1, c.duration_s),
            "ratios": c.ratios, "losses": c.losses, "heartbeat_slots": c.heartbeat_slots,
            "rule": "the least mean load summed over the losses among the points meeting every (session, bound) pair at every loss with a worst error of at most 0.95 of the bound",
            "points": points, "chosen": chosen });
        std::fs::write(path, serde_json::to_string_pretty(&doc)?)?;
    }
    Ok(())
}
