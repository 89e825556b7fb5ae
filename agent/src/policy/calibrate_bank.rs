//! The self-calibrating threshold chosen from what the twin would have shown at every threshold
//! ([`ThresholdBank`]), instead of from a model fitted to the one threshold the sender ran.
//!
//! The ratio controller ([`super::calibrate::Calibrator`]) models a window's error as `r θ²` and
//! learns `r` from the windows it ran. That model has no floor (the delay's own prediction error,
//! which no threshold lowers), so a threshold that is low when motion begins sees a high ratio and
//! stays low, climbing at the few per cent a window its slow rise allows. The bank measures the
//! curve itself, floor and all, on the readings the device has.
//!
//! Each window it:
//! - takes each threshold's expected error: the mean of its errors over the bank's last windows
//!   (a long history, so the threshold stays near the one a deadband tuned on the session so far
//!   would have: a threshold that follows every window's motion spends more, because load against
//!   error is steep below it and flat above), or once the device measures loss, a high quantile
//!   of them (a lost reading costs the twin the motion until the next one arrives, most where the
//!   threshold is wide, which the lossless bank does not see); times the ratio of the errors the
//!   twin reported to the bank's figures for the thresholds that ran;
//! - keeps the ledger of [`super::calibrate::Calibrator`] (errors the twin reported, those still
//!   on their way taken from the bank) against what the bound allows each window: the bound, or
//!   the fraction of the Baseline's error over that window;
//! - runs the widest threshold whose expected error meets the ledger's aim, read between the
//!   bank's thresholds; where none does (the delay's own error above what the bound allows now),
//!   the widest that errs about as little as the narrowest; rising at most a grid step a window
//!   (a pause, where every threshold costs nothing, does not open it wide before the next
//!   stroke), falling at once.
//!
//! Its parameters were chosen on star sessions 1–10 (`tools/bench/bank-grid.sh`).

use super::calibrate_bound::{BoundSource, BoundSpec};
use super::what_if::{BankGrid, ThresholdBank};
use codesign::predict::Predictor;
use codesign::twin::TwinConfig;
use codesign::JOINTS;
use std::collections::VecDeque;

/// The bank controller's parameters (chosen on star sessions 1–10; [`BankConfig::default`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BankConfig {
    /// The thresholds the bank runs.
    pub grid: BankGrid,
    /// The share of the bound kept in reserve.
    pub margin: f64,
    /// Windows over which a debt (or a slack) of the ledger is paid back (or spent).
    pub horizon_windows: f64,
    /// A window is aimed at no more than this many times the target mean.
    pub max_overspend: f64,
    /// Windows of the bank's rows a threshold's expected error is taken over.
    pub history_windows: usize,
    /// The quantile of those rows taken as the expected error while the twin reports no loss
    /// (None: their mean).
    pub quantile: Option<f64>,
    /// The quantile taken once the device measures loss at `lossy_at` or more: a lost reading
    /// costs the twin the motion until the next one arrives, most where the threshold is wide,
    /// which the lossless bank does not see, so a threshold is judged by its harder windows.
    pub lossy_quantile: Option<f64>,
    /// The measured loss from which the channel is taken as lossy.
    pub lossy_at: f64,
    /// The share of the bound kept in reserve on a lossy channel: a window a loss hit errs far
    /// above the others, and one late in a session leaves the ledger no windows to pay it back.
    pub lossy_margin: f64,
    /// Known windows the loss ratio (reported error over the bank's) is taken over.
    pub loss_windows: usize,
    /// Grid steps the threshold may rise in a window.
    pub max_rise_steps: usize,
    /// Whether the bank's channel loses readings at the measured rate.
    pub bank_loses: bool,
    /// Whether, while no loss is measured, the expected errors are scaled by the reported over
    /// the expected (true), or by the reported over the bank's figure for the threshold run
    /// (false; always so on a lossy channel).
    pub model_ratio: bool,
    /// The grid index run before any window is known.
    pub start_index: usize,
    /// Where no threshold meets the aim, the widest whose expected error is within this share
    /// above the narrowest's is run.
    pub floor_tolerance: f64,
}

