//! The learned event-triggered sender's conventions, shared by training, the evaluation and the
//! live agent: what the policy sees once a period (the device's own view: its mirror's error,
//! the loss its receive reports show, how fast the arm moves, what it sent) and how its two
//! normalised outputs become the next period's trigger threshold and redundancy.
//!
//! The device runs the twin's predictor as the deadband sender does ([`super::deadband`]); the
//! policy only sets the sender's knobs, so every reading that leaves is still one the twin's
//! prediction was wrong about (or a copy of one, or a heartbeat).

use crate::policy::action::normalise_state;
use crate::policy::deadband::DeadbandGuard;

/// Numbers in the policy's state.
pub const EVENT_STATE_DIM: usize = 4;

/// Arm speed that maps to 1 in the state, deg/s (the star session's typical joint speed is of
/// this order).
const SPEED_UNIT_DEG_S: f64 = 30.0;

/// How the policy's outputs map to the sender's knobs.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct EventSpace {
    /// Slots between decisions.
    pub period_slots: u32,
    /// Smallest threshold, deg.
    pub threshold_min_deg: f64,
    /// Largest threshold, deg.
    pub threshold_max_deg: f64,
    /// Most readings sent per trigger.
    pub max_copies: u32,
    /// Longest silence while the device measures loss, slots (no heartbeat without loss: then a
    /// reading sent is a reading the twin has, and silence means its prediction holds).
    pub heartbeat_slots: u64,
}

impl Default for EventSpace {
    fn default() -> Self {
        Self { period_slots: 100, threshold_min_deg: 0.05, threshold_max_deg: 3.0, max_copies: 4, heartbeat_slots: 100 }
    }
}

/// The sender's knobs for one period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventAction {
    /// Trigger threshold, deg.
    pub threshold_deg: f64,
    /// Readings per trigger.
    pub copies: u32,
}

/// Measured loss below which the device sends no heartbeat.
const LOSS_SEEN: f64 = 1e-3;

impl EventSpace {
    /// `a[0]` in [-1, 1] picks the threshold on a log scale; `a[1]` in [0, 1] the copies per
    /// trigger. A non-finite output falls back to the safe end: the finest threshold, most copies.
    pub fn decode(&self, a: [f32; 2]) -> EventAction {
        let a0 = if a[0].is_finite() { f64::from(a[0].clamp(-1.0, 1.0)) } else { -1.0 };
        let a1 = if a[1].is_finite() { f64::from(a[1].clamp(0.0, 1.0)) } else { 1.0 };
        let (lo, hi) = (self.threshold_min_deg.ln(), self.threshold_max_deg.ln());
        let copies = 1 + (a1 * f64::from(self.max_copies.max(1) - 1)).round() as u32;
        EventAction { threshold_deg: (lo + (a0 + 1.0) / 2.0 * (hi - lo)).exp(), copies }
    }

    /// The sender's guard for `action` when the device measures `measured_loss`.
    pub fn guard(&self, action: EventAction, measured_loss: f64) -> DeadbandGuard {
        DeadbandGuard {
            max_silence_slots: (measured_loss > LOSS_SEEN).then_some(self.heartbeat_slots.max(1)),
            copies: action.copies,
        }
    }
}

/// What the device saw over the last period.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PeriodView {
    /// Its mirror's mean squared error against the readings (the twin as the device believes it
    /// is, before each reading was taken in), deg^2 per joint and slot.
    pub mirror_error_deg2: f64,
    /// The share of samples lost, from the receive reports back so far.
    pub measured_loss: f64,
    /// The arm's mean joint speed, deg/s (root mean square over joints).
    pub speed_deg_s: f64,
    /// Readings sent per slot.
    pub load: f64,
}

/// The policy's state from what the device saw, the mirror's error over the bound it was
/// trained for.
pub fn event_state(v: &PeriodView, bound_deg2: f64) -> [f32; EVENT_STATE_DIM] {
    let finite = |x: f64| if x.is_finite() { x } else { 0.0 };
    [
        normalise_state(finite(v.mirror_error_deg2), bound_deg2),
        (finite(v.measured_loss) * 10.0).clamp(0.0, 10.0) as f32,
        (finite(v.speed_deg_s) / SPEED_UNIT_DEG_S).clamp(0.0, 10.0) as f32,
        (finite(v.load) * 10.0).clamp(0.0, 10.0) as f32,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_decode_to_the_ends_and_a_log_scale_between() {
        let s = EventSpace::default();
        let fine = s.decode([-1.0, 0.0]);
        assert!((fine.threshold_deg - 0.05).abs() < 1e-12);
        assert_eq!(fine.copies, 1);
        let coarse = s.decode([1.0, 1.0]);
        assert!((coarse.threshold_deg - 3.0).abs() < 1e-9);
        assert_eq!(coarse.copies, 4);
        // the middle is the geometric mean
        assert!((s.decode([0.0, 0.5]).threshold_deg - (0.05f64 * 3.0).sqrt()).abs() < 1e-9);
        for broken in [[f32::NAN, f32::NAN], [f32::NEG_INFINITY, f32::INFINITY]] {
            let safe = s.decode(broken);
            assert_eq!((safe.threshold_deg, safe.copies), (fine.threshold_deg, 4), "finest, most copies");
        }
    }

    #[test]
    fn the_heartbeat_comes_with_measured_loss() {
        let s = EventSpace::default();
        let a = EventAction { threshold_deg: 0.3, copies: 2 };
        assert_eq!(s.guard(a, 0.0), DeadbandGuard { max_silence_slots: None, copies: 2 });
        assert_eq!(s.guard(a, 0.05), DeadbandGuard { max_silence_slots: Some(100), copies: 2 });
    }

    #[test]
    fn the_state_is_bounded_and_finite() {
        let v = PeriodView { mirror_error_deg2: f64::NAN, measured_loss: 2.0, speed_deg_s: 1e9, load: 0.02 };
        let s = event_state(&v, 0.01);
        assert_eq!(s, [0.0, 10.0, 10.0, 0.2]);
    }
}
