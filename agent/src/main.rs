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

fn main() -> anyhow::Result<()> {
    // candle asks for its thread count on every kernel and, without this variable, counts physical
    // cores by reading /proc/cpuinfo each time (a seventh of a training run, profiled); the
    // learners run single-threaded kernels anyway (see `single_threaded_kernels`). Set here, before
    // any thread exists.
    if std::env::var_os("RAYON_NUM_THREADS").is_none() {
        std::env::set_var("RAYON_NUM_THREADS", "1");
    }
    match Cli::parse().command {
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
