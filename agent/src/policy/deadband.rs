//! The predictive deadband (dead-reckoning) sender's decision, shared by the offline evaluation
//! and the live agent: the device runs the twin's predictor on what it has sent and sends a
//! reading when that prediction is off by more than the threshold on any joint.

use crate::codesign::predict::Predictor;
use crate::codesign::reconstruct::Point;
use crate::codesign::sampling::{Segment, SegmentPlan};
use crate::codesign::twin::{Twin, TwinConfig};
use crate::codesign::JOINTS;

/// What a real event-triggered sender adds to the bare threshold, so that a lost update is not
/// lost for good: a heartbeat (a reading at the latest `max_silence_slots` after the last one) and
/// redundancy (each triggered reading followed by `copies - 1` more, the fresh reading of each
/// following slot).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DeadbandGuard {
    /// Longest silence, slots (`None`: no heartbeat).
    pub max_silence_slots: Option<u64>,
    /// Readings sent per trigger, at least 1.
    pub copies: u32,
}

impl DeadbandGuard {
    /// The bare threshold sender: no heartbeat, one reading per trigger.
    pub const NONE: Self = Self { max_silence_slots: None, copies: 1 };

    /// Redundancy from the measured loss: the fewest copies for which all of them are lost with
    /// probability at most `residual` when each is lost with probability `loss`, and a heartbeat
    /// every `max_silence_slots`.
    pub fn for_loss(loss: f64, residual: f64, max_silence_slots: u64) -> Self {
        let copies = if loss <= 0.0 || loss >= 1.0 || residual <= 0.0 || residual >= 1.0 {
            1
        } else {
            (residual.ln() / loss.ln()).ceil().clamp(1.0, 16.0) as u32
        };
        Self { max_silence_slots: Some(max_silence_slots.max(1)), copies }
    }
}

/// The sender's model of the twin (as if every reading it sent arrived at once) and its threshold.
pub struct DeadbandSender<P: Predictor> {
    mirror: Twin<P>,
    threshold_rad: f64,
    start_slot: u64,
    sent: u64,
    guard: DeadbandGuard,
    last_sent_slot: u64,
    copies_due: u32,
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
            guard: DeadbandGuard::NONE,
            last_sent_slot: start_slot,
            copies_due: 0,
        }
    }

    /// The same sender with a heartbeat and redundancy.
    pub fn with_guard(mut self, guard: DeadbandGuard) -> Self {
        self.guard = DeadbandGuard { copies: guard.copies.max(1), ..guard };
        self
    }

    /// A new threshold from the next reading on (a learned sender sets one per period).
    pub fn set_threshold_deg(&mut self, threshold_deg: f64) {
        self.threshold_rad = threshold_deg.to_radians();
    }

    /// A new heartbeat and redundancy from the next trigger on (copies already due are sent).
    pub fn set_guard(&mut self, guard: DeadbandGuard) {
        self.guard = DeadbandGuard { copies: guard.copies.max(1), ..guard };
    }

    /// What the sender's mirror of the twin shows for `slot` before the reading is taken in.
    pub fn mirror_shown(&self, slot: u64) -> [f64; JOINTS] {
        self.mirror.shown(slot)
    }

    /// The reading of `slot`: whether it is sent (the mirror then takes it in).
    pub fn on_reading(&mut self, slot: u64, q: &[f64; JOINTS]) -> bool {
        if slot <= self.start_slot {
            return false;
        }
        let send = if self.copies_due > 0 {
            self.copies_due -= 1;
            true
        } else if self.mirror.shown(slot).iter().zip(q.iter()).any(|(p, a)| (p - a).abs() > self.threshold_rad) {
            self.copies_due = self.guard.copies - 1;
            true
        } else {
            self.guard.max_silence_slots.is_some_and(|m| slot - self.last_sent_slot >= m)
        };
        if send {
            let seg = Segment { index: self.sent, start_slot: slot, plan: SegmentPlan::ONE };
            self.mirror.close_segment(&seg, &[Point { slot, q: *q }]);
            self.sent += 1;
            self.last_sent_slot = slot;
        }
        send
    }

    /// Readings sent.
    pub fn sent(&self) -> u64 {
        self.sent
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::codesign::predict::Hold;

    /// A hold twin: what it shows is the last reading it has, so a step is sent once.
    fn sender(guard: DeadbandGuard) -> DeadbandSender<Hold> {
        DeadbandSender::new(TwinConfig::default(), Hold, 1.0, 0, [0.0; JOINTS]).with_guard(guard)
    }

    /// Slots at which a sender sends, the arm still until `jump` and then 0.1 rad (5.7 deg) away.
    fn sends(mut s: DeadbandSender<Hold>, jump: u64, slots: u64) -> Vec<u64> {
        (1..slots).filter(|&k| s.on_reading(k, &[if k >= jump { 0.1 } else { 0.0 }; JOINTS])).collect()
    }

    #[test]
    fn a_still_arm_is_sent_only_by_the_heartbeat() {
        assert!(sends(sender(DeadbandGuard::NONE), u64::MAX, 500).is_empty());
        let beat = DeadbandGuard { max_silence_slots: Some(100), copies: 1 };
        assert_eq!(sends(sender(beat), u64::MAX, 500), vec![100, 200, 300, 400]);
    }

    #[test]
    fn a_trigger_sends_its_copies_in_the_following_slots() {
        assert_eq!(sends(sender(DeadbandGuard::NONE), 50, 200), vec![50]);
        let three = DeadbandGuard { max_silence_slots: None, copies: 3 };
        assert_eq!(sends(sender(three), 50, 200), vec![50, 51, 52]);
        // the heartbeat counts from the last copy
        let both = DeadbandGuard { max_silence_slots: Some(100), copies: 2 };
        assert_eq!(sends(sender(both), 50, 300), vec![50, 51, 151, 251]);
    }

    #[test]
    fn redundancy_follows_the_loss() {
        assert_eq!(DeadbandGuard::for_loss(0.0, 1e-3, 100).copies, 1);
        assert_eq!(DeadbandGuard::for_loss(0.01, 1e-3, 100).copies, 2);
        assert_eq!(DeadbandGuard::for_loss(0.1, 1e-3, 100).copies, 3);
        assert_eq!(DeadbandGuard::for_loss(0.3, 1e-3, 100).copies, 6);
        assert_eq!(DeadbandGuard::for_loss(0.1, 1e-3, 0).max_silence_slots, Some(1));
    }
}
