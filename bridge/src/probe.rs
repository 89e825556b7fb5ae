//! The network probe (the paper's initialisation stage) and the heartbeat's running estimates.
//!
//! Each probe gives NTP's four times: t1 (device sends), t2 (twin receives), t3 (twin answers),
//! t4 (device receives). Round trip `(t4 - t1) - (t3 - t2)`; clock offset (twin minus device)
//! `((t2 - t1) + (t3 - t4)) / 2`, which is exact when both ways take equally long — so the offset
//! is taken from the probes with the smallest round trips (a minimum-RTT filter: queueing only
//! adds delay). The one-way delay of each probe device to twin is `t2 - t1 - offset`; D_max is a
//! percentile of it plus a margin, and N_min follows from the measured loss and the outage target.

use std::collections::VecDeque;

/// The four times of one answered probe, ns (t1, t4 on the device's clock; t2, t3 on the twin's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ProbeTimes {
    /// Device sent.
    pub t1: u64,
    /// Twin received.
    pub t2: u64,
    /// Twin answered.
    pub t3: u64,
    /// Device received the answer.
    pub t4: u64,
}

impl ProbeTimes {
    /// Round trip without the twin's own time, ns.
    pub fn rtt_ns(&self) -> i64 {
        let [t1, t2, t3, t4] = self.wide();
        saturated((t4 - t1) - (t3 - t2))
    }

    /// Twin clock minus device clock, ns, if both ways took as long.
    pub fn offset_ns(&self) -> i64 {
        let [t1, t2, t3, t4] = self.wide();
        saturated(((t2 - t1) + (t3 - t4)) / 2)
    }

    /// The four times in i128, where no difference of u64s overflows: t2 and t3 are the twin's
    /// word, and a twin with a wild clock must not overflow the device's arithmetic.
    fn wide(&self) -> [i128; 4] {
        [self.t1, self.t2, self.t3, self.t4].map(i128::from)
    }
}

/// `v` held to i64's range.
fn saturated(v: i128) -> i64 {
    v.clamp(i128::from(i64::MIN), i128::from(i64::MAX)) as i64
}

/// What the probes say about the path.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PathEstimate {
    /// Probes sent and answered in the window.
    pub probes_sent: u64,
    /// Answered.
    pub probes_answered: u64,
    /// Smallest round trip, µs.
    pub rtt_min_us: f64,
    /// Median round trip, µs.
    pub rtt_p50_us: f64,
    /// Twin clock minus device clock, ns (minimum-RTT filter).
    pub clock_offset_ns: i64,
    /// Median one-way delay device to twin, µs.
    pub one_way_p50_us: f64,
    /// The percentile of it D_max covers, µs.
    pub one_way_pct_us: f64,
    /// Share of probes without an answer (loss either way; an upper bound on the forward loss).
    pub loss: f64,
}

/// A window of recent probes.
#[derive(Debug, Clone)]
pub struct PathEstimator {
    window: usize,
    answered: VecDeque<ProbeTimes>,
    /// (probe id, t1) of probes not answered yet, oldest first.
    outstanding: VecDeque<(u32, u64)>,
    sent: VecDeque<bool>,
    /// (device time, offset) of the first estimate, for the drift.
    first_offset: Option<(u64, i64)>,
}

impl PathEstimator {
    /// Keeps the last `window` probes.
    pub fn new(window: usize) -> Self {
        Self {
            window: window.max(4),
            answered: VecDeque::new(),
            outstanding: VecDeque::new(),
            sent: VecDeque::new(),
            first_offset: None,
        }
    }

    /// A probe went out.
    pub fn sent(&mut self, probe_id: u32, t1: u64) {
        self.outstanding.push_back((probe_id, t1));
        if self.outstanding.len() > self.window {
            // never answered: lost
            self.outstanding.pop_front();
            self.push_outcome(false);
        }
    }

