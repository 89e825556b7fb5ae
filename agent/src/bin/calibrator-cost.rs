//! `calibrator-cost`: what the calibrated sender's controller costs the agent on each frame, the
//! ratio model and the bank of what-if senders, against the fixed-threshold deadband sender's own
//! decision measured in the same run. Each frame of a star session is handed to the controller
//! and the sender as the offline walk and the live agent hand it (the reading, then at a window's
//! end its error and the next threshold), and the time of that is taken per frame. The three are
//! run in turn, `--rounds` times, so that each sees the machine as the others do. Percentiles and
//! their ratios to the reference's are written as JSON (`tools/bench/calibrator-cost.sh`).

use agent::policy::calibrate::CalibrationConfig;
use agent::policy::calibrate_bank::{BankCalibrator, BankConfig};
use agent::policy::calibrate_bound::{BoundSpec, BoundedCalibrator};
use agent::policy::calibrate_controller::Controller;
use agent::policy::deadband::{DeadbandGuard, DeadbandSender};
use clap::Parser;
use codesign::predict::KalmanCa;
use codesign::twin::TwinConfig;
use codesign::JOINTS;
use std::path::PathBuf;
use std::time::Instant;

/// The controllers' cost per frame.
#[derive(Debug, Parser)]
#[command(name = "calibrator-cost", version, about)]
struct Cli {
    /// The star session's seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Length of the session, s.
    #[arg(long, default_value_t = 20.0)]
    duration_s: f64,
    /// Rounds of the three runs.
    #[arg(long, default_value_t = 3)]
    rounds: usize,
    /// The bound, deg² (the shipped KC-TD3 actor's).
    #[arg(long, default_value_t = 7.008e-2)]
    bound_deg2: f64,
    /// The path's one-way delay, slots.
    #[arg(long, default_value_t = 50)]
    delay_slots: u64,
    /// Write the JSON here (stdout otherwise).
    #[arg(long)]
    json: Option<PathBuf>,
}

/// The window of the live agent's calibrated sender, slots.
const WINDOW: u64 = 50;

/// Nanoseconds per frame of one run.
fn run(kind: &str, cli: &Cli, q: &[[f64; JOINTS]]) -> Vec<u64> {
    let twin = TwinConfig::default();
    let spec = BoundSpec::Deg2(cli.bound_deg2);
    let mut controller: Option<Controller<KalmanCa>> = match kind {
        "ratio" => {
            Some(Controller::Ratio(Box::new(BoundedCalibrator::new(spec, CalibrationConfig::default(), WINDOW))))
        }
        "bank" => Some(Controller::Bank(Box::new(BankCalibrator::new(
            spec,
            BankConfig::default(),
            twin,
            WINDOW,
            KalmanCa::default,
        )))),
        _ => None,
    };
    let start = controller.as_ref().map_or(0.3, Controller::threshold_deg);
    let mut sender = DeadbandSender::new(twin, KalmanCa::default(), start, 0, q[0]).with_guard(
        DeadbandGuard::resynced(agent::policy::calibrate::heartbeat_slots(twin.horizon_slots, cli.delay_slots)),
    );
    let mut times = Vec::with_capacity(q.len());
    let mut window_sum = 0.0;
    for (slot, reading) in q.iter().enumerate().skip(1) {
        let slot = slot as u64;
        let t0 = Instant::now();
        if let Some(c) = controller.as_mut() {
            c.on_reading(reading, Some(cli.delay_slots));
            if slot.is_multiple_of(WINDOW) {
                // the window's error as the sender's mirror saw it (the twin's report comes a
                // delay later live; what is timed is the controller's work, the same either way)
                c.on_window_error(window_sum / WINDOW as f64);
                window_sum = 0.0;
                let th = c.next_threshold_deg();
                sender.set_threshold_deg(th);
            }
        }
        sender.on_reading(slot, reading);
        times.push(t0.elapsed().as_nanos() as u64);
        let shown = sender.mirror_shown(slot);
        window_sum += shown.iter().zip(reading).map(|(s, r)| (s - r).to_degrees().powi(2)).sum::<f64>() / JOINTS as f64;
    }
    times
}

/// p50, p99, p99.9, the largest and the mean, µs (the project's percentiles,
/// [`rt_core::stats::percentiles_us`]).
fn percentiles(ns: &[u64]) -> serde_json::Value {
    let mut h = rt_core::stats::histogram_ns();
    ns.iter().for_each(|&v| h.saturating_record(v));
    let p = rt_core::stats::percentiles_us(&h);
    serde_json::json!({
        "frames": p.count, "mean_us": h.mean() / 1e3, "p50_us": p.p50, "p99_us": p.p99, "p999_us": p.p999,
        "max_us": p.max,
    })
}

fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    anyhow::ensure!(cli.rounds > 0 && cli.duration_s > 0.0, "--rounds and --duration-s above zero");
    let t = agent::trajectory::star(cli.seed, cli.duration_s)?;
    let kinds = ["deadband", "ratio", "bank"];
    let mut all: Vec<Vec<u64>> = vec![Vec::new(); kinds.len()];
    for _ in 0..cli.rounds {
        for (kind, ns) in kinds.iter().zip(all.iter_mut()) {
            ns.extend(run(kind, &cli, &t.q));
        }
    }
    let rows: Vec<serde_json::Value> = kinds
        .iter()
        .zip(&all)
        .map(|(k, h)| {
            let mut p = percentiles(h);
            p["controller"] = serde_json::json!(k);
            p
        })
        .collect();
    let reference = rows[0].clone();
    let ratio = |r: &serde_json::Value, key: &str| {
        r[key].as_f64().unwrap_or(0.0) / reference[key].as_f64().unwrap_or(1.0).max(1e-9)
    };
    let rows: Vec<serde_json::Value> = rows
        .into_iter()
        .map(|mut r| {
            r["p50_over_reference"] = serde_json::json!(ratio(&r, "p50_us"));
            r["p99_over_reference"] = serde_json::json!(ratio(&r, "p99_us"));
            r["mean_over_reference"] = serde_json::json!(ratio(&r, "mean_us"));
            r
        })
        .collect();
    let out = serde_json::json!({
        "seed": cli.seed, "duration_s": cli.duration_s, "rounds": cli.rounds, "bound_deg2": cli.bound_deg2,
        "delay_slots": cli.delay_slots, "reference": "deadband", "rows": rows,
    });
    let text = serde_json::to_string_pretty(&out)?;
    match &cli.json {
        Some(p) => std::fs::write(p, text + "\n")?,
        None => println!("{text}"),
    }
    Ok(())
}
