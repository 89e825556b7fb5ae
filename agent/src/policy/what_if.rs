//! What the twin would have shown at other thresholds: a bank of predictive-deadband senders run
//! on the device beside the real one, one per threshold of a log grid, each on the readings the
//! device has, each with a twin of its own one path delay behind it, scored against every
//! reading as it comes. The device needs no report to know their error: a window's row of errors
//! is known at the window's end, a feedback delay before the twin's report of the real sender's.
//!
//! The channel the bank's senders use loses readings at the rate the device measures
//! ([`ThresholdBank::set_loss`]; none until told), the same readings for every threshold (a
//! reading of slot `k` is lost for all of them or none, so their errors differ by the threshold,
//! not by the draw); each sender learns of a loss a round trip after the send and rebuilds its
//! mirror without it, as the real one does. A lost reading costs a wide threshold more than a
//! narrow one (the next reading comes later), and the bank sees that.

use super::deadband::{DeadbandGuard, DeadbandSender};
use codesign::predict::Predictor;
use codesign::reconstruct::Point;
use codesign::sampling::{Segment, SegmentPlan};
use codesign::twin::{Twin, TwinConfig};
use codesign::JOINTS;
use std::collections::VecDeque;

/// The bank's thresholds: `count` from `lowest_deg`, each `step` times the one below.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BankGrid {
    /// The lowest threshold, deg.
    pub lowest_deg: f64,
    /// The ratio of one threshold to the one below.
    pub step: f64,
    /// Thresholds in the bank.
    pub count: usize,
}

impl Default for BankGrid {
    /// 0.02 to 7.2 deg in steps of √2 (18 senders).
    fn default() -> Self {
        Self { lowest_deg: 0.02, step: std::f64::consts::SQRT_2, count: 18 }
    }
}

impl BankGrid {
    /// The thresholds, deg, lowest first.
    pub fn thresholds_deg(&self) -> Vec<f64> {
        (0..self.count.max(1)).map(|i| self.lowest_deg * self.step.powi(i as i32)).collect()
    }
}

struct Member<P: Predictor> {
    sender: DeadbandSender<P>,
    /// The twin `delay` slots behind the sender.
    twin: Twin<P>,
    /// Readings sent and on their way: slot, reading, whether the channel loses it.
    in_flight: VecDeque<(u64, [f64; JOINTS], bool)>,
    /// Slots of the readings lost, until the sender learns of them.
    lost: VecDeque<u64>,
    err_sum: f64,
    sends: u64,
}

/// The bank over one session.
pub struct ThresholdBank<P: Predictor> {
    members: Vec<Member<P>>,
    delay: u64,
    window_slots: u64,
    /// Slots scored in the window open now.
    scored: u64,
    /// The last window's row: its mean error per threshold, deg², and readings sent per threshold.
    last_errors: Vec<f64>,
    last_sends: Vec<u64>,
    /// The share of readings the channel loses.
    loss: f64,
}

impl<P: Predictor> core::fmt::Debug for ThresholdBank<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("ThresholdBank").field("thresholds", &self.members.len()).field("delay", &self.delay).finish()
    }
}

