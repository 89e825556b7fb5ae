//! The device's re-run of the twin: the segments the bridge started, the twin's receive reports
//! for them, and the frames the arm really gave, through the same [`Display`] the twin runs. It
//! says exactly what the twin showed in every slot, and from that e(k) for every segment (and
//! every window, for the event-triggered sender).
//!
//! The display of slot s is final once every close effective at or before s is known: closes
//! come in segment order and a later segment's close is never effective before its own first
//! slot, so with the reports of every segment started before s in hand, s is final (and the
//! twin's "as of" says the same directly).

use codesign::assembler::ClosedSegment;
use codesign::display::Display;
use codesign::feedback::ErrorLedger;
use codesign::predict::Predictor;
use codesign::reconstruct::Point;
use codesign::sampling::{Segment, SegmentPlan};
use codesign::settings::TwinModel;
use codesign::JOINTS;
use rt_core::link::{LinkFeedback, PolicyId};
use std::collections::BTreeMap;
use std::io::Write;

/// Slots of truth kept.
const TRUTH: usize = 1 << 16;

/// A segment the bridge started, as the agent tracks it.
#[derive(Debug, Clone, Copy)]
pub struct Tracked {
    /// First slot.
    pub first_slot: u64,
    /// Plan.
    pub plan: SegmentPlan,
    /// Who chose it.
    pub policy: PolicyId,
    /// The epoch it was sent in (0: the link was down).
    pub epoch: u64,
    /// Slot when its report arrived.
    pub reported_at: Option<u64>,
    /// e(k), once the display over it is final (`Some(NaN)`: unknowable).
    pub error_deg2: Option<f64>,
    /// A slot of it was disturbed by the machine (a stall of rt-core or a reflex, or within
    /// [`super::stalls::REACH_SLOTS`] after one).
    pub disturbed: bool,
    sum: [f64; JOINTS],
    count: u32,
    unknown: bool,
}

impl Tracked {
    /// One past its last slot.
    pub fn end_slot(&self) -> u64 {
        self.first_slot + u64::from(self.plan.segment_len_slots)
    }

    /// Slot of its last planned sample.
    pub fn last_sample_slot(&self) -> u64 {
        let step = u64::from(self.plan.segment_len_slots / self.plan.samples_per_segment.max(1));
        self.first_slot + step * u64::from(self.plan.samples_per_segment.saturating_sub(1))
    }
}

/// A window's error (event-triggered sender).
#[derive(Debug, Clone, Copy, Default)]
struct Window {
    sum: [f64; JOINTS],
    count: u32,
    unknown: bool,
    disturbed: bool,
}

