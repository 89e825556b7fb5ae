//! `burst-outage`: what a loss burst does to an event-triggered sender's twin, window by window.
//! One session and channel (`agent eval`'s held-out star sessions seed both), the deadband
//! sender guarded (heartbeat and copies) and resynchronised (heartbeat and a mirror rebuilt from
//! the receive reports), each at its threshold: the error of every 100-slot window, the readings
//! sent and lost, and the longest the twin went without a reading. `tools/bench/loss-tradeoff.sh`
//! runs it for docs/results.md ("Loss, fairly").

use agent::env::EnvConfig;
use agent::policy::deadband::DeadbandGuard;
use agent::sender_sim::SenderSim;
use clap::Parser;
use codesign::channel::{ChannelConfig, LossModel};
use codesign::onnx_predictor::OnnxPredictor;
use codesign::twin::TwinConfig;
use std::path::PathBuf;

/// A burst's effect on the deadband senders' twins.
#[derive(Debug, Parser)]
#[command(name = "burst-outage", version, about)]
struct Cli {
    /// The star session's seed (and the channel's, as a held-out session of `agent eval`).
    #[arg(long, default_value_t = 1005)]
    seed: u64,
    /// Length of the session, s.
    #[arg(long, default_value_t = 10.0)]
    duration_s: f64,
    /// Long-run loss rate.
    #[arg(long, default_value_t = 0.01)]
    loss: f64,
    /// Mean burst length, packets (Gilbert's chain, every packet of the bad state lost).
    #[arg(long, default_value_t = 5.0)]
    burst: f64,
    /// Thresholds, deg: the guarded sender's, then the resynchronised one's.
    #[arg(long, value_delimiter = ',', default_value = "0.393,0.393")]
    threshold_deg: Vec<f64>,
    /// The twin's predictor (ONNX MLP, as the loss tables use).
    #[arg(long, default_value = "models/mlp-predictor.onnx")]
    model: PathBuf,
    /// Write the JSON here (stdout otherwise).
    #[arg(long)]
    json: Option<PathBuf>,
}

fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    anyhow::ensure!(cli.loss > 0.0 && cli.loss < 1.0 && cli.burst > 1.0, "--loss in (0, 1), --burst above 1");
    anyhow::ensure!(cli.threshold_deg.len() == 2, "--threshold-deg takes two thresholds");
    let t = agent::trajectory::star(cli.seed, cli.duration_s)?;
    let predictor = OnnxPredictor::load(&cli.model)?;
    let mut env = EnvConfig::new(ChannelConfig::table2(), TwinConfig::default(), cli.seed);
    env.channel.loss = LossModel::gilbert(cli.loss, cli.burst);
    let senders = [
        ("deadband-guarded", DeadbandGuard::for_loss(cli.loss, 1e-3, 100), cli.threshold_deg[0]),
        ("deadband-resynced", DeadbandGuard::resynced(100), cli.threshold_deg[1]),
    ];
    let mut rows = Vec::new();
    for (name, guard, th) in senders {
        let mut sim = SenderSim::new(t.q.clone(), &env, &predictor, th, guard, &[]);
        sim.walk_to(sim.len_slots());
        let o = agent::baselines::window_outcome(sim.truth(), sim.shown(), sim.sent(), 100, Some(th));
        let windows = o.window_errors_deg2.clone().unwrap_or_default();
        let worst = windows.iter().copied().fold(0.0, f64::max);
        println!(
            "{name}: threshold {th} deg, {} sent, {} lost, longest without a reading {} ms, average {:.3e} deg2, worst window {worst:.3e}",
            sim.sent(),
            sim.lost(),
            sim.longest_gap_slots(),
            o.avg_error_deg2
        );
        rows.push(serde_json::json!({
            "policy": name,
            "threshold_deg": th,
            "sent": sim.sent(),
            "lost": sim.lost(),
            "longest_gap_ms": sim.longest_gap_slots(),
            "load": o.load,
            "avg_error_deg2": o.avg_error_deg2,
            "window_errors_deg2": windows,
        }));
    }
    let doc = serde_json::json!({
        "session": t.name, "seed": cli.seed, "loss": cli.loss, "burst": cli.burst,
        "delay_ms": 50, "window_slots": 100, "rows": rows,
    });
    match &cli.json {
        Some(p) => std::fs::write(p, serde_json::to_string_pretty(&doc)?)?,
        None => println!("{}", serde_json::to_string_pretty(&doc)?),
    }
    Ok(())
}
