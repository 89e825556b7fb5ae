//! Predictors: from the last `L_in` rebuilt slots, the next `horizon` slots. One trait, so the
//! offline environment and the live twin use the same ones.
//!
//! Convention (shared with the ONNX models of a later step): the input is the last `L_in` rebuilt
//! samples, oldest first; the output is the next `horizon` samples, the first one being the slot
//! right after the input.

use crate::JOINTS;

/// Predicts the next slots from rebuilt history.
pub trait Predictor: Send {
    /// Short name for tables.
    fn name(&self) -> &'static str;
    /// How many past slots it reads (`L_in`).
    fn input_len(&self) -> usize;
    /// Writes `horizon` predicted slots into `out` (cleared first). `history` holds at least one
    /// sample and at most `input_len()`, oldest first.
    fn predict(&mut self, history: &[[f64; JOINTS]], horizon: usize, out: &mut Vec<[f64; JOINTS]>);
    /// The same, told which slots of `history` are received readings (`measured[i]`) and which
    /// were rebuilt between them. A predictor that weighs evidence (the Kalman filter) takes
    /// only the readings as measurements; the default reads the rebuilt history as it is.
    fn predict_measured(
        &mut self,
        history: &[[f64; JOINTS]],
        measured: &[bool],
        horizon: usize,
        out: &mut Vec<[f64; JOINTS]>,
    ) {
        let _ = measured;
        self.predict(history, horizon, out)
    }
}

impl<P: Predictor + ?Sized> Predictor for Box<P> {
    fn name(&self) -> &'static str {
        (**self).name()
    }
    fn input_len(&self) -> usize {
        (**self).input_len()
    }
    fn predict(&mut self, history: &[[f64; JOINTS]], horizon: usize, out: &mut Vec<[f64; JOINTS]>) {
        (**self).predict(history, horizon, out)
    }
    fn predict_measured(
        &mut self,
        history: &[[f64; JOINTS]],
        measured: &[bool],
        horizon: usize,
        out: &mut Vec<[f64; JOINTS]>,
    ) {
        (**self).predict_measured(history, measured, horizon, out)
    }
}

/// Which predictor the twin runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PredictorKind {
    /// No prediction.
    Hold,
    /// Least-squares line.
    Linear,
    /// Constant-acceleration Kalman filter fed only the received readings, tuned (the default,
    /// [`KalmanCa::default`]; `kalman`, also `kalman-readings`).
    KalmanCa,
    /// The same filter fed every rebuilt slot as a measurement, as the twin's default was before
    /// 2026-12-21 ([`KalmanCa::every_slot`]; `kalman-every-slot`): it loses from more data.
    KalmanEverySlot,
    /// The MLP, an ONNX model run by tract.
    Mlp,
}

impl std::str::FromStr for PredictorKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "hold" => Ok(Self::Hold),
            "linear" => Ok(Self::Linear),
            "kalman" | "kalman-ca" | "kalman-readings" => Ok(Self::KalmanCa),
            "kalman-every-slot" => Ok(Self::KalmanEverySlot),
            "mlp" => Ok(Self::Mlp),
            other => Err(format!("unknown predictor `{other}` (hold, linear, kalman, kalman-every-slot, mlp)")),
        }
    }
}

/// No prediction: the last rebuilt value, held.
#[derive(Debug, Clone, Copy, Default)]
pub struct Hold;

impl Predictor for Hold {
    fn name(&self) -> &'static str {
        "hold"
    }
    fn input_len(&self) -> usize {
        1
    }
    fn predict(&mut self, history: &[[f64; JOINTS]], horizon: usize, out: &mut Vec<[f64; JOINTS]>) {
        out.clear();
        let last = history[history.len() - 1];
        out.extend(std::iter::repeat_n(last, horizon));
    }
}

/// Least-squares line through the last `fit_len` slots, extended.
#[derive(Debug, Clone, Copy)]
pub struct LinearExtrapolation {
    /// Slots the line is fitted to.
    pub fit_len: usize,
}

impl Default for LinearExtrapolation {
    fn default() -> Self {
        Self { fit_len: 20 }
    }
}

