//! What the twin shows, slot by slot, from the segments it closed: the closes are applied in
//! order, each from its effective slot on, and the twin shows [`Twin::shown`] of the slot.
//!
//! One type for the three places that need it: the offline environment, the live twin (which
//! shows each slot to its viewers) and the device, which re-runs it from the twin's receive
//! reports and so knows exactly what the twin showed. The same closes in the same order give
//! the same display, bit for bit.
//!
//! A twin that knew nothing at the start (the live one) takes the earliest sample of its first
//! close with samples as its anchor; before that it shows nothing.

use crate::assembler::ClosedSegment;
use crate::predict::Predictor;
use crate::twin::{Closed, Twin, TwinConfig};
use crate::JOINTS;
use std::collections::VecDeque;

/// The display of one twin.
pub struct Display<P: Predictor> {
    cfg: TwinConfig,
    predictor: Option<P>,
    twin: Option<Twin<P>>,
    queue: VecDeque<ClosedSegment>,
    anchor_slot: Option<u64>,
    outages: u64,
    closes: u64,
}

impl<P: Predictor> core::fmt::Debug for Display<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Display")
            .field("anchor_slot", &self.anchor_slot)
            .field("queued", &self.queue.len())
            .field("closes", &self.closes)
            .finish()
    }
}

impl<P: Predictor> Display<P> {
    /// A twin that knows nothing yet: it anchors on its first close with samples.
    pub fn new(cfg: TwinConfig, predictor: P) -> Self {
        Self {
            cfg,
            predictor: Some(predictor),
            twin: None,
            queue: VecDeque::new(),
            anchor_slot: None,
            outages: 0,
            closes: 0,
        }
    }

    /// A twin that knows the arm's pose `q` at `slot` from the start.
    pub fn with_start(cfg: TwinConfig, predictor: P, slot: u64, q: [f64; JOINTS]) -> Self {
        Self {
            cfg,
            predictor: None,
            twin: Some(Twin::new(cfg, predictor, slot, q)),
            queue: VecDeque::new(),
            anchor_slot: Some(slot),
            outages: 0,
            closes: 0,
        }
    }

    /// Queues a close (closes come in order, effective slots never decreasing).
    pub fn push(&mut self, close: ClosedSegment) {
        self.queue.push_back(close);
    }

    /// Applies every queued close effective at or before `slot`; returns how many.
    pub fn apply_due(&mut self, slot: u64) -> usize {
        self.apply_due_with(slot, |_, _, _| {})
    }

    /// [`Display::apply_due`], calling `applied(close, twin, predicted)` after each close
    /// (`predicted`: the close made a new prediction).
    pub fn apply_due_with(&mut self, slot: u64, mut applied: impl FnMut(&ClosedSegment, &Twin<P>, bool)) -> usize {
        let mut n = 0;
        while self.queue.front().is_some_and(|c| c.effective_slot <= slot) {
            if let Some(c) = self.queue.pop_front() {
                let predicted = self.apply(&c);
                if let Some(t) = self.twin.as_ref() {
                    applied(&c, t, predicted);
                }
                n += 1;
            }
        }
        n
    }

    /// Applies one close; true when it made a new prediction.
    fn apply(&mut self, c: &ClosedSegment) -> bool {
        self.closes += 1;
        if self.twin.is_none() {
            let (Some(first), Some(p)) = (c.points.iter().min_by_key(|p| p.slot), self.predictor.take()) else {
                return false;
            };
            self.anchor_slot = Some(first.slot);
            self.twin = Some(Twin::new(self.cfg, p, first.slot, first.q));
        }
        let Some(twin) = self.twin.as_mut() else { return false };
        if !c.known {
            return false;
        }
        let before = twin.history_end();
        let outcome = twin.close_segment(&c.segment, &c.points);
        if let Closed::Outage(_) = outcome {
            self.outages += 1;
        }
        twin.history_end() > before
    }

    /// What the twin shows in `slot`, after applying the closes due by then; `None` before the
    /// anchor. Slots are shown in increasing order.
    pub fn show(&mut self, slot: u64) -> Option<[f64; JOINTS]> {
        self.apply_due(slot);
        self.twin.as_ref().map(|t| t.shown(slot))
    }

    /// What the twin shows in `slot` with the closes applied so far (no new ones).
    pub fn peek(&self, slot: u64) -> Option<[f64; JOINTS]> {
        self.twin.as_ref().map(|t| t.shown(slot))
    }

    /// The twin, once anchored.
    pub fn twin(&self) -> Option<&Twin<P>> {
        self.twin.as_ref()
    }

    /// The slot of the anchor (the start pose, or the first sample of the first close).
    pub fn anchor_slot(&self) -> Option<u64> {
        self.anchor_slot
    }

    /// Closes applied, and how many of them were outages.
    pub fn counts(&self) -> (u64, u64) {
        (self.closes, self.outages)
    }

    /// Closes queued and not yet applied.
    pub fn queued(&self) -> usize {
        self.queue.len()
    }

    /// The effective slot of the newest queued close, if any.
    pub fn last_queued_effective(&self) -> Option<u64> {
        self.queue.back().map(|c| c.effective_slot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predict::LinearExtrapolation;
    use crate::reconstruct::Point;
    use crate::sampling::{Segment, SegmentPlan};

    fn close(index: u64, start: u64, w: u32, n: u32, f: impl Fn(u64) -> f64, at: u64) -> ClosedSegment {
        let segment = Segment { index, start_slot: start, plan: SegmentPlan::new(w, n).expect("plan") };
        let points: Vec<Point> = segment.sample_slots().map(|s| Point { slot: s, q: [f(s); JOINTS] }).collect();
        ClosedSegment { segment, known: true, arrived: vec![true; points.len()], points, effective_slot: at }
    }

    #[test]
    fn closes_show_from_their_effective_slot_and_an_unanchored_twin_shows_nothing() {
        let ramp = |s: u64| s as f64 * 1e-3;
        let mut d = Display::new(TwinConfig::default(), LinearExtrapolation { fit_len: 10 });
        d.push(close(0, 100, 20, 5, ramp, 130));
        assert_eq!(d.show(129), None, "nothing before the first close");
        let q = d.show(130).expect("anchored");
        assert!((q[0] - ramp(130)).abs() < 1e-9, "ramp predicted ahead: {}", q[0]);
        assert_eq!(d.anchor_slot(), Some(100));
        assert_eq!(d.counts(), (1, 0));
    }

    #[test]
    fn the_same_closes_give_the_same_display_bit_for_bit() {
        let wave = |s: u64| (s as f64 * 0.01).sin();
        let run = || {
            let mut d = Display::new(TwinConfig::default(), crate::predict::KalmanCa::default());
            for k in 0..20u64 {
                d.push(close(k, 50 * k, 50, 3, wave, 50 * k + 90));
            }
            (0..1100).filter_map(|s| d.show(s)).map(|q| q.map(f64::to_bits)).collect::<Vec<_>>()
        };
        let a = run();
        assert!(a.len() > 1000);
        assert_eq!(a, run());
    }
}
