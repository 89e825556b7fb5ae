//! The twin's side of the co-design: collect a segment's samples, rebuild it, predict ahead, and
//! say what the twin shows at any slot. The offline environment, the live twin (bridge) and the
//! device's re-run of it all drive this one type (through [`crate::display`]), so an
//! offline result predicts the live one.

use crate::predict::Predictor;
use crate::reconstruct::{rebuild, Point, Reconstruction};
use crate::sampling::Segment;
use crate::JOINTS;

/// Settings of the twin.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TwinConfig {
    /// How the stream is rebuilt.
    pub reconstruction: Reconstruction,
    /// Slots each prediction covers (H_max), from the last known slot on.
    pub horizon_slots: usize,
}

impl Default for TwinConfig {
    fn default() -> Self {
        Self { reconstruction: Reconstruction::Linear, horizon_slots: 250 }
    }
}

/// What closing a segment did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Closed {
    /// Rebuilt from this many samples.
    Rebuilt(usize),
    /// Fewer samples than a reconstruction needs arrived (two; one when only one was sent): what
    /// did arrive is used, and the twin keeps showing its prediction where nothing is known.
    Outage(usize),
}

/// The longest gap between the known stream and a segment's first fresh sample that is rebuilt
/// slot by slot: 16 s at 1 kHz, past any silence a session survives (the twin's time-out is
/// 5 s). Beyond it the stream starts again at the sample: filling 2^40 slots would take the
/// twin's memory (the `twin_endpoint` fuzz target's find of 2026-12-18).
pub const MAX_REBUILD_GAP_SLOTS: u64 = 16_384;

/// The twin: what it knows of the arm (rebuilt up to the last received sample), its newest
/// prediction, and counters.
pub struct Twin<P: Predictor> {
    cfg: TwinConfig,
    predictor: P,
    /// Known slots, oldest first: slot `history_start + i`.
    history: Vec<[f64; JOINTS]>,
    /// Per known slot: whether it is a received reading (true) or rebuilt between readings.
    measured: Vec<bool>,
    history_start: u64,
    /// The newest prediction: slot `prediction_start + i`.
    prediction: Vec<[f64; JOINTS]>,
    prediction_start: u64,
    scratch: Vec<[f64; JOINTS]>,
    points: Vec<Point>,
    outages: u64,
    segments: u64,
}

impl<P: Predictor> core::fmt::Debug for Twin<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Twin")
            .field("predictor", &self.predictor.name())
            .field("history_end", &self.history_end())
            .field("outages", &self.outages)
            .finish()
    }
}

impl<P: Predictor> Twin<P> {
    /// A twin that knows only the arm's pose `start` at `start_slot`.
    pub fn new(cfg: TwinConfig, predictor: P, start_slot: u64, start: [f64; JOINTS]) -> Self {
        Self {
            cfg,
            predictor,
            history: vec![start],
            measured: vec![true],
            history_start: start_slot,
            prediction: Vec::new(),
            prediction_start: start_slot + 1,
            scratch: Vec::new(),
            points: Vec::new(),
            outages: 0,
            segments: 0,
        }
    }

    /// Forgets what it was told since it was made and knows only `start` at `start_slot`, as if
    /// new (its predictor and counts are kept): a sender rebuilding its mirror of the twin from
    /// the readings the twin really has starts here.
    pub fn restart(&mut self, start_slot: u64, start: [f64; JOINTS]) {
        self.history.clear();
        self.history.push(start);
        self.measured.clear();
        self.measured.push(true);
        self.history_start = start_slot;
        self.prediction.clear();
        self.prediction_start = start_slot + 1;
    }

    /// One past the last known slot.
    pub fn history_end(&self) -> u64 {
        self.history_start + self.history.len() as u64
    }

    /// Segments closed, and how many were outages.
    pub fn counts(&self) -> (u64, u64) {
        (self.segments, self.outages)
    }

    /// The newest prediction: its first slot and the predicted slots (empty before the first).
    pub fn prediction(&self) -> (u64, &[[f64; JOINTS]]) {
        (self.prediction_start, &self.prediction)
    }

    /// The predictor.
    pub fn predictor(&self) -> &P {
        &self.predictor
    }

    /// What the twin shows for `slot` now: the newest prediction from its first slot on, the
    /// known history before that, the last known value otherwise.
    pub fn shown(&self, slot: u64) -> [f64; JOINTS] {
        if slot >= self.prediction_start && !self.prediction.is_empty() {
            let i = ((slot - self.prediction_start) as usize).min(self.prediction.len() - 1);
            return self.prediction[i];
        }
        if slot >= self.history_start {
            if let Some(v) = self.history.get((slot - self.history_start) as usize) {
                return *v;
            }
        }
        self.history[self.history.len() - 1]
    }

