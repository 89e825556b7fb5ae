//! `rt-core`: runs the 1 kHz loop on a robot backend (the simulated Panda, or the real arm through
//! libfranka-rs with the `franka` feature) and prints (or writes) its summary.

use anyhow::Context;
use clap::Parser;
use rt_core::cli::Args;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

static STOP: OnceLock<Arc<AtomicBool>> = OnceLock::new();

extern "C" fn on_signal(_: libc::c_int) {
    if let Some(stop) = STOP.get() {
        stop.store(true, Ordering::Relaxed);
    }
}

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
    let stop = STOP.get_or_init(|| Arc::new(AtomicBool::new(false))).clone();
    // SAFETY: the handler only loads an initialised OnceLock and stores to an atomic, both
    // async-signal-safe; Ctrl-C ends the session at the next tick and the summary is still written.
    unsafe {
        libc::signal(libc::SIGINT, on_signal as *const () as libc::sighandler_t);
        libc::signal(libc::SIGTERM, on_signal as *const () as libc::sighandler_t);
    }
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