/// The mirror.
pub struct Mirror {
    model: TwinModel,
    display: Display<Box<dyn Predictor>>,
    epoch: u64,
    truth: Vec<Option<(u64, [f64; JOINTS])>>,
    /// Segments by wire id.
    pub segments: BTreeMap<u64, Tracked>,
    /// The error ledger of the current epoch (the policy's state).
    pub ledger: ErrorLedger,
    first_reported: Option<u64>,
    next_unreported: Option<u64>,
    as_of: u64,
    shown_until: Option<u64>,
    cursor: Option<u64>,
    windows: BTreeMap<u64, Window>,
    window_slots: u64,
    window_origin: Option<u64>,
    /// Finished window errors, deg^2 (NaN: unknowable), and whether the machine disturbed
    /// them, in order, not yet taken.
    window_errors: Vec<(f64, bool)>,
    /// Every segment below this id has been retired (handed to the agent's tally).
    retired_below: u64,
    log: Option<std::io::BufWriter<std::fs::File>>,
    /// Slots whose display was computed (and logged).
    pub slots_shown: u64,
    /// Reports for segments the agent never saw start.
    pub reports_unknown: u64,
    /// Errors that became known since the last [`Mirror::take_new_errors`], deg^2.
    new_errors: Vec<f64>,
    last_frame: Option<(u64, [f64; JOINTS])>,
    /// Slots without a frame (states the robot lost), filled in.
    pub slots_filled: u64,
    /// The machine's stalls and reflexes, as the frames show them.
    pub stalls: super::stalls::Stalls,
    /// Feedback mode `predictions`: the display is the twin's own predictions, not a re-run.
    predictions_mode: bool,
    predictions: std::collections::VecDeque<(u64, u64, Vec<[f64; JOINTS]>)>,
    current_prediction: Option<(u64, Vec<[f64; JOINTS]>)>,
    /// Reported closes whose prediction has not come yet, oldest first: (segment, effective
    /// slot). A queue, not one: the agent reads the link's feedback before the predictions, so
    /// after a stall several closes may come before the first of their predictions.
    awaiting: std::collections::VecDeque<(u64, u64)>,
    /// Segments whose prediction came before their close was read (the agent drains the
    /// feedback service before the predictions service, and the device may publish both
    /// between the two): their close finds its prediction here.
    predicted_early: std::collections::VecDeque<u64>,
    /// Reported closes with samples whose prediction never came (lost on the way).
    pub predictions_missing: u64,
    /// Closes that came after the mirror had shown a slot they change (their effective slot
    /// already shown): the display of those slots is not the twin's. The first
    /// [`LATE_CLOSES_KEPT`], with what the mirror had been told when it showed past them.
    pub closes_late: Vec<LateClose>,
    /// Closes that came late, counted (all of them, not only those kept).
    pub closes_late_count: u64,
    /// The newest as-of the twin gave, and the slot of the newest frame when it came.
    last_as_of: (u64, u64),
}

/// A close that came after the mirror had shown past its effective slot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct LateClose {
    /// The segment.
    pub segment_id: u64,
    /// Its effective slot (the twin showed it from there on).
    pub effective_slot: u64,
    /// The slot the mirror had shown up to (exclusive) when the close came.
    pub shown_until: u64,
    /// The as-of the close came with.
    pub as_of_slot: u64,
    /// The newest as-of the mirror had been told before it, and the newest frame's slot when
    /// that came.
    pub as_of_before: (u64, u64),
    /// The newest frame's slot when the close came.
    pub received_at: u64,
}

/// Late closes kept in [`Mirror::closes_late`].
pub const LATE_CLOSES_KEPT: usize = 16;

impl core::fmt::Debug for Mirror {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Mirror").field("epoch", &self.epoch).field("shown_until", &self.shown_until).finish()
    }
}

/// One record of the display log: slot (u64), valid (u8) and 7 bytes of padding, what the twin
/// showed (7 x f64, zero when not valid) and the truth (7 x f64), all little-endian: 128 bytes.
pub const DISPLAY_RECORD: usize = 128;

impl Mirror {
    /// A mirror of the twin of `model`; `window_slots` for the window errors; the display log
    /// goes to `log` if given.
    pub fn new(model: TwinModel, window_slots: u32, log: Option<std::fs::File>) -> Self {
        let display = Display::new(model.cfg, model.predictor());
        Self {
            model,
            display,
            epoch: 0,
            truth: vec![None; TRUTH],
            segments: BTreeMap::new(),
            ledger: ErrorLedger::new(0),
            first_reported: None,
            next_unreported: None,
            as_of: 0,
            shown_until: None,
            cursor: None,
            windows: BTreeMap::new(),
            window_slots: u64::from(window_slots.max(1)),
            window_origin: None,
            window_errors: Vec::new(),
            retired_below: 0,
            log: log.map(std::io::BufWriter::new),
            slots_shown: 0,
            reports_unknown: 0,
            new_errors: Vec::new(),
            last_frame: None,
            slots_filled: 0,
            stalls: super::stalls::Stalls::default(),
            predictions_mode: false,
            predictions: std::collections::VecDeque::new(),
            current_prediction: None,
            awaiting: std::collections::VecDeque::new(),
            predicted_early: std::collections::VecDeque::new(),
            predictions_missing: 0,
            closes_late: Vec::new(),
            closes_late_count: 0,
            last_as_of: (0, 0),
        }
    }