    /// Closes `segment` with the samples that arrived (absolute slots, any order), extends the
    /// known stream with them and predicts the slots after the last one.
    pub fn close_segment(&mut self, segment: &Segment, arrived: &[Point]) -> Closed {
        self.segments += 1;
        let known_until = self.history_end();
        self.points.clear();
        self.points.push(Point { slot: known_until - 1, q: self.history[self.history.len() - 1] });
        let mut fresh: Vec<Point> = arrived.iter().copied().filter(|p| p.slot >= known_until).collect();
        fresh.sort_by_key(|p| p.slot);
        fresh.dedup_by_key(|p| p.slot);
        let needed = if segment.plan.samples_per_segment == 1 { 1 } else { 2 };
        let outcome = if fresh.len() >= needed { Closed::Rebuilt(fresh.len()) } else { Closed::Outage(fresh.len()) };
        if matches!(outcome, Closed::Outage(_)) {
            self.outages += 1;
        }
        if fresh.is_empty() {
            // nothing new: keep showing the prediction
            return outcome;
        }
        if fresh[0].slot - known_until > MAX_REBUILD_GAP_SLOTS {
            // a gap too long to rebuild across (slots that jumped): the known stream starts again
            // at the first fresh sample instead of being filled slot by slot across the gap
            self.history.clear();
            self.history.push(fresh[0].q);
            self.measured.clear();
            self.measured.push(true);
            self.history_start = fresh[0].slot;
            self.points.clear();
        }
        self.points.extend_from_slice(&fresh);
        let before = self.history.len().checked_sub(2).map(|i| self.history[i]);
        rebuild(self.cfg.reconstruction, &self.points, before.as_ref(), &mut self.scratch);
        self.history.extend_from_slice(&self.scratch);
        // the rebuilt slots run from the first point's next slot to the last point's; the
        // points are sorted, so one pass marks the readings among them
        let first_rebuilt = self.points[0].slot + 1;
        let mut next = self.points.iter().skip(1).map(|p| p.slot).peekable();
        self.measured.extend((0..self.scratch.len() as u64).map(|i| {
            let slot = first_rebuilt + i;
            while next.next_if(|&s| s < slot).is_some() {}
            next.next_if_eq(&slot).is_some()
        }));
        // bound memory: keep what the predictor reads, plus slack
        let keep = self.predictor.input_len().max(2) + 512;
        if self.history.len() > 2 * keep {
            let drop = self.history.len() - keep;
            self.history.drain(..drop);
            self.measured.drain(..drop);
            self.history_start += drop as u64;
        }
        let n = self.predictor.input_len().max(1).min(self.history.len());
        let input = &self.history[self.history.len() - n..];
        let measured = &self.measured[self.measured.len() - n..];
        let mut out = std::mem::take(&mut self.prediction);
        self.predictor.predict_measured(input, measured, self.cfg.horizon_slots, &mut out);
        self.prediction = out;
        self.prediction_start = self.history_end();
        outcome
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predict::{Hold, LinearExtrapolation};
    use crate::sampling::SegmentPlan;

    fn seg(index: u64, start: u64, w: u32, n: u32) -> Segment {
        Segment { index, start_slot: start, plan: SegmentPlan::new(w, n).expect("valid") }
    }

    fn samples(segment: &Segment, f: impl Fn(u64) -> f64) -> Vec<Point> {
        segment.sample_slots().map(|s| Point { slot: s, q: [f(s); JOINTS] }).collect()
    }

    /// The `twin_endpoint` fuzz target's find: a sample 2^40 slots past the known stream made the
    /// twin rebuild every slot between (8 GB in 90 s). A gap up to MAX_REBUILD_GAP_SLOTS is still
    /// rebuilt across; beyond it the stream starts again at the sample.
    #[test]
    fn regression_a_sample_far_past_the_known_stream_restarts_it_instead_of_filling_the_gap() {
        let ramp = |s: u64| (s % 1000) as f64 * 1e-3;
        let mut twin = Twin::new(TwinConfig::default(), LinearExtrapolation { fit_len: 10 }, 0, [0.0; JOINTS]);
        let s0 = seg(0, 0, 20, 2);
        twin.close_segment(&s0, &samples(&s0, ramp));
        // within the limit: rebuilt slot by slot, as before
        let near = 10 + MAX_REBUILD_GAP_SLOTS;
        let s1 = seg(1, near, 20, 2);
        twin.close_segment(&s1, &samples(&s1, ramp));
        assert_eq!(twin.history_end(), near + 11, "every slot up to the last sample is known");
        assert!(twin.shown(near / 2)[0].is_finite());
        // far beyond it: the stream starts again at the sample, at once
        let far = 1u64 << 40;
        let s2 = seg(2, far, 20, 2);
        assert_eq!(twin.close_segment(&s2, &samples(&s2, ramp)), Closed::Rebuilt(2));
        assert_eq!(twin.history_end(), far + 11);
        for s in [far, far + 5, far + 10] {
            assert!((twin.shown(s)[0] - ramp(s)).abs() < 1e-12, "slot {s}: {}", twin.shown(s)[0]);
        }
    }

    #[test]
    fn a_ramp_is_rebuilt_and_extrapolated_exactly() {
        let ramp = |s: u64| s as f64 * 1e-3;
        let mut twin = Twin::new(TwinConfig::default(), LinearExtrapolation { fit_len: 10 }, 0, [0.0; JOINTS]);
        let s0 = seg(0, 0, 20, 5); // samples at 0, 4, 8, 12, 16
        assert_eq!(twin.close_segment(&s0, &samples(&s0, ramp)), Closed::Rebuilt(4), "slot 0 was known already");
        assert_eq!(twin.history_end(), 17, "known up to the last sample");
        for s in 0..60 {
            assert!((twin.shown(s)[0] - ramp(s)).abs() < 1e-9, "slot {s}: {}", twin.shown(s)[0]);
        }
        // the next segment's samples fill the tail 17..20 by interpolation
        let s1 = seg(1, 20, 20, 2);
        twin.close_segment(&s1, &samples(&s1, ramp));
        assert_eq!(twin.history_end(), 31);
        assert!((twin.shown(18)[0] - ramp(18)).abs() < 1e-12);
    }

    #[test]
    fn an_outage_keeps_showing_the_prediction_and_is_counted() {
        let mut twin = Twin::new(TwinConfig::default(), Hold, 0, [0.5; JOINTS]);
        let s0 = seg(0, 1, 10, 5);
        let before = twin.shown(5);
        assert_eq!(twin.close_segment(&s0, &[]), Closed::Outage(0));
        assert_eq!(twin.counts(), (1, 1));
        assert_eq!(twin.shown(5), before);
        // one sample of five: still an outage, but what arrived is used
        let s1 = seg(1, 11, 10, 5);
        assert_eq!(twin.close_segment(&s1, &[Point { slot: 13, q: [1.5; JOINTS] }]), Closed::Outage(1));
        assert_eq!(twin.shown(13), [1.5; JOINTS]);
        assert_eq!(twin.counts(), (2, 2));
    }

    /// Records the readings mask it is given.
    #[derive(Clone, Default)]
    struct MaskProbe(std::sync::Arc<std::sync::Mutex<Vec<bool>>>);
    impl Predictor for MaskProbe {
        fn name(&self) -> &'static str {
            "mask-probe"
        }
        fn input_len(&self) -> usize {
            40
        }
        fn predict(&mut self, history: &[[f64; JOINTS]], horizon: usize, out: &mut Vec<[f64; JOINTS]>) {
            Hold.predict(history, horizon, out)
        }
        fn predict_measured(
            &mut self,
            history: &[[f64; JOINTS]],
            measured: &[bool],
            horizon: usize,
            out: &mut Vec<[f64; JOINTS]>,
        ) {
            assert_eq!(history.len(), measured.len());
            *self.0.lock().expect("probe") = measured.to_vec();
            Hold.predict(history, horizon, out)
        }
    }

