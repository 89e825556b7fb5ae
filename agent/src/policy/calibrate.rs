//! The self-calibrating threshold: the event-triggered sender's threshold set window by window
//! from the errors the device learns one feedback delay late (the twin's reports of what it
//! showed), so that the session's mean window error stays under the bound on motion nobody tuned
//! it for.
//!
//! Three parts, their parameters chosen on star sessions 1–10 only (`calibration-grid`,
//! docs/results.md):
//! - **a model of the motion now**: a window's error against the threshold it ran with,
//!   `e ≈ r θ²` (a predictive deadband lets each joint drift by up to θ before it sends). `r` is
//!   a high quantile of the last windows' `e / θ²`, so a motion that speeds up is met by the
//!   windows that showed it, not by an average over calmer ones;
//! - **the budget**: the bound is on the session's mean, so the controller keeps the ledger
//!   (errors known, and those of the windows still on their way estimated by the model) and aims
//!   the next windows at what brings the mean back to `(1 − margin) × bound` over a horizon: a
//!   window that overshot is paid back by the next ones, slack left by calm ones is spent;
//! - **a slow rise**: the threshold falls at once but rises by a few per cent a window, so a
//!   pause (where any threshold costs nothing) does not leave it wide open for the next stroke.
//!
//! Nothing here reads the trajectory: the walk ([`crate::baselines::calibrated`]) and the live
//! agent hand it each window's error as the device learns it.

use std::collections::VecDeque;

/// The controller's parameters (chosen on star sessions 1–10; [`CalibrationConfig::default`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CalibrationConfig {
    /// The share of the bound kept in reserve: the mean is aimed at `(1 − margin) × bound`.
    pub margin: f64,
    /// Windows over which a debt (or a slack) of the ledger is paid back (or spent).
    pub horizon_windows: f64,
    /// Known windows the model's ratio is taken over.
    pub history_windows: usize,
    /// The quantile of those windows' `e / θ²` taken as the model's ratio.
    pub quantile: f64,
    /// A window is aimed at no more than this many times the target mean (slack is spent slowly).
    pub max_overspend: f64,
    /// The ratio before any window is known, deg² per deg² (a cautious start: a fast motion's).
    pub prior_ratio: f64,
    /// The threshold's range, deg.
    pub threshold_range_deg: (f64, f64),
    /// The threshold rises by at most this factor a window (it falls at once): a calm spell
    /// does not leave it so wide that the next fast stroke runs up a debt.
    pub max_rise: f64,
    /// The threshold falls by at most this factor a window (0.01: as far as the model says).
    /// Where the error has a floor the threshold cannot lower (the delay's own prediction error),
    /// `e / θ²` grows as θ shrinks and the fall runs on; a limit of 0.8 was tried on the star
    /// sessions and cost more load than it saved (`calibration-grid`), so the default has none.
    pub max_fall: f64,
}

impl Default for CalibrationConfig {
    fn default() -> Self {
        Self {
            margin: 0.05,
            horizon_windows: 40.0,
            history_windows: 20,
            quantile: 0.95,
            max_overspend: 2.0,
            prior_ratio: 1.0,
            threshold_range_deg: (0.01, 20.0),
            max_rise: 1.02,
            max_fall: 0.01,
        }
    }
}

/// The sender's heartbeat with this controller: the longest silence the twin's prediction still
/// covers when the next reading arrives (`horizon_slots` from the last reading it has, the reading
/// `delay_slots` on its way). A shorter one is load spent on nothing; a longer one leaves the twin
/// without a prediction before the next reading comes, and the controller would pay for that
/// error with a narrower threshold.
pub fn heartbeat_slots(horizon_slots: usize, delay_slots: u64) -> u64 {
    (horizon_slots as u64).saturating_sub(delay_slots).max(1)
}

/// The controller's state over one session.
#[derive(Debug, Clone)]
pub struct Calibrator {
    cfg: CalibrationConfig,
    bound_deg2: f64,
    /// The scale (`θ²` for a threshold) of the windows begun whose error is not yet known,
    /// oldest first.
    pending: VecDeque<f64>,
    /// `e / scale` of the last known windows, newest last.
    ratios: VecDeque<f64>,
    known_sum_deg2: f64,
    known_windows: u64,
    threshold_deg: f64,
}

