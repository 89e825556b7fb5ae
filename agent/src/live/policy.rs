//! The policies the live agent runs: the trained KC-TD3 actor (ONNX, tract), a fixed plan, the
//! Baseline (every reading) and the deadband sender. Segment policies choose (W, n) from the
//! state; the deadband sender decides per reading.

use crate::codesign::predict::Predictor;
use crate::codesign::sampling::SegmentPlan;
use crate::policy::deadband::DeadbandSender;
use crate::policy::onnx_actor::OnnxActor;
use rt_core::link::PolicyId;

/// A live policy.
pub enum LivePolicy {
    /// The trained actor; n is kept at or above N_min.
    KcTd3(OnnxActor),
    /// A fixed plan.
    Fixed(SegmentPlan),
    /// Every reading.
    Baseline,
    /// The deadband sender (its decision needs the twin's predictor; built at the first frame).
    Deadband {
        /// Threshold, deg.
        threshold_deg: f64,
        /// The sender, once started.
        sender: Option<DeadbandSender<Box<dyn Predictor>>>,
    },
}

impl core::fmt::Debug for LivePolicy {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

impl LivePolicy {
    /// Name in logs and summaries.
    pub fn name(&self) -> &'static str {
        self.id().name()
    }

    /// Its id on the link.
    pub fn id(&self) -> PolicyId {
        match self {
            LivePolicy::KcTd3(_) => PolicyId::KcTd3,
            LivePolicy::Fixed(_) => PolicyId::Fixed,
            LivePolicy::Baseline => PolicyId::Baseline,
            LivePolicy::Deadband { .. } => PolicyId::Deadband,
        }
    }

    /// Whether it decides per reading rather than per segment.
    pub fn is_event_triggered(&self) -> bool {
        matches!(self, LivePolicy::Deadband { .. })
    }

    /// The next segment's plan from the state `error_deg2` (e(k) as the device knows it) and the
    /// link's N_min.
    pub fn plan(&mut self, error_deg2: f64, n_min: u32) -> SegmentPlan {
        match self {
            LivePolicy::KcTd3(actor) => {
                let p = actor.plan(error_deg2);
                let n = p.samples_per_segment.max(n_min).min(p.segment_len_slots);
                SegmentPlan { samples_per_segment: n, ..p }
            }
            LivePolicy::Fixed(p) => *p,
            LivePolicy::Baseline => SegmentPlan::ONE,
            LivePolicy::Deadband { .. } => SegmentPlan::ONE,
        }
    }

    /// The bound the actor was trained for, deg^2.
    pub fn trained_bound_deg2(&self) -> Option<f64> {
        match self {
            LivePolicy::KcTd3(a) => Some(a.bound_deg2()),
            _ => None,
        }
    }
}
