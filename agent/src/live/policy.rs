//! The policies the live agent runs: the trained KC-TD3 actor (ONNX, tract), a fixed plan, the
//! Baseline (every reading), the deadband sender and the learned event-triggered sender. Segment
//! policies choose (W, n) from the state; the event-triggered senders decide per reading.

use crate::policy::calibrate::CalibrationConfig;
use crate::policy::calibrate_bank::{BankCalibrator, BankConfig};
use crate::policy::calibrate_bound::{BoundSpec, BoundedCalibrator};
pub use crate::policy::calibrate_controller::{CalibratorKind, Controller};
use crate::policy::deadband::{DeadbandGuard, DeadbandSender};
use crate::policy::event_trigger::LossMeter;
use crate::policy::onnx_actor::OnnxActor;
use codesign::predict::Predictor;
use codesign::sampling::SegmentPlan;
use codesign::settings::TwinModel;
use rt_core::link::PolicyId;

/// A live policy.
pub enum LivePolicy {
    /// The trained actor; n is kept at or above N_min.
    KcTd3(OnnxActor),
    /// A fixed plan.
    Fixed(SegmentPlan),
    /// Every reading.
    Baseline,
    /// The learned event-triggered sender (its deadband sender is built at the first frame).
    EventTriggered(Box<super::learned_sender::LearnedSender>),
    /// The deadband sender (its decision needs the twin's predictor; built at the first frame).
    Deadband {
        /// Threshold, deg.
        threshold_deg: f64,
        /// Its heartbeat, redundancy and resynchronisation (`deadband`: none;
        /// `deadband-resynced`: [`DeadbandGuard::resynced`]; `calibrated`: resynchronised, its
        /// heartbeat from the twin's horizon and the path's delay when the sender starts).
        guard: DeadbandGuard,
        /// The sender, once started.
        sender: Option<DeadbandSender<Box<dyn Predictor>>>,
        /// The threshold's controller (`calibrated`; None: the threshold stays as it is).
        calibration: Option<Box<LiveCalibration>>,
    },
}

/// The self-calibrating sender's controller in the live agent: windows of `window_slots` from
/// the first frame, each begun with the threshold the [`Controller`] chooses from the window
/// errors the device knows by then (the mirror's, final once the twin's reports cover them).
#[derive(Debug)]
pub struct LiveCalibration {
    /// The controller, with its bound's source.
    pub cal: Controller<Box<dyn Predictor>>,
    /// Its windows, slots (the agent's error window).
    pub window_slots: u64,
    /// Windows begun.
    pub windows: u64,
    /// The sum of the thresholds chosen, deg (their mean in the summary).
    pub threshold_sum_deg: f64,
    /// Their smallest and largest, deg.
    pub threshold_range_deg: (f64, f64),
    /// The share of its readings lost, from the twin's reports (the offline walk's meter).
    pub loss: LossMeter,
}

impl LiveCalibration {
    /// The ratio controller for the bound `spec` over windows of `window_slots`.
    pub fn new(spec: BoundSpec, cfg: CalibrationConfig, window_slots: u64) -> Self {
        Self::with(Controller::Ratio(Box::new(BoundedCalibrator::new(spec, cfg, window_slots))), window_slots)
    }

    /// The bank controller for `spec`, its senders on `twin`'s predictor.
    pub fn bank(spec: BoundSpec, cfg: BankConfig, window_slots: u64, twin: &TwinModel) -> Self {
        let t = twin.clone();
        let c = BankCalibrator::new(spec, cfg, twin.cfg, window_slots, move || t.predictor());
        Self::with(Controller::Bank(Box::new(c)), window_slots)
    }

    fn with(cal: Controller<Box<dyn Predictor>>, window_slots: u64) -> Self {
        Self {
            cal,
            window_slots: window_slots.max(1),
            windows: 0,
            threshold_sum_deg: 0.0,
            threshold_range_deg: (f64::INFINITY, 0.0),
            loss: LossMeter::default(),
        }
    }

    /// The twin's report on one of its readings.
    pub fn on_report(&mut self, arrived: bool) {
        self.loss.on_report(1, u32::from(arrived));
        self.cal.set_measured_loss(self.loss.loss());
    }

    /// The threshold for the window that `slot` (`slots_since_origin` after the first frame)
    /// begins, if it begins one: every window is begun, in order, so the controller pairs each
    /// error it is told with the threshold its window ran with.
    pub fn on_slot(&mut self, slots_since_origin: u64) -> Option<f64> {
        if slots_since_origin / self.window_slots < self.windows {
            return None;
        }
        self.windows += 1;
        let th = self.cal.next_threshold_deg();
        self.threshold_sum_deg += th;
        self.threshold_range_deg = (self.threshold_range_deg.0.min(th), self.threshold_range_deg.1.max(th));
        Some(th)
    }

