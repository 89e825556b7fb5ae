//! What the device makes of the twin's feedback once the link has opened it: each report of a
//! closed segment becomes the agent's `SegmentClosed` (matched to the segment the device sent),
//! and the chunks of the twin's predictions are put back together into whole predictions. Kept
//! apart from the device's loop (which owns the iceoryx2 ports) so that the fuzz target
//! `device_feedback` drives it with whatever an authenticated twin may send.

use super::timeline::Started;
use crate::wire::{PredictionChunk, Report};
use rt_core::link::{FeedbackKind, LinkFeedback, TwinPrediction, MAX_PREDICTION_SLOTS};
use std::collections::BTreeMap;

/// Segments the device remembers, by id: a ring, so a report or chunk of a segment too old to
/// remember is unmatched, not an error.
#[derive(Debug, Clone)]
pub struct SentLog {
    slots: Vec<Option<(Started, u32)>>,
}

impl SentLog {
    /// Remembers the newest `len` segments (at least one).
    pub fn new(len: usize) -> Self {
        Self { slots: vec![None; len.max(1)] }
    }

    /// Remembers a segment, forgetting the one `len` ids before it.
    pub fn insert(&mut self, s: Started) {
        let i = s.id as usize % self.slots.len();
        self.slots[i] = Some((s, 0));
    }

    /// The segment of this id, if still remembered.
    pub fn get(&self, id: u32) -> Option<Started> {
        self.entry(id).map(|e| e.0)
    }

    /// Counts a sample of segment `id` sent (nothing if the segment is forgotten).
    pub fn count_sent(&mut self, id: u32) {
        let i = id as usize % self.slots.len();
        if let Some((s, n)) = self.slots[i].as_mut() {
            if s.id == id {
                *n += 1;
            }
        }
    }

    /// Samples of segment `id` sent, if the segment is still remembered.
    pub fn sent_count(&self, id: u32) -> Option<u32> {
        self.entry(id).map(|e| e.1)
    }

    fn entry(&self, id: u32) -> Option<(Started, u32)> {
        self.slots[id as usize % self.slots.len()].filter(|e| e.0.id == id)
    }
}

/// The agent's `SegmentClosed` for a report of segment `seg`.
pub fn segment_closed(seg: &Started, r: &Report, as_of_slot: u64, epoch: u64) -> LinkFeedback {
    let mut fb = LinkFeedback::new(FeedbackKind::SegmentClosed);
    fb.epoch = epoch;
    fb.policy = seg.policy as u32;
    fb.segment_id = u64::from(seg.id);
    fb.first_slot = seg.first_slot;
    fb.segment_len_slots = seg.plan.segment_len_slots;
    fb.samples_per_segment = seg.plan.samples_per_segment;
    fb.effective_slot = seg.first_slot.saturating_add(u64::from(r.effective_delta));
    fb.as_of_slot = as_of_slot;
    fb.arrived = r.arrived;
    fb.mean_delay_us = u32::from(r.mean_delay_10us) * 10;
    fb.max_delay_us = u32::from(r.max_delay_10us) * 10;
    fb
}

/// Predictions being put together at once; older unfinished ones (a chunk lost) are given up.
pub const MAX_ASSEMBLING: usize = 16;

/// A prediction being put together from its chunks.
#[derive(Debug)]
struct Assembly {
    /// What every chunk of one prediction says alike: its length, first slot and close.
    header: (u16, u64, u32),
    rows: Vec<Option<[f32; 7]>>,
    filled: usize,
}

fn header(c: &PredictionChunk) -> (u16, u64, u32) {
    (c.total, c.start_slot, c.effective_delta)
}

impl Assembly {
    fn new(c: &PredictionChunk) -> Self {
        Self { header: header(c), rows: vec![None; usize::from(c.total)], filled: 0 }
    }

    /// Adds a chunk; the whole prediction once every row is in.
    fn add(&mut self, c: &PredictionChunk) -> Option<Vec<[f32; 7]>> {
        for (i, q) in c.q.iter().enumerate() {
            if let Some(slot) = self.rows.get_mut(usize::from(c.first) + i) {
                if slot.is_none() {
                    self.filled += 1;
                }
                *slot = Some(*q);
            }
        }
        (self.filled == self.rows.len()).then(|| self.rows.iter().flatten().copied().collect())
    }
}

/// What became of a chunk.
#[derive(Debug)]
pub enum ChunkOutcome {
    /// Its segment is not in the sent log.
    Unmatched,
    /// Kept; the prediction is not whole yet.
    Partial,
    /// The prediction is whole.
    Whole(Box<TwinPrediction>),
}

/// Puts the twin's predictions back together.
#[derive(Debug, Default)]
pub struct Predictions {
    assembling: BTreeMap<u32, Assembly>,
    seq: u64,
    /// Predictions received whole.
    pub whole: u64,
    /// Predictions given up with a chunk missing.
    pub incomplete: u64,
}

