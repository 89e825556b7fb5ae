//! Policies without learning: the paper's Baseline (every sample, no prediction), a fixed (W, n),
//! exhaustive search over all static (W, n), and a predictive deadband sender.

use crate::env::EnvConfig;
use crate::policy::calibrate::CalibrationConfig;
use crate::policy::calibrate_bank::{BankCalibrator, BankConfig};
use crate::policy::calibrate_bound::{BoundSpec, BoundedCalibrator};
use crate::policy::calibrate_controller::Controller;
use crate::policy::deadband::DeadbandGuard;
use crate::sender_sim::{ReportTiming, SenderSim};
use codesign::error::tracking_error_deg2;
use codesign::predict::Predictor;
use codesign::sampling::SegmentPlan;
use codesign::JOINTS;
use std::sync::Arc;

/// What a policy achieved over a session. One definition of each metric for every policy: the
/// load is packets sent over the session's slots, whatever the policy.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Outcome {
    /// Packets sent per slot over the session (time-weighted: sum of n over sum of W).
    pub load: f64,
    /// Mean per-segment error, deg^2 (the paper's (1/N) sum e(k): the constraint's average).
    pub avg_error_deg2: f64,
    /// Time-weighted error, deg^2: the mean over slots (segments weighted by their length).
    pub time_avg_error_deg2: f64,
    /// Bytes a second on the wire, both directions, headers, feedback and heartbeat included
    /// ([`codesign::wire_cost`]).
    pub wire_bytes_per_s: f64,
    /// Per-segment errors, deg^2 (deadband: per 100 ms window).
    pub segment_errors_deg2: Vec<f64>,
    /// The plan, for static policies.
    pub plan: Option<(u32, u32)>,
    /// The deadband threshold, deg, for the deadband sender.
    pub threshold_deg: Option<f64>,
    /// The deadband sender: every window's error in order, NaN where the twin showed nothing yet.
    #[serde(skip)]
    pub window_errors_deg2: Option<Vec<f64>>,
    /// The error over consecutive windows of [`TAIL_WINDOW_SLOTS`] slots, wherever the twin
    /// showed something: the same unit for every policy, so tails compare (segments differ in
    /// length between policies, and the deadband has none). Empty when not known.
    #[serde(skip)]
    pub tail_windows_deg2: Vec<f64>,
}

/// Slots of the windows tails are taken over (100 ms).
pub const TAIL_WINDOW_SLOTS: usize = 100;

/// The error over consecutive [`TAIL_WINDOW_SLOTS`]-slot windows of `shown` against `truth`
/// (windows where the twin showed nothing yet, NaN, are left out).
pub fn tail_windows(truth: &[[f64; JOINTS]], shown: &[[f64; JOINTS]]) -> Vec<f64> {
    truth
        .chunks(TAIL_WINDOW_SLOTS)
        .zip(shown.chunks(TAIL_WINDOW_SLOTS))
        .map(|(t, s)| tracking_error_deg2(t, s).overall_deg2)
        .filter(|e| e.is_finite())
        .collect()
}

impl Outcome {
    /// The outcome of a segment policy from its trace: (W, n, error deg^2; NaN where unknown)
    /// per segment, in order.
    pub fn of_segments(trace: &[(u32, u32, f64)], plan: Option<(u32, u32)>) -> Self {
        let slots: u64 = trace.iter().map(|t| u64::from(t.0)).sum();
        let samples: u64 = trace.iter().map(|t| u64::from(t.1)).sum();
        let known: Vec<&(u32, u32, f64)> = trace.iter().filter(|t| t.2.is_finite()).collect();
        let known_slots: f64 = known.iter().map(|t| f64::from(t.0)).sum();
        let errors: Vec<f64> = known.iter().map(|t| t.2).collect();
        Outcome {
            load: samples as f64 / slots.max(1) as f64,
            avg_error_deg2: errors.iter().sum::<f64>() / errors.len().max(1) as f64,
            time_avg_error_deg2: known.iter().map(|t| f64::from(t.0) * t.2).sum::<f64>() / known_slots.max(1.0),
            wire_bytes_per_s: codesign::wire_cost::bytes_per_s(samples, trace.len() as u64, slots),
            segment_errors_deg2: errors,
            plan,
            threshold_deg: None,
            window_errors_deg2: None,
            tail_windows_deg2: Vec::new(),
        }
    }