    /// Shows the twin's own predictions (feedback mode `predictions`) instead of re-running it.
    pub fn with_predictions(mut self) -> Self {
        self.predictions_mode = true;
        self
    }

    /// A prediction of the twin (feedback mode `predictions`).
    pub fn on_prediction(&mut self, p: &rt_core::link::TwinPrediction) {
        if p.epoch != self.epoch || !self.predictions_mode {
            return;
        }
        // predictions come in segment order: an older close still waiting never got its own
        while self.awaiting.front().is_some_and(|(id, _)| *id < p.segment_id) {
            self.awaiting.pop_front();
            self.predictions_missing += 1;
        }
        if self.awaiting.front().is_some_and(|(id, _)| *id == p.segment_id) {
            self.awaiting.pop_front();
        } else if self.awaiting.is_empty() {
            self.predicted_early.push_back(p.segment_id);
            while self.predicted_early.len() > MAX_AWAITING {
                self.predicted_early.pop_front();
            }
        }
        let n = (p.len as usize).min(p.q.len());
        let q = p.q[..n].iter().map(|r| r.map(f64::from)).collect();
        self.predictions.push_back((p.effective_slot, p.start_slot, q));
    }

    fn show_prediction(&mut self, s: u64) -> Option<[f64; JOINTS]> {
        while self.predictions.front().is_some_and(|(e, _, _)| *e <= s) {
            if let Some((_, start, q)) = self.predictions.pop_front() {
                self.current_prediction = Some((start, q));
            }
        }
        let (start, q) = self.current_prediction.as_ref()?;
        let i = (s.saturating_sub(*start) as usize).min(q.len().checked_sub(1)?);
        Some(q[i])
    }

    /// The epoch mirrored.
    pub fn epoch(&self) -> u64 {
        self.epoch
    }

    /// A frame: the truth of `slot` (`reflex`: the arm stopped with a reflex in it). Slots the
    /// robot lost since the previous frame are filled by a straight line between the two (the
    /// arm moved through them), and counted.
    pub fn on_frame(&mut self, slot: u64, q: [f64; JOINTS], reflex: bool) {
        self.stalls.on_frame(self.last_frame.map(|(p, _)| p), slot, reflex);
        if let Some((prev, pq)) = self.last_frame {
            let gap = slot.saturating_sub(prev);
            if (2..=1000).contains(&gap) {
                for s in prev + 1..slot {
                    let t = (s - prev) as f64 / gap as f64;
                    self.truth[s as usize % TRUTH] = Some((s, core::array::from_fn(|j| pq[j] + (q[j] - pq[j]) * t)));
                    self.slots_filled += 1;
                }
            }
        }
        self.last_frame = Some((slot, q));
        self.truth[slot as usize % TRUTH] = Some((slot, q));
        self.window_origin.get_or_insert(slot);
    }

    fn truth(&self, slot: u64) -> Option<[f64; JOINTS]> {
        self.truth[slot as usize % TRUTH].filter(|(s, _)| *s == slot).map(|(_, q)| q)
    }

    fn reset(&mut self, epoch: u64) {
        self.epoch = epoch;
        self.display = Display::new(self.model.cfg, self.model.predictor());
        self.first_reported = None;
        self.next_unreported = None;
        self.shown_until = None;
        self.as_of = 0;
        self.predictions.clear();
        self.current_prediction = None;
        self.awaiting.clear();
        self.predicted_early.clear();
    }

    /// A segment started (feedback `SegmentStarted`).
    pub fn on_started(&mut self, fb: &LinkFeedback) {
        let plan = SegmentPlan { segment_len_slots: fb.segment_len_slots, samples_per_segment: fb.samples_per_segment };
        self.segments.insert(
            fb.segment_id,
            Tracked {
                first_slot: fb.first_slot,
                plan,
                policy: PolicyId::try_from(fb.policy).unwrap_or(PolicyId::Fixed),
                epoch: fb.epoch,
                reported_at: None,
                error_deg2: None,
                disturbed: false,
                sum: [0.0; JOINTS],
                count: 0,
                unknown: false,
            },
        );
        if fb.epoch == self.epoch && self.first_reported.is_some() {
            self.ledger.segment(fb.segment_id, fb.first_slot + u64::from(fb.segment_len_slots));
        }
        // keep a bounded history
        while self.segments.len() > 200_000 {
            self.segments.pop_first();
        }
    }