impl Predictions {
    /// Takes one chunk of segment `seg` (from the sent log), in session `epoch`.
    pub fn on_chunk(&mut self, chunk: &PredictionChunk, seg: Option<Started>, epoch: u64) -> ChunkOutcome {
        let Some(seg) = seg else { return ChunkOutcome::Unmatched };
        // a chunk that disagrees with the ones before it on the prediction's length, first slot
        // or close is of another prediction of the segment: the newer one is put together, the
        // older is given up (whole predictions are never a mix of two)
        if self.assembling.get(&chunk.segment_id).is_some_and(|a| a.header != header(chunk)) {
            self.assembling.remove(&chunk.segment_id);
            self.incomplete += 1;
        }
        let a = self.assembling.entry(chunk.segment_id).or_insert_with(|| Assembly::new(chunk));
        let out = match a.add(chunk) {
            Some(done) => {
                self.assembling.remove(&chunk.segment_id);
                self.seq += 1;
                self.whole += 1;
                let mut p = Box::new(TwinPrediction {
                    seq: self.seq,
                    epoch,
                    segment_id: u64::from(chunk.segment_id),
                    effective_slot: seg.first_slot.saturating_add(u64::from(chunk.effective_delta)),
                    start_slot: chunk.start_slot,
                    len: done.len().min(MAX_PREDICTION_SLOTS) as u32,
                    reserved: 0,
                    q: [[0.0; 7]; MAX_PREDICTION_SLOTS],
                });
                for (row, q) in p.q.iter_mut().zip(&done) {
                    *row = *q;
                }
                ChunkOutcome::Whole(p)
            }
            None => ChunkOutcome::Partial,
        };
        // an unfinished one (a chunk lost) is given up once newer ones complete
        while self.assembling.len() > MAX_ASSEMBLING {
            self.assembling.pop_first();
            self.incomplete += 1;
        }
        out
    }

    /// Predictions being put together now.
    pub fn assembling(&self) -> usize {
        self.assembling.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use codesign::sampling::SegmentPlan;
    use rt_core::link::PolicyId;

    fn seg(id: u32) -> Started {
        Started {
            id,
            first_slot: 1000 + u64::from(id) * 50,
            plan: SegmentPlan { segment_len_slots: 50, samples_per_segment: 2 },
            policy: PolicyId::Default,
        }
    }

    fn chunk(id: u32, total: u16, first: u16, rows: usize) -> PredictionChunk {
        PredictionChunk {
            segment_id: id,
            effective_delta: 3,
            start_slot: 7,
            total,
            first,
            q: (0..rows).map(|i| [f32::from(first) + i as f32; 7]).collect(),
        }
    }

    #[test]
    fn a_prediction_in_two_chunks_comes_out_whole_in_order_once() {
        let mut p = Predictions::default();
        assert!(matches!(p.on_chunk(&chunk(4, 5, 3, 2), Some(seg(4)), 1), ChunkOutcome::Partial));
        let ChunkOutcome::Whole(w) = p.on_chunk(&chunk(4, 5, 0, 3), Some(seg(4)), 1) else { panic!("not whole") };
        assert_eq!((w.len, w.effective_slot, w.start_slot, w.seq), (5, 1203, 7, 1));
        assert_eq!(w.q[..5].iter().map(|r| r[0]).collect::<Vec<_>>(), [0.0, 1.0, 2.0, 3.0, 4.0]);
        assert_eq!((p.whole, p.assembling()), (1, 0));
    }

    #[test]
    fn chunks_of_unknown_segments_and_lost_chunks_are_counted_not_kept() {
        let mut p = Predictions::default();
        assert!(matches!(p.on_chunk(&chunk(9, 4, 0, 1), None, 1), ChunkOutcome::Unmatched));
        for id in 0..(MAX_ASSEMBLING as u32 + 5) {
            assert!(matches!(p.on_chunk(&chunk(id, 4, 0, 2), Some(seg(id)), 1), ChunkOutcome::Partial));
        }
        assert_eq!(p.assembling(), MAX_ASSEMBLING);
        assert_eq!(p.incomplete, 5);
    }

    #[test]
    fn chunks_that_disagree_on_the_prediction_are_never_mixed_into_one() {
        let mut p = Predictions::default();
        assert!(matches!(p.on_chunk(&chunk(4, 6, 0, 3), Some(seg(4)), 1), ChunkOutcome::Partial));
        // a chunk of a prediction of 3 slots, from another start: it would have completed the
        // first with rows of two predictions
        let mut other = chunk(4, 3, 0, 3);
        other.start_slot = 9;
        let ChunkOutcome::Whole(w) = p.on_chunk(&other, Some(seg(4)), 1) else { panic!("not whole") };
        assert_eq!((w.len, w.start_slot), (3, 9));
        assert_eq!(p.incomplete, 1);
        // and the first one's rest arriving late starts its own again, not a mix
        assert!(matches!(p.on_chunk(&chunk(4, 6, 3, 3), Some(seg(4)), 1), ChunkOutcome::Partial));
    }

    #[test]
    fn the_sent_log_forgets_a_segment_once_its_slot_is_reused() {
        let mut s = SentLog::new(8);
        s.insert(seg(3));
        assert_eq!(s.get(3), Some(seg(3)));
        s.count_sent(3);
        assert_eq!(s.sent_count(3), Some(1));
        s.insert(seg(11));
        assert_eq!((s.get(3), s.get(11)), (None, Some(seg(11))));
        // a new segment in the slot starts its own count; a forgotten one counts nothing
        s.count_sent(3);
        assert_eq!((s.sent_count(3), s.sent_count(11)), (None, Some(0)));
        s.count_sent(11);
        s.count_sent(11);
        assert_eq!(s.sent_count(11), Some(2));
        let fb = segment_closed(
            &seg(11),
            &crate::wire::Report {
                segment_id: 11,
                effective_delta: 2,
                n: 2,
                arrived: [3; 16],
                mean_delay_10us: 5,
                max_delay_10us: 9,
            },
            1600,
            2,
        );
        assert_eq!((fb.effective_slot, fb.as_of_slot, fb.mean_delay_us, fb.max_delay_us), (1552, 1600, 50, 90));
    }
}
