//! The offline environment: a segment-level simulation of a session over a recorded trajectory.
//! Each step takes the agent's action (W, n) for the next segment, sends its samples through the
//! channel, lets the twin rebuild and predict, and returns the observation, the reward -n/W and
//! the cost e(k).
//!
//! Time is walked slot by slot: samples reach the twin when the channel says, the twin closes
//! segments by the live twin's own rule ([`SegmentAssembler`]) and shows what it knows in each
//! slot ([`Display`], the type the live twin and the device run too). The observation is e(k) as
//! the device would know it when it decides the next plan ([`ErrorLedger`]): the newest error
//! whose receive reports have come back over the feedback channel ([`FeedbackModel`]), not the
//! instant truth.

use codesign::assembler::{SampleMeta, SegmentAssembler};
use codesign::channel::{feedback_seed, Channel, ChannelConfig, Delivery};
use codesign::display::Display;
use codesign::error::{tracking_error_deg2, TrackingError};
use codesign::feedback::{ErrorLedger, FeedbackModel};
use codesign::predict::Predictor;
use codesign::sampling::{Segment, SegmentPlan};
use codesign::twin::TwinConfig;
use codesign::JOINTS;
use std::collections::{BTreeMap, VecDeque};
use std::sync::Arc;

/// How the device learns the error (the live bridge's feedback path).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FeedbackConfig {
    /// Segment reports each feedback datagram repeats.
    pub redundancy: u32,
    /// The next plan is decided this many slots before its segment starts.
    pub lead_slots: u32,
}

impl Default for FeedbackConfig {
    fn default() -> Self {
        Self { redundancy: 4, lead_slots: 10 }
    }
}

/// Settings of the environment.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EnvConfig {
    /// The network.
    pub channel: ChannelConfig,
    /// The twin.
    pub twin: TwinConfig,
    /// Seed of the channel.
    pub seed: u64,
    /// The feedback path.
    pub feedback: FeedbackConfig,
    /// The twin knows the arm's pose in slot 0 from the start (the evaluation); off, it knows
    /// nothing until its first close, as the live twin (errors before that are unknown: NaN).
    pub start_known: bool,
}

impl EnvConfig {
    /// Settings with the default feedback path and a twin that knows the start pose.
    pub fn new(channel: ChannelConfig, twin: TwinConfig, seed: u64) -> Self {
        Self { channel, twin, seed, feedback: FeedbackConfig::default(), start_known: true }
    }
}

/// One step's result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResult {
    /// The segment that was run (its plan clipped to the end of the trajectory).
    pub segment: Segment,
    /// e(k): what the twin showed against the truth over the segment.
    pub error: TrackingError,
    /// The state for the next decision: the newest e(j) the device knows when it decides the
    /// next plan, deg^2 (0 before any is known).
    pub observation: f64,
    /// -n/W.
    pub reward: f64,
    /// e(k), deg^2 (overall); NaN when the twin showed nothing yet (`start_known` off).
    pub cost: f64,
    /// Samples of this segment that arrived in time.
    pub samples_arrived: u32,
    /// Whether the trajectory is used up.
    pub done: bool,
}

/// A segment with the truth and what the twin showed over it.
pub type SegmentView<'a> = (Segment, &'a [[f64; JOINTS]], &'a [[f64; JOINTS]]);

/// The environment over one trajectory.
pub struct CodesignEnv<P: Predictor> {
    traj: Arc<[[f64; JOINTS]]>,
    cfg: EnvConfig,
    channel: Channel,
    assembler: SegmentAssembler,
    display: Display<P>,
    feedback: FeedbackModel,
    ledger: ErrorLedger,
    /// Samples on their way: (arrival slot, send order) -> sample.
    in_flight: BTreeMap<(u64, u64), (SampleMeta, [f64; JOINTS])>,
    sent: u64,
    next_start: u64,
    k: u64,
    shown: Vec<[f64; JOINTS]>,
    /// Slots walked so far.
    walked: u64,
    /// The last two segments run, newest last.
    recent: VecDeque<Segment>,
    /// Slots whose reading does not exist (states the robot lost): never sent.
    missing: Vec<bool>,
}

impl<P: Predictor> core::fmt::Debug for CodesignEnv<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("CodesignEnv")
            .field("slot", &self.next_start)
            .field("segment", &self.k)
            .field("display", &self.display)
            .finish()
    }
}