    /// The q-quantile of the per-segment error (nearest rank).
    pub fn error_quantile(&self, q: f64) -> f64 {
        let mut v = self.segment_errors_deg2.clone();
        if v.is_empty() {
            return 0.0;
        }
        v.sort_by(f64::total_cmp);
        let i = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1;
        v[i]
    }
}

/// Runs one static plan. The load is over every segment; the error over the segments whose error
/// is known (all of them unless the twin starts knowing nothing: `cfg.start_known`).
pub fn fixed<P: Predictor>(traj: &Arc<[[f64; JOINTS]]>, cfg: &EnvConfig, predictor: P, plan: SegmentPlan) -> Outcome {
    let mut o = run_segments(traj, cfg, predictor, |_| plan);
    o.plan = Some((plan.segment_len_slots, plan.samples_per_segment));
    o
}

/// Runs a segment policy over the session: `policy` gets the device's e(k) as it knows it when
/// the next plan is due (the environment's observation; 0 before the first) and gives the plan.
pub fn run_segments<P: Predictor>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: P,
    mut policy: impl FnMut(f64) -> SegmentPlan,
) -> Outcome {
    let mut env = crate::env::CodesignEnv::new(traj.clone(), *cfg, predictor);
    let mut trace = Vec::new();
    let mut observation = 0.0;
    while !env.done() {
        let s = env.step(policy(observation));
        trace.push((s.segment.plan.segment_len_slots, s.segment.plan.samples_per_segment, s.cost));
        observation = s.observation;
    }
    let mut o = Outcome::of_segments(&trace, trace.first().map(|(w, n, _)| (*w, *n)));
    o.tail_windows_deg2 = tail_windows(traj, env.shown());
    o
}

/// The paper's Baseline: every reading sent, the twin shows each on arrival (no prediction).
/// Its error is reported over segments of `w_report` slots so it compares with the others.
pub fn baseline(traj: &Arc<[[f64; JOINTS]]>, cfg: &EnvConfig, w_report: u32) -> Outcome {
    let mut o = fixed(traj, cfg, codesign::predict::Hold, SegmentPlan { segment_len_slots: 1, samples_per_segment: 1 });
    o.segment_errors_deg2 =
        o.segment_errors_deg2.chunks(w_report as usize).map(|c| c.iter().sum::<f64>() / c.len() as f64).collect();
    o.avg_error_deg2 = o.segment_errors_deg2.iter().sum::<f64>() / o.segment_errors_deg2.len().max(1) as f64;
    o
}

/// The Baseline's error measured online, reading by reading, as a device can: every reading sent,
/// the twin showing each on arrival `delay_slots` later (the start pose before the first, as
/// [`baseline`] with the start known). Its mean is [`baseline`]'s on a lossless channel of that
/// constant delay; the device has the readings and the probed delay, so it can give a bound as
/// a fraction of this without a run of the Baseline. Fixed memory: a ring of `delay_slots + 1`
/// readings.
#[derive(Debug, Clone)]
pub struct BaselineMeter {
    ring: Vec<[f64; JOINTS]>,
    seen: u64,
    start: Option<[f64; JOINTS]>,
    sum_deg2: f64,
}

impl BaselineMeter {
    /// A meter for a twin `delay_slots` behind the readings.
    pub fn new(delay_slots: u64) -> Self {
        let len = delay_slots.min(60_000) as usize + 1;
        Self { ring: vec![[0.0; JOINTS]; len], seen: 0, start: None, sum_deg2: 0.0 }
    }

    /// The delay it measures, slots.
    pub fn delay_slots(&self) -> u64 {
        self.ring.len() as u64 - 1
    }

