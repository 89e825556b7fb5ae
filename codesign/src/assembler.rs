//! When the twin closes a segment: the rule shared by the offline environment and the live twin.
//!
//! A segment closes once all of its n samples are in, or D_max slots after its last planned
//! sample (what has not arrived by then is stale anyway), and segments close in order: one that
//! is complete early waits for the one before it. A close takes effect from a slot on (the
//! *effective* slot): the slot it happened in, never before the previous close, and never before
//! a floor the caller gives (the live twin passes the slot after the last one it has shown, so a
//! close never changes what was already shown).
//!
//! Segments are known from their samples (the live twin) or registered up front (the offline
//! environment knows every segment it sent). A segment of which nothing arrived is unknown to the
//! live twin: it is closed empty, in order, when a later one closes.

use crate::reconstruct::Point;
use crate::sampling::{Segment, SegmentPlan};
use std::collections::BTreeMap;

/// What a sample says about its segment (on the wire: segment id, first slot, W, n, index).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SampleMeta {
    /// The segment's id, increasing by one per segment.
    pub segment_id: u64,
    /// The segment's first slot.
    pub first_slot: u64,
    /// The segment's plan.
    pub plan: SegmentPlan,
    /// Which of the segment's samples this is, from 0.
    pub index: u32,
}

impl SampleMeta {
    /// The slot the sample was taken in: `first_slot + floor(W/n) * index`.
    pub fn slot(&self) -> u64 {
        self.first_slot + u64::from(self.plan.segment_len_slots / self.plan.samples_per_segment) * u64::from(self.index)
    }

    /// The segment.
    pub fn segment(&self) -> Segment {
        Segment { index: self.segment_id, start_slot: self.first_slot, plan: self.plan }
    }
}

/// What happened to a sample handed to [`SegmentAssembler::on_sample`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SampleVerdict {
    /// Kept for its segment.
    Accepted,
    /// This sample was already in.
    Duplicate,
    /// Its segment is already closed.
    AlreadyClosed,
    /// It contradicts an earlier sample of its segment (another plan), its index is not below n,
    /// or its segment is more than [`MAX_SEGMENTS_AHEAD`] past the next one to close.
    Inconsistent,
}

/// How far past the next segment to close a sample's segment may be. Every segment in between
/// is closed empty when it arrives, so a segment id from far ahead (a corrupt or hostile device:
/// the fuzzer's 0x46000000) would mean billions of closes; a real device gets this far ahead only
/// through an outage longer than a twin keeps a silent session (16 s at one segment per slot,
/// against the 5 s time-out).
pub const MAX_SEGMENTS_AHEAD: u64 = 16_384;

/// Most sample places the segments waiting may hold together (the sum of their n): 72 bytes
/// each, 2.4 MB. Segments ahead are bounded in number, but each may plan up to 1024 samples: a
/// device holding the key that opened one sample of every segment it may name would make the
/// twin hold 1.2 GB for that session. A real device has a few segments in flight, a few hundred
/// samples at Baseline's rate; a sample that would open a segment past this is inconsistent.
pub const MAX_PENDING_SAMPLES: u64 = 32_768;

/// A closed segment, for the twin.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedSegment {
    /// The segment (an empty close of a segment never heard of has a zero-length plan and
    /// `known == false`).
    pub segment: Segment,
    /// Whether any sample of it was ever seen (or it was registered).
    pub known: bool,
    /// The samples that arrived, in index order.
    pub points: Vec<Point>,
    /// Which of the n samples arrived (index order).
    pub arrived: Vec<bool>,
    /// The first slot the close shows in.
    pub effective_slot: u64,
}

#[derive(Debug, Clone)]
struct Pending {
    segment: Segment,
    samples: Vec<Option<Point>>,
    count: u32,
    deadline: u64,
    complete_at: Option<u64>,
}