impl<P: Predictor> CodesignEnv<P> {
    /// A session over `traj` (1 ms slots; at least two).
    pub fn new(traj: Arc<[[f64; JOINTS]]>, cfg: EnvConfig, predictor: P) -> Self {
        let display = if cfg.start_known {
            Display::with_start(cfg.twin, predictor, 0, traj[0])
        } else {
            Display::new(cfg.twin, predictor)
        };
        let ch = &cfg.channel;
        let round_trip = [ch.forward, ch.feedback].iter().map(typical_delay_slots).sum();
        Self {
            channel: Channel::new(cfg.channel, cfg.seed),
            assembler: SegmentAssembler::new(cfg.channel.d_max_slots, 0),
            display,
            feedback: FeedbackModel::new(
                Channel::new(cfg.channel, feedback_seed(cfg.seed)),
                cfg.feedback.redundancy,
                round_trip,
            ),
            ledger: ErrorLedger::new(0),
            in_flight: BTreeMap::new(),
            sent: 0,
            traj,
            cfg,
            next_start: 0,
            k: 0,
            shown: Vec::new(),
            walked: 0,
            recent: VecDeque::with_capacity(3),
            missing: Vec::new(),
        }
    }

    /// Marks the slots whose reading does not exist (a live session's lost states): a sample due
    /// in one is not sent, as the live bridge cannot send it.
    pub fn with_missing(mut self, missing: Vec<bool>) -> Self {
        self.missing = missing;
        self
    }

    /// Slots in the trajectory.
    pub fn len_slots(&self) -> u64 {
        self.traj.len() as u64
    }

    /// Whether every slot has been run.
    pub fn done(&self) -> bool {
        self.next_start >= self.len_slots()
    }

    /// What the twin shows, slot by slot.
    pub fn display(&self) -> &Display<P> {
        &self.display
    }

    /// Segments so far that were outages.
    pub fn outages(&self) -> u64 {
        self.display.counts().1
    }

    /// The settings.
    pub fn config(&self) -> &EnvConfig {
        &self.cfg
    }

    /// The last two segments run (oldest first) with the truth and what the twin showed over each.
    pub fn recent_segments(&self) -> Vec<SegmentView<'_>> {
        self.recent
            .iter()
            .map(|s| {
                let (a, b) = (s.start_slot as usize, s.end_slot() as usize);
                (*s, &self.traj[a..b], &self.shown[a..b])
            })
            .collect()
    }

    /// What the twin showed in each slot so far (NaN before it showed anything).
    pub fn shown(&self) -> &[[f64; JOINTS]] {
        &self.shown
    }

    /// Walks one slot: arrivals, closes (and their feedback), what the twin shows.
    fn walk(&mut self, slot: u64) -> Option<[f64; JOINTS]> {
        while let Some(entry) = self.in_flight.first_entry() {
            if entry.key().0 > slot {
                break;
            }
            let (meta, q) = entry.remove();
            self.assembler.on_sample(meta, q, slot);
        }
        while let Some(c) = self.assembler.due(slot, 0) {
            self.feedback.on_close(c.segment.index, slot, &mut self.ledger);
            self.display.push(c);
        }
        self.walked = slot + 1;
        self.display.show(slot)
    }

    /// Runs the next segment with `plan` (clipped to the trajectory's end).
    pub fn step(&mut self, plan: SegmentPlan) -> StepResult {
        let start = self.next_start;
        let left = (self.len_slots() - start.min(self.len_slots())).max(1) as u32;
        let w = plan.segment_len_slots.min(left);
        let plan = SegmentPlan { segment_len_slots: w, samples_per_segment: plan.samples_per_segment.min(w) };
        let segment = Segment { index: self.k, start_slot: start, plan };

        // send this segment's samples
        self.assembler.register(segment);
        let mut arrived = 0;
        for (index, slot) in segment.sample_slots().enumerate() {
            if self.missing.get(slot as usize).copied().unwrap_or(false) {
                continue;
            }
            self.sent += 1;
            if let Delivery::Arrives(at) = self.channel.forward(slot) {
                arrived += 1;
                let meta = SampleMeta { segment_id: self.k, first_slot: start, plan, index: index as u32 };
                self.in_flight.insert((at, self.sent), (meta, self.traj[slot as usize]));
            }
        }
        self.ledger.segment(self.k, segment.end_slot());

        // walk the segment's slots; the next plan is decided `lead` slots before the end
        let decide_at = segment.end_slot().saturating_sub(u64::from(self.cfg.feedback.lead_slots)).max(start);
        let mut observation = 0.0;
        let mut known = true;
        for slot in start..segment.end_slot() {
            match self.walk(slot) {
                Some(q) => self.shown.push(q),
                None => {
                    known = false;
                    self.shown.push([f64::NAN; JOINTS]);
                }
            }
            if slot == decide_at {
                observation = self.ledger.state_at(slot).map_or(0.0, |(_, e)| e);
            }
        }
        let truth = &self.traj[start as usize..segment.end_slot() as usize];
        let error = tracking_error_deg2(truth, &self.shown[start as usize..]);
        let cost = if known { error.overall_deg2 } else { f64::NAN };
        self.ledger.error(self.k, known.then_some(error.overall_deg2));
        self.next_start = segment.end_slot();
        self.k += 1;
        self.recent.push_back(segment);
        if self.recent.len() > 2 {
            self.recent.pop_front();
        }
        StepResult {
            segment,
            error,
            observation,
            reward: -plan.load(),
            cost,
            samples_arrived: arrived,
            done: self.done(),
        }
    }
}

