//! The learned policy's action and state conventions, shared by training and the live agent: the
//! normalised action (W, n/W) decoded into a segment plan, and the scalar state e(k) / bound.

use codesign::sampling::SegmentPlan;

/// Decodes the normalised action into a segment plan.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ActionSpace {
    /// Shortest segment (D_max), slots.
    pub w_min: u32,
    /// Longest segment, slots.
    pub w_max: u32,
    /// Fewest samples (N_min).
    pub n_min: u32,
    /// The paper's interdependent normalisation (share n/W); off: n on its own range.
    pub interdependent: bool,
}

impl ActionSpace {
    /// `a[0]` in [-1, 1] picks W; `a[1]` in [0, 1] is the share n/W (the paper's interdependent
    /// normalisation), clamped to at least N_min.
    pub fn decode(&self, a: [f32; 2]) -> SegmentPlan {
        // a non-finite output falls back to the safe end: shortest segment, every sample
        let a0 = if a[0].is_finite() { a[0].clamp(-1.0, 1.0) } else { -1.0 };
        let a1 = if a[1].is_finite() { a[1].clamp(0.0, 1.0) } else { 1.0 };
        let span = f64::from(self.w_max - self.w_min);
        let w = (f64::from(self.w_min) + (f64::from(a0) + 1.0) / 2.0 * span).round() as u32;
        let n = if self.interdependent {
            (f64::from(a1) * f64::from(w)).round() as u32
        } else {
            (f64::from(self.n_min) + f64::from(a1) * f64::from(self.w_max - self.n_min.min(self.w_max))).round() as u32
        };
        SegmentPlan { segment_len_slots: w, samples_per_segment: n.clamp(self.n_min.min(w), w) }
    }
}

/// The state the agent sees: the last segment's error over the bound, capped.
pub fn normalise_state(error_deg2: f64, bound_deg2: f64) -> f32 {
    (error_deg2 / bound_deg2).min(10.0) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn actions_decode_to_valid_plans() {
        let s = ActionSpace { w_min: 50, w_max: 100, n_min: 7, interdependent: true };
        assert_eq!(s.decode([-1.0, 0.0]), SegmentPlan { segment_len_slots: 50, samples_per_segment: 7 });
        assert_eq!(s.decode([1.0, 1.0]), SegmentPlan { segment_len_slots: 100, samples_per_segment: 100 });
        assert_eq!(s.decode([0.0, 0.5]), SegmentPlan { segment_len_slots: 75, samples_per_segment: 38 });
        assert_eq!(s.decode([f32::NAN, 2.0]).segment_len_slots, 50);
        // without interdependent normalisation n has its own range and is clipped to W
        let flat = ActionSpace { interdependent: false, ..s };
        assert_eq!(flat.decode([-1.0, 1.0]), SegmentPlan { segment_len_slots: 50, samples_per_segment: 50 });
        assert_eq!(flat.decode([1.0, 0.5]).samples_per_segment, 54);
    }
}
