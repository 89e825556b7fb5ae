//! `rt-bench`: the real-time benchmark. Runs the 1 kHz loop on the sim backend under SCHED_FIFO
//! with a subscriber process attached and, in the same run and concurrently, `cyclictest` at the
//! same period and priority; then a bare iceoryx2 publisher (no simulator, no tick) as the IPC
//! reference, again beside cyclictest. Prints both side by side and writes JSON (`--json`).
//!
//! Concurrent, not one after the other: the VM's millisecond stalls then hit both runs alike,
//! and the ratio measures the loop rather than the minute it ran in.

use anyhow::Context;
use clap::Parser;
use rt_core::config::{FileConfig, Settings};
use serde_json::json;
use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use tools::cyclictest;
use tools::latency::{histogram, ratio, summarise_ns, Summary};

/// Benchmarks the 1 kHz loop against cyclictest and a bare iceoryx2 publisher.
#[derive(Debug, Parser)]
struct Args {
    /// Length of the loop and cyclictest runs, s.
    #[arg(long, default_value_t = 60)]
    seconds: u64,
    /// SCHED_FIFO priority of both the loop and cyclictest.
    #[arg(long, default_value_t = 90)]
    priority: u8,
    /// Pin the loop to this CPU (cyclictest is pinned to the other one).
    #[arg(long)]
    cpu: Option<usize>,
    /// Length of the bare iceoryx2 reference run, s.
    #[arg(long, default_value_t = 10)]
    reference_seconds: u64,
    /// cyclictest binary.
    #[arg(long, default_value = "cyclictest")]
    cyclictest: String,
    /// Write the results here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
}

#[derive(Debug, serde::Deserialize, serde::Serialize)]
struct ProbeReport {
    latency_us: Summary,
    frames: u64,
    missed: u64,
}

fn start_probe(prefix: &str) -> anyhow::Result<(Child, BufReader<std::process::ChildStdout>)> {
    let probe = tools::sibling_binary("frame-probe")
        .context("frame-probe is not built next to rt-bench (cargo build --release -p tools)")?;
    let mut child = Command::new(probe)
        .args(["--prefix", prefix])
        .stdout(Stdio::piped())
        .spawn()
        .context("cannot start frame-probe")?;
    let mut out = BufReader::new(child.stdout.take().context("probe stdout")?);
    let mut line = String::new();
    out.read_line(&mut line)?;
    anyhow::ensure!(line.trim() == "ready", "frame-probe did not start: {line}");
    Ok((child, out))
}

fn finish_probe(mut child: Child, mut out: BufReader<std::process::ChildStdout>) -> anyhow::Result<ProbeReport> {
    let mut line = String::new();
    out.read_line(&mut line)?;
    child.wait()?;
    serde_json::from_str(line.trim()).with_context(|| format!("frame-probe said `{line}`"))
}