impl Pending {
    fn new(segment: Segment, d_max: u64) -> Self {
        let last = segment.sample_slots().last().unwrap_or(segment.start_slot);
        Self {
            segment,
            samples: vec![None; segment.plan.samples_per_segment as usize],
            count: 0,
            deadline: last.saturating_add(d_max),
            complete_at: None,
        }
    }
}

/// Segments being collected, closed by the shared rule.
#[derive(Debug, Clone)]
pub struct SegmentAssembler {
    d_max_slots: u64,
    pending: BTreeMap<u64, Pending>,
    /// The sum of the waiting segments' n.
    pending_samples: u64,
    next_id: u64,
    last_effective: u64,
}

impl SegmentAssembler {
    /// An assembler whose first segment is `first_id`.
    pub fn new(d_max_slots: u32, first_id: u64) -> Self {
        Self {
            d_max_slots: u64::from(d_max_slots),
            pending: BTreeMap::new(),
            pending_samples: 0,
            next_id: first_id,
            last_effective: 0,
        }
    }

    /// D_max, slots.
    pub fn d_max_slots(&self) -> u64 {
        self.d_max_slots
    }

    /// Changes D_max for segments heard of from now on.
    pub fn set_d_max_slots(&mut self, d_max_slots: u32) {
        self.d_max_slots = u64::from(d_max_slots);
    }

    /// The id of the next segment to close.
    pub fn next_id(&self) -> u64 {
        self.next_id
    }

    /// Segments waiting.
    pub fn pending(&self) -> usize {
        self.pending.len()
    }

    /// Sample places the waiting segments hold (at most [`MAX_PENDING_SAMPLES`]).
    pub fn pending_samples(&self) -> u64 {
        self.pending_samples
    }

    /// Whether a segment of `n` samples not yet waiting fits the budget.
    fn room_for(&self, id: u64, n: u32) -> bool {
        self.pending.contains_key(&id) || self.pending_samples + u64::from(n) <= MAX_PENDING_SAMPLES
    }

    /// Makes a segment known before any of its samples (the offline environment; a segment
    /// beyond [`MAX_SEGMENTS_AHEAD`] or the sample budget is not kept).
    pub fn register(&mut self, segment: Segment) {
        let n = segment.plan.samples_per_segment;
        if segment.index >= self.next_id
            && segment.index - self.next_id <= MAX_SEGMENTS_AHEAD
            && self.room_for(segment.index, n)
        {
            let d = self.d_max_slots;
            if let std::collections::btree_map::Entry::Vacant(e) = self.pending.entry(segment.index) {
                e.insert(Pending::new(segment, d));
                self.pending_samples += u64::from(n);
            }
        }
    }

    /// A sample that arrived in `now_slot` (already checked for staleness by the caller).
    pub fn on_sample(&mut self, meta: SampleMeta, q: [f64; crate::JOINTS], now_slot: u64) -> SampleVerdict {
        if meta.segment_id < self.next_id {
            return SampleVerdict::AlreadyClosed;
        }
        if meta.index >= meta.plan.samples_per_segment
            || meta.segment_id - self.next_id > MAX_SEGMENTS_AHEAD
            || !self.room_for(meta.segment_id, meta.plan.samples_per_segment)
        {
            return SampleVerdict::Inconsistent;
        }
        let d = self.d_max_slots;
        let budget = &mut self.pending_samples;
        let p = self.pending.entry(meta.segment_id).or_insert_with(|| {
            *budget += u64::from(meta.plan.samples_per_segment);
            Pending::new(meta.segment(), d)
        });
        if p.segment.start_slot != meta.first_slot || p.segment.plan != meta.plan {
            return SampleVerdict::Inconsistent;
        }
        let slot = &mut p.samples[meta.index as usize];
        if slot.is_some() {
            return SampleVerdict::Duplicate;
        }
        *slot = Some(Point { slot: meta.slot(), q });
        p.count += 1;
        if p.count == p.segment.plan.samples_per_segment {
            p.complete_at = Some(now_slot);
        }
        SampleVerdict::Accepted
    }