    /// A segment's report (feedback `SegmentClosed`) received in slot `now_slot`.
    pub fn on_closed(&mut self, fb: &LinkFeedback, now_slot: u64) {
        if fb.epoch != self.epoch {
            self.reset(fb.epoch);
        }
        let Some(t) = self.segments.get_mut(&fb.segment_id) else {
            // a report for a segment retired (over a minute old) says nothing the tally lacks
            if fb.segment_id >= self.retired_below {
                self.reports_unknown += 1;
            }
            return;
        };
        t.reported_at = Some(now_slot);
        let t = *t;
        if self.first_reported.is_none() {
            self.first_reported = Some(fb.segment_id);
            self.ledger = ErrorLedger::new(fb.segment_id);
            self.shown_until = Some(t.first_slot);
            self.cursor = Some(fb.segment_id);
            for (id, s) in self.segments.range(fb.segment_id..) {
                self.ledger.segment(*id, s.end_slot());
            }
        }
        self.ledger.report(fb.segment_id, now_slot);
        self.next_unreported = Some(fb.segment_id + 1);
        let shown_until = self.shown_until.unwrap_or(0);
        if fb.arrived_count() > 0 && fb.effective_slot < shown_until {
            self.closes_late_count += 1;
            if self.closes_late.len() < LATE_CLOSES_KEPT {
                self.closes_late.push(LateClose {
                    segment_id: fb.segment_id,
                    effective_slot: fb.effective_slot,
                    shown_until,
                    as_of_slot: fb.as_of_slot,
                    as_of_before: self.last_as_of,
                    received_at: now_slot,
                });
            }
        }
        self.note_as_of(fb.as_of_slot, now_slot);
        let segment = Segment { index: fb.segment_id, start_slot: t.first_slot, plan: t.plan };
        let step = u64::from(t.plan.segment_len_slots / t.plan.samples_per_segment.max(1));
        let mut points = Vec::new();
        let mut arrived = Vec::with_capacity(t.plan.samples_per_segment as usize);
        for i in 0..t.plan.samples_per_segment {
            let a = fb.sample_arrived(i);
            arrived.push(a);
            if a {
                let slot = t.first_slot + step * u64::from(i);
                // the twin has the f32 the wire carried: so does the mirror
                if let Some(q) = self.truth(slot) {
                    points.push(Point { slot, q: q.map(|v| f64::from(v as f32)) });
                }
            }
        }
        let known = !points.is_empty();
        if self.predictions_mode {
            // a prediction read before this close was its own
            while self.predicted_early.front().is_some_and(|id| *id < fb.segment_id) {
                self.predicted_early.pop_front();
            }
            let predicted = self.predicted_early.front() == Some(&fb.segment_id);
            if predicted {
                self.predicted_early.pop_front();
            } else if known {
                self.awaiting.push_back((fb.segment_id, fb.effective_slot));
            }
            // the device gives a prediction up once 16 newer ones are being put together
            while self.awaiting.len() > MAX_AWAITING {
                self.awaiting.pop_front();
                self.predictions_missing += 1;
            }
            return;
        }
        self.display.push(ClosedSegment { segment, known, points, arrived, effective_slot: fb.effective_slot });
    }

    /// The twin's as-of (feedback `AsOf`).
    pub fn on_as_of(&mut self, fb: &LinkFeedback, now_slot: u64) {
        if fb.epoch == self.epoch {
            self.note_as_of(fb.as_of_slot, now_slot);
        }
    }

    fn note_as_of(&mut self, as_of: u64, now_slot: u64) {
        if as_of > self.as_of {
            self.last_as_of = (as_of, now_slot);
        }
        self.as_of = self.as_of.max(as_of);
    }