    /// The mean threshold chosen, deg (None before the first window).
    pub fn mean_threshold_deg(&self) -> Option<f64> {
        (self.windows > 0).then(|| self.threshold_sum_deg / self.windows as f64)
    }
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
            LivePolicy::Deadband { calibration: Some(_), .. } => PolicyId::Calibrated,
            LivePolicy::Deadband { .. } => PolicyId::Deadband,
            LivePolicy::EventTriggered(_) => PolicyId::EventTriggered,
        }
    }

    /// Whether it decides per reading rather than per segment.
    pub fn is_event_triggered(&self) -> bool {
        matches!(self, LivePolicy::Deadband { .. } | LivePolicy::EventTriggered(_))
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
            LivePolicy::Deadband { .. } | LivePolicy::EventTriggered(_) => SegmentPlan::ONE,
        }
    }

    /// The bound the actor was trained for, deg^2.
    pub fn trained_bound_deg2(&self) -> Option<f64> {
        match self {
            LivePolicy::KcTd3(a) => Some(a.bound_deg2()),
            LivePolicy::EventTriggered(l) => Some(l.bound_deg2()),
            _ => None,
        }
    }
}

/// A guard on the constraint for the learned policy, beside it: while the mean of the last
/// `window` known errors is above the bound, segments are kept at most `w_cap` long (the error
/// grows with W far more than with n); below `release` times the bound the policy's W is used
/// again. Not in the paper: a trained actor meets its bound only on the motion, channel and
/// state timing it was trained for, and an operator needs the bound kept when those shift.
#[derive(Debug, Clone)]
pub struct ConstraintGuard {
    bound_deg2: f64,
    window: usize,
    recent: std::collections::VecDeque<f64>,
    /// The cap on W while active, slots.
    pub w_cap: u32,
    release: f64,
    active: bool,
    /// Segments planned under the cap.
    pub capped_segments: u64,
    /// Times it engaged.
    pub engagements: u64,
}

impl ConstraintGuard {
    /// A guard for `bound_deg2`.
    pub fn new(bound_deg2: f64, window: usize, w_cap: u32) -> Self {
        Self {
            bound_deg2,
            window: window.max(1),
            recent: std::collections::VecDeque::new(),
            w_cap,
            release: 0.8,
            active: false,
            capped_segments: 0,
            engagements: 0,
        }
    }

    /// A newly known e(k); returns true when the guard engages or releases.
    pub fn on_error(&mut self, e: f64) -> bool {
        self.recent.push_back(e);
        if self.recent.len() > self.window {
            self.recent.pop_front();
        }
        if self.recent.len() < self.window.min(5) {
            return false;
        }
        let mean = self.recent.iter().sum::<f64>() / self.recent.len() as f64;
        let was = self.active;
        if mean > self.bound_deg2 {
            self.active = true;
        } else if mean < self.release * self.bound_deg2 {
            self.active = false;
        }
        if self.active && !was {
            self.engagements += 1;
        }
        self.active != was
    }

    /// Whether it holds W down now.
    pub fn active(&self) -> bool {
        self.active
    }

    /// The plan after the guard.
    pub fn apply(&mut self, p: SegmentPlan) -> SegmentPlan {
        if !self.active || p.segment_len_slots <= self.w_cap {
            return p;
        }
        self.capped_segments += 1;
        let w = self.w_cap;
        SegmentPlan { segment_len_slots: w, samples_per_segment: p.samples_per_segment.min(w) }
    }

    /// The mean of the recent errors, deg^2.
    pub fn recent_mean(&self) -> f64 {
        self.recent.iter().sum::<f64>() / self.recent.len().max(1) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_live_calibration_begins_every_window_once_in_order_and_pairs_each_error_with_it() {
        let mut c = LiveCalibration::new(BoundSpec::Deg2(0.01), CalibrationConfig::default(), 50);
        // the first frame begins window 0; the next 49 slots begin nothing
        let first = c.on_slot(0).expect("window 0");
        assert!((1..50).all(|s| c.on_slot(s).is_none()));
        // a gap of frames (a stall) past two boundaries: the windows it skipped are begun too,
        // one per slot seen, so the controller's count stays the windows' count
        assert!(c.on_slot(160).is_some() && c.on_slot(161).is_some() && c.on_slot(162).is_some());
        assert_eq!(c.windows, 4);
        assert!(c.on_slot(163).is_none());
        // errors far under the bound: the next thresholds rise, a few per cent a window
        for _ in 0..4 {
            c.cal.on_window_error(1e-5);
        }
        let next = c.on_slot(200).expect("window 4");
        assert!(next > first && next <= first * 1.02f64.powi(5) + 1e-12, "{first} -> {next}");
        assert_eq!(c.mean_threshold_deg().map(|m| m > 0.0), Some(true));
    }

    #[test]
    fn the_guard_caps_w_above_the_bound_and_releases_well_below_it() {
        let mut g = ConstraintGuard::new(1.0, 5, 50);
        let p = SegmentPlan::new(90, 2).expect("plan");
        for _ in 0..5 {
            g.on_error(0.5);
        }
        assert_eq!(g.apply(p), p);
        for _ in 0..5 {
            g.on_error(1.5);
        }
        assert!(g.active());
        assert_eq!(g.apply(p).segment_len_slots, 50);
        for _ in 0..5 {
            g.on_error(0.9); // under the bound, not yet 0.8 of it: still held
        }
        assert!(g.active());
        for _ in 0..5 {
            g.on_error(0.5);
        }
        assert!(!g.active());
        assert_eq!((g.engagements, g.capped_segments), (1, 1));
    }
}