    /// The reading of the next slot.
    pub fn push(&mut self, q: &[f64; JOINTS]) {
        let start = *self.start.get_or_insert(*q);
        let d = self.delay_slots();
        let len = self.ring.len() as u64;
        self.ring[(self.seen % len) as usize] = *q;
        let shown = if self.seen >= d { self.ring[((self.seen - d) % len) as usize] } else { start };
        self.seen += 1;
        let e = (1.0 / JOINTS as f64) * (0..JOINTS).map(|j| (q[j] - shown[j]).to_degrees().powi(2)).sum::<f64>();
        self.sum_deg2 += e;
    }

    /// Readings seen.
    pub fn slots(&self) -> u64 {
        self.seen
    }

    /// The sum of the Baseline's error over the readings so far, deg² slots.
    pub fn sum_deg2(&self) -> f64 {
        self.sum_deg2
    }

    /// The Baseline's mean error over the readings so far, deg² (NaN before any).
    pub fn mean_deg2(&self) -> f64 {
        self.sum_deg2 / self.seen as f64
    }
}

/// The static plans of an exhaustive search: W from `w_range` in steps of `w_step`, every n from
/// `n_min` to W.
pub fn grid(w_range: (u32, u32), w_step: u32, n_min: u32) -> Vec<SegmentPlan> {
    let mut out = Vec::new();
    let mut w = w_range.0;
    while w <= w_range.1 {
        for n in n_min.max(1)..=w {
            out.push(SegmentPlan { segment_len_slots: w, samples_per_segment: n });
        }
        w += w_step.max(1);
    }
    out
}

/// Evaluates every plan (on all cores) and returns the outcomes in plan order.
pub fn sweep<P: Predictor + Clone + Sync>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    plans: &[SegmentPlan],
) -> Vec<Outcome> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let chunk = plans.len().div_ceil(threads).max(1);
    std::thread::scope(|s| {
        let handles: Vec<_> = plans
            .chunks(chunk)
            .map(|c| s.spawn(move || c.iter().map(|p| fixed(traj, cfg, predictor.clone(), *p)).collect::<Vec<_>>()))
            .collect();
        // a worker that panicked is a defect: its panic goes on, its plans are never dropped from
        // the middle of the outcomes (which would shift every later one onto the wrong plan)
        handles.into_iter().flat_map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
    })
}

/// The static plan with the lowest load whose average error meets `bound` (ties: lower error).
pub fn best_static(outcomes: &[Outcome], bound: f64) -> Option<&Outcome> {
    outcomes
        .iter()
        .filter(|o| o.avg_error_deg2 <= bound)
        .min_by(|a, b| a.load.total_cmp(&b.load).then(a.avg_error_deg2.total_cmp(&b.avg_error_deg2)))
}

/// The predictive deadband (dead-reckoning) sender ([`crate::policy::deadband::DeadbandSender`]): each reading it sends
/// is a one-slot segment; the twin receives them through the channel and closes them by the
/// live twin's rule. Errors are over windows of `window` slots (with `cfg.start_known` off, the
/// windows before the twin's first close are left out, and the start reading is sent so the twin
/// can anchor, as the live agent does).
pub fn deadband<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    threshold_deg: f64,
    window: usize,
) -> Outcome {
    deadband_guarded(traj, cfg, predictor, threshold_deg, DeadbandGuard::NONE, window, &[])
}

/// [`deadband`] where the readings of the `missing` slots do not exist (a live session's lost
/// states): the sender never sees them, so never sends them.
pub fn deadband_with_missing<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    threshold_deg: f64,
    window: usize,
    missing: &[bool],
) -> Outcome {
    deadband_guarded(traj, cfg, predictor, threshold_deg, DeadbandGuard::NONE, window, missing)
}

/// [`deadband_with_missing`] with a heartbeat and redundancy ([`DeadbandGuard`]).
pub fn deadband_guarded<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    threshold_deg: f64,
    guard: DeadbandGuard,
    window: usize,
    missing: &[bool],
) -> Outcome {
    walked(SenderSim::new(traj.clone(), cfg, predictor, threshold_deg, guard, missing), window, threshold_deg)
}

/// `sim` walked to its end, scored over windows of `window` slots.
fn walked<P: Predictor>(mut sim: SenderSim<P>, window: usize, threshold_deg: f64) -> Outcome {
    sim.walk_to(sim.len_slots());
    window_outcome(sim.truth(), sim.shown(), sim.sent(), window, Some(threshold_deg))
}