impl Default for BankConfig {
    fn default() -> Self {
        Self {
            grid: BankGrid::default(),
            margin: 0.05,
            horizon_windows: 40.0,
            max_overspend: 2.0,
            history_windows: 200,
            quantile: None,
            lossy_quantile: Some(0.9),
            lossy_at: 0.005,
            // the only one of 0.05 and 0.15 that met every bound on star seeds 1-10 at 10 % loss
            lossy_margin: 0.15,
            loss_windows: 20,
            max_rise_steps: 1,
            bank_loses: true,
            model_ratio: true,
            // the grid's middle (0.45 deg)
            start_index: 9,
            floor_tolerance: 0.5,
        }
    }
}

/// A window begun: the threshold it ran (its place on the grid, in steps from the lowest), and
/// the bank's error for it once the window closed.
#[derive(Debug, Clone, Copy)]
struct Begun {
    pos: f64,
    bank_deg2: Option<f64>,
    /// The Baseline's error over the window (a fractional bound), once it closed.
    baseline_deg2: Option<f64>,
    /// The expected error of its threshold when it was chosen, before any ratio.
    expected_deg2: f64,
}

/// The controller over one session; `P` is the twin's predictor.
pub struct BankCalibrator<P: Predictor> {
    cfg: BankConfig,
    source: BoundSource,
    twin: TwinConfig,
    window_slots: u64,
    predictor: Box<dyn FnMut() -> P + Send>,
    bank: Option<ThresholdBank<P>>,
    thresholds: Vec<f64>,
    /// The bank's newest rows, newest last, and the Baseline's error over each (a fractional
    /// bound; 0 otherwise).
    rows: VecDeque<Vec<f64>>,
    baseline_rows: VecDeque<f64>,
    /// The Baseline meter's sum and readings when the last row closed.
    baseline_mark: (f64, u64),
    /// The Baseline's error summed over the windows whose reported error is known.
    known_baseline_deg2: f64,
    /// Windows begun whose reported error is not known yet, oldest first; the bank's rows close
    /// in the same order (`unscored` of them, the newest, have none yet).
    begun: VecDeque<Begun>,
    unscored: usize,
    /// (reported, bank's) of the last known windows.
    loss: VecDeque<(f64, f64)>,
    /// (reported, expected when chosen) of the last known windows.
    model: VecDeque<(f64, f64)>,
    known_sum_deg2: f64,
    known_windows: u64,
    /// The threshold run now, in grid steps from the lowest (between two of the bank's, its
    /// error is read between theirs).
    pos: f64,
    /// Slots given to the bank.
    slots: u64,
    /// The loss the device measures from the twin's reports.
    measured_loss: f64,
}

impl<P: Predictor> core::fmt::Debug for BankCalibrator<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("BankCalibrator").field("threshold_deg", &self.threshold_deg()).finish()
    }
}

impl<P: Predictor> BankCalibrator<P> {
    /// A controller for `spec` over windows of `window_slots`, its bank's senders with the real
    /// one's heartbeat ([`super::calibrate::heartbeat_slots`] of the twin's horizon and the path's
    /// delay) and `predictor`'s predictors.
    pub fn new(
        spec: BoundSpec,
        cfg: BankConfig,
        twin: TwinConfig,
        window_slots: u64,
        predictor: impl FnMut() -> P + Send + 'static,
    ) -> Self {
        Self {
            thresholds: cfg.grid.thresholds_deg(),
            cfg,
            source: BoundSource::new(spec),
            twin,
            window_slots: window_slots.max(1),
            predictor: Box::new(predictor),
            bank: None,
            rows: VecDeque::new(),
            baseline_rows: VecDeque::new(),
            baseline_mark: (0.0, 0),
            known_baseline_deg2: 0.0,
            begun: VecDeque::new(),
            unscored: 0,
            loss: VecDeque::new(),
            model: VecDeque::new(),
            known_sum_deg2: 0.0,
            known_windows: 0,
            pos: cfg.start_index.min(cfg.grid.count.max(1) - 1) as f64,
            slots: 0,
            measured_loss: 0.0,
        }
    }

