//! The calibrated sender's bound as a user gives it: in deg², or as a fraction of the session's
//! own Baseline error, which the device measures as the session goes from the readings it has and
//! the path's delay ([`BaselineMeter`]). One controller for the live agent and the offline walk.
//!
//! A fractional bound is still rising while the Baseline so far is that of an arm leaving rest.
//! Over the controller's horizon (`horizon_windows` windows of readings) it starts afresh at each
//! window with the bound as measured, as it would have at the first frame with that bound: its
//! model is not taught by windows run at a bound that was a fraction of the real one. (A threshold
//! held low gives windows whose error is the delay's own floor, whose high ratio to θ² keeps the
//! threshold low; measured live on star, a climb of 8 s.) After that, the bound is followed as
//! it moves ([`Calibrator::set_bound_deg2`]).

use super::calibrate::{CalibrationConfig, Calibrator};
use crate::baselines::BaselineMeter;

/// How the bound is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BoundSpec {
    /// An absolute bound on the mean window error, deg².
    Deg2(f64),
    /// This fraction of the session's Baseline error, measured online.
    BaselineFraction(f64),
}

/// Where the bound comes from: given in deg², or a fraction of the Baseline measured as the
/// session goes. Shared by the controllers that hold the error under it.
#[derive(Debug, Clone)]
pub struct BoundSource {
    absolute: Option<f64>,
    /// The fraction and the Baseline's meter (made when the path's delay is known).
    baseline: Option<(f64, Option<BaselineMeter>)>,
}

impl BoundSource {
    /// The source of `spec`.
    pub fn new(spec: BoundSpec) -> Self {
        match spec {
            BoundSpec::Deg2(b) => Self { absolute: Some(b), baseline: None },
            BoundSpec::BaselineFraction(f) => Self { absolute: None, baseline: Some((f, None)) },
        }
    }

    /// The reading of the next slot, for the Baseline's meter; `delay_slots` is the path's
    /// one-way delay once known (the meter starts then).
    pub fn on_reading(&mut self, q: &[f64; 7], delay_slots: Option<u64>) {
        if let Some((_, meter)) = self.baseline.as_mut() {
            if meter.is_none() {
                *meter = delay_slots.map(BaselineMeter::new);
            }
            if let Some(m) = meter.as_mut() {
                m.push(q);
            }
        }
    }

    /// The fraction of the Baseline, if the bound is one.
    pub fn fraction(&self) -> Option<f64> {
        self.baseline.as_ref().map(|(f, _)| *f)
    }

    /// The bound now, deg²: the absolute one, or the fraction of the Baseline measured so far
    /// (None while that is not above zero).
    pub fn bound_deg2(&self) -> Option<f64> {
        match &self.baseline {
            None => self.absolute,
            Some((f, m)) => m.as_ref().map(|m| f * m.mean_deg2()).filter(|b| b.is_finite() && *b > 0.0),
        }
    }

    /// The Baseline's error measured so far, deg² (None for an absolute bound, or before the
    /// delay was known).
    pub fn baseline_deg2(&self) -> Option<f64> {
        self.baseline.as_ref()?.1.as_ref().map(BaselineMeter::mean_deg2).filter(|b| b.is_finite())
    }

    /// The Baseline's error summed over the readings so far, and the readings (None for an
    /// absolute bound, or before the delay was known).
    pub fn baseline_sum(&self) -> Option<(f64, u64)> {
        self.baseline.as_ref()?.1.as_ref().map(|m| (m.sum_deg2(), m.slots()))
    }

    /// Whether the Baseline's meter has seen fewer than `slots` readings (false for an
    /// absolute bound, and before the meter started).
    pub fn measured_fewer_than(&self, slots: u64) -> bool {
        matches!(&self.baseline, Some((_, Some(m))) if m.slots() < slots)
    }
}

/// The controller with its bound's source.
#[derive(Debug, Clone)]
pub struct BoundedCalibrator {
    cal: Calibrator,
    source: BoundSource,
    window_slots: u64,
    /// Errors still to come of windows begun before the controller's last fresh start.
    discard: usize,
}

impl BoundedCalibrator {
    /// A controller for `spec` over windows of `window_slots`.
    pub fn new(spec: BoundSpec, cfg: CalibrationConfig, window_slots: u64) -> Self {
        let source = BoundSource::new(spec);
        // a fraction is unknown until the Baseline so far is above zero: the threshold at its floor
        let bound = source.bound_deg2().unwrap_or(f64::MIN_POSITIVE);
        Self { cal: Calibrator::new(bound, cfg), source, window_slots: window_slots.max(1), discard: 0 }
    }

    /// The reading of the next slot, for the Baseline's meter; `delay_slots` is the path's
    /// one-way delay once known (the meter starts then).
    pub fn on_reading(&mut self, q: &[f64; 7], delay_slots: Option<u64>) {
        self.source.on_reading(q, delay_slots);
    }