/// The self-calibrating sender's guard on `cfg`: the mirror resynchronised from the receive
/// reports, and a reading at the latest when the twin's prediction would run out before it
/// arrives ([`crate::policy::calibrate::heartbeat_slots`]).
pub fn calibrated_guard(cfg: &EnvConfig) -> DeadbandGuard {
    let delay = crate::env::typical_delay_slots(&cfg.channel.forward);
    DeadbandGuard::resynced(crate::policy::calibrate::heartbeat_slots(cfg.twin.horizon_slots, delay))
}

/// The self-calibrating sender ([`Calibrator`]) over `traj`: its threshold set at every window
/// of `window` slots from the window errors the device knows by then (those that ended one
/// feedback delay ago: it has the readings, and the twin's reports of what it showed), with
/// `guard`'s heartbeat and resynchronisation. It is given the bound, nothing else about the motion:
/// in deg², or as a fraction of the Baseline it measures from the readings it has, the twin one
/// path delay behind ([`BoundedCalibrator`], the live agent's controller).
pub fn calibrated<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    bound: BoundSpec,
    calibration: CalibrationConfig,
    guard: DeadbandGuard,
    window: usize,
) -> Outcome {
    let cal = BoundedCalibrator::new(bound, calibration, window.max(1) as u64);
    calibrated_with::<P>(traj, cfg, predictor, Controller::Ratio(Box::new(cal)), guard, window)
}

/// [`calibrated`] with the threshold chosen from the bank of what-if senders
/// ([`BankCalibrator`]) instead of the ratio model (the bank's senders take the heartbeat of
/// [`calibrated_guard`], from the twin's horizon and the path's delay).
pub fn calibrated_bank<P: Predictor + Clone + 'static>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    bound: BoundSpec,
    bank: BankConfig,
    guard: DeadbandGuard,
    window: usize,
) -> Outcome {
    let p = predictor.clone();
    let cal = BankCalibrator::new(bound, bank, cfg.twin, window.max(1) as u64, move || p.clone());
    calibrated_with(traj, cfg, predictor, Controller::Bank(Box::new(cal)), guard, window)
}

/// The calibrated sender over `traj` with the controller `cal`, as the live agent runs it: the
/// readings the device has had given it before each window's decision, the errors of the windows
/// that ended one feedback delay ago, and the loss the device measures from the twin's reports.
pub fn calibrated_with<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    mut cal: Controller<P>,
    guard: DeadbandGuard,
    window: usize,
) -> Outcome {
    let mut sim = SenderSim::new(traj.clone(), cfg, predictor, cal.threshold_deg(), guard, &[]);
    let (window, delay) = (window.max(1) as u64, sim.feedback_slots());
    let path_delay = crate::env::typical_delay_slots(&cfg.channel.forward);
    let (mut learnt, mut windows, mut threshold_sum) = (0u64, 0u32, 0.0);
    let mut read = 0usize; // the readings the device has had, as the live agent has each frame's
    let feed = |cal: &mut Controller<P>, read: &mut usize, upto: usize| {
        while *read < upto.min(traj.len()) {
            cal.on_reading(&traj[*read], Some(path_delay));
            *read += 1;
        }
    };
    while !sim.done() {
        let now = sim.next_slot();
        feed(&mut cal, &mut read, now as usize);
        while (learnt + 1) * window + delay <= now {
            let span = (learnt * window) as usize..((learnt + 1) * window) as usize;
            cal.on_window_error(tracking_error_deg2(&sim.truth()[span.clone()], &sim.shown()[span]).overall_deg2);
            learnt += 1;
        }
        // the loss measured by now, then the reading of this slot (the bank's channel draws its
        // fate at that loss), then the decision
        cal.set_measured_loss(sim.measured_loss());
        feed(&mut cal, &mut read, now as usize + 1);
        let th = cal.next_threshold_deg();
        (windows, threshold_sum) = (windows + 1, threshold_sum + th);
        sim.sender_mut().set_threshold_deg(th);
        sim.walk_to(now + window);
    }
    let mean_threshold = threshold_sum / f64::from(windows.max(1));
    window_outcome(sim.truth(), sim.shown(), sim.sent(), window as usize, Some(mean_threshold))
}

