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
use codesign::JOINTS;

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
            resync: false,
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

/// Weight of each newly reported sample in the measured loss (about the last 32 samples).
const LOSS_EWMA: f64 = 1.0 / 32.0;

/// The share of its samples lost, as the device learns it from the twin's receive reports (late
/// samples count as lost: the twin drops them): a mean over about the last 32 samples reported,
/// recent ones weighted most. The offline environment feeds it each sample's fate one round
/// trip after sending; the live agent the twin's reports as they come back.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LossMeter {
    loss: f64,
}

impl LossMeter {
    /// A report: of `sent` samples, `arrived` arrived in time.
    pub fn on_report(&mut self, sent: u32, arrived: u32) {
        for i in 0..sent {
            let lost = if i < arrived { 0.0 } else { 1.0 };
            self.loss += LOSS_EWMA * (lost - self.loss);
        }
    }

    /// The measured share lost.
    pub fn loss(&self) -> f64 {
        self.loss
    }
}

/// What the device sees of a period as it goes, reading by reading: the offline environment and
/// the live agent both keep one, so the policy gets the same state in both.
#[derive(Debug, Clone, Default)]
pub struct PeriodMeter {
    readings: u64,
    sent: u64,
    mirror_sq_rad2: f64,
    speed_sq: f64,
    diffs: u64,
    last: Option<(u64, [f64; JOINTS])>,
}

impl PeriodMeter {
    /// The reading `q` of `slot`, what the mirror showed for it before taking it in, and whether
    /// it was sent.
    pub fn on_reading(&mut self, slot: u64, q: &[f64; JOINTS], mirror: &[f64; JOINTS], sent: bool) {
        self.readings += 1;
        self.sent += u64::from(sent);
        self.mirror_sq_rad2 += mirror.iter().zip(q.iter()).map(|(m, a)| (m - a) * (m - a)).sum::<f64>();
        if let Some((s0, q0)) = self.last.filter(|(s0, _)| slot > *s0) {
            let dt = (slot - s0) as f64 * 1e-3;
            self.speed_sq += q.iter().zip(q0.iter()).map(|(a, b)| ((a - b) / dt).powi(2)).sum::<f64>();
            self.diffs += 1;
        }
        self.last = Some((slot, *q));
    }

    /// The period that ended over `slots` slots, with the loss the device measures now; starts
    /// the next (the last reading is kept, so the speed spans the boundary).
    pub fn take(&mut self, slots: u64, measured_loss: f64) -> PeriodView {
        let per_joint = |x: f64, n: u64| x / (n.max(1) * JOINTS as u64) as f64;
        let view = PeriodView {
            mirror_error_deg2: per_joint(self.mirror_sq_rad2, self.readings) * (180.0 / core::f64::consts::PI).powi(2),
            measured_loss,
            speed_deg_s: per_joint(self.speed_sq, self.diffs).sqrt().to_degrees(),
            load: self.sent as f64 / slots.max(1) as f64,
        };
        *self = Self { last: self.last, ..Self::default() };
        view
    }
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
        assert_eq!(s.guard(a, 0.0), DeadbandGuard { max_silence_slots: None, copies: 2, resync: false });
        assert_eq!(s.guard(a, 0.05), DeadbandGuard { max_silence_slots: Some(100), copies: 2, resync: false });
    }

    #[test]
    fn a_meter_sees_speed_mirror_error_and_load() {
        let mut m = PeriodMeter::default();
        // joint 0 moves 1 mrad a slot (57.3 deg/s on one of 7 joints), the mirror is 0.01 rad off
        for slot in 0..100u64 {
            let q: [f64; JOINTS] = core::array::from_fn(|j| if j == 0 { slot as f64 * 1e-3 } else { 0.0 });
            let mut mirror = q;
            mirror[1] += 0.01;
            m.on_reading(slot, &q, &mirror, slot % 10 == 0);
        }
        let v = m.take(100, 0.2);
        assert!((v.speed_deg_s - 1f64.to_degrees() / 7f64.sqrt()).abs() < 1e-9, "{v:?}");
        assert!((v.mirror_error_deg2 - 0.01f64.to_degrees().powi(2) / 7.0).abs() < 1e-9, "{v:?}");
        assert_eq!((v.load, v.measured_loss), (0.1, 0.2));
        // the next period starts empty but keeps the last reading for the speed
        let next: [f64; JOINTS] = core::array::from_fn(|j| if j == 0 { 0.101 } else { 0.0 });
        m.on_reading(101, &next, &next, false);
        let v = m.take(1, 0.0);
        assert!(v.speed_deg_s > 0.0 && v.mirror_error_deg2 == 0.0 && v.load == 0.0, "{v:?}");
    }

    #[test]
    fn the_loss_meter_follows_the_reports_and_forgets() {
        let mut m = LossMeter::default();
        m.on_report(1, 1);
        assert_eq!(m.loss(), 0.0);
        m.on_report(1, 0);
        assert!((m.loss() - 1.0 / 32.0).abs() < 1e-12);
        // one lost in ten, for long: about a tenth
        for k in 0..3000 {
            m.on_report(1, u32::from(k % 10 != 0));
        }
        assert!((0.05..0.15).contains(&m.loss()), "{}", m.loss());
        for _ in 0..300 {
            m.on_report(2, 2);
        }
        assert!(m.loss() < 1e-3, "forgotten: {}", m.loss());
    }

    #[test]
    fn the_state_is_bounded_and_finite() {
        let v = PeriodView { mirror_error_deg2: f64::NAN, measured_loss: 2.0, speed_deg_s: 1e9, load: 0.02 };
        let s = event_state(&v, 0.01);
        assert_eq!(s, [0.0, 10.0, 10.0, 0.2]);
    }
}