    /// The reading of the next slot; `delay_slots` is the path's one-way delay once known (the
    /// bank and the Baseline's meter start then, the bank with the arm where this reading has it).
    pub fn on_reading(&mut self, q: &[f64; JOINTS], delay_slots: Option<u64>) {
        self.source.on_reading(q, delay_slots);
        if self.bank.is_none() {
            let Some(d) = delay_slots else { return };
            let p = &mut self.predictor;
            self.bank = Some(ThresholdBank::new(
                self.twin,
                p,
                self.cfg.grid,
                super::calibrate::heartbeat_slots(self.twin.horizon_slots, d),
                d,
                self.window_slots,
                self.slots,
                *q,
            ));
            if let (true, Some(b)) = (self.cfg.bank_loses, self.bank.as_mut()) {
                b.set_loss(self.measured_loss);
            }
        }
        let Some(bank) = self.bank.as_mut() else { return };
        if bank.on_reading(self.slots, q) {
            let row = bank.last_row().0.to_vec();
            let base = match self.source.baseline_sum() {
                Some((sum, n)) if n > self.baseline_mark.1 => {
                    let b = (sum - self.baseline_mark.0) / (n - self.baseline_mark.1) as f64;
                    self.baseline_mark = (sum, n);
                    b
                }
                _ => 0.0,
            };
            // the oldest window begun without a row is the one that closed
            let n = self.begun.len();
            if self.unscored > 0 {
                let b = &mut self.begun[n - self.unscored];
                b.bank_deg2 = Some(at(&row, b.pos));
                b.baseline_deg2 = Some(base);
                self.unscored -= 1;
            }
            self.rows.push_back(row);
            self.baseline_rows.push_back(base);
            while self.rows.len() > self.cfg.history_windows.max(1) {
                self.rows.pop_front();
                self.baseline_rows.pop_front();
            }
        }
        self.slots += 1;
    }

    /// The error the twin reported for the oldest window begun whose error was not known. A
    /// window in which the twin showed nothing (NaN) is not counted.
    pub fn on_window_error(&mut self, error_deg2: f64) {
        let Some(b) = self.begun.pop_front() else { return };
        if self.unscored > self.begun.len() {
            self.unscored -= 1;
        }
        if !error_deg2.is_finite() || error_deg2 < 0.0 {
            return;
        }
        self.known_sum_deg2 += error_deg2;
        self.known_windows += 1;
        self.known_baseline_deg2 += b.baseline_deg2.unwrap_or_else(|| self.recent_baseline_deg2());
        if let Some(bank) = b.bank_deg2 {
            self.loss.push_back((error_deg2, bank));
            while self.loss.len() > self.cfg.loss_windows.max(1) {
                self.loss.pop_front();
            }
        }
        if b.expected_deg2 > 0.0 {
            self.model.push_back((error_deg2, b.expected_deg2));
            while self.model.len() > self.cfg.loss_windows.max(1) {
                self.model.pop_front();
            }
        }
    }

    /// The share of the readings sent that the twin's reports say were lost, as the device
    /// measures it.
    pub fn set_measured_loss(&mut self, loss: f64) {
        self.measured_loss = loss;
        if let (true, Some(b)) = (self.cfg.bank_loses, self.bank.as_mut()) {
            b.set_loss(loss);
        }
    }

    /// The threshold for the window that begins now (every window is begun, in order, with the
    /// bank's rows closing at the same boundaries).
    pub fn next_threshold_deg(&mut self) -> f64 {
        self.pos = self.choose();
        let expected_deg2 = if self.rows.is_empty() { 0.0 } else { at(&self.expected(1.0), self.pos) };
        self.begun.push_back(Begun { pos: self.pos, bank_deg2: None, baseline_deg2: None, expected_deg2 });
        self.unscored += 1;
        self.threshold_deg()
    }

    /// The threshold the last decision chose, deg.
    pub fn threshold_deg(&self) -> f64 {
        self.cfg.grid.lowest_deg * self.cfg.grid.step.powf(self.pos)
    }

    /// The bound now, deg² (None while a fraction's Baseline is not above zero).
    pub fn bound_deg2(&self) -> Option<f64> {
        self.source.bound_deg2()
    }

    /// The fraction of the Baseline, if the bound is one.
    pub fn fraction(&self) -> Option<f64> {
        self.source.fraction()
    }

