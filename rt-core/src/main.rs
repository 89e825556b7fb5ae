//! `rt-core`: runs the 1 kHz loop on the sim backend and prints (or writes) its summary.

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
        print_summary(&summary);
    }
    Ok(if summary.end == "finished" { std::process::ExitCode::SUCCESS } else { std::process::ExitCode::from(1) })
}

fn print_summary(s: &rt_core::session::SessionSummary) {
    println!("twinsync rt-core: {} backend, {} clock, seed {}", s.backend, s.clock, s.seed);
    println!("  source      {}", s.source);
    if let Some(r) = &s.source_report {
        println!("  loaded      {r}");
    }
    println!("  ended       {}{}", s.end, s.error.as_ref().map(|e| format!(": {e}")).unwrap_or_default());
    println!("  ticks       {} ({} frames published, {} failed, {} states lost)", s.ticks, s.frames_published, s.publish_failures, s.states_lost);
    let p = |x: &rt_core::stats::PercentilesUs| format!("p50 {:.1}  p99 {:.1}  p99.9 {:.1}  max {:.1} us", x.p50, x.p99, x.p999, x.max);
    if s.lateness_us.count > 0 {
        println!("  lateness    {}", p(&s.lateness_us));
    }
    println!("  tick        {}", p(&s.tick_us));
    println!("  publish     {}", p(&s.publish_us));
    println!("  overruns    {} (late wake-ups {})", s.overruns, s.late_wakeups);
    println!(
        "  targets     {} taken, {} refused, {} clamped; holding {} ticks, watchdog trips {}",
        s.targets_received, s.targets_rejected, s.targets_clamped, s.holding_ticks, s.watchdog_trips
    );
    println!("  subscribers {} at most", s.subscribers_max);
    let rt = &s.rt;
    println!(
        "  real time   SCHED_FIFO {}, cpu {}, memory {}",
        rt.fifo_priority.map_or("off".into(), |p| p.to_string()),
        rt.cpu.map_or("any".into(), |c| c.to_string()),
        if rt.memory_locked { "locked" } else { "not locked" }
    );
}