/// [`deadband_guarded`] as a live session ran it: the readings sent in the `lost_at` slots
/// are lost, no other ([`SenderSim::losing_at`]), and the device learns of each when the live
/// twin would report it ([`ReportTiming::TwinCloses`]).
#[allow(clippy::too_many_arguments)]
pub fn deadband_as_live<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    threshold_deg: f64,
    guard: DeadbandGuard,
    window: usize,
    missing: &[bool],
    lost_at: &[u64],
) -> Outcome {
    let sim = SenderSim::new(traj.clone(), cfg, predictor, threshold_deg, guard, missing)
        .losing_at(lost_at.iter().copied())
        .reporting(ReportTiming::TwinCloses);
    walked(sim, window, threshold_deg)
}

/// The outcome of an event-triggered sender that sent `sent` readings over `traj` while the twin
/// showed `shown`: errors over windows of `window` slots (the constraint's unit), load per slot.
pub fn window_outcome(
    traj: &[[f64; JOINTS]],
    shown: &[[f64; JOINTS]],
    sent: u64,
    window: usize,
    threshold_deg: Option<f64>,
) -> Outcome {
    let windows: Vec<f64> =
        traj.chunks(window).zip(shown.chunks(window)).map(|(t, s)| tracking_error_deg2(t, s).overall_deg2).collect();
    let lens: Vec<f64> = traj.chunks(window).map(|c| c.len() as f64).collect();
    let known: Vec<(f64, f64)> =
        windows.iter().zip(&lens).filter(|(e, _)| e.is_finite()).map(|(e, l)| (*e, *l)).collect();
    let errors: Vec<f64> = known.iter().map(|k| k.0).collect();
    Outcome {
        window_errors_deg2: Some(windows),
        load: sent as f64 / traj.len() as f64,
        avg_error_deg2: errors.iter().sum::<f64>() / errors.len().max(1) as f64,
        time_avg_error_deg2: known.iter().map(|(e, l)| e * l).sum::<f64>()
            / known.iter().map(|k| k.1).sum::<f64>().max(1.0),
        // every reading sent is a one-slot segment, reported in the feedback interval's datagram
        wire_bytes_per_s: codesign::wire_cost::bytes_per_s(sent, sent, traj.len() as u64),
        segment_errors_deg2: errors,
        plan: None,
        threshold_deg,
        tail_windows_deg2: tail_windows(traj, shown),
    }
}

/// The largest deadband threshold that meets `bound`, by bisection on a log scale (error grows
/// with the threshold, up to noise).
pub fn tune_deadband<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    bound: f64,
    window: usize,
) -> Option<Outcome> {
    tune_deadband_guarded(traj, cfg, predictor, bound, DeadbandGuard::NONE, window)
}