impl Predictor for LinearExtrapolation {
    fn name(&self) -> &'static str {
        "linear"
    }
    fn input_len(&self) -> usize {
        self.fit_len
    }
    fn predict(&mut self, history: &[[f64; JOINTS]], horizon: usize, out: &mut Vec<[f64; JOINTS]>) {
        out.clear();
        let h = &history[history.len().saturating_sub(self.fit_len)..];
        let n = h.len() as f64;
        if h.len() < 2 {
            return Hold.predict(history, horizon, out);
        }
        // x = 0..n-1; slope = cov(x, y) / var(x), anchored at the fitted last point
        let x_mean = (n - 1.0) / 2.0;
        let var_x: f64 = (0..h.len()).map(|i| (i as f64 - x_mean).powi(2)).sum();
        let mut slope = [0.0; JOINTS];
        let mut at_last = [0.0; JOINTS];
        for j in 0..JOINTS {
            let y_mean = h.iter().map(|q| q[j]).sum::<f64>() / n;
            let cov: f64 = h.iter().enumerate().map(|(i, q)| (i as f64 - x_mean) * (q[j] - y_mean)).sum();
            slope[j] = cov / var_x;
            at_last[j] = y_mean + slope[j] * (n - 1.0 - x_mean);
        }
        out.extend((1..=horizon).map(|s| core::array::from_fn(|j| at_last[j] + slope[j] * s as f64)));
    }
}

/// A constant-acceleration Kalman filter per joint, run over the history, then extrapolated.
/// State (q, dq, ddq), white jerk of spectral density `jerk_psd`, measurement noise `r_rad`.
///
/// The default takes only the received readings as measurements (the slots rebuilt between them
/// are stepped over), over 250 slots, fading the extrapolated acceleration at 40/s; it does not
/// lose from more data. [`KalmanCa::every_slot`], the twin's default before 2026-12-21, feeds it
/// every rebuilt slot over 60 slots, fading at 10/s: it counts the straight lines drawn between
/// sparse readings as evidence of no acceleration and the arm's real acceleration between dense
/// ones as a trend to extrapolate 50-150 ms, and does worse the more it is sent (docs/results.md,
/// "The twin and more data").
/// `r_rad` stands for the motion model's error at a reading, not the encoders' (2e-6 rad).
#[derive(Debug, Clone, Copy)]
pub struct KalmanCa {
    /// Slots of history filtered.
    pub window: usize,
    /// Process noise: white jerk power spectral density, rad^2/s^5.
    pub jerk_psd: f64,
    /// Measurement noise of a reading, rad.
    pub r_rad: f64,
    /// Extrapolate with the acceleration fading by this factor per second (1/s; 0 keeps it).
    pub accel_fade_per_s: f64,
    /// Take only the received readings as measurements (the slots rebuilt between them are
    /// stepped over), when the caller says which they are.
    pub readings_only: bool,
}

impl KalmanCa {
    /// The filter fed every rebuilt slot, over 60 slots, fading at 10/s: the twin's default before
    /// 2026-12-21, kept for the tables made over it and as the base the residual predictor
    /// corrects (`twinsync.residual_over = kalman-ca` in its model).
    pub fn every_slot() -> Self {
        Self { window: 60, jerk_psd: 50.0, r_rad: 1e-4, accel_fade_per_s: 10.0, readings_only: false }
    }

