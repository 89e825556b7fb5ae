//! The calibrated sender's two controllers of its threshold behind one type: the ratio model
//! ([`super::calibrate_bound::BoundedCalibrator`]) and the bank of what-if senders
//! ([`super::calibrate_bank::BankCalibrator`]).

use super::calibrate_bank::BankCalibrator;
use super::calibrate_bound::BoundedCalibrator;
use codesign::predict::Predictor;

/// How the calibrated sender sets its threshold ([`Controller`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CalibratorKind {
    /// The ratio model, fitted to the windows the sender ran ([`super::calibrate`]).
    Ratio,
    /// The bank of what-if senders ([`super::calibrate_bank`]).
    Bank,
}

impl CalibratorKind {
    /// Its name in the session file (`[agent] calibrator`) and the summary.
    pub fn name(self) -> &'static str {
        match self {
            CalibratorKind::Ratio => "ratio",
            CalibratorKind::Bank => "bank",
        }
    }
}

/// The calibrated sender's controller of its threshold, `P` the twin's predictor: the live agent
/// and the offline walk ([`crate::baselines::calibrated_with`]) run the same one.
pub enum Controller<P: Predictor> {
    /// The ratio model.
    Ratio(Box<BoundedCalibrator>),
    /// The bank, its senders on the twin's predictor.
    Bank(Box<BankCalibrator<P>>),
}

impl<P: Predictor> core::fmt::Debug for Controller<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Controller::Ratio(c) => c.fmt(f),
            Controller::Bank(c) => c.fmt(f),
        }
    }
}

impl<P: Predictor> Controller<P> {
    /// The reading of the next slot; `delay_slots` the path's one-way delay once probed.
    pub fn on_reading(&mut self, q: &[f64; 7], delay_slots: Option<u64>) {
        match self {
            Controller::Ratio(c) => c.on_reading(q, delay_slots),
            Controller::Bank(c) => c.on_reading(q, delay_slots),
        }
    }

    /// The threshold for the window that begins now, deg.
    pub fn next_threshold_deg(&mut self) -> f64 {
        match self {
            Controller::Ratio(c) => c.next_threshold_deg(),
            Controller::Bank(c) => c.next_threshold_deg(),
        }
    }

    /// The error of the oldest window begun whose error was not known, as the device learns it.
    pub fn on_window_error(&mut self, error_deg2: f64) {
        match self {
            Controller::Ratio(c) => c.on_window_error(error_deg2),
            Controller::Bank(c) => c.on_window_error(error_deg2),
        }
    }

    /// The loss the device measures from the twin's reports (the bank judges a threshold by its
    /// harder windows on a lossy channel; the ratio model does not use it).
    pub fn set_measured_loss(&mut self, loss: f64) {
        if let Controller::Bank(c) = self {
            c.set_measured_loss(loss);
        }
    }

    /// The threshold the last decision chose, deg.
    pub fn threshold_deg(&self) -> f64 {
        match self {
            Controller::Ratio(c) => c.threshold_deg(),
            Controller::Bank(c) => c.threshold_deg(),
        }
    }

    /// The fraction of the Baseline, if the bound is one.
    pub fn fraction(&self) -> Option<f64> {
        match self {
            Controller::Ratio(c) => c.fraction(),
            Controller::Bank(c) => c.fraction(),
        }
    }

    /// The bound now, deg².
    pub fn bound_deg2(&self) -> Option<f64> {
        match self {
            Controller::Ratio(c) => c.bound_deg2(),
            Controller::Bank(c) => c.bound_deg2(),
        }
    }

    /// The Baseline's error measured so far, deg².
    pub fn baseline_deg2(&self) -> Option<f64> {
        match self {
            Controller::Ratio(c) => c.baseline_deg2(),
            Controller::Bank(c) => c.baseline_deg2(),
        }
    }

    /// Which it is.
    pub fn kind(&self) -> CalibratorKind {
        match self {
            Controller::Ratio(_) => CalibratorKind::Ratio,
            Controller::Bank(_) => CalibratorKind::Bank,
        }
    }
}