    /// The oldest segment of this epoch without a report, if any.
    pub fn oldest_unreported(&self) -> Option<(u64, Tracked)> {
        let from = self.next_unreported.or(self.first_reported)?;
        self.segments.range(from..).next().map(|(id, t)| (*id, *t)).filter(|(_, t)| t.epoch == self.epoch)
    }

    /// The segment errors that became known since the last call, oldest first.
    pub fn take_new_errors(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.new_errors)
    }

    /// The window errors finished since the last call, oldest first, deg^2 (NaN: unknowable),
    /// and whether the machine disturbed each.
    pub fn take_window_errors(&mut self, mut f: impl FnMut(f64, bool)) {
        for (e, disturbed) in self.window_errors.drain(..) {
            f(e, disturbed);
        }
    }

    /// Hands every segment that ended [`TRUTH`] slots or more before `newest_slot` to `f`, oldest
    /// first, and forgets it: its frames have left the truth kept, so nothing can change its
    /// error any more (a segment not final by then is unknown). What the mirror holds stays
    /// bounded however long the session.
    pub fn retire(&mut self, newest_slot: u64, mut f: impl FnMut(Tracked)) {
        while let Some(entry) = self.segments.first_entry() {
            if entry.get().end_slot() + TRUTH as u64 > newest_slot {
                break;
            }
            self.retired_below = *entry.key() + 1;
            f(entry.remove());
        }
    }

    /// Every segment still held, oldest first (the session's end).
    pub fn drain(&mut self, f: impl FnMut(Tracked)) {
        std::mem::take(&mut self.segments).into_values().for_each(f);
    }

    /// How far the final display is behind the frame of `slot`, slots (`None` before the first
    /// report of the session).
    pub fn display_lag(&self, slot: u64) -> Option<u64> {
        self.shown_until.map(|s| slot.saturating_sub(s))
    }

    /// Computes the display for every slot now final, up to the newest frame `newest_slot`.
    pub fn advance(&mut self, newest_slot: u64) {
        let Some(mut s) = self.shown_until else { return };
        let blocked = self.oldest_unreported().map_or(newest_slot + 1, |(_, t)| t.first_slot.min(newest_slot + 1));
        let mut until = blocked.max(self.as_of).min(newest_slot + 1);
        if let Some(&(_, effective)) = self.awaiting.front() {
            until = until.min(effective); // its prediction shows from there on
        }
        while s < until {
            let shown = if self.predictions_mode { self.show_prediction(s) } else { self.display.show(s) };
            let truth = self.truth(s);
            self.log_slot(s, shown, truth);
            self.account(s, shown, truth);
            s += 1;
            self.slots_shown += 1;
        }
        self.shown_until = Some(s);
    }

    fn log_slot(&mut self, s: u64, shown: Option<[f64; JOINTS]>, truth: Option<[f64; JOINTS]>) {
        let Some(w) = self.log.as_mut() else { return };
        let mut rec = [0u8; DISPLAY_RECORD];
        rec[..8].copy_from_slice(&s.to_le_bytes());
        rec[8] = u8::from(shown.is_some()) | (u8::from(truth.is_some()) << 1);
        for (j, v) in shown.unwrap_or([0.0; JOINTS]).iter().enumerate() {
            rec[16 + 8 * j..24 + 8 * j].copy_from_slice(&v.to_le_bytes());
        }
        for (j, v) in truth.unwrap_or([0.0; JOINTS]).iter().enumerate() {
            rec[72 + 8 * j..80 + 8 * j].copy_from_slice(&v.to_le_bytes());
        }
        if w.write_all(&rec).is_err() {
            self.log = None;
        }
    }

    fn account(&mut self, s: u64, shown: Option<[f64; JOINTS]>, truth: Option<[f64; JOINTS]>) {
        let sq = match (shown, truth) {
            (Some(a), Some(b)) => Some(core::array::from_fn::<f64, JOINTS, _>(|j| (a[j] - b[j]).to_degrees().powi(2))),
            _ => None,
        };
        let disturbed = self.stalls.disturbs(s);
        // the segment holding s (segments are in slot order)
        let mut id = self.cursor.unwrap_or(0).max(self.retired_below);
        while let Some(t) = self.segments.get(&id) {
            if s < t.end_slot() {
                break;
            }
            id += 1;
        }
        self.cursor = Some(id);
        let finished = if let Some(t) = self.segments.get_mut(&id).filter(|t| s >= t.first_slot) {
            t.disturbed |= disturbed;
            match sq {
                Some(e) => {
                    for j in 0..JOINTS {
                        t.sum[j] += e[j];
                    }
                    t.count += 1;
                }
                None => t.unknown = true,
            }
            (s + 1 == t.end_slot()).then(|| {
                let e = if t.unknown || t.count == 0 {
                    f64::NAN
                } else {
                    t.sum.iter().sum::<f64>() / (JOINTS as f64 * f64::from(t.count))
                };
                t.error_deg2 = Some(e);
                e
            })
        } else {
            None
        };
        if let Some(e) = finished {
            self.ledger.error(id, e.is_finite().then_some(e));
            if e.is_finite() {
                self.new_errors.push(e);
            }
        }
        // windows from the first frame
        let origin = self.window_origin.unwrap_or(s);
        if s >= origin {
            let k = (s - origin) / self.window_slots;
            let w = self.windows.entry(k).or_default();
            w.disturbed |= disturbed;
            match sq {
                Some(e) => {
                    for j in 0..JOINTS {
                        w.sum[j] += e[j];
                    }
                    w.count += 1;
                }
                None => w.unknown = true,
            }
            if (s - origin + 1).is_multiple_of(self.window_slots) {
                if let Some(w) = self.windows.remove(&k) {
                    let e = if w.unknown || w.count == 0 {
                        f64::NAN
                    } else {
                        w.sum.iter().sum::<f64>() / (JOINTS as f64 * f64::from(w.count))
                    };
                    self.window_errors.push((e, w.disturbed));
                }
            }
        }
    }

    /// Flushes the display log.
    pub fn flush(&mut self) {
        if let Some(w) = self.log.as_mut() {
            let _ = w.flush();
        }
    }
}

