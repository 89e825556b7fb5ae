//! The witness of the host's stalls, a process of its own beside the one being judged: one thread
//! per CPU, pinned, at SCHED_FIFO 90 (above rt-core's tick, the FCI server's 80 and the client's
//! 70), waking at 1 ms deadlines as cyclictest does. It testifies to nothing but the host: its
//! own work is a clock read per millisecond, and it shares no code path with what it judges.
//!
//! Lines on stdout (times on `CLOCK_MONOTONIC`, which every process of the host shares):
//! - `stall <woke_ns> <late_ns> <missed>`: a wake-up [`LATE_NS`] late or more, when it woke, how
//!   late, and the 1 ms deadlines it missed (the late one and those that passed before it woke);
//! - `now <ns> <wakeups>` every 20 ms: every stall up to `ns` has been said, and the wake-ups so far.
//!
//! It exits when its stdin closes (the test that started it is gone).
//!
//! `--hog MS/PERIOD_MS` makes the host stall, for showing what the judgement does with a stall:
//! one thread per CPU at SCHED_FIFO 99, pinned, spins MS ms of every PERIOD_MS, taking the CPU
//! from everything below it (rt-core, the FCI server and client, and the witness's own threads,
//! which see it as any stall). `.ci/run` never passes it; `TWINSYNC_HOST_HOG` hands it on.

use franka_facts::clock::monotonic_ns;
use sim_backend::clock::{Pacer, Pacing};
use std::io::{Read, Write};
use std::sync::atomic::{AtomicU64, Ordering::Relaxed};
use std::sync::mpsc;
use std::sync::Arc;
use std::time::Duration;
use system_tests::witness::LATE_NS;

/// Spins `ms` of every `period_ms` on `cpu` at SCHED_FIFO 99.
fn hog(cpu: usize, ms: u64, period_ms: u64) {
    let _ = rt_core::rt::apply(&rt_core::rt::RtSettings {
        priority: Some(99),
        cpu: Some(cpu),
        lock_memory: false,
        prefault_stack_kib: 64,
        require: false,
        idle_poll: false,
    });
    // periods on absolute times: a late wake-up shortens the next rest, it never shifts the rest
    let mut start = monotonic_ns();
    loop {
        let until = start + ms * 1_000_000;
        while monotonic_ns() < until {
            std::hint::spin_loop();
        }
        start += period_ms * 1_000_000;
        std::thread::sleep(Duration::from_nanos(start.saturating_sub(monotonic_ns())));
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let hog_arg = (a == "--hog").then(|| args.next()).flatten();
        let Some((ms, period)) = hog_arg.as_deref().and_then(|v| v.split_once('/')) else {
            eprintln!("stall-witness: unknown argument {a} (usage: stall-witness [--hog MS/PERIOD_MS])");
            std::process::exit(2);
        };
        let (Ok(ms), Ok(period)) = (ms.parse::<u64>(), period.parse::<u64>()) else {
            eprintln!("stall-witness: --hog takes MS/PERIOD_MS, not {ms}/{period}");
            std::process::exit(2);
        };
        let cpus = std::thread::available_parallelism().map_or(1, usize::from);
        for cpu in 0..cpus {
            std::thread::spawn(move || hog(cpu, ms, period));
        }
    }
    let wakeups = Arc::new(AtomicU64::new(0));
    let (tx, rx) = mpsc::channel::<(u64, u64, u64)>();
    let cpus = std::thread::available_parallelism().map_or(1, usize::from);
    for cpu in 0..cpus {
        let (tx, wakeups) = (tx.clone(), Arc::clone(&wakeups));
        std::thread::spawn(move || {
            // best effort: without real time the witness still reports, and sees more stalls
            let _ = rt_core::rt::apply(&rt_core::rt::RtSettings {
                priority: Some(90),
                cpu: Some(cpu),
                lock_memory: false,
                prefault_stack_kib: 64,
                require: false,
                idle_poll: false,
            });
            let mut pacer = Pacer::new(Pacing::RealTime, 1_000_000);
            loop {
                let w = pacer.wait_next();
                let late = w.lateness_ns.unwrap_or(0);
                wakeups.fetch_add(1, Relaxed);
                let dropped = pacer.drop_missed(late);
                if late >= LATE_NS && tx.send((monotonic_ns(), late, 1 + dropped)).is_err() {
                    return;
                }
            }
        });
    }
    drop(tx);
    // the parent's end of stdin closing ends the witness
    std::thread::spawn(|| {
        let mut sink = [0u8; 64];
        while std::io::stdin().read(&mut sink).is_ok_and(|n| n > 0) {}
        std::process::exit(0);
    });
    let mut out = std::io::stdout().lock();
    loop {
        // every stall sent before `now` was read is in the channel: drain, then say the time
        let now = monotonic_ns();
        while let Ok((woke, late, missed)) = rx.try_recv() {
            if writeln!(out, "stall {woke} {late} {missed}").is_err() {
                return;
            }
        }
        if writeln!(out, "now {now} {}", wakeups.load(Relaxed)).and_then(|()| out.flush()).is_err() {
            return;
        }
        // the cadence of the `now` lines only: each carries its own time, so drift is harmless
        std::thread::sleep(Duration::from_millis(20));
    }
}
