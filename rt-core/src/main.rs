//! `rt-core`: runs the 1 kHz loop on a robot backend (the simulated Panda, or the real arm through
//! libfranka-rs with the `franka` feature) and prints (or writes) its summary.

use anyhow::Context;
use clap::Parser;
use rt_core::cli::Args;

fn main() -> std::process::ExitCode {
    match run() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("rt-core: error: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}

fn run() -> anyhow::Result<std::process::ExitCode> {
    let args = Args::parse();
    let settings = args.settings()?;
    // Ctrl-C ends the session at the next tick and the summary is still written
    let stop = rt_core::signals::stop_on_signals();
    let summary = rt_core::session::run_session(&settings, stop)?;
    for w in &summary.rt.warnings {
        eprintln!("rt-core: warning: {w}");
    }
    let json = serde_json::to_string_pretty(&summary)?;
    if let Some(path) = &settings.json {
        std::fs::write(path, &json).with_context(|| format!("cannot write {}", path.display()))?;
    }
    if args.quiet {
        println!("{json}");
    } else {
        print!("{summary}");
    }
    Ok(if summary.end == "finished" { std::process::ExitCode::SUCCESS } else { std::process::ExitCode::from(1) })
}
