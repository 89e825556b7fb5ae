//! N_min kept on the loss the samples meet, not only on the session's first probes.
//!
//! A session's N_min is first set from the probes that open it (64 by default): on a bursty
//! channel those can fall in a good spell and see almost nothing lost, and the session then
//! plans two samples a segment on a path that loses a third of them. The twin's reports say,
//! for every segment, which of its samples arrived: that is the forward loss itself, measured on
//! the traffic that flows anyway. This watch keeps the last [`WINDOW`] samples reported and
//! moves N_min only on evidence: up when even the low end of the loss's interval needs more
//! samples than N_min gives (to what the estimate itself needs), down when even its high end
//! needs fewer, and then only over a window wholly taken since the last change. The path is the
//! same across a reconnection, so the window is kept across sessions.

use std::collections::VecDeque;

/// Samples the estimate covers.
pub const WINDOW: u64 = 256;
/// Samples reported before the watch says anything.
pub const MIN_EVIDENCE: u64 = 32;
/// New samples between two decisions: the evidence is weighed a quarter-window at a time, not at
/// every statistics tick, so a session of an hour at a few per cent load is weighed some 500
/// times, not tens of thousands.
pub const DECIDE_EVERY: u64 = WINDOW / 4;
/// The interval's half-width in standard deviations (one side 5e-5): over those 500 decisions a
/// path whose loss N_min was set for moves N_min by chance in about one hour in forty, and one
/// loss in the first 32 samples still raises an N_min of 2 (which assumes almost none).
pub const Z: f64 = 3.89;

/// A change of N_min and the evidence for it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct NminChange {
    /// N_min before.
    pub from: u32,
    /// After.
    pub to: u32,
    /// Samples lost in the window.
    pub lost: u64,
    /// Samples reported in the window.
    pub reported: u64,
}

impl NminChange {
    /// The window's loss.
    pub fn loss(&self) -> f64 {
        self.lost as f64 / self.reported.max(1) as f64
    }
}

/// What the watch saw over the run (the device's summary).
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct LossWatchSummary {
    /// Samples lost in the window at the end.
    pub window_lost: u64,
    /// Samples reported in it.
    pub window_reported: u64,
    /// Times N_min was raised on the samples' loss.
    pub raised: u64,
    /// Times it was lowered.
    pub lowered: u64,
    /// The first changes.
    pub changes: Vec<NminChange>,
}

/// Changes kept in the summary (the rest are counted).
pub const CHANGES_KEPT: usize = 16;

/// The window of reported samples.
#[derive(Debug, Clone, Default)]
pub struct LossWatch {
    /// (reported, lost) per observation, oldest first.
    blocks: VecDeque<(u64, u64)>,
    reported: u64,
    lost: u64,
    /// Samples reported since N_min last changed (by this watch or by a session's probes).
    since_change: u64,
    /// Samples still to be reported before the next decision (0: at the next observation with
    /// [`MIN_EVIDENCE`] in the window).
    until_decision: u64,
    /// The device's cumulative (reported, arrived) at the last observation.
    last: (u64, u64),
    sum: LossWatchSummary,
}

impl LossWatch {
    /// Takes the device's cumulative counts of samples reported and arrived.
    pub fn observe(&mut self, reported: u64, arrived: u64) {
        let (r, a) = (reported.saturating_sub(self.last.0), arrived.saturating_sub(self.last.1));
        self.last = (reported.max(self.last.0), arrived.max(self.last.1));
        if r == 0 {
            return;
        }
        // a block longer than the window (reports held behind a gap, released at once) is
        // taken as its last WINDOW samples at its own loss
        let lost = r.saturating_sub(a);
        let (r, lost) = if r > WINDOW { (WINDOW, (lost * WINDOW).div_ceil(r)) } else { (r, lost) };
        self.blocks.push_back((r, lost));
        self.reported += r;
        self.lost += lost;
        self.since_change += r;
        self.until_decision = self.until_decision.saturating_sub(r);
        // the oldest blocks go while the window stays full without them
        while let Some(&(r0, l0)) = self.blocks.front() {
            if self.reported - r0 < WINDOW {
                break;
            }
            self.blocks.pop_front();
            self.reported -= r0;
            self.lost -= l0;
        }
    }

    /// N_min was set by other means (a session's probes): the window is weighed against it at
    /// once (a reconnection's probes in a good spell must not stand until the next quarter-window),
    /// and a lowering waits for a new window.
    pub fn reset_since_change(&mut self) {
        self.since_change = 0;
        self.until_decision = 0;
    }

    /// The N_min the window's evidence asks for instead of `n_min`, if any, at outage target
    /// `outage`.
    pub fn decide(&mut self, n_min: u32, outage: f64) -> Option<NminChange> {
        if self.reported < MIN_EVIDENCE || self.until_decision > 0 {
            return None;
        }
        self.until_decision = DECIDE_EVERY;
        let need = |p: f64| codesign::outage::min_samples(p, outage, 1024).unwrap_or(1024);
        let (low, high) = codesign::outage::loss_interval(self.lost, self.reported, Z);
        let estimate = self.lost as f64 / self.reported as f64;
        let to = if need(low) > n_min {
            need(estimate).max(need(low))
        } else if self.reported >= WINDOW && self.since_change >= WINDOW && need(high) < n_min {
            need(high)
        } else {
            return None;
        };
        let c = NminChange { from: n_min, to, lost: self.lost, reported: self.reported };
        if to > n_min {
            self.sum.raised += 1;
        } else {
            self.sum.lowered += 1;
        }
        if self.sum.changes.len() < CHANGES_KEPT {
            self.sum.changes.push(c);
        }
        self.since_change = 0;
        Some(c)
    }