impl Calibrator {
    /// A controller holding the mean window error under `bound_deg2`.
    pub fn new(bound_deg2: f64, cfg: CalibrationConfig) -> Self {
        let mut c = Self {
            cfg,
            bound_deg2,
            pending: VecDeque::new(),
            ratios: VecDeque::new(),
            known_sum_deg2: 0.0,
            known_windows: 0,
            threshold_deg: cfg.threshold_range_deg.0,
        };
        c.threshold_deg = c.threshold_for(c.target_deg2(), cfg.prior_ratio);
        c
    }

    /// The bound, deg².
    pub fn bound_deg2(&self) -> f64 {
        self.bound_deg2
    }

    /// A new bound for the windows that begin from now (a bound measured as the session goes:
    /// the ledger's mean is held under the newest). The threshold is scaled with it as the model
    /// scales (`e ≈ r θ²`: θ by the square root of the bound's change) before the next window's
    /// rise or fall, so a bound that grows as the session's Baseline does is followed at once,
    /// not at the few per cent a window the rise allows against a pause.
    pub fn set_bound_deg2(&mut self, bound_deg2: f64) {
        if bound_deg2.is_finite() && bound_deg2 > 0.0 {
            let (lo, hi) = self.cfg.threshold_range_deg;
            self.threshold_deg = (self.threshold_deg * (bound_deg2 / self.bound_deg2).sqrt()).clamp(lo, hi);
            self.bound_deg2 = bound_deg2;
        }
    }

    /// Its parameters.
    pub fn config(&self) -> CalibrationConfig {
        self.cfg
    }

    /// Windows begun whose error is not yet known.
    pub fn pending_windows(&self) -> usize {
        self.pending.len()
    }

    /// The threshold the last decision chose, deg.
    pub fn threshold_deg(&self) -> f64 {
        self.threshold_deg
    }

    /// The mean of the windows known so far, deg² (NaN before any).
    pub fn known_mean_deg2(&self) -> f64 {
        self.known_sum_deg2 / self.known_windows as f64
    }

    /// The error of the oldest window begun whose error was not yet known, as the device learns
    /// it. A window in which the twin showed nothing (NaN) is not counted, as offline.
    pub fn on_window_error(&mut self, error_deg2: f64) {
        let Some(scale) = self.pending.pop_front() else { return };
        if !error_deg2.is_finite() || error_deg2 < 0.0 {
            return;
        }
        self.known_sum_deg2 += error_deg2;
        self.known_windows += 1;
        self.ratios.push_back(error_deg2 / scale.max(1e-12));
        while self.ratios.len() > self.cfg.history_windows.max(1) {
            self.ratios.pop_front();
        }
    }

    /// The threshold for the window that begins now (recorded as pending until its error comes).
    pub fn next_threshold_deg(&mut self) -> f64 {
        let (aim, ratio) = self.aim();
        let rise = self.threshold_deg * self.cfg.max_rise.max(1.0);
        let fall = self.threshold_deg * self.cfg.max_fall.clamp(0.01, 1.0);
        self.threshold_deg = self.threshold_for(aim, ratio).clamp(fall, rise);
        self.begin(self.threshold_deg * self.threshold_deg);
        self.threshold_deg
    }

    /// What the window that begins now should cost, deg², and the model's ratio of error to
    /// scale: a sender whose knob is not a threshold picks the cheapest setting whose scale
    /// times the ratio is at most the aim, then says which it took ([`Calibrator::begin`]).
    pub fn aim(&self) -> (f64, f64) {
        let ratio = self.ratio();
        let pending_deg2: f64 = self.pending.iter().map(|g| ratio * g).sum();
        let target = self.target_deg2();
        let h = self.cfg.horizon_windows.max(1.0);
        let windows = self.known_windows as f64 + self.pending.len() as f64 + h;
        let next = (target * windows - self.known_sum_deg2 - pending_deg2) / h;
        (next.clamp(target * 0.01, target * self.cfg.max_overspend), ratio)
    }

    /// A window begins with a setting of this scale (its error is expected near ratio × scale).
    pub fn begin(&mut self, scale: f64) {
        self.pending.push_back(scale);
    }