    #[test]
    fn the_predictor_is_told_which_known_slots_are_readings() {
        let probe = MaskProbe::default();
        let mut twin = Twin::new(TwinConfig::default(), probe.clone(), 0, [0.0; JOINTS]);
        let ramp = |s: u64| s as f64 * 1e-3;
        for k in 0..3 {
            let s = seg(k, 20 * k, 20, 4);
            twin.close_segment(&s, &samples(&s, ramp));
        }
        // readings at offsets 0, 5, 10, 15 of segments at 0, 20 and 40; the known stream ends
        // at slot 55 and the probe sees its last 40 slots, 16..=55
        let seen = probe.0.lock().expect("probe").clone();
        let expected: Vec<bool> = (16..=55u64).map(|s| s % 5 == 0).collect();
        assert_eq!(seen, expected);
        // a lost reading is rebuilt, not a reading
        let s = seg(3, 60, 20, 4);
        let arrived: Vec<Point> = samples(&s, ramp).into_iter().filter(|p| p.slot != 65).collect();
        twin.close_segment(&s, &arrived);
        let seen = probe.0.lock().expect("probe").clone();
        let expected: Vec<bool> = (36..=75u64).map(|s| s % 5 == 0 && s != 65).collect();
        assert_eq!(seen, expected);
    }
}
