//! `twinsync`: the launcher. `twinsync demo` runs the main job on the simulated Panda.
//!
//! Until the agent, bridge and twin exist (later issues), the demo is the real-time core on the
//! sim backend with the star-drawing operator, publishing every frame over iceoryx2.

use clap::{Parser, Subcommand};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// twinsync: keep a robot arm's digital twin in step over a real network.
#[derive(Debug, Parser)]
#[command(name = "twinsync", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Debug, Subcommand)]
enum Cmd {
    /// Run the demo on the simulated Panda: the star operator drives the arm at 1 kHz.
    Demo {
        /// Length, e.g. 5s, 20s.
        #[arg(long, default_value = "5s")]
        duration: String,
        /// Seed of the simulated world and the operator.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Write the JSON summary here.
        #[arg(long)]
        json: Option<std::path::PathBuf>,
    },
}

fn main() -> anyhow::Result<()> {
    let Cmd::Demo { duration, seed, json } = Cli::parse().command;
    let settings = rt_core::cli::Args {
        duration: Some(duration),
        seed: Some(seed),
        json: json.clone(),
        ..rt_core::cli::Args::default_for_demo()
    }
    .settings()?;
    println!(
        "twinsync demo: the simulated Panda follows a person drawing a star, 1 kHz, frames over iceoryx2 (`{}`)",
        rt_core::ipc::ServiceNames::new(&settings.service_prefix).joint_frames()
    );
    let summary = rt_core::session::run_session(&settings, Arc::new(AtomicBool::new(false)))?;
    for w in &summary.rt.warnings {
        eprintln!("twinsync: warning: {w}");
    }
    if let Some(path) = &json {
        std::fs::write(path, serde_json::to_string_pretty(&summary)?)?;
    }
    print!("{summary}");
    anyhow::ensure!(summary.end == "finished", "the session ended early: {}", summary.error.unwrap_or_default());
    Ok(())
}