    /// Filters `h` (measurements where `measured` says so, or everywhere without it), then
    /// extrapolates `horizon` slots.
    fn run(&self, h: &[[f64; JOINTS]], measured: Option<&[bool]>, horizon: usize, out: &mut Vec<[f64; JOINTS]>) {
        out.clear();
        let dt: f64 = 1e-3;
        let q = self.jerk_psd;
        // discrete white-jerk process noise for (p, v, a)
        let qm = [
            [q * dt.powi(5) / 20.0, q * dt.powi(4) / 8.0, q * dt.powi(3) / 6.0],
            [q * dt.powi(4) / 8.0, q * dt.powi(3) / 3.0, q * dt.powi(2) / 2.0],
            [q * dt.powi(3) / 6.0, q * dt.powi(2) / 2.0, q * dt],
        ];
        let r = self.r_rad * self.r_rad;
        let is_reading = |i: usize| measured.is_none_or(|m| m.get(i).copied().unwrap_or(true));
        // a first slot rebuilt between readings is known to about a millirad, not to r
        let p0 = if is_reading(0) { r } else { r.max(1e-6) };
        let mut states = [[0.0f64; 3]; JOINTS];
        for j in 0..JOINTS {
            let mut x = [h[0][j], 0.0, 0.0];
            let mut p = [[p0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 100.0]];
            for (i, z) in h.iter().map(|s| s[j]).enumerate().skip(1) {
                // predict: F = [[1, dt, dt^2/2], [0, 1, dt], [0, 0, 1]]
                x = [x[0] + dt * x[1] + 0.5 * dt * dt * x[2], x[1] + dt * x[2], x[2]];
                let f = [[1.0, dt, 0.5 * dt * dt], [0.0, 1.0, dt], [0.0, 0.0, 1.0]];
                let mut fp = [[0.0; 3]; 3];
                for a in 0..3 {
                    for b in 0..3 {
                        fp[a][b] = (0..3).map(|c| f[a][c] * p[c][b]).sum();
                    }
                }
                for a in 0..3 {
                    for b in 0..3 {
                        p[a][b] = (0..3).map(|c| fp[a][c] * f[b][c]).sum::<f64>() + qm[a][b];
                    }
                }
                if !is_reading(i) {
                    continue;
                }
                // update with H = [1, 0, 0]
                let s = p[0][0] + r;
                let k = [p[0][0] / s, p[1][0] / s, p[2][0] / s];
                let innov = z - x[0];
                for a in 0..3 {
                    x[a] += k[a] * innov;
                }
                let row0 = p[0];
                for a in 0..3 {
                    for b in 0..3 {
                        p[a][b] -= k[a] * row0[b];
                    }
                }
            }
            states[j] = x;
        }
        let fade = self.accel_fade_per_s;
        out.extend((1..=horizon).map(|s| {
            let t = s as f64 * dt;
            // the acceleration fades as exp(-fade t); its double integral is
            // (t - (1 - exp(-fade t)) / fade) / fade, or t^2 / 2 without fading
            let iia = if fade > 0.0 { (t - (1.0 - (-fade * t).exp()) / fade) / fade } else { 0.5 * t * t };
            core::array::from_fn(|j| {
                let [p0, v0, a0] = states[j];
                p0 + v0 * t + a0 * iia
            })
        }));
    }
}

impl Default for KalmanCa {
    /// The settings that do not lose from more data, tuned on star seeds 101-110 by
    /// `tools/bench/kalman_tuning.py`: only the readings taken as measurements, over 250 slots,
    /// the extrapolated acceleration fading at 40/s.
    fn default() -> Self {
        Self { window: 250, jerk_psd: 50.0, r_rad: 1e-4, accel_fade_per_s: 40.0, readings_only: true }
    }
}

