//! A deadline on every call into the arm's client library (libfranka-rs, franka-rs). Some of
//! their waits have no timeout (the TCP response to a request; on a closed connection
//! libfranka-rs spins forever), so a thread of its own
//! watches: when a call overruns, the [`HangHandler`] runs — by default it reports the hang and
//! exits the process, instead of leaving an operator in front of a frozen controller.
//!
//! The RT thread only stores a deadline (one relaxed atomic store) per cycle.

use franka_facts::clock::monotonic_ns;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicU8, Ordering::Relaxed};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Duration;

/// The client library's call being watched.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Call {
    /// `Robot::new`: TCP connect, Connect request, first UDP state.
    Connect = 1,
    /// A setter (collision behaviour, impedance).
    Setter = 2,
    /// A motion or read loop (fed every cycle).
    Loop = 3,
    /// Reading the state after a motion ended.
    ReadState = 4,
    /// `automatic_error_recovery`.
    Recovery = 5,
}

impl Call {
    fn from_u8(v: u8) -> Option<Self> {
        [Call::Connect, Call::Setter, Call::Loop, Call::ReadState, Call::Recovery].into_iter().find(|c| *c as u8 == v)
    }

    fn what(self) -> &'static str {
        match self {
            Call::Connect => "connecting (TCP connect, version check, first UDP state)",
            Call::Setter => "a settings request",
            Call::Loop => "the motion loop (no state or response from the robot)",
            Call::ReadState => "reading the state after the motion ended",
            Call::Recovery => "automatic error recovery",
        }
    }
}

/// A call that overran its deadline.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HangReport {
    /// The call.
    pub call: Call,
    /// How long it had been silent when the watchdog fired.
    pub silent: Duration,
    /// The robot's address.
    pub address: String,
    /// The client library (`libfranka-rs`, `franka-rs`).
    pub client: &'static str,
}

impl core::fmt::Display for HangReport {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "{} got no answer from the robot at {} for {} ms during {}: the connection is lost",
            self.client,
            self.address,
            self.silent.as_millis(),
            self.call.what()
        )
    }
}

/// What to do about a hang. The hung thread cannot be woken: the handler runs on the watchdog's
/// thread while it stays stuck.
pub type HangHandler = Arc<dyn Fn(&HangReport) + Send + Sync>;

/// The default handler: report and exit with status 3.
pub fn exit_on_hang() -> HangHandler {
    Arc::new(|r: &HangReport| {
        eprintln!("rt-core: error: {r}; exiting instead of hanging");
        std::process::exit(3);
    })
}

#[derive(Debug, Default)]
struct Shared {
    /// `CLOCK_MONOTONIC` deadline of the watched call, ns; 0 when nothing is watched.
    deadline_ns: AtomicU64,
    /// When the deadline was last set, ns.
    armed_at_ns: AtomicU64,
    call: AtomicU8,
    stop: AtomicBool,
    fired: AtomicBool,
}

/// The watchdog thread and its deadline.
pub struct Watchdog {
    shared: Arc<Shared>,
    thread: Option<JoinHandle<()>>,
}

impl core::fmt::Debug for Watchdog {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Watchdog").field("fired", &self.fired()).finish()
    }
}

impl Watchdog {
    /// Starts the watching thread (it checks every 10 ms).
    pub fn spawn(address: String, client: &'static str, on_hang: HangHandler) -> std::io::Result<Self> {
        let shared = Arc::new(Shared::default());
        let s = shared.clone();
        let thread = std::thread::Builder::new().name("franka-watchdog".into()).spawn(move || {
            while !s.stop.load(Relaxed) {
                std::thread::sleep(Duration::from_millis(10));
                let deadline = s.deadline_ns.load(Relaxed);
                let now = monotonic_ns();
                if deadline != 0 && now > deadline && !s.fired.swap(true, Relaxed) {
                    let report = HangReport {
                        call: Call::from_u8(s.call.load(Relaxed)).unwrap_or(Call::Loop),
                        silent: Duration::from_nanos(now.saturating_sub(s.armed_at_ns.load(Relaxed))),
                        address: address.clone(),
                        client,
                    };
                    on_hang(&report);
                }
            }
        })?;
        Ok(Self { shared, thread: Some(thread) })
    }

    /// Watches `call`, which must make progress within `timeout`.
    pub fn arm(&self, call: Call, timeout: Duration) {
        self.shared.call.store(call as u8, Relaxed);
        self.feed(timeout.as_nanos() as u64);
    }

    /// Moves the deadline `timeout_ns` past now (RT-safe: a clock read and two stores).
    pub fn feed(&self, timeout_ns: u64) {
        let now = monotonic_ns();
        self.shared.armed_at_ns.store(now, Relaxed);
        self.shared.deadline_ns.store(now + timeout_ns, Relaxed);
    }

    /// Stops watching.
    pub fn disarm(&self) {
        self.shared.deadline_ns.store(0, Relaxed);
    }

    /// Whether a hang was reported.
    pub fn fired(&self) -> bool {
        self.shared.fired.load(Relaxed)
    }
}

impl Drop for Watchdog {
    fn drop(&mut self) {
        self.shared.stop.store(true, Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_call_that_overruns_is_reported_once_and_a_fed_one_is_not() {
        let (tx, rx) = std::sync::mpsc::channel();
        let w = Watchdog::spawn(
            "127.0.0.1".into(),
            "libfranka-rs",
            Arc::new(move |r: &HangReport| tx.send(r.clone()).expect("open")),
        )
        .expect("thread");
        // fed far inside its deadline for 200 ms: never reported
        w.arm(Call::Loop, Duration::from_secs(5));
        for _ in 0..10 {
            std::thread::sleep(Duration::from_millis(20)); // time passing, not a timing assumption
            w.feed(5_000_000_000);
        }
        w.arm(Call::Recovery, Duration::from_millis(30));
        let r = rx.recv_timeout(Duration::from_secs(30)).expect("the overrun is reported");
        assert_eq!(r.call, Call::Recovery, "the fed call was not reported");
        assert!(r.silent >= Duration::from_millis(30));
        assert!(r.to_string().contains("automatic error recovery"), "{r}");
        assert!(rx.recv_timeout(Duration::from_millis(100)).is_err(), "reported once");
        assert!(w.fired());
    }
}
