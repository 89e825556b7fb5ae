//! `agent`: runs the co-design policy live beside the arm (`agent run`), and (feature `train`)
//! trains and evaluates policies offline.

#[cfg(feature = "train")]
mod train_commands;

use clap::{Parser, Subcommand};

/// twinsync's co-design agent.
#[derive(Debug, Parser)]
#[command(name = "agent", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Debug, Subcommand)]
enum Cmd {
    /// Run the policy live: frames in, plans out, e(k) from the twin's reports (iceoryx2).
    Run(RunArgs),
    /// Train KC-TD3 (or an ablation) on a trajectory; write the training log (CSV) and the actor.
    #[cfg(feature = "train")]
    Train(train_commands::TrainArgs),
    /// Train the MLP predictor on star sessions, write it as ONNX, compare it with the others on a
    /// held-out session and the recordings.
    #[cfg(feature = "train")]
    TrainPredictor(train_commands::TrainPredictorArgs),
    /// Write a trained actor (a checkpoint of `agent train`) as ONNX for the live agent.
    #[cfg(feature = "train")]
    ExportActor {
        /// The checkpoint (JSON).
        #[arg(long)]
        checkpoint: std::path::PathBuf,
        /// The ONNX file to write.
        #[arg(long)]
        out: std::path::PathBuf,
    },
    /// The paper's Table II on a trajectory (the star session by default).
    #[cfg(feature = "train")]
    Eval(Box<train_commands::EvalArgs>),
}

/// Arguments of `agent run` (flags override the session file's `[agent]` and `[twin]`).
#[derive(Debug, clap::Args)]
struct RunArgs {
    /// The session file (TOML).
    #[arg(long)]
    config: Option<std::path::PathBuf>,
    /// kc-td3, fixed, deadband, deadband-resynced, event-triggered or baseline.
    #[arg(long)]
    policy: Option<String>,
    /// The actor (ONNX) for kc-td3.
    #[arg(long)]
    model: Option<std::path::PathBuf>,
    /// W of the fixed plan.
    #[arg(long)]
    w: Option<u32>,
    /// n of the fixed plan.
    #[arg(long)]
    n: Option<u32>,
    /// Threshold of the deadband sender, deg.
    #[arg(long)]
    threshold_deg: Option<f64>,
    /// The bound on the average error, deg^2.
    #[arg(long)]
    bound_deg2: Option<f64>,
    /// Prefix of the iceoryx2 service names.
    #[arg(long)]
    service_prefix: Option<String>,
    /// Write what the twin showed, slot by slot, here (binary records of 128 bytes).
    #[arg(long)]
    display_log: Option<std::path::PathBuf>,
    /// Write every counted segment here as it becomes final (CSV; the JSON summary keeps the
    /// first 2,000).
    #[arg(long)]
    segments_csv: Option<std::path::PathBuf>,
    /// Write the JSON summary here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
}

fn run_cmd(a: RunArgs) -> anyhow::Result<()> {
    use anyhow::Context;
    let mut c = match &a.config {
        Some(p) => rt_core::config::FileConfig::load(p)?,
        None => rt_core::config::FileConfig::default(),
    };
    let g = &mut c.agent;
    macro_rules! over {
        ($($f:ident),*) => { $(if a.$f.is_some() { g.$f = a.$f.clone(); })* };
    }
    over!(policy, model, w, n, threshold_deg, bound_deg2, display_log, segments_csv, json);
    if a.service_prefix.is_some() {
        c.ipc.service_prefix = a.service_prefix.clone();
    }
    let json = c.agent.json.clone();
    let settings = agent::live::AgentSettings::from_file_config(&c)?;
    let stop = rt_core::signals::stop_on_signals();
    let say = |l: &str| {
        use std::io::Write;
        let mut o = std::io::stdout().lock();
        let _ = writeln!(o, "agent: {l}");
        let _ = o.flush();
    };
    say(&format!(
        "running {} (bound {})",
        settings.policy.name(),
        settings.bound_deg2.map_or("none".into(), |b| format!("{b:.4e} deg^2"))
    ));
    let s = agent::live::run(settings, &stop, &mut |l| say(l))?;
    say(&format!(
        "done: {} frames, load {:.2} % ({:.4} readings per slot), average error {:.3e} deg^2 over {} of {} segments{}; {} fallbacks",
        s.frames,
        100.0 * s.load,
        s.packets_per_slot,
        s.avg_error_deg2,
        s.errors_known,
        s.errors_counted,
        s.constraint_met.map_or(String::new(), |m| if m { ", within the bound".into() } else { ", ABOVE the bound".into() }),
        s.fallbacks
    ));
    if s.machine_stalls.0 > 0 || s.errors_disturbed > 0 {
        say(&format!(
            "the machine stalled rt-core {} times ({} states lost); {} of {} segments were disturbed, the other {} with a known error average {:.3e} deg^2{}",
            s.machine_stalls.0,
            s.machine_stalls.1,
            s.errors_disturbed,
            s.errors_counted,
            s.undisturbed_errors_known,
            s.undisturbed_avg_error_deg2,
            s.undisturbed_constraint_met
                .map_or(String::new(), |m| if m { ", within the bound".into() } else { ", ABOVE the bound".into() }),
        ));
    }
    if let Some(e) = &s.segments_csv_error {
        say(&format!("the segments file is incomplete, the counts above are whole: {e}"));
    }
    if let Some(p) = json {
        std::fs::write(&p, serde_json::to_string_pretty(&s)?)
            .with_context(|| format!("cannot write {}", p.display()))?;
    }
    Ok(())
}

fn main() -> anyhow::Result<()> {
    agent::pipe::end_quietly_when_the_reader_goes();
    // candle asks for its thread count on every kernel and, without this variable, counts physical
    // cores by reading /proc/cpuinfo each time (a seventh of a training run, profiled); the
    // learners run single-threaded kernels anyway (see `single_threaded_kernels`). Set here, before
    // any thread exists.
    if std::env::var_os("RAYON_NUM_THREADS").is_none() {
        std::env::set_var("RAYON_NUM_THREADS", "1");
    }
    match Cli::parse().command {
        Cmd::Run(args) => run_cmd(args),
        #[cfg(feature = "train")]
        Cmd::Train(args) => train_commands::train_cmd(args),
        #[cfg(feature = "train")]
        Cmd::TrainPredictor(args) => train_commands::train_predictor_cmd(args),
        #[cfg(feature = "train")]
        Cmd::ExportActor { checkpoint, out } => train_commands::export_actor_cmd(&checkpoint, &out),
        #[cfg(feature = "train")]
        Cmd::Eval(args) => train_commands::eval_cmd(*args),
    }
}