/// One record of a display log: the slot, what the twin showed (if anything) and the truth (if
/// the frame was seen).
pub type DisplayRecord = (u64, Option<[f64; JOINTS]>, Option<[f64; JOINTS]>);

/// Reads a display log.
pub fn read_display_log(bytes: &[u8]) -> Vec<DisplayRecord> {
    bytes
        .chunks_exact(DISPLAY_RECORD)
        .map(|r| {
            let f = |at: usize| -> [f64; JOINTS] {
                core::array::from_fn(|j| {
                    let mut b = [0u8; 8];
                    b.copy_from_slice(&r[at + 8 * j..at + 8 * j + 8]);
                    f64::from_le_bytes(b)
                })
            };
            let mut s = [0u8; 8];
            s.copy_from_slice(&r[..8]);
            (u64::from_le_bytes(s), (r[8] & 1 != 0).then(|| f(16)), (r[8] & 2 != 0).then(|| f(72)))
        })
        .collect()
}

/// Closes waiting for their prediction at most; an older one is counted missing.
const MAX_AWAITING: usize = 16;

#[cfg(test)]
mod tests {
    use super::*;
    use rt_core::link::FeedbackKind;

    /// A session of `slots` slots in segments of W = 50, n = 2, every sample arriving and each
    /// report 20 slots after its segment ends, the frames of `lost` never coming (states lost);
    /// `retire` says whether the mirror retires as the agent has it do. Returns every segment's
    /// (first slot, error, disturbed) and the most held at once.
    fn session(slots: u64, retire: bool, lost: &[std::ops::Range<u64>]) -> (Vec<(u64, Option<f64>, bool)>, usize) {
        let model = TwinModel::default_twin();
        let mut m = Mirror::new(model, 100, None);
        let (w, n) = (50u32, 2u32);
        let mut out = Vec::new();
        let mut held = 0;
        let mut closes = std::collections::VecDeque::new();
        for slot in 0..slots {
            if slot % u64::from(w) == 0 {
                let mut fb = LinkFeedback::new(FeedbackKind::SegmentStarted);
                (fb.epoch, fb.segment_id, fb.first_slot) = (1, slot / u64::from(w), slot);
                (fb.segment_len_slots, fb.samples_per_segment) = (w, n);
                m.on_started(&fb);
                fb.kind = FeedbackKind::SegmentClosed as u32;
                fb.effective_slot = slot + u64::from(w);
                (0..n).for_each(|i| fb.set_arrived(i));
                closes.push_back((slot + u64::from(w) + 20, fb));
            }
            let t = slot as f64 * 1e-3;
            if !lost.iter().any(|r| r.contains(&slot)) {
                m.on_frame(slot, core::array::from_fn(|j| (t * (1.0 + j as f64)).sin()), false);
            }
            while closes.front().is_some_and(|(at, _)| *at == slot) {
                let (_, fb) = closes.pop_front().expect("a close due");
                m.on_closed(&fb, slot);
            }
            m.advance(slot);
            held = held.max(m.segments.len());
            if retire {
                m.retire(slot, |t| out.push((t.first_slot, t.error_deg2, t.disturbed)));
            }
        }
        m.drain(|t| out.push((t.first_slot, t.error_deg2, t.disturbed)));
        (out, held)
    }

