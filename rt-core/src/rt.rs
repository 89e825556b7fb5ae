//! Real-time setup of the thread that runs the loop, done once before the loop starts:
//! SCHED_FIFO priority (thread-priority), CPU affinity, `mlockall`, a prefaulted stack, and a
//! CPU wake-up latency request of 0 µs (`/dev/cpu_dma_latency`, as cyclictest makes by default):
//! idle CPUs then poll instead of entering a sleep state. In a VM a sleeping vCPU is halted and
//! its next timer wake-up waits for the host to run it again; on this project's 2-vCPU VM the
//! FCI path lost ~1,000 states and commands in 4 s that way while the host was busy (35 % of
//! the time stolen), and 30 with the request held (steal 2 %). The cost is idle CPUs kept busy.
//! Where a step is not permitted the session runs soft real-time with a clear warning, or fails
//! with [`RtSetupError`] when real time is required.

use thread_priority::unix::{
    set_thread_priority_and_policy, thread_native_id, RealtimeThreadSchedulePolicy, ScheduleParams,
    ThreadSchedulePolicy,
};
use thread_priority::ThreadPriority;

/// What to set up.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct RtSettings {
    /// SCHED_FIFO priority 1..=99; `None` keeps the normal scheduler.
    pub priority: Option<u8>,
    /// Pin the thread to this CPU.
    pub cpu: Option<usize>,
    /// Lock current and future memory (`mlockall`).
    pub lock_memory: bool,
    /// Stack to touch before the loop, KiB, so the loop never page-faults on it.
    pub prefault_stack_kib: usize,
    /// Fail instead of warning when a step is not permitted.
    pub require: bool,
    /// Ask for a CPU wake-up latency of 0 µs for the life of the process (idle CPUs poll).
    pub idle_poll: bool,
}

impl Default for RtSettings {
    fn default() -> Self {
        Self {
            priority: Some(80),
            cpu: None,
            lock_memory: true,
            prefault_stack_kib: 256,
            require: false,
            idle_poll: true,
        }
    }
}

/// What was set up.
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize)]
pub struct RtReport {
    /// SCHED_FIFO priority in force.
    pub fifo_priority: Option<u8>,
    /// CPU pinned to.
    pub cpu: Option<usize>,
    /// Whether memory is locked.
    pub memory_locked: bool,
    /// Whether the CPU wake-up latency request of 0 µs is held (idle CPUs poll).
    pub idle_poll: bool,
    /// Steps that were not permitted (the session runs soft real-time).
    pub warnings: Vec<String>,
}

impl RtReport {
    /// Whether every requested step worked.
    pub fn is_hard_real_time(&self) -> bool {
        self.warnings.is_empty() && self.fifo_priority.is_some()
    }
}

/// A required real-time step that was not permitted.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("real time was required (--require-rt) but {step} failed: {detail}")]
pub struct RtSetupError {
    /// The step.
    pub step: &'static str,
    /// Why.
    pub detail: String,
}

/// Sets up the calling thread.
pub fn apply(s: &RtSettings) -> Result<RtReport, RtSetupError> {
    let mut report = RtReport::default();
    let fail = |report: &mut RtReport, step: &'static str, detail: String| -> Result<(), RtSetupError> {
        if s.require {
            return Err(RtSetupError { step, detail });
        }
        report.warnings.push(format!("{step} failed ({detail}): running soft real-time"));
        Ok(())
    };
    if s.lock_memory {
        // SAFETY: plain syscall with constant flags.
        let rc = unsafe { libc::mlockall(libc::MCL_CURRENT | libc::MCL_FUTURE) };
        if rc == 0 {
            report.memory_locked = true;
        } else {
            fail(&mut report, "mlockall", std::io::Error::last_os_error().to_string())?;
        }
    }
    if let Some(cpu) = s.cpu {
        // SAFETY: `set` is a plain bit set, zero-initialised, used as documented.
        let rc = unsafe {
            let mut set: libc::cpu_set_t = core::mem::zeroed();
            libc::CPU_SET(cpu, &mut set);
            libc::sched_setaffinity(0, core::mem::size_of::<libc::cpu_set_t>(), &set)
        };
        if rc == 0 {
            report.cpu = Some(cpu);
        } else {
            fail(&mut report, "CPU affinity", std::io::Error::last_os_error().to_string())?;
        }
    }
    if let Some(p) = s.priority {
        let prio = ThreadPriority::from_posix(ScheduleParams { sched_priority: i32::from(p) });
        match set_thread_priority_and_policy(
            thread_native_id(),
            prio,
            ThreadSchedulePolicy::Realtime(RealtimeThreadSchedulePolicy::Fifo),
        ) {
            Ok(()) => report.fifo_priority = Some(p),
            Err(e) => fail(&mut report, "SCHED_FIFO", format!("{e:?}"))?,
        }
    }
    if s.idle_poll {
        match hold_idle_poll() {
            Ok(()) => report.idle_poll = true,
            // not a real-time step of the thread: a warning even where real time is required
            Err(e) => report.warnings.push(format!(
                "the CPU wake-up latency request (/dev/cpu_dma_latency) failed ({e}): idle CPUs may sleep, and wake late"
            )),
        }
    }
    prefault_stack(s.prefault_stack_kib);
    Ok(report)
}

/// The open request: the kernel keeps it while the file is open, so it is held until the
/// process exits (a second call finds it held).
static IDLE_POLL: std::sync::OnceLock<std::fs::File> = std::sync::OnceLock::new();

/// Holds a PM QoS CPU latency request of 0 µs (`/dev/cpu_dma_latency`, the value as a native
/// 32-bit integer) for the rest of the process.
pub fn hold_idle_poll() -> std::io::Result<()> {
    use std::io::Write;
    if IDLE_POLL.get().is_some() {
        return Ok(());
    }
    let mut f = std::fs::OpenOptions::new().write(true).open("/dev/cpu_dma_latency")?;
    f.write_all(&0i32.to_ne_bytes())?;
    let _ = IDLE_POLL.set(f);
    Ok(())
}

#[inline(never)]
fn prefault_stack(kib: usize) {
    const CHUNK: usize = 16 * 1024;
    fn touch(left: usize) {
        let mut buf = [0u8; CHUNK];
        // black_box keeps the writes (and so the page faults) from being optimised away
        core::hint::black_box(&mut buf);
        if left > CHUNK {
            touch(left - CHUNK);
        }
        core::hint::black_box(&buf);
    }
    if kib > 0 {
        touch(kib * 1024);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nothing_requested_is_hard_failure_free() {
        let r = apply(&RtSettings {
            priority: None,
            cpu: None,
            lock_memory: false,
            prefault_stack_kib: 64,
            require: true,
            idle_poll: false,
        })
        .expect("no-op setup");
        assert!(r.warnings.is_empty());
        assert!(!r.is_hard_real_time(), "no FIFO priority was asked for");
    }

    #[test]
    fn an_impossible_cpu_warns_or_fails_as_asked() {
        let s = RtSettings {
            priority: None,
            cpu: Some(1023),
            lock_memory: false,
            prefault_stack_kib: 0,
            require: false,
            idle_poll: false,
        };
        let r = std::thread::spawn(move || apply(&s)).join().expect("thread").expect("soft fallback");
        assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
        let s = RtSettings {
            priority: None,
            cpu: Some(1023),
            lock_memory: false,
            prefault_stack_kib: 0,
            require: true,
            idle_poll: false,
        };
        let e = std::thread::spawn(move || apply(&s)).join().expect("thread").expect_err("required");
        assert_eq!(e.step, "CPU affinity");
    }
}