    /// The Baseline's error measured so far, deg².
    pub fn baseline_deg2(&self) -> Option<f64> {
        self.source.baseline_deg2()
    }

    /// Whether the measured loss is at `lossy_at` or more.
    fn lossy(&self) -> bool {
        self.measured_loss >= self.cfg.lossy_at
    }

    /// Reported error over the bank's, on the last known windows (1 before any).
    fn loss_ratio(&self) -> f64 {
        ratio_of(&self.loss)
    }

    /// Reported error over what was expected of its threshold when it was chosen, on the last
    /// known windows (1 before any, and at least 1): what choosing from the rows' statistic
    /// misses (a bias the ledger alone pays back only over its horizon, so a short session
    /// would end above its aim by the bias times the horizon over its windows).
    fn model_ratio(&self) -> f64 {
        // never below one: a threshold is not expected to err less than the bank's figure says
        // (a calm spell after the rows' busier history would open the threshold just before
        // the next stroke)
        ratio_of(&self.model).max(1.0)
    }

    /// Each threshold's expected error over the next window: the quantile of its recent rows, made
    /// non-decreasing in the threshold (a wider threshold is not expected to err less).
    fn expected(&self, ratio: f64) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.thresholds.len());
        let mut col = Vec::with_capacity(self.rows.len());
        let mut floor = 0.0f64;
        for j in 0..self.thresholds.len() {
            let e = match if self.lossy() { self.cfg.lossy_quantile } else { self.cfg.quantile } {
                None => self.rows.iter().map(|r| r[j]).sum::<f64>() / self.rows.len() as f64,
                Some(q) => {
                    col.clear();
                    col.extend(self.rows.iter().map(|r| r[j]));
                    col.sort_by(f64::total_cmp);
                    col[((col.len() - 1) as f64 * q.clamp(0.0, 1.0)).round() as usize]
                }
            };
            floor = floor.max(ratio * e);
            out.push(floor);
        }
        out
    }

    /// The Baseline's mean window error over the rows kept, deg².
    fn recent_baseline_deg2(&self) -> f64 {
        self.baseline_rows.iter().sum::<f64>() / self.baseline_rows.len().max(1) as f64
    }

    /// The ledger, in what the bound allows: the windows whose error is known, those begun whose
    /// error is still to come, and each next one. An absolute bound allows every window the same;
    /// a fraction of the Baseline allows a window that fraction of the Baseline's error over it
    /// (the session is judged against the fraction of the Baseline's mean, so a window of fast
    /// motion is allowed more than one of slow), the next ones the recent windows' mean.
    fn allowance(&self) -> Option<(f64, f64, f64)> {
        let keep = 1.0 - if self.lossy() { self.cfg.lossy_margin } else { self.cfg.margin }.clamp(0.0, 0.99);
        match self.source.fraction() {
            None => {
                let b = keep * self.source.bound_deg2()?;
                Some((b * self.known_windows as f64, b * self.begun.len() as f64, b))
            }
            Some(f) => {
                let recent = self.recent_baseline_deg2();
                let pending: f64 = self.begun.iter().map(|b| b.baseline_deg2.unwrap_or(recent)).sum();
                let next = keep * f * recent;
                (next > 0.0).then_some((keep * f * self.known_baseline_deg2, keep * f * pending, next))
            }
        }
    }

    fn choose(&self) -> f64 {
        if self.rows.is_empty() {
            return self.pos;
        }
        // a fraction of a Baseline that has not moved yet: the arm at rest, where every
        // threshold sends the same
        let Some((allowed_known, allowed_pending, target)) = self.allowance() else { return self.pos };
        let ratio = self.loss_ratio();
        // on a lossy channel the quantile is the reserve, and a ratio to what it expected would
        // take it back
        let model = self.cfg.model_ratio && !self.lossy();
        let expected = self.expected(if model { self.model_ratio() } else { ratio });
        // the windows begun whose report is still to come: the bank's figure (times the loss
        // ratio) where their row closed, the expected error of their threshold where not
        let pending: f64 = self.begun.iter().map(|b| b.bank_deg2.map_or(at(&expected, b.pos), |e| ratio * e)).sum();
        let h = self.cfg.horizon_windows.max(1.0);
        let aim = ((allowed_known + allowed_pending + h * target - self.known_sum_deg2 - pending) / h)
            .clamp(target * 0.01, target * self.cfg.max_overspend);
        // where no threshold meets the aim (the delay's own error above what the bound allows
        // now), the widest that errs about as little as the narrowest: a narrower one sends more
        // and buys next to nothing
        let reach = if expected[0] <= aim { aim } else { expected[0] * (1.0 + self.cfg.floor_tolerance.max(0.0)) };
        let cap = (self.pos + self.cfg.max_rise_steps as f64).min((self.thresholds.len() - 1) as f64);
        let pos = match expected.iter().rposition(|&e| e <= reach) {
            None => 0.0,
            Some(j) if j + 1 == expected.len() => j as f64,
            // between the widest that meets it and the next, where the error read between them
            // (log-linear in the threshold) meets it
            Some(j) => {
                let (lo, hi) = (expected[j], expected[j + 1]);
                let t = if lo > 0.0 && hi > lo { (reach / lo).ln() / (hi / lo).ln() } else { 0.0 };
                j as f64 + t.clamp(0.0, 1.0)
            }
        }
        .min(cap);
        pos
    }
}