    #[test]
    fn retiring_old_segments_bounds_the_mirror_and_changes_no_error() {
        let slots = 3 * TRUTH as u64;
        let (kept, held_all) = session(slots, false, &[]);
        let (retired, held) = session(slots, true, &[]);
        assert_eq!(held_all as u64, slots.div_ceil(50), "without retiring every segment stays");
        // a segment goes once it ended TRUTH slots ago: about TRUTH / W held, never more
        assert!(held <= TRUTH / 50 + 2, "held {held}");
        assert_eq!(retired.len(), kept.len(), "every segment handed over once");
        for (a, b) in retired.iter().zip(&kept) {
            assert_eq!(a.0, b.0, "in order");
            assert_eq!(a.1.map(f64::to_bits), b.1.map(f64::to_bits), "segment at {}", a.0);
        }
        let known = retired.iter().filter(|(_, e, _)| e.is_some_and(f64::is_finite)).count();
        assert!(known as u64 >= slots / 50 - 3, "errors known: {known} of {}", slots / 50);
        assert!(retired.iter().all(|s| !s.2), "no stall, nothing disturbed");
    }

    #[test]
    fn a_stall_of_rt_core_marks_the_segments_it_and_its_reach_touch_and_no_others() {
        // 10 states lost at 1000 (a stall), 3 at 3000 (a straight line through: not one)
        let (segs, _) = session(5000, true, &[1000..1010, 3000..3003]);
        let disturbed: Vec<u64> = segs.iter().filter(|s| s.2).map(|s| s.0).collect();
        // slots 1000 to 1009 + 200 = 1209: the segments from 1000 to the one holding 1209
        assert_eq!(disturbed, vec![1000, 1050, 1100, 1150, 1200]);
        // (the last ones are reported after the session ends)
        // (the first is before the first report, the last is never reported)
        let unknown: Vec<_> =
            segs.iter().filter(|s| !s.2 && (50..4900).contains(&s.0) && !s.1.is_some_and(f64::is_finite)).collect();
        assert!(unknown.is_empty(), "the rest are known: {unknown:?}");
    }

