//! An independent witness of the machine's stalls during a real-time test: one thread per CPU,
//! pinned, at SCHED_FIFO 90 (above the FCI server's 80 and the client's 70), waking at 1 ms
//! deadlines as cyclictest does and counting the wake-ups that came late. A real-time path that
//! lost commands while its witnesses woke on time lost them by its own doing; one that lost them
//! while the witnesses were woken late beside it met the host's stalls, which nothing in the
//! guest runs through. The witnesses' own work is a clock read per millisecond.
//!
//! A stall is counted in the path's unit, cycles: one of d ms wakes each witness late once but
//! takes up to d states and d commands from the path, so the witnesses also count the deadlines
//! they missed (the late one and those it dropped).

use sim_backend::clock::{Pacer, Pacing};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering::Relaxed};
use std::sync::Arc;

/// A wake-up this late or more counts: a quarter of the FCI cycle, as much as the state's trip
/// to the client, its work and the command's trip back may take before the robot's deadline.
pub const LATE_NS: u64 = 250_000;

/// The witnesses, running until dropped.
#[derive(Debug)]
pub struct Witness {
    stop: Arc<AtomicBool>,
    late: Arc<AtomicU64>,
    wakeups: Arc<AtomicU64>,
    missed: Arc<AtomicU64>,
    threads: Vec<std::thread::JoinHandle<()>>,
}

impl Witness {
    /// One witness per CPU of the machine.
    pub fn start() -> Self {
        let (stop, late, wakeups, missed) =
            (Arc::default(), Arc::new(AtomicU64::new(0)), Arc::new(AtomicU64::new(0)), Arc::new(AtomicU64::new(0)));
        let cpus = std::thread::available_parallelism().map_or(1, usize::from);
        let threads = (0..cpus)
            .map(|cpu| {
                let (stop, late, wakeups, missed): (Arc<AtomicBool>, _, _, _) =
                    (Arc::clone(&stop), late.clone(), wakeups.clone(), missed.clone());
                std::thread::spawn(move || {
                    let _ = rt_core::rt::apply(&rt_core::rt::RtSettings {
                        priority: Some(90),
                        cpu: Some(cpu),
                        lock_memory: false,
                        prefault_stack_kib: 64,
                        require: false,
                        // the rig's request (if any) is the process's: the witness adds none
                        idle_poll: false,
                    });
                    let mut pacer = Pacer::new(Pacing::RealTime, 1_000_000);
                    while !stop.load(Relaxed) {
                        let w = pacer.wait_next();
                        let l = w.lateness_ns.unwrap_or(0);
                        wakeups.fetch_add(1, Relaxed);
                        let dropped = pacer.drop_missed(l);
                        if l >= LATE_NS {
                            late.fetch_add(1, Relaxed);
                            missed.fetch_add(1 + dropped, Relaxed);
                        }
                    }
                })
            })
            .collect();
        Self { stop, late, wakeups, missed, threads }
    }

    /// Wake-ups so far, those [`LATE_NS`] late or more, and the deadlines those late wake-ups
    /// missed (each late one, and the 1 ms deadlines that passed before it woke).
    pub fn counts(&self) -> (u64, u64, u64) {
        (self.wakeups.load(Relaxed), self.late.load(Relaxed), self.missed.load(Relaxed))
    }
}

impl Drop for Witness {
    fn drop(&mut self) {
        self.stop.store(true, Relaxed);
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}