impl<P: Predictor> ThresholdBank<P> {
    /// A bank of senders at `grid`'s thresholds with `heartbeat_slots` of longest silence, the
    /// twin `delay_slots` behind, starting with the arm at `start_q` at `start_slot` (the twin
    /// knows it); rows over windows of `window_slots`. `predictor` makes each member's.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        twin: TwinConfig,
        mut predictor: impl FnMut() -> P,
        grid: BankGrid,
        heartbeat_slots: u64,
        delay_slots: u64,
        window_slots: u64,
        start_slot: u64,
        start_q: [f64; JOINTS],
    ) -> Self {
        let guard = DeadbandGuard::resynced(heartbeat_slots);
        let members = grid
            .thresholds_deg()
            .iter()
            .map(|&t| Member {
                sender: DeadbandSender::new(twin, predictor(), t, start_slot, start_q).with_guard(guard),
                twin: Twin::new(twin, predictor(), start_slot, start_q),
                in_flight: VecDeque::new(),
                lost: VecDeque::new(),
                err_sum: 0.0,
                sends: 0,
            })
            .collect();
        Self {
            members,
            delay: delay_slots,
            window_slots: window_slots.max(1),
            scored: 0,
            last_errors: Vec::new(),
            last_sends: Vec::new(),
            loss: 0.0,
        }
    }

    /// The share of readings the bank's channel loses from now on (the device's measure).
    pub fn set_loss(&mut self, loss: f64) {
        self.loss = if loss.is_finite() { loss.clamp(0.0, 1.0) } else { 0.0 };
    }

    /// The reading of `slot` (every slot in order, from the one after the start): each member
    /// decides on it, and the twin behind it is scored on it. True when it closed a window, whose
    /// row [`ThresholdBank::last_row`] then holds.
    pub fn on_reading(&mut self, slot: u64, q: &[f64; JOINTS]) -> bool {
        let d = self.delay;
        let lost = self.loss > 0.0 && unit(slot) < self.loss;
        for m in &mut self.members {
            while m.in_flight.front().is_some_and(|r| r.0 + d <= slot) {
                let Some((s, p, gone)) = m.in_flight.pop_front() else { break };
                if !gone {
                    let seg = Segment { index: 0, start_slot: s, plan: SegmentPlan::ONE };
                    m.twin.close_segment(&seg, &[Point { slot: s, q: p }]);
                }
            }
            // the twin's report of a loss reaches the sender a round trip after the send
            while m.lost.front().is_some_and(|&s| s + 2 * d <= slot) {
                let Some(s) = m.lost.pop_front() else { break };
                m.sender.on_lost(s);
            }
            m.err_sum += error_deg2(q, &m.twin.shown(slot));
            if m.sender.on_reading(slot, q) {
                m.sends += 1;
                m.in_flight.push_back((slot, *q, lost));
                if lost {
                    m.lost.push_back(slot);
                }
            }
        }
        self.scored += 1;
        if self.scored < self.window_slots {
            return false;
        }
        let n = self.scored as f64;
        self.last_errors = self.members.iter().map(|m| m.err_sum / n).collect();
        self.last_sends = self.members.iter().map(|m| m.sends).collect();
        for m in &mut self.members {
            (m.err_sum, m.sends) = (0.0, 0);
        }
        self.scored = 0;
        true
    }

    /// The last closed window's row: the mean error per threshold, deg², and the readings each
    /// sent (empty before the first window closed).
    pub fn last_row(&self) -> (&[f64], &[u64]) {
        (&self.last_errors, &self.last_sends)
    }
}

/// A number in [0, 1) drawn from `slot` (splitmix64): the same for every sender of the bank.
fn unit(slot: u64) -> f64 {
    let mut z = slot.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    (z ^ (z >> 31)) as f64 / 2f64.powi(64)
}