    /// The threshold for the window that begins now, the bound brought up to date first.
    pub fn next_threshold_deg(&mut self) -> f64 {
        if self.source.fraction().is_some() {
            if let Some(b) = self.source.bound_deg2() {
                if self.warming_up() {
                    self.discard += self.cal.pending_windows();
                    self.cal = Calibrator::new(b, self.cal.config());
                } else {
                    self.cal.set_bound_deg2(b);
                }
            }
        }
        self.cal.next_threshold_deg()
    }

    /// The error of the oldest window begun whose error was not known, as the device learns it.
    pub fn on_window_error(&mut self, error_deg2: f64) {
        if self.discard > 0 {
            self.discard -= 1;
        } else {
            self.cal.on_window_error(error_deg2);
        }
    }

    /// The threshold the last decision chose, deg.
    pub fn threshold_deg(&self) -> f64 {
        self.cal.threshold_deg()
    }

    /// The fraction of the Baseline, if the bound is one.
    pub fn fraction(&self) -> Option<f64> {
        self.source.fraction()
    }

    /// The bound now, deg²: the absolute one, or the fraction of the Baseline measured so far
    /// (None while that is not above zero).
    pub fn bound_deg2(&self) -> Option<f64> {
        match self.source.fraction() {
            None => Some(self.cal.bound_deg2()),
            Some(_) => self.source.bound_deg2(),
        }
    }

    /// The Baseline's error measured so far, deg² (None for an absolute bound, or before the
    /// delay was known).
    pub fn baseline_deg2(&self) -> Option<f64> {
        self.source.baseline_deg2()
    }

    /// Whether the Baseline's meter has seen less than the controller's horizon of readings.
    fn warming_up(&self) -> bool {
        let horizon = self.cal.config().horizon_windows.max(1.0) as u64 * self.window_slots;
        self.source.measured_fewer_than(horizon)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_absolute_bound_is_the_calibrator_itself() {
        let cfg = CalibrationConfig::default();
        let (mut a, mut b) = (BoundedCalibrator::new(BoundSpec::Deg2(0.05), cfg, 50), Calibrator::new(0.05, cfg));
        for w in 0..200 {
            a.on_reading(&[0.1 * w as f64; 7], Some(50));
            assert_eq!(a.next_threshold_deg(), b.next_threshold_deg());
            let e = 0.01 + 0.04 * ((w as f64) * 0.3).sin().abs();
            a.on_window_error(e);
            b.on_window_error(e);
        }
        assert_eq!((a.bound_deg2(), a.fraction(), a.baseline_deg2()), (Some(0.05), None, None));
    }

    #[test]
    fn a_fraction_is_unknown_until_the_arm_moves_restarts_while_it_rises_then_is_followed() {
        let cfg = CalibrationConfig::default();
        let mut c = BoundedCalibrator::new(BoundSpec::BaselineFraction(0.125), cfg, 50);
        // at rest, and before the delay is known: no bound, the threshold at its floor
        let floor = cfg.threshold_range_deg.0;
        c.on_reading(&[0.0; 7], None);
        assert_eq!((c.bound_deg2(), c.next_threshold_deg()), (None, floor));
        // a ramp on one joint, the twin 10 slots behind: the Baseline's error is (10 × step)² / 7
        let step = 1e-3f64; // rad a slot
        let mut windows = 1u64;
        for slot in 0..6000u64 {
            c.on_reading(&[step * slot as f64, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], Some(10));
            if slot % 50 == 49 {
                let th = c.next_threshold_deg();
                windows += 1;
                if slot + 1 < 2000 {
                    // the meter has had slot + 1 readings: under the horizon of 40 windows
                    // fresh at each window: the threshold the model's prior gives the bound now
                    let fresh = Calibrator::new(c.bound_deg2().expect("known"), cfg).threshold_deg();
                    assert!((th - fresh).abs() <= 1e-12 * fresh, "slot {slot}: {th} against a fresh start's {fresh}");
                }
                c.on_window_error(0.5 * c.bound_deg2().expect("known"));
            }
        }
        let steady = (10.0 * step).to_degrees().powi(2) / 7.0;
        let baseline = c.baseline_deg2().expect("measured");
        // the first 10 slots show the start pose: a ramp's error grows to the steady one
        assert!(baseline < steady && baseline > 0.99 * steady, "{baseline} against {steady}");
        assert_eq!(c.fraction(), Some(0.125));
        assert!((c.bound_deg2().expect("known") - 0.125 * baseline).abs() < 1e-15);
        assert!(windows > 40 && c.threshold_deg() > floor, "the threshold left its floor: {}", c.threshold_deg());
    }
}
