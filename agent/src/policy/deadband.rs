//! The predictive deadband (dead-reckoning) sender's decision, shared by the offline evaluation
//! and the live agent: the device runs the twin's predictor on what it has sent and sends a
//! reading when that prediction is off by more than the threshold on any joint.

use crate::codesign::predict::Predictor;
use crate::codesign::reconstruct::Point;
use crate::codesign::sampling::{Segment, SegmentPlan};
use crate::codesign::twin::{Twin, TwinConfig};
use crate::codesign::JOINTS;

/// The sender's model of the twin (as if every reading it sent arrived at once) and its threshold.
pub struct DeadbandSender<P: Predictor> {
    mirror: Twin<P>,
    threshold_rad: f64,
    start_slot: u64,
    sent: u64,
}

impl<P: Predictor> core::fmt::Debug for DeadbandSender<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("DeadbandSender").field("threshold_rad", &self.threshold_rad).field("sent", &self.sent).finish()
    }
}

impl<P: Predictor> DeadbandSender<P> {
    /// A sender that starts at `start_slot` with the arm at `start_q` (which the twin knows).
    pub fn new(cfg: TwinConfig, predictor: P, threshold_deg: f64, start_slot: u64, start_q: [f64; JOINTS]) -> Self {
        Self {
            mirror: Twin::new(cfg, predictor, start_slot, start_q),
            threshold_rad: threshold_deg.to_radians(),
            start_slot,
            sent: 0,
        }
    }

    /// The reading of `slot`: whether it is sent (the mirror then takes it in).
    pub fn on_reading(&mut self, slot: u64, q: &[f64; JOINTS]) -> bool {
        if slot <= self.start_slot {
            return false;
        }
        let off = self.mirror.shown(slot).iter().zip(q.iter()).any(|(p, a)| (p - a).abs() > self.threshold_rad);
        if off {
            let seg = Segment { index: self.sent, start_slot: slot, plan: SegmentPlan::ONE };
            self.mirror.close_segment(&seg, &[Point { slot, q: *q }]);
            self.sent += 1;
        }
        off
    }

    /// Readings sent.
    pub fn sent(&self) -> u64 {
        self.sent
    }
}