/// A bare 1 kHz iceoryx2 publisher with the same RT setup: no simulator, no tick.
fn reference_publisher(prefix: &str, seconds: u64, priority: u8, cpu: Option<usize>) -> anyhow::Result<Summary> {
    let prefix = prefix.to_string();
    let h = std::thread::spawn(move || -> anyhow::Result<Summary> {
        let names = rt_core::ipc::ServiceNames::new(&prefix);
        let node = rt_core::ipc::create_node("rt-bench-reference")?;
        let service = rt_core::ipc::joint_frame_service(&node, &names)?;
        let publisher = service
            .publisher_builder()
            .backpressure_strategy(iceoryx2::prelude::BackpressureStrategy::DiscardData)
            .create()
            .map_err(|e| anyhow::anyhow!("{e:?}"))?;
        rt_core::rt::apply(&rt_core::rt::RtSettings { priority: Some(priority), cpu, ..Default::default() })?;
        let mut pacer = sim_backend::clock::Pacer::new(sim_backend::clock::Pacing::RealTime, 1_000_000);
        let mut cost = histogram();
        for seq in 0..seconds * 1000 {
            pacer.wait_next();
            let t0 = sim_backend::clock::monotonic_ns();
            let frame = rt_core::frames::JointFrame { seq, sent_ns: t0, ..rt_core::frames::JointFrame::ZERO };
            if let Ok(s) = publisher.loan_uninit() {
                let _ = s.write_payload(frame).send();
            }
            cost.saturating_record((sim_backend::clock::monotonic_ns() - t0).max(1));
        }
        Ok(summarise_ns(&cost))
    });
    h.join().map_err(|_| anyhow::anyhow!("reference publisher panicked"))?
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    let pid = std::process::id();
    let prefix = format!("rt-bench-{pid}");
    let other_cpu = args.cpu.map(|c| if c == 0 { 1 } else { 0 });

    // 1. The loop and cyclictest, concurrently, with a subscriber process attached.
    let (probe, probe_out) = start_probe(&prefix)?;
    let cyc = cyclictest::start(&args.cyclictest, args.priority, 1000, args.seconds * 1000, other_cpu)?;
    let toml = format!(
        "[session]\nduration = \"{}s\"\nclock = \"real-time\"\nsource = \"star\"\nseed = 1\n[control]\nauto-recover = 1000\n[rt]\npriority = {}\n{}[ipc]\nservice-prefix = \"{prefix}\"\n",
        args.seconds,
        args.priority,
        args.cpu.map(|c| format!("cpu = {c}\n")).unwrap_or_default()
    );
    let settings = Settings::from_file_config(&FileConfig::parse(&toml, std::path::Path::new("rt-bench"))?)?;
    eprintln!("rt-bench: {} s of the 1 kHz loop (SCHED_FIFO {}) beside cyclictest ...", args.seconds, args.priority);
    let summary = rt_core::session::run_session(&settings, Arc::new(AtomicBool::new(false)))?;
    let cyc = cyclictest::finish(cyc, 1000)?;
    let frames = finish_probe(probe, probe_out)?;

    // 2. The IPC reference: a bare publisher, same subscriber process.
    eprintln!("rt-bench: {} s of a bare iceoryx2 publisher ...", args.reference_seconds);
    let ref_prefix = format!("rt-bench-ref-{pid}");
    let (probe, probe_out) = start_probe(&ref_prefix)?;
    // cyclictest runs beside the bare publisher too, so both IPC runs share the same conditions
    let cyc_ref = cyclictest::start(&args.cyclictest, args.priority, 1000, args.reference_seconds * 1000, other_cpu)?;
    let ref_publish = reference_publisher(&ref_prefix, args.reference_seconds, args.priority, args.cpu)?;
    let _ = cyclictest::finish(cyc_ref, 1000)?;
    let raw = finish_probe(probe, probe_out)?;

    println!(
        "session: {} after {} ticks ({} states lost, {} reflexes recovered from: {}){}",
        summary.end,
        summary.ticks,
        summary.states_lost,
        summary.reflexes_recovered.len(),
        summary.reflexes_recovered.join(", "),
        summary.error.as_ref().map(|e| format!(": {e}")).unwrap_or_default()
    );
    let l = summary.lateness_us;
    let c = cyc.latency_us;
    println!("wake-up lateness, us      {:>9} {:>9} {:>9} {:>9} {:>9}", "p50", "p99", "p99.9", "max", "overruns");
    println!(
        "  twinsync loop           {:>9.1} {:>9.1} {:>9.1} {:>9.1} {:>9}",
        l.p50, l.p99, l.p999, l.max, summary.overruns
    );
    println!(
        "  cyclictest (same run)   {:>9.1} {:>9.1} {:>9.1} {:>9.1} {:>9}",
        c.p50, c.p99, c.p999, c.max, cyc.overruns
    );
    println!(
        "  ratio loop/cyclictest   {:>9.2} {:>9.2} {:>9.2} {:>9.2}",
        ratio(l.p50, c.p50),
        ratio(l.p99, c.p99),
        ratio(l.p999, c.p999),
        ratio(l.max, c.max)
    );
    let t = summary.tick_us;
    println!("tick duration, us         {:>9.1} {:>9.1} {:>9.1} {:>9.1}", t.p50, t.p99, t.p999, t.max);
    let p = summary.publish_us;
    println!(
        "publish per frame, us     {:>9.2} {:>9.2} {:>9.2} {:>9.2}   (bare publisher: {:.2} {:.2} {:.2} {:.2})",
        p.p50, p.p99, p.p999, p.max, ref_publish.p50, ref_publish.p99, ref_publish.p999, ref_publish.max
    );
    let (f, r) = (frames.latency_us, raw.latency_us);
    println!(
        "one-way iceoryx2, us      {:>9.1} {:>9.1} {:>9.1} {:>9.1}   ({} frames, {} missed)",
        f.p50, f.p99, f.p999, f.max, frames.frames, frames.missed
    );
    println!(
        "  bare publisher          {:>9.1} {:>9.1} {:>9.1} {:>9.1}   ({} frames, {} missed)",
        r.p50, r.p99, r.p999, r.max, raw.frames, raw.missed
    );
    let p99_ok = l.p99 <= 1.2 * c.p99;
    let overruns_ok = summary.overruns <= cyc.overruns;
    println!(
        "target: loop p99 within 1.2x cyclictest p99: {}; overruns not above cyclictest's: {}",
        if p99_ok { "met" } else { "missed" },
        if overruns_ok { "met" } else { "missed" }
    );

    if let Some(path) = &args.json {
        let v = json!({
            "seconds": args.seconds,
            "priority": args.priority,
            "loop": { "end": summary.end, "error": summary.error, "ticks": summary.ticks, "states_lost": summary.states_lost, "reflexes_recovered": summary.reflexes_recovered, "lateness_us": l, "overruns": summary.overruns, "late_wakeups": summary.late_wakeups, "tick_us": t, "publish_us": p,
                      "frames_published": summary.frames_published, "publish_failures": summary.publish_failures, "rt": summary.rt },
            "cyclictest": cyc,
            "ratio_loop_to_cyclictest": { "p50": ratio(l.p50, c.p50), "p99": ratio(l.p99, c.p99), "p999": ratio(l.p999, c.p999), "max": ratio(l.max, c.max) },
            "ipc_one_way_us": { "twinsync_frames": frames, "bare_publisher": raw, "ratio_p50": ratio(f.p50, r.p50), "ratio_p99": ratio(f.p99, r.p99) },
            "bare_publish_us": ref_publish,
            "targets": { "p99_within_1_2x_cyclictest": p99_ok, "overruns_not_above_cyclictest": overruns_ok },
        });
        std::fs::write(path, serde_json::to_string_pretty(&v)?)
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
}