/// [`tune_deadband`] for the sender with `guard`.
pub fn tune_deadband_guarded<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    bound: f64,
    guard: DeadbandGuard,
    window: usize,
) -> Option<Outcome> {
    let deadband =
        |traj, cfg, predictor, threshold, window| deadband_guarded(traj, cfg, predictor, threshold, guard, window, &[]);
    let (mut lo, mut hi) = (1e-4f64, 30.0f64);
    let mut best = None;
    let at_lo = deadband(traj, cfg, predictor, lo, window);
    if at_lo.avg_error_deg2 > bound {
        return None;
    }
    best = best.or(Some(at_lo));
    for _ in 0..30 {
        let mid = (lo * hi).sqrt();
        let o = deadband(traj, cfg, predictor, mid, window);
        if o.avg_error_deg2 <= bound {
            lo = mid;
            if best.as_ref().is_none_or(|b: &Outcome| o.load < b.load) {
                best = Some(o);
            }
        } else {
            hi = mid;
        }
        if hi / lo < 1.01 {
            break;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use codesign::channel::ChannelConfig;
    use codesign::predict::LinearExtrapolation;
    use codesign::twin::TwinConfig;

    fn traj() -> Arc<[[f64; JOINTS]]> {
        (0..6000)
            .map(|i| core::array::from_fn(|j| 0.3 * ((i as f64) * 1e-3 * (1.0 + 0.3 * j as f64)).sin()))
            .collect::<Vec<_>>()
            .into()
    }

    fn cfg() -> EnvConfig {
        EnvConfig::new(ChannelConfig::table2(), TwinConfig::default(), 1)
    }

    #[test]
    fn the_online_baseline_is_the_offline_one_on_a_lossless_channel() {
        use codesign::channel::{DelayModel, LossModel};
        let t = traj();
        for delay_ms in [0.0, 1.0, 10.0, 50.0] {
            let mut c = cfg();
            c.channel.forward = DelayModel::Constant { ms: delay_ms };
            c.channel.loss = LossModel::None;
            c.channel.d_max_slots = delay_ms as u32 + 2;
            let offline = baseline(&t, &c, 50);
            let mut m = BaselineMeter::new(delay_ms as u64);
            t.iter().for_each(|q| m.push(q));
            let (on, off) = (m.mean_deg2(), offline.avg_error_deg2);
            eprintln!("delay {delay_ms}: online {on} offline {off}");
            // the same sum in another order: equal to rounding (a delay of 0 is a zero error)
            assert!(
                (on - off).abs() <= 1e-9 * on.max(off) + 1e-30,
                "delay {delay_ms} ms: online {} deg², offline {}",
                m.mean_deg2(),
                offline.avg_error_deg2
            );
        }
    }

    #[test]
    fn the_grid_covers_w_and_n() {
        let g = grid((50, 60), 5, 2);
        assert_eq!(g.len(), 49 + 54 + 59);
        assert!(g.iter().all(|p| p.samples_per_segment <= p.segment_len_slots));
    }

    #[test]
    fn exhaustive_search_finds_a_cheaper_plan_than_sending_everything() {
        let t = traj();
        let base = baseline(&t, &cfg(), 50);
        let plans = grid((50, 100), 25, 2);
        let outs = sweep(&t, &cfg(), &LinearExtrapolation::default(), &plans);
        assert_eq!(outs.len(), plans.len());
        let best = best_static(&outs, base.avg_error_deg2 / 8.0).expect("a plan meets 1/8 of the baseline");
        assert!(best.load < 0.5, "load {}", best.load);
        assert!(best.avg_error_deg2 <= base.avg_error_deg2 / 8.0);
    }

    #[test]
    fn under_loss_a_guarded_deadband_recovers_what_the_bare_one_loses() {
        use codesign::channel::LossModel;
        let t = traj();
        let mut lossy = cfg();
        lossy.channel.loss = LossModel::Bernoulli { p: 0.1 };
        let p = LinearExtrapolation::default();
        let worst = |o: &Outcome| o.tail_windows_deg2.iter().copied().fold(0.0, f64::max);
        let bare = deadband(&t, &lossy, &p, 0.3, 100);
        let guard = DeadbandGuard::for_loss(0.1, 1e-3, 100);
        assert_eq!(guard.copies, 3);
        let guarded = deadband_guarded(&t, &lossy, &p, 0.3, guard, 100, &[]);
        assert!(guarded.load > bare.load, "copies and heartbeats cost readings");
        assert!(
            worst(&guarded) < worst(&bare) && guarded.avg_error_deg2 < bare.avg_error_deg2,
            "worst window {} against {}, average {} against {}",
            worst(&guarded),
            worst(&bare),
            guarded.avg_error_deg2,
            bare.avg_error_deg2
        );
        // without loss and without a heartbeat, one copy is the bare sender exactly
        let same = deadband_guarded(&t, &cfg(), &p, 0.3, DeadbandGuard::NONE, 100, &[]);
        assert_eq!(same.segment_errors_deg2, deadband(&t, &cfg(), &p, 0.3, 100).segment_errors_deg2);
    }

    #[test]
    fn under_bursty_loss_a_resynchronised_deadband_errs_less_for_about_the_same_load() {
        use codesign::channel::LossModel;
        let t = traj();
        let mut bursty = cfg();
        // Gilbert's chain: 10 % of packets lost in bursts of 5 on average
        bursty.channel.loss = LossModel::gilbert(0.1, 5.0);
        let p = LinearExtrapolation::default();
        let beat = DeadbandGuard { resync: false, ..DeadbandGuard::resynced(100) };
        for th in [0.3, 1.0] {
            let alone = deadband_guarded(&t, &bursty, &p, th, beat, 100, &[]);
            let resync = deadband_guarded(&t, &bursty, &p, th, DeadbandGuard::resynced(100), 100, &[]);
            assert!(
                resync.avg_error_deg2 < 0.9 * alone.avg_error_deg2 && resync.load <= 1.1 * alone.load,
                "threshold {th}: resynchronised {} deg2 at {}; the heartbeat alone {} deg2 at {}",
                resync.avg_error_deg2,
                resync.load,
                alone.avg_error_deg2,
                alone.load
            );
        }
        // without loss no report says lost: the same sender as the heartbeat alone
        let clean = deadband_guarded(&t, &cfg(), &p, 0.3, DeadbandGuard::resynced(100), 100, &[]);
        assert_eq!(
            clean.segment_errors_deg2,
            deadband_guarded(&t, &cfg(), &p, 0.3, beat, 100, &[]).segment_errors_deg2
        );
    }

    #[test]
    fn the_calibrated_sender_meets_a_bound_it_was_only_told_on_motion_that_changes_pace() {
        // the synthetic motion, then the same at twice the pace: one threshold cannot fit both
        let phase = |i: usize| if i < 6000 { i as f64 } else { 6000.0 + 2.0 * (i - 6000) as f64 } * 1e-3;
        let t: Arc<[[f64; JOINTS]]> = (0..9000)
            .map(|i| core::array::from_fn(|j| 0.3 * (phase(i) * (1.0 + 0.3 * j as f64)).sin()))
            .collect::<Vec<_>>()
            .into();
        let p = LinearExtrapolation::default();
        let base = baseline(&t, &cfg(), 50).avg_error_deg2;
        let guard = DeadbandGuard::resynced(200);
        for ratio in [1.0 / 8.0, 1.0 / 4.0, 7.0 / 16.0] {
            let bound = ratio * base;
            let o = calibrated(&t, &cfg(), &p, BoundSpec::Deg2(bound), CalibrationConfig::default(), guard, 50);
            // told only the fraction, the Baseline measured as it goes (the offline one: no loss)
            let f =
                calibrated(&t, &cfg(), &p, BoundSpec::BaselineFraction(ratio), CalibrationConfig::default(), guard, 50);
            assert!(
                f.avg_error_deg2 <= bound,
                "ratio {ratio}, told the fraction: error {} over {bound}",
                f.avg_error_deg2
            );
            // and it does not buy that by sending everything: within 1.5x of the deadband tuned
            // on this very session
            let tuned = tune_deadband(&t, &cfg(), &p, bound, 50).expect("reachable");
            assert!(
                o.avg_error_deg2 <= bound,
                "ratio {ratio}: error {} over the bound {bound} (load {}; the tuned deadband {:?} deg: {} at {})",
                o.avg_error_deg2,
                o.load,
                tuned.threshold_deg,
                tuned.avg_error_deg2,
                tuned.load
            );
            assert!(o.load <= 1.5 * tuned.load, "ratio {ratio}: load {} against the tuned {}", o.load, tuned.load);
        }
    }

    #[test]
    fn deadband_trades_load_for_error_and_tunes_to_the_bound() {
        let t = traj();
        let p = LinearExtrapolation::default();
        let tight = deadband(&t, &cfg(), &p, 0.05, 100);
        let loose = deadband(&t, &cfg(), &p, 1.0, 100);
        assert!(tight.load > loose.load && tight.avg_error_deg2 < loose.avg_error_deg2);
        let bound = baseline(&t, &cfg(), 50).avg_error_deg2 / 8.0;
        let tuned = tune_deadband(&t, &cfg(), &p, bound, 100).expect("reachable");
        assert!(tuned.avg_error_deg2 <= bound);
    }
}
