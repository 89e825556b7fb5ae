//! `training-bench`: training throughput on this machine. The reference, in the same run: the
//! environment alone (the same session, random plans, no learning), so the ratio says how much of
//! a training run is learning. Then KC-TD3 for `--episodes` on the same session: environment
//! steps and learning updates per second, and the wall time projected to 800 episodes.

use agent::env::CodesignEnv;
use agent::eval::EvalConfig;
use agent::rl::kctd3::{train, ActionSpace, KcTd3Config};
use clap::Parser;
use codesign::predict::KalmanCa;
use rand::{Rng, SeedableRng};
use std::io::Write;
use std::time::Instant;

/// Measures training throughput.
#[derive(Debug, Parser)]
#[command(name = "training-bench", version, about)]
struct Cli {
    /// Training episodes timed (the first 1000 steps are random warm-up without learning).
    #[arg(long, default_value_t = 60)]
    episodes: usize,
    /// Length of the star session, s.
    #[arg(long, default_value_t = 10.0)]
    duration_s: f64,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

fn main() -> anyhow::Result<()> {
    agent::pipe::end_quietly_when_the_reader_goes();
    if std::env::var_os("RAYON_NUM_THREADS").is_none() {
        // as the agent binary does: candle otherwise reads /proc/cpuinfo on every kernel
        std::env::set_var("RAYON_NUM_THREADS", "1");
    }
    let c = Cli::parse();
    let t = agent::trajectory::star(c.seed, c.duration_s)?;
    let cfg = EvalConfig {
        delay_ms: 50.0,
        loss: 0.0,
        burst: None,
        outage: 1e-5,
        constraint_ratios: vec![0.125],
        w_range: (50, 100),
        w_step: 5,
        // the predictor the reference build (tools/bench/training-speed.sh) trains over, so the
        // two learn on the same environment
        predictor: codesign::choice::PredictorChoice::KalmanEverySlot,
        seed: c.seed,
        episodes: c.episodes,
        learners: Vec::new(),
        event_triggered: false,
        event_variant: agent::rl::kctd3::Variant::KcTd3,

        out_dir: None,

        calibration: None,
    };
    let env_cfg = cfg.env();
    let space = ActionSpace { w_min: 50, w_max: 100, n_min: 2, interdependent: true };
    let bound = 0.125 * agent::baselines::baseline(&t.q, &env_cfg, 50).avg_error_deg2;

    // the reference: the environment alone
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(c.seed);
    let start = Instant::now();
    let mut env_steps = 0usize;
    while start.elapsed().as_secs_f64() < 3.0 {
        let mut env = CodesignEnv::new(t.q.clone(), env_cfg, KalmanCa::every_slot());
        while !env.done() {
            env.step(space.decode([rng.gen_range(-1.0..=1.0), rng.gen_range(0.0..=1.0)]));
            env_steps += 1;
        }
    }
    let env_rate = env_steps as f64 / start.elapsed().as_secs_f64();

    let kc = KcTd3Config { episodes: c.episodes, seed: c.seed, ..KcTd3Config::default() };
    let warmup = kc.warmup_steps;
    let start = Instant::now();
    let (learner, log) = train(&t.q, &env_cfg, &KalmanCa::every_slot(), space, bound, kc, |_, _| {})?;
    let secs = start.elapsed().as_secs_f64();
    let steps: usize = log.iter().map(|e| e.segments).sum();
    let per_episode = steps as f64 / c.episodes.max(1) as f64;
    let learn_rate = (steps.saturating_sub(warmup)) as f64 / secs;
    let report = serde_json::json!({
        "session": t.name,
        "environment_only_steps_per_s": env_rate,
        "training_episodes": c.episodes,
        "training_seconds": secs,
        "training_env_steps": steps,
        "training_updates": learner.updates(),
        "training_steps_per_s": steps as f64 / secs,
        "training_updates_per_s": learner.updates() as f64 / secs,
        "environment_share_of_training": (steps as f64 / env_rate) / secs,
        "projected_800_episodes_s": 800.0 * per_episode / learn_rate,
    });
    let _ = writeln!(std::io::stdout(), "{}", serde_json::to_string_pretty(&report)?);
    Ok(())
}