/// One slot's error: the mean over the joints of the squared difference, deg² (the definition of
/// [`codesign::error::tracking_error_deg2`]).
fn error_deg2(truth: &[f64; JOINTS], shown: &[f64; JOINTS]) -> f64 {
    truth.iter().zip(shown).map(|(t, s)| (t - s).to_degrees().powi(2)).sum::<f64>() / JOINTS as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use codesign::predict::KalmanCa;

    /// A sine on every joint, 1 kHz slots.
    fn motion(slots: usize) -> Vec<[f64; JOINTS]> {
        (0..slots).map(|k| [0.4 * (k as f64 * 2e-3).sin(); JOINTS]).collect()
    }

    #[test]
    fn a_row_scores_each_threshold_as_the_twin_a_delay_behind_would_show_it() {
        let traj = motion(2001);
        let (delay, window) = (20u64, 100u64);
        let grid = BankGrid { lowest_deg: 0.05, step: 2.0, count: 5 };
        let twin = TwinConfig::default();
        let mut bank = ThresholdBank::new(twin, KalmanCa::default, grid, 200, delay, window, 0, traj[0]);
        // the reference: a lone sender at one of the thresholds and a twin told of each reading
        // it sent `delay` slots later, scored the way the evaluation scores
        let pick = 3usize;
        let mut lone = DeadbandSender::new(twin, KalmanCa::default(), grid.thresholds_deg()[pick], 0, traj[0])
            .with_guard(DeadbandGuard { max_silence_slots: Some(200), copies: 1, resync: false });
        let mut twin_behind = codesign::twin::Twin::new(twin, KalmanCa::default(), 0, traj[0]);
        let mut sent: VecDeque<(u64, [f64; JOINTS])> = VecDeque::new();
        let (mut truth, mut shown) = (Vec::new(), Vec::new());
        let mut rows = Vec::new();
        for (k, q) in traj.iter().enumerate().skip(1) {
            let k = k as u64;
            while sent.front().is_some_and(|(s, _)| s + delay <= k) {
                let (s, p) = sent.pop_front().expect("front");
                let seg =
                    codesign::sampling::Segment { index: 0, start_slot: s, plan: codesign::sampling::SegmentPlan::ONE };
                twin_behind.close_segment(&seg, &[codesign::reconstruct::Point { slot: s, q: p }]);
            }
            truth.push(*q);
            shown.push(twin_behind.shown(k));
            if lone.on_reading(k, q) {
                sent.push_back((k, *q));
            }
            if bank.on_reading(k, q) {
                let (e, s) = bank.last_row();
                rows.push((e[pick], s[pick]));
            }
        }
        assert_eq!(rows.len(), 20);
        let reference: Vec<f64> = truth
            .chunks(window as usize)
            .zip(shown.chunks(window as usize))
            .map(|(t, s)| codesign::error::tracking_error_deg2(t, s).overall_deg2)
            .collect();
        for (w, ((e, _), r)) in rows.iter().zip(&reference).enumerate() {
            assert!((e - r).abs() <= 1e-9 * r.max(1e-12), "window {w}: bank {e} against the twin's {r}");
        }
        assert!(reference.iter().any(|&r| r > 1e-6), "the motion was scored: {reference:?}");
        assert_eq!(rows.iter().map(|r| r.1).sum::<u64>(), lone.sent());
    }

    #[test]
    fn a_wider_threshold_sends_less_and_errs_more() {
        let traj = motion(3001);
        let grid = BankGrid { lowest_deg: 0.02, step: 2.0, count: 6 };
        let mut bank = ThresholdBank::new(TwinConfig::default(), KalmanCa::default, grid, 200, 50, 1000, 0, traj[0]);
        let mut last = None;
        for (k, q) in traj.iter().enumerate().skip(1) {
            if bank.on_reading(k as u64, q) {
                let (e, s) = bank.last_row();
                last = Some((e.to_vec(), s.to_vec()));
            }
        }
        let (e, s) = last.expect("three windows closed");
        assert!(s.windows(2).all(|p| p[0] >= p[1]), "sends {s:?}");
        assert!(s[0] > 3 * s[5], "sends {s:?}");
        assert!(e[5] > e[0], "errors {e:?}");
    }

    #[test]
    fn a_lossy_channel_costs_a_wide_threshold_more_than_a_narrow_one() {
        let traj = motion(6001);
        let grid = BankGrid { lowest_deg: 0.05, step: 4.0, count: 4 };
        let run = |loss: f64| {
            let mut bank =
                ThresholdBank::new(TwinConfig::default(), KalmanCa::default, grid, 200, 50, 1000, 0, traj[0]);
            bank.set_loss(loss);
            let (mut e, mut sends) = (vec![0.0; 4], vec![0u64; 4]);
            for (k, q) in traj.iter().enumerate().skip(1) {
                if bank.on_reading(k as u64, q) {
                    let (row, s) = bank.last_row();
                    for j in 0..4 {
                        e[j] += row[j];
                        sends[j] += s[j];
                    }
                }
            }
            (e, sends)
        };
        let ((clean, _), (lossy, sends)) = (run(0.0), run(0.3));
        let cost: Vec<f64> = clean.iter().zip(&lossy).map(|(c, l)| l / c).collect();
        assert!(cost.iter().all(|&c| c > 1.0), "loss costs every threshold: {cost:?}");
        assert!(cost[3] > cost[0], "more at the widest: {cost:?}");
        // the same draw for every threshold: each lost about 30 % of what it sent, and a sender
        // that learns of a loss sends again sooner than it would have
        assert!(sends.iter().all(|&s| s > 0), "{sends:?}");
        assert!((0..6001u64).filter(|&k| unit(k) < 0.3).count().abs_diff(1800) < 150);
    }
}