    fn push_outcome(&mut self, answered: bool) {
        self.sent.push_back(answered);
        while self.sent.len() > self.window {
            self.sent.pop_front();
        }
    }

    /// A probe's answer; `None` if it answers no outstanding probe (replayed, or given up on).
    pub fn answered(&mut self, probe_id: u32, t1: u64, t2: u64, t3: u64, t4: u64) -> Option<ProbeTimes> {
        let i = self.outstanding.iter().position(|(id, t)| *id == probe_id && *t == t1)?;
        // probes older than this one are taken as lost
        for _ in 0..i {
            self.outstanding.pop_front();
            self.push_outcome(false);
        }
        self.outstanding.pop_front();
        self.push_outcome(true);
        let p = ProbeTimes { t1, t2, t3, t4 };
        if p.rtt_ns() < 0 {
            return None;
        }
        self.answered.push_back(p);
        while self.answered.len() > self.window {
            self.answered.pop_front();
        }
        if self.first_offset.is_none() && self.answered.len() >= 8 {
            self.first_offset = self.offset_ns().map(|o| (t4, o));
        }
        Some(p)
    }

    /// Probes answered in the window.
    pub fn count(&self) -> usize {
        self.answered.len()
    }

    /// The offset from the quarter of probes with the smallest round trips (their mean).
    pub fn offset_ns(&self) -> Option<i64> {
        if self.answered.is_empty() {
            return None;
        }
        let mut v: Vec<&ProbeTimes> = self.answered.iter().collect();
        v.sort_by_key(|p| p.rtt_ns());
        let k = (v.len() / 4).max(1);
        Some(saturated(v[..k].iter().map(|p| i128::from(p.offset_ns())).sum::<i128>() / k as i128))
    }

    /// Drift of the offset since the first estimate, ppm.
    pub fn drift_ppm(&self) -> f64 {
        match (self.first_offset, self.offset_ns(), self.answered.back()) {
            (Some((t0, o0)), Some(o), Some(last)) if last.t4 > t0.saturating_add(1_000_000_000) => {
                (i128::from(o) - i128::from(o0)) as f64 / (last.t4 - t0) as f64 * 1e6
            }
            _ => 0.0,
        }
    }

    /// The estimate, with the one-way percentile `pct` (e.g. 99).
    pub fn estimate(&self, pct: f64) -> Option<PathEstimate> {
        let offset = self.offset_ns()?;
        let mut rtt: Vec<f64> = self.answered.iter().map(|p| p.rtt_ns() as f64 / 1e3).collect();
        let mut fwd: Vec<f64> = self
            .answered
            .iter()
            .map(|p| (i128::from(p.t2) - i128::from(p.t1) - i128::from(offset)) as f64 / 1e3)
            .collect();
        rtt.sort_by(f64::total_cmp);
        fwd.sort_by(f64::total_cmp);
        let answered = self.sent.iter().filter(|a| **a).count() as u64;
        let lost = self.sent.len() as u64 - answered;
        Some(PathEstimate {
            probes_sent: self.sent.len() as u64,
            probes_answered: answered,
            rtt_min_us: rtt[0],
            rtt_p50_us: quantile(&rtt, 0.5),
            clock_offset_ns: offset,
            one_way_p50_us: quantile(&fwd, 0.5),
            one_way_pct_us: quantile(&fwd, pct / 100.0),
            loss: if self.sent.is_empty() { 0.0 } else { lost as f64 / self.sent.len() as f64 },
        })
    }
}

/// Nearest-rank quantile of sorted values.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let i = ((q.clamp(0.0, 1.0) * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1;
    sorted[i]
}