impl Predictor for KalmanCa {
    fn name(&self) -> &'static str {
        if self.readings_only {
            "kalman-ca"
        } else {
            "kalman-every-slot"
        }
    }
    fn input_len(&self) -> usize {
        self.window
    }
    fn predict(&mut self, history: &[[f64; JOINTS]], horizon: usize, out: &mut Vec<[f64; JOINTS]>) {
        let h = &history[history.len().saturating_sub(self.window)..];
        self.run(h, None, horizon, out);
    }
    fn predict_measured(
        &mut self,
        history: &[[f64; JOINTS]],
        measured: &[bool],
        horizon: usize,
        out: &mut Vec<[f64; JOINTS]>,
    ) {
        let from = history.len().saturating_sub(self.window);
        let mask = (self.readings_only && measured.len() == history.len()).then(|| &measured[from..]);
        self.run(&history[from..], mask, horizon, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp(n: usize, slope: f64) -> Vec<[f64; JOINTS]> {
        (0..n).map(|i| [i as f64 * slope; JOINTS]).collect()
    }

    #[test]
    fn hold_repeats_the_last_value() {
        let mut out = Vec::new();
        Hold.predict(&ramp(5, 1.0), 3, &mut out);
        assert_eq!(out, vec![[4.0; JOINTS]; 3]);
    }

    #[test]
    fn linear_extrapolation_continues_a_line_exactly() {
        let mut out = Vec::new();
        LinearExtrapolation { fit_len: 10 }.predict(&ramp(30, 0.01), 5, &mut out);
        for (s, q) in out.iter().enumerate() {
            assert!((q[3] - (29 + s + 1) as f64 * 0.01).abs() < 1e-12, "step {s}: {}", q[3]);
        }
    }

    #[test]
    fn the_kalman_filter_tracks_a_ramp_and_beats_hold_on_a_curve() {
        let mut out = Vec::new();
        let mut k = KalmanCa::default();
        k.predict(&ramp(60, 1e-3), 10, &mut out);
        assert!((out[9][0] - 69e-3).abs() < 2e-4, "{}", out[9][0]);
        // a sine of 1 Hz, 0.3 rad: predict 50 ms ahead
        let sine: Vec<[f64; JOINTS]> =
            (0..200).map(|i| [0.3 * (i as f64 * 1e-3 * core::f64::consts::TAU).sin(); JOINTS]).collect();
        let truth = 0.3 * (249.0 * 1e-3 * core::f64::consts::TAU).sin();
        k.predict(&sine, 50, &mut out);
        let kalman_err = (out[49][0] - truth).abs();
        Hold.predict(&sine, 50, &mut out);
        let hold_err = (out[49][0] - truth).abs();
        assert!(kalman_err < 0.5 * hold_err, "kalman {kalman_err} vs hold {hold_err}");
    }

    #[test]
    fn the_kalman_filter_takes_only_the_readings_when_told_which_they_are() {
        // readings every 20 slots of a curve, the slots between them rebuilt two ways
        let curve = |i: usize| 0.2 * (i as f64 * 4e-3).sin();
        let measured: Vec<bool> = (0..241).map(|i| i % 20 == 0).collect();
        let lerped: Vec<[f64; JOINTS]> = (0..241)
            .map(|i| {
                let (a, t) = (i / 20 * 20, (i % 20) as f64 / 20.0);
                [curve(a) + (curve((a + 20).min(240)) - curve(a)) * t; JOINTS]
            })
            .collect();
        let garbled: Vec<[f64; JOINTS]> =
            lerped.iter().zip(&measured).map(|(q, &m)| if m { *q } else { [q[0] + 0.1; JOINTS] }).collect();
        let (mut a, mut b) = (Vec::new(), Vec::new());
        let mut k = KalmanCa::default();
        k.predict_measured(&lerped, &measured, 80, &mut a);
        k.predict_measured(&garbled, &measured, 80, &mut b);
        for (x, y) in a.iter().zip(&b) {
            assert!((x[0] - y[0]).abs() < 1e-12, "{} vs {}", x[0], y[0]);
        }
        // the prediction follows the curve (80 ms ahead of the last reading)
        assert!((a[79][0] - curve(320)).abs() < 0.01, "{} vs {}", a[79][0], curve(320));
        // fed every slot as a measurement, the garbage moves it
        let mut every = KalmanCa { readings_only: false, ..KalmanCa::default() };
        every.predict_measured(&garbled, &measured, 80, &mut b);
        assert!((a[79][0] - b[79][0]).abs() > 1e-3, "{} vs {}", a[79][0], b[79][0]);
        // a session file's `predictor = "kalman"` (or "kalman-readings", its name before it was
        // the default) is this filter; "kalman-every-slot" is the one fed every slot
        for name in ["kalman", "kalman-readings"] {
            let kind: PredictorKind = name.parse().expect("a predictor");
            let mut chosen = crate::choice::PredictorChoice::new(kind, None).expect("needs no model").build();
            chosen.predict_measured(&garbled, &measured, 80, &mut b);
            assert_eq!(a, b, "the twin's {name} predictor is KalmanCa::default");
        }
        let kind: PredictorKind = "kalman-every-slot".parse().expect("a predictor");
        let mut chosen = crate::choice::PredictorChoice::new(kind, None).expect("needs no model").build();
        chosen.predict_measured(&garbled, &measured, 80, &mut b);
        let mut old = KalmanCa::every_slot();
        let mut c = Vec::new();
        old.predict_measured(&garbled, &measured, 80, &mut c);
        assert_eq!(b, c, "kalman-every-slot is KalmanCa::every_slot");
        assert_ne!(a, c, "the every-slot filter is moved by the slots rebuilt between readings");
        let unknown = "kalman-tuned".parse::<PredictorKind>().expect_err("not a predictor");
        assert!(unknown.contains("kalman-every-slot"), "{unknown}");
    }
}
