//! The independent witness of the machine's stalls during a real-time test: a process of its own
//! (`stall-witness`, started once per test process and kept for its life) with one thread per
//! CPU, pinned, at SCHED_FIFO 90, waking at 1 ms deadlines as cyclictest does. A real-time path
//! that lost cycles while the witness woke on time lost them by its own doing; one whose losses
//! the witness's missed deadlines cover, over the same window, met the host's stalls.
//!
//! A stall is counted in the path's unit, cycles: one of d ms wakes each witness thread late once
//! but takes up to d states and d commands from the path, so the witness counts the deadlines it
//! missed (the late one and those it dropped).
//!
//! Every judgement asks over a window of `CLOCK_MONOTONIC` (which every process of the host
//! shares): the life of rt-core's loop (its summary's `loop_mono_ns`), the time just before it
//! ended, a fault's window.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Condvar, Mutex, OnceLock, PoisonError};
use std::time::Duration;

/// A wake-up this late or more counts: a quarter of the FCI cycle, as much as the state's trip
/// to the client, its work and the command's trip back may take before the robot's deadline.
pub const LATE_NS: u64 = 250_000;

/// How long a judgement waits for the witness to have said everything up to its window's end.
const CATCH_UP: Duration = Duration::from_secs(5);

/// What the witness has said.
#[derive(Debug, Default)]
struct Heard {
    /// (woke at, late by, deadlines missed), ns.
    stalls: Vec<(u64, u64, u64)>,
    /// (time, wake-ups so far): every stall up to `time` has been said.
    marks: Vec<(u64, u64)>,
    /// The witness process ended (its last words are in).
    gone: bool,
}

/// What the witness saw over a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Seen {
    /// Wake-ups in the window (all threads).
    pub wakeups: u64,
    /// Of those, [`LATE_NS`] late or more.
    pub late: u64,
    /// Deadlines the late ones missed.
    pub missed: u64,
    /// The longest stall, ns.
    pub longest_ns: u64,
}

impl core::fmt::Display for Seen {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "the witness process woke {} of {} times {} µs late or more, missing {} 1 ms deadlines (longest stall {:.1} ms)",
            self.late,
            self.wakeups,
            LATE_NS / 1000,
            self.missed,
            self.longest_ns as f64 / 1e6
        )
    }
}

/// The witness process and what it said.
#[derive(Debug)]
pub struct Witness {
    heard: Arc<(Mutex<Heard>, Condvar)>,
    _child: Mutex<Child>,
}

/// The witness of this test process, started at the first call and kept until the process ends
/// (it exits when its stdin closes). Call it before the session it judges starts.
pub fn global() -> &'static Witness {
    static W: OnceLock<Witness> = OnceLock::new();
    W.get_or_init(Witness::start)
}

impl Witness {
    fn start() -> Self {
        let mut cmd = Command::new(crate::live::bin("stall-witness"));
        // a stall made on purpose (`--hog`), to show what the judgement does with one
        if let Some(h) = std::env::var_os("TWINSYNC_HOST_HOG") {
            cmd.arg("--hog").arg(h);
        }
        let mut child = cmd
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start the stall witness: {e}"));
        let out = child.stdout.take().unwrap_or_else(|| panic!("the stall witness has no stdout"));
        let heard: Arc<(Mutex<Heard>, Condvar)> = Arc::default();
        let h = Arc::clone(&heard);
        std::thread::spawn(move || {
            for line in BufReader::new(out).lines().map_while(Result::ok) {
                let f: Vec<u64> = line.split(' ').skip(1).filter_map(|x| x.parse().ok()).collect();
                let mut g = h.0.lock().unwrap_or_else(PoisonError::into_inner);
                match (line.split(' ').next(), f.as_slice()) {
                    (Some("stall"), &[woke, late, missed]) => g.stalls.push((woke, late, missed)),
                    (Some("now"), &[t, n]) => {
                        g.marks.push((t, n));
                        h.1.notify_all();
                    }
                    _ => {}
                }
            }
            h.0.lock().unwrap_or_else(PoisonError::into_inner).gone = true;
            h.1.notify_all();
        });
        let w = Self { heard, _child: Mutex::new(child) };
        // running before anything is judged: its first mark says its threads are up
        drop(w.wait_until(franka_facts::clock::monotonic_ns()));
        w
    }

    /// Waits until the witness has said everything up to `t` (or is gone, or [`CATCH_UP`]).
    fn wait_until(&self, t: u64) -> std::sync::MutexGuard<'_, Heard> {
        let (m, cv) = &*self.heard;
        let g = m.lock().unwrap_or_else(PoisonError::into_inner);
        // a stall stamped just before a mark may be said just after it: a mark 25 ms past `t`
        let (g, _) = cv
            .wait_timeout_while(g, CATCH_UP, |h| !h.gone && h.marks.last().is_none_or(|m| m.0 < t + 25_000_000))
            .unwrap_or_else(PoisonError::into_inner);
        g
    }

    /// What the witness saw from `from` to `to` (`CLOCK_MONOTONIC`, ns): the stalls that overlap
    /// the window (a stall of d ns that woke at w spans w − d..w).
    pub fn seen(&self, from: u64, to: u64) -> Seen {
        let g = self.wait_until(to);
        let mut s = Seen { wakeups: 0, late: 0, missed: 0, longest_ns: 0 };
        for &(woke, late, missed) in &g.stalls {
            if woke >= from && woke.saturating_sub(late) <= to {
                s.late += 1;
                s.missed += missed;
                s.longest_ns = s.longest_ns.max(late);
            }
        }
        let at = |t: u64| g.marks.iter().rev().find(|m| m.0 <= t).or(g.marks.first()).map_or(0, |m| m.1);
        s.wakeups = at(to).saturating_sub(at(from));
        s
    }

    /// What the witness saw from `from` until now.
    pub fn seen_since(&self, from: u64) -> Seen {
        self.seen(from, franka_facts::clock::monotonic_ns())
    }
}

/// How long before rt-core's loop ended a stall must have come to account for the reflex that
/// ended it: the robot stops after 20 commands lost in a row, so the stall that took them ended
/// at most a few cycles before the loop did; 250 ms leaves room for the cycles between.
pub const BEFORE_END_NS: u64 = 250_000_000;

/// A stall that takes 20 commands in a row is one of 20 ms; the witness sees it as one stall of
/// at least half that (on another CPU it may see only part of it). Many short stalls do not add
/// up to one that stops the arm (a CI run of 2026-12-23 saw 5 stalls of up to 4.4 ms, 10 missed
/// deadlines, in the 250 ms before a session that ran to its end).
pub const LONGEST_FOR_A_REFLEX_NS: u64 = 10_000_000;

/// rt-core's loop's window from its summary (`loop_mono_ns`), if it wrote one.
pub fn loop_window(rt: &serde_json::Value) -> Option<(u64, u64)> {
    Some((rt["loop_mono_ns"][0].as_u64()?, rt["loop_mono_ns"][1].as_u64()?))
}
