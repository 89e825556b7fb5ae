//! Pacing of the simulated robot's 1 ms cycle: a virtual clock (as fast as possible, bit-for-bit
//! deterministic) or real time with absolute-time sleeps (`clock_nanosleep(TIMER_ABSTIME)` on
//! `CLOCK_MONOTONIC`, so lateness never accumulates as drift).

pub use franka_facts::clock::monotonic_ns;

fn sleep_until_ns(deadline_ns: u64) {
    let ts = libc::timespec {
        tv_sec: (deadline_ns / 1_000_000_000) as libc::time_t,
        tv_nsec: (deadline_ns % 1_000_000_000) as libc::c_long,
    };
    loop {
        // SAFETY: `ts` is a valid timespec; a null remainder is allowed with TIMER_ABSTIME.
        let rc =
            unsafe { libc::clock_nanosleep(libc::CLOCK_MONOTONIC, libc::TIMER_ABSTIME, &ts, core::ptr::null_mut()) };
        if rc != libc::EINTR {
            return;
        }
    }
}

/// How the cycle is paced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pacing {
    /// No sleeping: time is the cycle count. Deterministic.
    Virtual,
    /// Absolute-time sleeps on `CLOCK_MONOTONIC`.
    RealTime,
}

/// When a cycle started.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Wake {
    /// When the cycle was due, ns (virtual: since start; real time: `CLOCK_MONOTONIC`).
    pub deadline_ns: u64,
    /// How late the wake-up was, ns; `None` on the virtual clock.
    pub lateness_ns: Option<u64>,
    /// When the wait began, ns (`CLOCK_MONOTONIC`; the deadline on the virtual clock): the end of
    /// the previous cycle's work.
    pub waited_from_ns: u64,
}

impl Wake {
    /// The deadline had already passed when the wait began: the previous cycle's work ran into
    /// this one and there was no sleep, so any lateness is the loop's own, not a late wake-up
    /// from the timer, the scheduler or the host (always false on the virtual clock).
    pub fn overdue(&self) -> bool {
        self.lateness_ns.is_some() && self.waited_from_ns >= self.deadline_ns
    }
}

/// Paces cycles of a fixed period.
#[derive(Debug, Clone)]
pub struct Pacer {
    pacing: Pacing,
    period_ns: u64,
    origin_ns: u64,
    cycle: u64,
}

impl Pacer {
    /// A pacer whose first cycle is due one period from now.
    pub fn new(pacing: Pacing, period_ns: u64) -> Self {
        let origin_ns = match pacing {
            Pacing::Virtual => 0,
            Pacing::RealTime => monotonic_ns(),
        };
        Self { pacing, period_ns, origin_ns, cycle: 0 }
    }

    /// The pacing mode.
    pub fn pacing(&self) -> Pacing {
        self.pacing
    }

    /// Cycles started so far.
    pub fn cycles(&self) -> u64 {
        self.cycle
    }

    /// Waits for the next cycle's deadline and says how late the wake-up was.
    pub fn wait_next(&mut self) -> Wake {
        self.cycle += 1;
        let deadline_ns = self.origin_ns + self.cycle * self.period_ns;
        match self.pacing {
            Pacing::Virtual => Wake { deadline_ns, lateness_ns: None, waited_from_ns: deadline_ns },
            Pacing::RealTime => {
                let before = monotonic_ns();
                if before < deadline_ns {
                    sleep_until_ns(deadline_ns);
                }
                let now = monotonic_ns();
                Wake { deadline_ns, lateness_ns: Some(now.saturating_sub(deadline_ns)), waited_from_ns: before }
            }
        }
    }

    /// After a wake-up `lateness_ns` late, the deadlines already past are dropped, as cyclictest
    /// does and as a robot's state stream does (the states of those cycles are gone). Returns how
    /// many cycles were missed; the next [`Pacer::wait_next`] sleeps for the first future one.
    pub fn drop_missed(&mut self, lateness_ns: u64) -> u64 {
        let missed = lateness_ns / self.period_ns;
        self.cycle += missed;
        missed
    }

    /// Lets `cycles` periods pass without a wake-up (a stalled host or link).
    pub fn skip(&mut self, cycles: u64) {
        self.cycle += cycles;
        if self.pacing == Pacing::RealTime {
            sleep_until_ns(self.origin_ns + self.cycle * self.period_ns);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn virtual_clock_counts_periods_and_never_reports_lateness() {
        let mut p = Pacer::new(Pacing::Virtual, 1_000_000);
        assert_eq!(p.wait_next(), Wake { deadline_ns: 1_000_000, lateness_ns: None, waited_from_ns: 1_000_000 });
        p.skip(3);
        assert_eq!(p.wait_next().deadline_ns, 5_000_000);
    }

    #[test]
    fn missed_deadlines_are_dropped() {
        let mut p = Pacer::new(Pacing::Virtual, 1_000_000);
        p.wait_next();
        assert_eq!(p.drop_missed(3_500_000), 3);
        assert_eq!(p.wait_next().deadline_ns, 5_000_000);
        assert_eq!(p.drop_missed(999_999), 0);
    }

    #[test]
    fn real_time_wakes_at_or_after_the_deadline() {
        let mut p = Pacer::new(Pacing::RealTime, 200_000);
        for _ in 0..5 {
            let w = p.wait_next();
            assert!(monotonic_ns() >= w.deadline_ns);
            assert!(w.lateness_ns.is_some());
        }
    }

    #[test]
    fn work_past_the_deadline_is_told_apart_from_a_late_wake_up() {
        let mut p = Pacer::new(Pacing::RealTime, 1_000_000);
        p.wait_next();
        // the cycle's work runs 3 ms: the next deadline has passed before the wait begins
        let busy_until = monotonic_ns() + 3_000_000;
        while monotonic_ns() < busy_until {}
        let w = p.wait_next();
        assert!(w.overdue());
        assert!(w.lateness_ns.is_some_and(|l| l >= 1_000_000), "{w:?}");
        assert!(w.waited_from_ns >= w.deadline_ns);
    }
}