    /// The next close due by `now_slot`, if any; call until `None`. `floor` is the earliest
    /// effective slot allowed (0 offline; the live twin's first unshown slot).
    pub fn due(&mut self, now_slot: u64, floor: u64) -> Option<ClosedSegment> {
        let (&id, p) = self.pending.iter().next()?;
        let natural = match p.complete_at {
            Some(at) => at,
            None if now_slot >= p.deadline => p.deadline,
            None => return None,
        };
        let effective = natural.max(floor).max(self.last_effective);
        if id > self.next_id {
            // segments never heard of before this one: closed empty, in order
            let skipped = self.next_id;
            self.next_id += 1;
            self.last_effective = effective;
            return Some(ClosedSegment {
                segment: Segment {
                    index: skipped,
                    start_slot: p.segment.start_slot,
                    plan: SegmentPlan { segment_len_slots: 0, samples_per_segment: 0 },
                },
                known: false,
                points: Vec::new(),
                arrived: Vec::new(),
                effective_slot: effective,
            });
        }
        let p = self.pending.remove(&id)?;
        self.pending_samples -= u64::from(p.segment.plan.samples_per_segment);
        self.next_id = id + 1;
        self.last_effective = effective;
        let arrived = p.samples.iter().map(Option::is_some).collect();
        Some(ClosedSegment {
            segment: p.segment,
            known: true,
            points: p.samples.into_iter().flatten().collect(),
            arrived,
            effective_slot: effective,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::JOINTS;

    /// Security review (2026-12-23): one 1024-sample segment opened per segment id ahead made
    /// a session hold about 1.2 GB; the waiting segments' sample places are now budgeted.
    #[test]
    fn regression_a_device_cannot_make_the_assembler_hold_more_than_its_sample_budget() {
        let mut a = SegmentAssembler::new(50, 0);
        let mut accepted = 0u64;
        for id in 0..=MAX_SEGMENTS_AHEAD {
            if a.on_sample(meta(id, id * 1024, 1024, 1024, 0), [0.0; JOINTS], 0) == SampleVerdict::Accepted {
                accepted += 1;
            }
        }
        assert_eq!(accepted, MAX_PENDING_SAMPLES / 1024);
        assert!(a.pending_samples() <= MAX_PENDING_SAMPLES);
        // closing frees the budget: a new segment fits again
        while a.due(u64::MAX / 2, 0).is_some() {}
        assert_eq!(a.pending_samples(), 0);
        let next = a.next_id();
        assert_eq!(a.on_sample(meta(next, next * 1024, 1024, 1024, 0), [0.0; JOINTS], 0), SampleVerdict::Accepted);
    }

    fn meta(id: u64, first: u64, w: u32, n: u32, index: u32) -> SampleMeta {
        SampleMeta { segment_id: id, first_slot: first, plan: SegmentPlan::new(w, n).expect("plan"), index }
    }

    #[test]
    fn a_complete_segment_closes_when_its_last_sample_arrives() {
        let mut a = SegmentAssembler::new(50, 0);
        assert_eq!(a.on_sample(meta(0, 0, 50, 2, 0), [0.0; JOINTS], 50), SampleVerdict::Accepted);
        assert_eq!(a.due(60, 0), None, "one of two");
        assert_eq!(a.on_sample(meta(0, 0, 50, 2, 1), [1.0; JOINTS], 75), SampleVerdict::Accepted);
        let c = a.due(75, 0).expect("complete");
        assert_eq!((c.effective_slot, c.points.len(), c.arrived), (75, 2, vec![true, true]));
        assert_eq!(c.points[1].slot, 25);
        assert_eq!(a.on_sample(meta(0, 0, 50, 2, 1), [1.0; JOINTS], 76), SampleVerdict::AlreadyClosed);
    }

    #[test]
    fn an_incomplete_segment_closes_d_max_after_its_last_planned_sample() {
        let mut a = SegmentAssembler::new(50, 0);
        a.on_sample(meta(0, 100, 50, 2, 0), [0.0; JOINTS], 150);
        assert_eq!(a.due(174, 0), None);
        let c = a.due(175, 0).expect("deadline: last planned sample 125 + 50");
        assert_eq!((c.effective_slot, c.arrived.clone()), (175, vec![true, false]));
        // noticed late: the close still takes effect at its deadline, unless the floor is later
        let mut b = SegmentAssembler::new(50, 0);
        b.on_sample(meta(0, 100, 50, 2, 0), [0.0; JOINTS], 150);
        assert_eq!(b.clone().due(190, 0).expect("due").effective_slot, 175);
        assert_eq!(b.due(190, 181).expect("due").effective_slot, 181);
    }

    #[test]
    fn closes_are_in_order_and_unheard_segments_close_empty() {
        let mut a = SegmentAssembler::new(10, 0);
        // segment 1 complete at slot 30 while segment 0 waits for its deadline (slot 5 + 10)
        a.on_sample(meta(0, 0, 10, 2, 0), [0.0; JOINTS], 3);
        a.on_sample(meta(1, 10, 10, 1, 0), [0.0; JOINTS], 12);
        let c0 = a.due(15, 0).expect("segment 0 at its deadline");
        assert_eq!((c0.segment.index, c0.effective_slot), (0, 15));
        let c1 = a.due(15, 0).expect("segment 1 right after");
        assert_eq!((c1.segment.index, c1.effective_slot), (1, 15), "complete at 12, shown after segment 0");
        // segment 2 never heard of; segment 3 complete
        a.on_sample(meta(3, 30, 10, 1, 0), [0.0; JOINTS], 33);
        let c2 = a.due(33, 0).expect("empty close of 2");
        assert!(!c2.known && c2.points.is_empty() && c2.segment.index == 2);
        assert_eq!(a.due(33, 0).expect("3").segment.index, 3);
        assert_eq!(a.due(1000, 0), None);
    }

    #[test]
    fn duplicates_and_contradictions_are_refused() {
        let mut a = SegmentAssembler::new(10, 0);
        assert_eq!(a.on_sample(meta(0, 0, 10, 2, 0), [0.0; JOINTS], 1), SampleVerdict::Accepted);
        assert_eq!(a.on_sample(meta(0, 0, 10, 2, 0), [0.0; JOINTS], 2), SampleVerdict::Duplicate);
        assert_eq!(a.on_sample(meta(0, 0, 20, 2, 1), [0.0; JOINTS], 2), SampleVerdict::Inconsistent);
        assert_eq!(a.on_sample(meta(0, 0, 10, 2, 2), [0.0; JOINTS], 2), SampleVerdict::Inconsistent);
        assert_eq!(a.on_sample(meta(0, 1, 10, 2, 1), [0.0; JOINTS], 2), SampleVerdict::Inconsistent);
    }

    /// The fuzzer's `twin_endpoint` find: a segment id far ahead used to close every segment in
    /// between (billions) and run the twin out of memory.
    #[test]
    fn a_segment_from_far_ahead_is_refused_not_closed_up_to() {
        let mut a = SegmentAssembler::new(50, 17);
        let far = meta(17 + MAX_SEGMENTS_AHEAD + 1, 1000, 70, 2, 0);
        assert_eq!(a.on_sample(far, [0.0; 7], 1000), SampleVerdict::Inconsistent);
        assert_eq!(a.pending(), 0);
        // as far as a long outage reaches is still taken, and closes what it skipped, in order
        let near = meta(17 + MAX_SEGMENTS_AHEAD, 1000, 70, 2, 0);
        assert_eq!(a.on_sample(near, [0.0; 7], 1000), SampleVerdict::Accepted);
        let mut closes = 0u64;
        while let Some(c) = a.due(2000, 0) {
            closes += 1;
            assert_eq!(c.known, c.segment.index == 17 + MAX_SEGMENTS_AHEAD);
        }
        assert_eq!(closes, MAX_SEGMENTS_AHEAD + 1);
    }
}