    fn target_deg2(&self) -> f64 {
        self.bound_deg2 * (1.0 - self.cfg.margin.clamp(0.0, 0.99))
    }

    /// The model's ratio now: the quantile of the known windows' (the prior before any).
    fn ratio(&self) -> f64 {
        if self.ratios.is_empty() {
            return self.cfg.prior_ratio;
        }
        let mut r: Vec<f64> = self.ratios.iter().copied().collect();
        r.sort_by(f64::total_cmp);
        let i = ((r.len() - 1) as f64 * self.cfg.quantile.clamp(0.0, 1.0)).round() as usize;
        r[i].max(1e-12)
    }

    fn threshold_for(&self, error_deg2: f64, ratio: f64) -> f64 {
        let (lo, hi) = self.cfg.threshold_range_deg;
        (error_deg2 / ratio.max(1e-12)).sqrt().clamp(lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A window's error on a motion whose ratio is `r`: `r θ²`.
    fn run(c: &mut Calibrator, r: impl Fn(usize) -> f64, windows: usize, delay_windows: usize) -> Vec<f64> {
        let mut errors = Vec::new();
        let mut thresholds = Vec::new();
        for w in 0..windows {
            if w >= delay_windows {
                let k = w - delay_windows;
                c.on_window_error(errors[k]);
            }
            let th = c.next_threshold_deg();
            thresholds.push(th);
            errors.push(r(w) * th * th);
        }
        errors
    }

    fn mean(v: &[f64]) -> f64 {
        v.iter().sum::<f64>() / v.len() as f64
    }

    #[test]
    fn a_steady_motion_is_held_near_the_target_whatever_its_ratio() {
        for r in [1e-3, 0.05, 3.0] {
            let mut c = Calibrator::new(0.04, CalibrationConfig::default());
            let e = run(&mut c, |_| r, 400, 2);
            let m = mean(&e);
            assert!(m <= 0.04, "ratio {r}: mean {m} over the bound");
            assert!(m >= 0.8 * 0.04 * 0.85, "ratio {r}: mean {m} leaves most of the bound unspent");
        }
    }

    #[test]
    fn a_motion_that_turns_sixteen_times_harder_keeps_the_session_under_its_bound() {
        let mut c = Calibrator::new(0.04, CalibrationConfig::default());
        let e = run(&mut c, |w| if w < 100 { 0.05 } else { 0.8 }, 300, 2);
        let m = mean(&e);
        assert!((0.8 * 0.04..=0.04).contains(&m), "mean {m}");
        // the slack of the calm part is spent at no more than twice the aim a window, and the
        // change itself costs the windows before the threshold has fallen to it (a fifth a
        // window at most: from 4x its level, 7 windows)
        let target = 0.04 * 0.95;
        let over: Vec<usize> = (100..300).filter(|&w| e[w] > 2.0 * target * 1.001).collect();
        assert!(
            over.len() <= 9 && over.iter().all(|&w| w < 110),
            "windows over twice the aim after the change: {over:?}"
        );
    }

    #[test]
    fn a_window_the_twin_showed_nothing_in_is_not_counted() {
        let mut c = Calibrator::new(0.04, CalibrationConfig::default());
        c.next_threshold_deg();
        c.on_window_error(f64::NAN);
        assert!(c.known_mean_deg2().is_nan());
        c.next_threshold_deg();
        c.on_window_error(0.02);
        assert_eq!(c.known_mean_deg2(), 0.02);
        // an error for no window begun is ignored
        c.on_window_error(5.0);
        assert_eq!(c.known_mean_deg2(), 0.02);
    }

    #[test]
    fn an_overshoot_lowers_the_next_threshold_and_slack_raises_it() {
        let mut c = Calibrator::new(0.04, CalibrationConfig::default());
        let th = c.next_threshold_deg();
        c.on_window_error(0.4);
        let after_overshoot = c.next_threshold_deg();
        assert!(after_overshoot < th);
        let mut d = Calibrator::new(0.04, CalibrationConfig::default());
        let th = d.next_threshold_deg();
        d.on_window_error(0.001 * th * th);
        assert!(d.next_threshold_deg() > th);
    }
}