/// The sum of the first over the sum of the second (1 before any), within [0.5, 20].
fn ratio_of(pairs: &VecDeque<(f64, f64)>) -> f64 {
    let (a, b) = pairs.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    if b > 0.0 {
        (a / b).clamp(0.5, 20.0)
    } else {
        1.0
    }
}

/// A row's error at `pos` grid steps from the lowest threshold: log-linear between the two
/// thresholds around it (linear where either is zero).
fn at(row: &[f64], pos: f64) -> f64 {
    let last = row.len() - 1;
    let pos = pos.clamp(0.0, last as f64);
    let j = (pos.floor() as usize).min(last);
    if j == last {
        return row[last];
    }
    let (t, lo, hi) = (pos - j as f64, row[j], row[j + 1]);
    if lo > 0.0 && hi > 0.0 {
        lo * (hi / lo).powf(t)
    } else {
        lo + t * (hi - lo)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use codesign::predict::KalmanCa;

    fn controller(spec: BoundSpec) -> BankCalibrator<KalmanCa> {
        BankCalibrator::new(spec, BankConfig::default(), TwinConfig::default(), 50, KalmanCa::default)
    }

    /// A walk of `traj` with the controller choosing each window's threshold and the device
    /// told each window's error `feedback` windows after it ended, scored by the bank's own
    /// figure for the threshold run, read between the two around it (a lossless twin).
    fn walk(c: &mut BankCalibrator<KalmanCa>, traj: &[[f64; JOINTS]], feedback: usize) -> Vec<(f64, f64)> {
        let mut chosen = Vec::new();
        let mut places = Vec::new();
        let mut errors: Vec<f64> = Vec::new();
        let mut told = 0;
        for (k, q) in traj.iter().enumerate() {
            if k % 50 == 0 {
                while told + feedback < errors.len() {
                    c.on_window_error(errors[told]);
                    told += 1;
                }
                chosen.push(c.next_threshold_deg());
                places.push(c.pos);
            }
            c.on_reading(q, Some(50));
            if k % 50 == 49 {
                let w = errors.len();
                let (row, _) = c.bank.as_ref().expect("started").last_row();
                errors.push(at(row, places[w]));
            }
        }
        chosen.into_iter().zip(errors).collect()
    }

    fn strokes(slots: usize, amplitude: f64) -> Vec<[f64; JOINTS]> {
        (0..slots).map(|k| [amplitude * (k as f64 * 3e-3).sin(); JOINTS]).collect()
    }

    #[test]
    fn the_session_mean_is_held_under_the_bound_with_little_of_it_unspent() {
        // the delay's own floor on these motions is about 0.002 and 0.02 deg²
        for amplitude in [0.1, 0.3] {
            let traj = strokes(10_000, amplitude);
            let bound = 0.2;
            let mut c = controller(BoundSpec::Deg2(bound));
            let w = walk(&mut c, &traj, 2);
            let mean = w.iter().map(|x| x.1).sum::<f64>() / w.len() as f64;
            assert!(mean <= bound, "amplitude {amplitude}: mean {mean} over the bound {bound}");
            assert!(mean >= 0.7 * bound, "amplitude {amplitude}: mean {mean} leaves most of {bound} unspent");
        }
    }

    #[test]
    fn a_harder_motion_gets_a_narrower_threshold() {
        let run = |amplitude| {
            let mut c = controller(BoundSpec::Deg2(0.2));
            let w = walk(&mut c, &strokes(6000, amplitude), 2);
            w[60..].iter().map(|x| x.0).sum::<f64>() / (w.len() - 60) as f64
        };
        let (calm, hard) = (run(0.1), run(0.3));
        assert!(hard < calm, "threshold {hard} on the harder motion against {calm}");
    }

    #[test]
    fn the_threshold_rises_a_step_a_window_from_the_grids_middle() {
        let mut c = controller(BoundSpec::Deg2(0.02));
        let grid = BankConfig::default().grid;
        assert!((c.threshold_deg() - grid.thresholds_deg()[9]).abs() < 1e-12);
        // at rest: every threshold costs nothing, so it rises one grid step a window to the top
        let rest = vec![[0.1; JOINTS]; 1000];
        let w = walk(&mut c, &rest, 2);
        let steps: Vec<f64> = w.windows(2).map(|p| p[1].0 / p[0].0).collect();
        assert!(steps.iter().all(|&s| s <= grid.step * (1.0 + 1e-12)), "{steps:?}");
        let top = *grid.thresholds_deg().last().expect("a grid");
        assert!((w.last().expect("windows").0 - top).abs() < 1e-12 * top, "it rose to the top: {w:?}");
    }

    #[test]
    fn a_fraction_is_unknown_at_rest_and_the_threshold_stays_where_it_started() {
        let mut c = controller(BoundSpec::BaselineFraction(0.125));
        let start = c.threshold_deg();
        let rest = vec![[0.1; JOINTS]; 500];
        let w = walk(&mut c, &rest, 2);
        assert_eq!(c.bound_deg2(), None);
        assert!(w.iter().all(|x| x.0 == start), "{w:?}");
    }

    #[test]
    fn a_bound_below_the_delays_own_error_gets_the_widest_threshold_near_the_narrowests_error() {
        // the floor on this motion is about 0.02 deg²: a bound of a tenth of it cannot be met
        let traj = strokes(6000, 0.3);
        let mut c = controller(BoundSpec::Deg2(0.002));
        let w = walk(&mut c, &traj, 2);
        let expected = c.expected(1.0);
        let late: Vec<&(f64, f64)> = w[40..].iter().collect();
        let lowest = BankConfig::default().grid.lowest_deg;
        assert!(late.iter().all(|x| x.0 > lowest), "not the narrowest: {late:?}");
        // the threshold run last is where the expected error (the rows' mean) is half again the
        // narrowest's
        assert!(expected[0] > 0.002, "the bound is below the floor: {}", expected[0]);
        c.next_threshold_deg();
        let e = at(&expected, c.pos);
        assert!((e - 1.5 * expected[0]).abs() <= 1e-9 * e, "{e} against the narrowest's {}", expected[0]);
    }

    #[test]
    fn a_fraction_allows_a_window_its_share_of_the_baselines_error_over_it() {
        let mut c = controller(BoundSpec::BaselineFraction(0.5));
        let w = walk(&mut c, &strokes(4000, 0.1), 2);
        assert!(w.len() == 80);
        let (known, pending, next) = c.allowance().expect("the arm moved");
        let keep = 0.95 * 0.5;
        // every window closed is allowed the fraction of the Baseline's error over it
        let base_known = c.known_baseline_deg2;
        assert!((known - keep * base_known).abs() <= 1e-12 * known);
        assert!((next - keep * c.recent_baseline_deg2()).abs() <= 1e-12 * next);
        assert!(pending > 0.0 && pending < 3.0 * next, "{pending} against {next} a window");
        let (sum, n) = c.source.baseline_sum().expect("measured");
        assert_eq!(n, 4000);
        assert!(
            (base_known + c.begun.iter().filter_map(|b| b.baseline_deg2).sum::<f64>() - sum / 50.0).abs() <= 1e-9 * sum
        );
    }
}