/// A delay model's typical value, slots (the mean; for the feedback model's round trip).
pub(crate) fn typical_delay_slots(m: &codesign::channel::DelayModel) -> u64 {
    use codesign::channel::DelayModel;
    let ms = match *m {
        DelayModel::Constant { ms } => ms,
        DelayModel::Uniform { min_ms, max_ms } => 0.5 * (min_ms + max_ms),
        DelayModel::ShiftedExponential { floor_ms, mean_tail_ms } => floor_ms + mean_tail_ms,
    };
    ms.max(0.0).ceil() as u64
}

/// Runs a whole session with one fixed plan; returns every step.
pub fn run_fixed<P: Predictor>(
    traj: Arc<[[f64; JOINTS]]>,
    cfg: EnvConfig,
    predictor: P,
    plan: SegmentPlan,
) -> Vec<StepResult> {
    let mut env = CodesignEnv::new(traj, cfg, predictor);
    let mut out = Vec::new();
    while !env.done() {
        out.push(env.step(plan));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use codesign::channel::{DelayModel, LossModel};
    use codesign::predict::{Hold, LinearExtrapolation};

    fn sine(len: usize) -> Arc<[[f64; JOINTS]]> {
        (0..len)
            .map(|i| {
                core::array::from_fn(|j| {
                    0.2 * ((i as f64) * 1e-3 * core::f64::consts::TAU * (0.3 + 0.1 * j as f64)).sin()
                })
            })
            .collect::<Vec<_>>()
            .into()
    }

    fn cfg(delay_ms: f64, d_max: u32, loss: LossModel) -> EnvConfig {
        let channel = ChannelConfig {
            forward: DelayModel::Constant { ms: delay_ms },
            feedback: DelayModel::Constant { ms: delay_ms },
            d_max_slots: d_max,
            loss,
            feedback_loss: LossModel::None,
        };
        EnvConfig::new(channel, TwinConfig::default(), 1)
    }

    fn mean_cost(steps: &[StepResult]) -> f64 {
        steps.iter().map(|s| s.cost).sum::<f64>() / steps.len() as f64
    }

    #[test]
    fn no_delay_and_every_sample_shows_the_truth() {
        let traj = sine(2000);
        let steps = run_fixed(traj, cfg(0.0, 10, LossModel::None), Hold, SegmentPlan::new(1, 1).expect("valid"));
        assert_eq!(steps.len(), 2000);
        assert!(mean_cost(&steps) < 1e-20, "{}", mean_cost(&steps));
        assert!(steps.iter().all(|s| (s.reward + 1.0).abs() < 1e-12));
    }

    #[test]
    fn the_baseline_lags_by_the_delay() {
        // every sample, no prediction, 50 ms: the twin shows the arm as it was 50 ms ago
        let traj = sine(5000);
        let steps =
            run_fixed(traj.clone(), cfg(50.0, 50, LossModel::None), Hold, SegmentPlan::new(1, 1).expect("valid"));
        let k = 3000;
        let shown = {
            let mut env = CodesignEnv::new(traj.clone(), cfg(50.0, 50, LossModel::None), Hold);
            while !env.done() {
                env.step(SegmentPlan::new(1, 1).expect("valid"));
            }
            env.shown()[k]
        };
        assert_eq!(shown, traj[k - 50]);
        assert!(mean_cost(&steps) > 0.0);
    }

    #[test]
    fn prediction_beats_holding_at_the_same_load() {
        let traj = sine(6000);
        let plan = SegmentPlan::new(50, 10).expect("valid");
        let hold = mean_cost(&run_fixed(traj.clone(), cfg(50.0, 50, LossModel::None), Hold, plan));
        let lin = mean_cost(&run_fixed(traj, cfg(50.0, 50, LossModel::None), LinearExtrapolation::default(), plan));
        assert!(lin < 0.2 * hold, "linear {lin} vs hold {hold}");
    }

    #[test]
    fn losses_make_outages_and_the_same_seed_repeats_them() {
        let traj = sine(4000);
        let plan = SegmentPlan::new(50, 2).expect("valid");
        let run = |seed| {
            let mut c = cfg(20.0, 50, LossModel::Bernoulli { p: 0.4 });
            c.seed = seed;
            let mut env = CodesignEnv::new(traj.clone(), c, LinearExtrapolation::default());
            let costs: Vec<f64> = std::iter::from_fn(|| (!env.done()).then(|| env.step(plan).cost)).collect();
            (costs, env.outages())
        };
        let (a, outages) = run(3);
        assert!(outages > 0);
        assert_eq!(run(3).0, a);
        assert_ne!(run(4).0, a);
    }
}
