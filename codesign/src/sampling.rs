//! Segments and the paper's sampling rule.
//!
//! Segment k lasts `W_k` slots of 1 ms; of its `W_k` readings only `n_k` are sent, at the 1-based
//! indices `floor(W_k / n_k) * (i - 1) + 1`, i = 1..n_k (Meng et al., JSAC 2023, Sec. II). Here
//! indices are 0-based offsets into the segment.

/// One segment's plan: its length and how many of its readings are sent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct SegmentPlan {
    /// W_k, slots (1 ms each).
    pub segment_len_slots: u32,
    /// n_k, readings sent.
    pub samples_per_segment: u32,
}

/// A plan that cannot be used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum PlanError {
    /// W must be at least 1.
    #[error("segment length must be at least 1 slot")]
    EmptySegment,
    /// n must be within 1..=W.
    #[error("samples per segment must be within 1..={len}, got {samples}")]
    SamplesOutOfRange {
        /// W.
        len: u32,
        /// n.
        samples: u32,
    },
}

impl SegmentPlan {
    /// One slot, one reading (an event-triggered update).
    pub const ONE: SegmentPlan = SegmentPlan { segment_len_slots: 1, samples_per_segment: 1 };

    /// A checked plan.
    pub fn new(segment_len_slots: u32, samples_per_segment: u32) -> Result<Self, PlanError> {
        if segment_len_slots == 0 {
            return Err(PlanError::EmptySegment);
        }
        if samples_per_segment == 0 || samples_per_segment > segment_len_slots {
            return Err(PlanError::SamplesOutOfRange { len: segment_len_slots, samples: samples_per_segment });
        }
        Ok(Self { segment_len_slots, samples_per_segment })
    }

    /// Normalised load n/W: the share of readings sent.
    pub fn load(&self) -> f64 {
        f64::from(self.samples_per_segment) / f64::from(self.segment_len_slots)
    }

    /// Offsets (0-based) of the sent readings within the segment: `floor(W/n) * (i - 1)`,
    /// i = 1..n (the paper's 1-based `floor(W/n)(i-1)+1`).
    pub fn sample_offsets(&self) -> impl Iterator<Item = u32> + '_ {
        let step = self.segment_len_slots / self.samples_per_segment;
        (0..self.samples_per_segment).map(move |i| step * i)
    }

    /// Whether offset `o` is sent.
    pub fn is_sampled(&self, o: u32) -> bool {
        let step = self.segment_len_slots / self.samples_per_segment;
        o < self.segment_len_slots && o.is_multiple_of(step) && o / step < self.samples_per_segment
    }
}

/// A segment placed in time: plan, index and first slot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Segment {
    /// k, from 0.
    pub index: u64,
    /// First slot (absolute, 1 ms slots from the session start).
    pub start_slot: u64,
    /// The plan.
    pub plan: SegmentPlan,
}

impl Segment {
    /// One past the last slot.
    pub fn end_slot(&self) -> u64 {
        self.start_slot + u64::from(self.plan.segment_len_slots)
    }

    /// Absolute slots of the sent readings.
    pub fn sample_slots(&self) -> impl Iterator<Item = u64> + '_ {
        self.plan.sample_offsets().map(move |o| self.start_slot + u64::from(o))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_rule_by_hand() {
        // W = 10, n = 3: floor(10/3) = 3, 1-based indices 1, 4, 7 -> offsets 0, 3, 6
        let p = SegmentPlan::new(10, 3).expect("valid");
        assert_eq!(p.sample_offsets().collect::<Vec<_>>(), vec![0, 3, 6]);
        // W = 100, n = 7: step 14 -> 0, 14, ..., 84
        let p = SegmentPlan::new(100, 7).expect("valid");
        assert_eq!(p.sample_offsets().last(), Some(84));
        // n = W: every reading
        let p = SegmentPlan::new(50, 50).expect("valid");
        assert_eq!(p.sample_offsets().count(), 50);
        assert!((p.load() - 1.0).abs() < 1e-12);
        assert!((SegmentPlan::new(80, 20).expect("valid").load() - 0.25).abs() < 1e-12);
    }

    #[test]
    fn is_sampled_agrees_with_the_offsets() {
        for (w, n) in [(10, 3), (100, 7), (57, 57), (64, 1)] {
            let p = SegmentPlan::new(w, n).expect("valid");
            let offs: Vec<u32> = p.sample_offsets().collect();
            for o in 0..w {
                assert_eq!(p.is_sampled(o), offs.contains(&o), "W={w} n={n} o={o}");
            }
        }
    }

    #[test]
    fn bad_plans_are_refused() {
        assert_eq!(SegmentPlan::new(0, 1), Err(PlanError::EmptySegment));
        assert_eq!(SegmentPlan::new(10, 0), Err(PlanError::SamplesOutOfRange { len: 10, samples: 0 }));
        assert_eq!(SegmentPlan::new(10, 11), Err(PlanError::SamplesOutOfRange { len: 10, samples: 11 }));
    }
}