    /// What the watch saw.
    pub fn summary(&self) -> LossWatchSummary {
        LossWatchSummary { window_lost: self.lost, window_reported: self.reported, ..self.sum.clone() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    const OUTAGE: f64 = 1e-5;

    /// N_min for loss `p` (1024 past the largest).
    fn need(p: f64) -> u32 {
        codesign::outage::min_samples(p, OUTAGE, 1024).unwrap_or(1024)
    }

    /// Feeds `samples` samples lost with probability `p`, 8 at a time (a statistics tick's worth
    /// at a few per cent load), N_min following the watch from `n_min`; the changes.
    fn run(w: &mut LossWatch, n_min: &mut u32, p: f64, samples: u64, seed: u64) -> Vec<NminChange> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut changes = Vec::new();
        let (mut reported, mut arrived) = w.last;
        for _ in 0..samples / 8 {
            reported += 8;
            arrived += (0..8).filter(|_| !rng.gen_bool(p)).count() as u64;
            w.observe(reported, arrived);
            if let Some(c) = w.decide(*n_min, OUTAGE) {
                *n_min = c.to;
                changes.push(c);
            }
        }
        changes
    }

    #[test]
    fn a_path_losing_a_third_raises_n_min_from_two_within_the_first_evidence() {
        let (mut w, mut n) = (LossWatch::default(), 2);
        let changes = run(&mut w, &mut n, 0.3, MIN_EVIDENCE, 1);
        assert!(!changes.is_empty() && changes[0].from == 2, "{changes:?}");
        run(&mut w, &mut n, 0.3, 2 * WINDOW, 1);
        // and N_min is where the window's evidence puts it: no fewer than its interval's low end
        // needs, no more than its high end does
        let s = w.summary();
        let (low, high) = codesign::outage::loss_interval(s.window_lost, s.window_reported, Z);
        assert!((need(low)..=need(high)).contains(&n), "N_min {n}, the evidence {}..={}", need(low), need(high));
        assert!(n >= need(0.3), "N_min {n} below what the loss needs, {}", need(0.3));
        assert_eq!(w.summary().raised, changes.len() as u64);
    }

    #[test]
    fn the_loss_n_min_was_set_for_moves_nothing_over_many_windows() {
        // 1 % and the N_min it needs: 40 windows of samples and not one change, on ten seeds
        for seed in 0..10 {
            let (mut w, mut n) = (LossWatch::default(), need(0.01));
            let changes = run(&mut w, &mut n, 0.01, 40 * WINDOW, seed);
            assert!(changes.is_empty(), "seed {seed}: {changes:?}");
        }
    }

    #[test]
    fn a_probe_that_overstated_the_loss_is_lowered_only_after_a_whole_window() {
        // the probes saw loss both ways (20 %); the samples meet 10 % forward
        let probed = need(0.2);
        let (mut w, mut n) = (LossWatch::default(), probed);
        assert!(run(&mut w, &mut n, 0.1, WINDOW - 8, 3).is_empty(), "nothing before a whole window");
        let changes = run(&mut w, &mut n, 0.1, 4 * WINDOW, 3);
        assert!(!changes.is_empty() && changes.iter().all(|c| c.to < c.from), "{changes:?}");
        // never below what the loss needs
        assert!(n >= need(0.1), "N_min {n}");
        assert!(w.summary().lowered >= 1);
    }

    #[test]
    fn a_new_sessions_probes_are_weighed_against_the_window_at_once() {
        let (mut w, mut n) = (LossWatch::default(), 2);
        run(&mut w, &mut n, 0.3, WINDOW, 7);
        let raised = n;
        assert!(raised > 2);
        // a reconnection: its probes fell in a good spell and said N_min 2
        w.reset_since_change();
        n = 2;
        let c = run(&mut w, &mut n, 0.3, 8, 8);
        let s = w.summary();
        let low = codesign::outage::loss_interval(s.window_lost, s.window_reported, Z).0;
        let floor = need(low);
        assert!(c.len() == 1 && c[0].from == 2 && n >= floor && floor > 2, "{c:?}, N_min {n}");
    }

    #[test]
    fn the_window_forgets_what_is_older_than_it() {
        let (mut w, mut n) = (LossWatch::default(), 2);
        run(&mut w, &mut n, 0.5, 4 * WINDOW, 5);
        run(&mut w, &mut n, 0.0, 2 * WINDOW, 5);
        let s = w.summary();
        assert_eq!((s.window_lost, s.window_reported), (0, WINDOW));
    }

    #[test]
    fn counts_that_go_backwards_or_stand_still_are_no_evidence() {
        let mut w = LossWatch::default();
        w.observe(100, 90);
        w.observe(100, 90);
        w.observe(50, 40);
        w.observe(110, 100);
        let s = w.summary();
        assert_eq!((s.window_reported, s.window_lost), (110, 10));
        // arrivals ahead of the reports (a report held to what arrived) are no negative loss
        w.observe(120, 125);
        assert_eq!(w.summary().window_lost, 10);
        // a release of reports held behind a gap, longer than the window: its last WINDOW at
        // its loss
        w.observe(120 + 4 * WINDOW, 125 + 3 * WINDOW);
        let s = w.summary();
        assert_eq!((s.window_reported, s.window_lost), (WINDOW, WINDOW / 4));
    }
}