/// D_max from the probed one-way delay: the percentile plus the margin, rounded up to whole
/// slots, at least one slot, µs.
pub fn d_max_us(estimate: &PathEstimate, margin_ms: f64) -> u64 {
    let us = estimate.one_way_pct_us.max(0.0) + margin_ms * 1e3;
    ((us / 1e3).ceil().max(1.0) * 1e3) as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A path with `fwd` and `back` ms of delay and a twin clock `offset` ns ahead.
    fn probe(e: &mut PathEstimator, id: u32, t1: u64, fwd_us: u64, back_us: u64, offset: i64) -> Option<ProbeTimes> {
        e.sent(id, t1);
        let t2 = (t1 as i64 + fwd_us as i64 * 1000 + offset) as u64;
        let t3 = t2 + 20_000;
        let t4 = (t3 as i64 - offset) as u64 + back_us * 1000;
        e.answered(id, t1, t2, t3, t4)
    }

    #[test]
    fn the_offset_comes_from_the_fastest_probes_and_d_max_covers_the_percentile() {
        let mut e = PathEstimator::new(128);
        let offset = 3_000_000_000i64;
        for i in 0..100u32 {
            // 50 ms each way, plus queueing on some probes (in one direction only)
            let extra = if i % 3 == 0 { u64::from(i) * 50 } else { 0 };
            probe(&mut e, i, 1_000_000_000 + u64::from(i) * 5_000_000, 50_000 + extra, 50_000, offset);
        }
        let est = e.estimate(99.0).expect("estimate");
        assert!((est.clock_offset_ns - offset).abs() < 1_000, "offset {}", est.clock_offset_ns - offset);
        assert!((est.one_way_p50_us - 50_000.0).abs() < 10.0, "{}", est.one_way_p50_us);
        assert!(est.one_way_pct_us > 54_000.0, "the queued probes are in the tail: {}", est.one_way_pct_us);
        assert_eq!(est.loss, 0.0);
        let d = d_max_us(&est, 2.0);
        assert!(d >= est.one_way_pct_us as u64 + 2_000 && d.is_multiple_of(1000), "{d}");
    }

    /// The class of the twin_endpoint fuzz find of 2026-12-18 on the device's side: a twin with
    /// the key and a wild clock answers with t2 and t3 near the ends of u64. The device's
    /// estimates saturate (they wrapped through `as i64` before, and overflowed where a
    /// difference crossed i64's range), and an answer whose round trip is negative is left out.
    #[test]
    fn answers_from_a_twin_with_a_wild_clock_saturate_not_overflow() {
        let mut e = PathEstimator::new(64);
        for (i, (t2, t3)) in
            [(u64::MAX, u64::MAX), (0, u64::MAX), (u64::MAX - 5, 0), (1 << 63, (1 << 63) + 1)].into_iter().enumerate()
        {
            let t1 = 1_000_000 * (i as u64 + 1);
            e.sent(i as u32, t1);
            let answer = e.answered(i as u32, t1, t2, t3, t1 + 100_000);
            if let Some(p) = answer {
                assert!(p.rtt_ns() >= 0, "kept only with a round trip of 0 or more: {p:?}");
            }
        }
        assert_eq!(e.count(), 3, "the answer with t3 - t2 near 2^64 has a negative round trip and is left out");
        let est = e.estimate(99.0).expect("an estimate from the answers kept");
        assert!(est.clock_offset_ns > 0, "the twin's clock is far ahead: {}", est.clock_offset_ns);
        assert!(est.one_way_pct_us.is_finite() && e.drift_ppm().is_finite());
    }

    #[test]
    fn unanswered_probes_are_loss_and_stray_answers_are_ignored() {
        let mut e = PathEstimator::new(64);
        for i in 0..40u32 {
            let t1 = u64::from(i) * 1_000_000;
            if i % 4 == 0 {
                e.sent(i, t1); // lost
            } else {
                probe(&mut e, i, t1, 1_000, 1_000, 0);
            }
        }
        let est = e.estimate(99.0).expect("estimate");
        assert!((est.loss - 0.25).abs() < 0.03, "{}", est.loss);
        assert!(e.answered(999, 5, 6, 7, 8).is_none(), "answers no probe");
    }
}