    /// A close that comes after the mirror showed past its effective slot (told by an as-of
    /// that ran ahead of it) is counted late, with what the mirror had been told; one in time
    /// is not.
    #[test]
    fn a_close_shown_past_is_counted_late_and_one_in_time_is_not() {
        let mut m = Mirror::new(TwinModel::default_twin(), 100, None);
        for id in 0..3u64 {
            let mut fb = LinkFeedback::new(FeedbackKind::SegmentStarted);
            (fb.epoch, fb.segment_id, fb.first_slot) = (1, id, id * 50);
            (fb.segment_len_slots, fb.samples_per_segment) = (50, 2);
            m.on_started(&fb);
        }
        for slot in 0..300 {
            m.on_frame(slot, [0.1; 7], false);
        }
        let close = |id: u64, as_of: u64| {
            let mut fb = LinkFeedback::new(FeedbackKind::SegmentClosed);
            (fb.epoch, fb.segment_id, fb.first_slot) = (1, id, id * 50);
            (fb.segment_len_slots, fb.samples_per_segment) = (50, 2);
            (fb.effective_slot, fb.as_of_slot) = (id * 50 + 75, as_of);
            (0..2).for_each(|i| fb.set_arrived(i));
            fb
        };
        m.on_closed(&close(0, 0), 130);
        m.advance(299);
        assert_eq!(m.display_lag(299), Some(299 - 50), "held at segment 1's first slot");
        // an as-of past segment 1's close (effective 125), before that close came
        let mut as_of = LinkFeedback::new(FeedbackKind::AsOf);
        (as_of.epoch, as_of.as_of_slot) = (1, 200);
        m.on_as_of(&as_of, 180);
        m.advance(299);
        m.on_closed(&close(1, 200), 190);
        assert_eq!(m.closes_late_count, 1);
        let late = m.closes_late[0];
        assert_eq!((late.segment_id, late.effective_slot, late.shown_until), (1, 125, 200));
        assert_eq!((late.as_of_before, late.received_at), ((200, 180), 190));
        // segment 2's close (effective 175) after the mirror showed to 200 is late too; had it
        // come first it would not have been
        m.on_closed(&close(2, 0), 195);
        assert_eq!(m.closes_late_count, 2);
    }

    fn prediction(segment_id: u64, effective_slot: u64) -> rt_core::link::TwinPrediction {
        rt_core::link::TwinPrediction {
            seq: segment_id,
            epoch: 1,
            segment_id,
            effective_slot,
            start_slot: effective_slot,
            len: 1,
            reserved: 0,
            q: [[0.0; 7]; rt_core::link::MAX_PREDICTION_SLOTS],
        }
    }

    /// Regression: the agent reads the link's feedback before the predictions, so after a stall
    /// of the agent two closes came before the first one's prediction, and the first was
    /// counted missing though it came right after (a CI run of 2026-12-19 failed on it).
    #[test]
    fn closes_read_before_their_predictions_are_not_counted_missing() {
        let model = TwinModel::default_twin();
        let mut m = Mirror::new(model, 100, None).with_predictions();
        let closed = |m: &mut Mirror, id: u64| {
            let mut fb = LinkFeedback::new(FeedbackKind::SegmentStarted);
            (fb.epoch, fb.segment_id, fb.first_slot) = (1, id, id * 50);
            (fb.segment_len_slots, fb.samples_per_segment) = (50, 2);
            m.on_started(&fb);
            fb.kind = FeedbackKind::SegmentClosed as u32;
            fb.effective_slot = id * 50 + 60;
            (0..2).for_each(|i| fb.set_arrived(i));
            m.on_closed(&fb, id * 50 + 60);
        };
        for slot in 0..400 {
            m.on_frame(slot, [0.1; 7], false);
        }
        closed(&mut m, 0);
        closed(&mut m, 1);
        m.on_prediction(&prediction(0, 60));
        m.on_prediction(&prediction(1, 110));
        assert_eq!(m.predictions_missing, 0);
        // a close whose prediction never comes is counted once a later one's does
        closed(&mut m, 2);
        closed(&mut m, 3);
        m.on_prediction(&prediction(3, 210));
        assert_eq!(m.predictions_missing, 1);
        assert!(m.awaiting.is_empty());
        // a prediction read before its own close (the device published both between the
        // agent's reads of the two services) is that close's: nothing missing
        m.on_prediction(&prediction(4, 260));
        closed(&mut m, 4);
        closed(&mut m, 5);
        m.on_prediction(&prediction(5, 310));
        assert_eq!(m.predictions_missing, 1);
        assert!(m.awaiting.is_empty() && m.predicted_early.is_empty());
    }
}
