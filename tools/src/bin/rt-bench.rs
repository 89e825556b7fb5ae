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
    /// Run the loop without the subscriber process (a busy-polling probe that takes a CPU).
    #[arg(long)]
    no_probe: bool,
    /// Write the results here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
}

/// The bare publisher's run: its publish cost, and its own wake-up lateness and overruns (the
/// loop's pacing and IPC with the tick's work and rt-core's other threads removed).
#[derive(Debug, serde::Serialize)]
struct Bare {
    publish_us: Summary,
    lateness_us: Summary,
    overruns: u64,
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
fn reference_publisher(prefix: &str, seconds: u64, priority: u8, cpu: Option<usize>) -> anyhow::Result<Bare> {
    let prefix = prefix.to_string();
    let h = std::thread::spawn(move || -> anyhow::Result<Bare> {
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
        let (mut cost, mut late, mut overruns) = (histogram(), histogram(), 0u64);
        for seq in 0..seconds * 1000 {
            let wake = pacer.wait_next();
            let lateness = wake.lateness_ns.unwrap_or(0);
            late.saturating_record(lateness.max(1));
            // as the loop and cyclictest do: a wake-up a period late drops the deadlines past
            if pacer.drop_missed(lateness) > 0 {
                overruns += 1;
            }
            let t0 = franka_facts::clock::monotonic_ns();
            let frame = rt_core::frames::JointFrame { seq, sent_ns: t0, ..rt_core::frames::JointFrame::ZERO };
            if let Ok(s) = publisher.loan_uninit() {
                let _ = s.write_payload(frame).send();
            }
            cost.saturating_record((franka_facts::clock::monotonic_ns() - t0).max(1));
        }
        Ok(Bare { publish_us: summarise_ns(&cost), lateness_us: summarise_ns(&late), overruns })
    });
    h.join().map_err(|_| anyhow::anyhow!("reference publisher panicked"))?
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    let pid = std::process::id();
    let prefix = format!("rt-bench-{pid}");
    let other_cpu = args.cpu.map(|c| if c == 0 { 1 } else { 0 });

    // 1. The loop and cyclictest, concurrently, with a subscriber process attached.
    let probe = if args.no_probe { None } else { Some(start_probe(&prefix)?) };
    let cyc = cyclictest::start(&args.cyclictest, args.priority, 1000, args.seconds * 1000, other_cpu)?;
    let toml = format!(
        "[session]\nduration = \"{}s\"\nclock = \"real-time\"\nsource = \"star\"\nseed = 1\n[control]\nauto-recover = 1000\n[rt]\npriority = {}\n{}[ipc]\nservice-prefix = \"{prefix}\"\n",
        args.seconds,
        args.priority,
        args.cpu.map(|c| format!("cpu = {c}\n")).unwrap_or_default()
    );
    let settings = Settings::from_file_config(&FileConfig::parse(&toml, std::path::Path::new("rt-bench"))?)?;
    eprintln!("rt-bench: {} s of the 1 kHz loop (SCHED_FIFO {}) beside cyclictest ...", args.seconds, args.priority);
    let steal_before = tools::steal::steal_ms();
    let summary = rt_core::session::run_session(&settings, Arc::new(AtomicBool::new(false)))?;
    let steal = tools::steal::steal_during(&steal_before, &tools::steal::steal_ms());
    let cyc = cyclictest::finish(cyc, 1000)?;
    let frames = probe.map(|(p, out)| finish_probe(p, out)).transpose()?;

    // 2. The IPC reference: a bare publisher, same subscriber process.
    eprintln!("rt-bench: {} s of a bare iceoryx2 publisher ...", args.reference_seconds);
    let ref_prefix = format!("rt-bench-ref-{pid}");
    let (probe, probe_out) = start_probe(&ref_prefix)?;
    // cyclictest runs beside the bare publisher too, so both IPC runs share the same conditions
    let cyc_ref = cyclictest::start(&args.cyclictest, args.priority, 1000, args.reference_seconds * 1000, other_cpu)?;
    let bare = reference_publisher(&ref_prefix, args.reference_seconds, args.priority, args.cpu)?;
    let cyc_ref = cyclictest::finish(cyc_ref, 1000)?;
    let ref_publish = bare.publish_us;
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
    println!(
        "  late wake-ups (> 1 period; cyclictest's overrun): loop {} ({} behind its own work, {} woken late), cyclictest {}",
        summary.late_wakeups,
        summary.late_wakeups_overdue,
        summary.late_wakeups - summary.late_wakeups_overdue,
        cyc.overruns
    );
    let t = summary.tick_us;
    println!("tick duration, us         {:>9.1} {:>9.1} {:>9.1} {:>9.1}", t.p50, t.p99, t.p999, t.max);
    let b = summary.backend_us;
    println!("sim arm's work per cycle  {:>9.1} {:>9.1} {:>9.1} {:>9.1}", b.p50, b.p99, b.p999, b.max);
    println!(
        "host steal during the loop run, ms per CPU: {}",
        steal.iter().map(|v| format!("{v:.0}")).collect::<Vec<_>>().join(" ")
    );
    let p = summary.publish_us;
    println!(
        "publish per frame, us     {:>9.2} {:>9.2} {:>9.2} {:>9.2}   (bare publisher: {:.2} {:.2} {:.2} {:.2})",
        p.p50, p.p99, p.p999, p.max, ref_publish.p50, ref_publish.p99, ref_publish.p999, ref_publish.max
    );
    let (bl, bc) = (bare.lateness_us, cyc_ref.latency_us);
    println!(
        "  bare publisher lateness {:>9.1} {:>9.1} {:>9.1} {:>9.1} {:>9}   (its cyclictest: {:.1} {:.1} {:.1} {:.1} {}; ratio p99.9 {:.2}, overruns {:.2})",
        bl.p50, bl.p99, bl.p999, bl.max, bare.overruns, bc.p50, bc.p99, bc.p999, bc.max, cyc_ref.overruns,
        ratio(bl.p999, bc.p999),
        ratio(bare.overruns as f64, cyc_ref.overruns as f64)
    );
    let r = raw.latency_us;
    if let Some(frames) = &frames {
        let f = frames.latency_us;
        println!(
            "one-way iceoryx2, us      {:>9.1} {:>9.1} {:>9.1} {:>9.1}   ({} frames, {} missed)",
            f.p50, f.p99, f.p999, f.max, frames.frames, frames.missed
        );
    }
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
            "loop": { "end": summary.end, "error": summary.error, "ticks": summary.ticks, "states_lost": summary.states_lost, "reflexes_recovered": summary.reflexes_recovered, "lateness_us": l, "overruns": summary.overruns, "late_wakeups": summary.late_wakeups, "late_wakeups_overdue": summary.late_wakeups_overdue, "tick_us": t, "backend_us": b, "publish_us": p,
                      "frames_published": summary.frames_published, "publish_failures": summary.publish_failures, "rt": summary.rt },
            "cyclictest": cyc,
            "ratio_loop_to_cyclictest": { "p50": ratio(l.p50, c.p50), "p99": ratio(l.p99, c.p99), "p999": ratio(l.p999, c.p999), "max": ratio(l.max, c.max) },
            "probe": !args.no_probe,
            "ratio_overruns_loop_to_cyclictest": ratio(summary.overruns as f64, cyc.overruns as f64),
            // like for like: wake-ups more than a period late, by both
            "ratio_late_wakeups_loop_to_cyclictest": ratio(summary.late_wakeups as f64, cyc.overruns as f64),
            "ratio_woken_late_loop_to_cyclictest": ratio((summary.late_wakeups - summary.late_wakeups_overdue) as f64, cyc.overruns as f64),
            "steal_ms_per_cpu": steal,
            "ipc_one_way_us": { "twinsync_frames": frames, "bare_publisher": raw,
                "ratio_p50": frames.as_ref().map(|f| ratio(f.latency_us.p50, r.p50)), "ratio_p99": frames.as_ref().map(|f| ratio(f.latency_us.p99, r.p99)) },
            "bare_publish_us": ref_publish,
            "bare_publisher": { "lateness_us": bl, "overruns": bare.overruns, "cyclictest": cyc_ref,
                "ratio_to_its_cyclictest": { "p50": ratio(bl.p50, bc.p50), "p99": ratio(bl.p99, bc.p99), "p999": ratio(bl.p999, bc.p999), "overruns": ratio(bare.overruns as f64, cyc_ref.overruns as f64) } },
            "targets": { "p99_within_1_2x_cyclictest": p99_ok, "overruns_not_above_cyclictest": overruns_ok },
        });
        std::fs::write(path, serde_json::to_string_pretty(&v)?)
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
}
