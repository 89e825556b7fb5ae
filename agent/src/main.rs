//! `agent`: evaluates sampling–communication–prediction policies on a trajectory.

use agent::eval::{table, EvalConfig, PredictorKind};
use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// twinsync's co-design agent.
#[derive(Debug, Parser)]
#[command(name = "agent", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Debug, Subcommand)]
enum Cmd {
    /// The paper's Table II on a trajectory (the star session by default).
    Eval {
        /// A trajectory CSV (joints `t_s,q1..q7`, or an end-effector path `t_s,x,y,z`).
        #[arg(long)]
        trajectory: Option<PathBuf>,
        /// Recording to use from a file of several.
        #[arg(long)]
        group: Option<i64>,
        /// Time scale of an end-effector path file.
        #[arg(long, default_value_t = 1.0)]
        time_scale: f64,
        /// Length of the star session, s.
        #[arg(long, default_value_t = 20.0)]
        duration_s: f64,
        /// Seeds (the star session and the channel).
        #[arg(long, default_value_t = 1)]
        seeds: u64,
        /// Constraint as a fraction of the Baseline's error (repeat for several).
        #[arg(long = "constraint-ratio", default_values_t = [0.125, 0.4375])]
        constraint_ratios: Vec<f64>,
        /// One-way delay, ms (D_max equals it).
        #[arg(long, default_value_t = 50.0)]
        delay_ms: f64,
        /// Packet loss probability.
        #[arg(long, default_value_t = 0.0)]
        loss: f64,
        /// Twin predictor: hold, linear, kalman.
        #[arg(long, default_value = "kalman")]
        predictor: PredictorKind,
        /// Largest segment, slots (the smallest is D_max).
        #[arg(long, default_value_t = 100)]
        w_max: u32,
        /// Step of the W grid of the exhaustive search.
        #[arg(long, default_value_t = 5)]
        w_step: u32,
        /// KC-TD3 training episodes per constraint (0 skips KC-TD3; the paper: 800).
        #[arg(long, default_value_t = 0)]
        episodes: usize,
        /// Also train these (repeatable): ddpg-lag, no-double-q, no-action-norm.
        #[arg(long = "also")]
        also: Vec<agent::rl::kctd3::Variant>,
        /// Write `{"rows": [...]}` here.
        #[arg(long)]
        json: Option<PathBuf>,
    },
}

fn main() -> anyhow::Result<()> {
    let Cmd::Eval {
        trajectory,
        group,
        time_scale,
        duration_s,
        seeds,
        constraint_ratios,
        delay_ms,
        loss,
        predictor,
        w_max,
        w_step,
        episodes,
        also,
        json,
    } = Cli::parse().command;
    let mut learners = vec![(agent::rl::kctd3::Variant::KcTd3, "kc-td3")];
    for v in also {
        use agent::rl::kctd3::Variant;
        learners.push((
            v,
            match v {
                Variant::KcTd3 => "kc-td3",
                Variant::NoDoubleQ => "kc-td3 without double Q",
                Variant::NoActionNorm => "kc-td3 without action normalisation",
                Variant::DdpgLag => "ddpg-lag",
            },
        ));
    }
    anyhow::ensure!(delay_ms >= 0.0 && delay_ms.is_finite(), "--delay-ms must be a non-negative number");
    anyhow::ensure!((0.0..1.0).contains(&loss), "--loss must be within [0, 1)");
    anyhow::ensure!(constraint_ratios.iter().all(|r| *r > 0.0), "--constraint-ratio must be positive");
    let w_min = (delay_ms.ceil() as u32).max(1);
    anyhow::ensure!(w_max >= w_min, "--w-max {w_max} is below D_max = {w_min} ms");
    let mut all = Vec::new();
    for seed in 1..=seeds {
        let t = match &trajectory {
            Some(p) => agent::trajectory::from_csv(p, group, time_scale, seed)?,
            None => agent::trajectory::star(seed, duration_s)?,
        };
        if let Some(n) = &t.note {
            eprintln!("agent: {}: {n}", t.name);
        }
        let cfg = EvalConfig {
            delay_ms,
            loss,
            outage: 1e-5,
            constraint_ratios: constraint_ratios.clone(),
            w_range: (w_min, w_max),
            w_step,
            predictor,
            seed,
            episodes,
            learners: learners.clone(),
        };
        let (base, rows) = table(&t, &cfg);
        println!("{} — delay {delay_ms} ms, loss {loss}, W {w_min}..{w_max}, predictor {predictor:?}, baseline error {base:.3e} deg^2", t.name);
        println!(
            "  {:<36} {:>6} {:>7} {:>11} {:>11} {:>11} {:>5}  plan",
            "policy", "bound", "load", "avg deg^2", "p99", "p99.9", "met"
        );
        for r in &rows {
            let plan = match (r.plan, r.threshold_deg) {
                (Some((w, n)), _) => format!("W={w} n={n}"),
                (_, Some(th)) => format!("threshold {th:.3} deg"),
                _ => String::new(),
            };
            println!(
                "  {:<36} {:>6.4} {:>6.1}% {:>11.3e} {:>11.3e} {:>11.3e} {:>5}  {plan}",
                r.policy,
                r.constraint_ratio,
                100.0 * r.load,
                r.avg_error_deg2,
                r.p99_error_deg2,
                r.p999_error_deg2,
                if r.constraint_met { "yes" } else { "NO" }
            );
        }
        all.extend(rows);
    }
    if let Some(path) = json {
        std::fs::write(&path, serde_json::to_string_pretty(&serde_json::json!({ "rows": all }))?)?;
    }
    Ok(())
}
