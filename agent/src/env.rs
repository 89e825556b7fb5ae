//! The offline environment: a segment-level simulation of a session over a recorded trajectory.
//! Each step takes the agent's action (W, n) for the next segment, sends its samples through the
//! channel, lets the twin (the same [`Twin`] the live bridge runs) rebuild and predict, and
//! returns the observation, the reward -n/W and the cost e(k).
//!
//! Time is walked slot by slot inside each segment: a segment's samples reach the twin when the
//! channel says, the twin closes the segment once all of them are in (or D_max after its last one),
//! and what the twin shows in each slot is what it knew at that slot.

use crate::codesign::channel::{Channel, ChannelConfig, Delivery};
use crate::codesign::error::{tracking_error_deg2, TrackingError};
use crate::codesign::predict::Predictor;
use crate::codesign::reconstruct::Point;
use crate::codesign::sampling::{Segment, SegmentPlan};
use crate::codesign::twin::{Closed, Twin, TwinConfig};
use crate::codesign::JOINTS;
use std::collections::VecDeque;
use std::sync::Arc;

/// Settings of the environment.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EnvConfig {
    /// The network.
    pub channel: ChannelConfig,
    /// The twin.
    pub twin: TwinConfig,
    /// Seed of the channel.
    pub seed: u64,
}

/// One step's result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResult {
    /// The segment that was run (its plan clipped to the end of the trajectory).
    pub segment: Segment,
    /// e(k): what the twin showed against the truth over the segment.
    pub error: TrackingError,
    /// The paper's scalar state for the next decision: e(k), deg^2.
    pub observation: f64,
    /// -n/W.
    pub reward: f64,
    /// e(k), deg^2 (overall).
    pub cost: f64,
    /// Samples of this segment that arrived in time.
    pub samples_arrived: u32,
    /// Whether the trajectory is used up.
    pub done: bool,
}

/// A segment with the truth and what the twin showed over it.
pub type SegmentView<'a> = (Segment, &'a [[f64; JOINTS]], &'a [[f64; JOINTS]]);

struct PendingClose {
    at_slot: u64,
    segment: Segment,
    points: Vec<Point>,
}

/// The environment over one trajectory.
pub struct CodesignEnv<P: Predictor> {
    traj: Arc<[[f64; JOINTS]]>,
    cfg: EnvConfig,
    channel: Channel,
    twin: Twin<P>,
    next_start: u64,
    k: u64,
    pending: VecDeque<PendingClose>,
    shown: Vec<[f64; JOINTS]>,
    last_close: u64,
    outages: u64,
    /// The last two segments run, newest last.
    recent: VecDeque<Segment>,
}

impl<P: Predictor> core::fmt::Debug for CodesignEnv<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("CodesignEnv")
            .field("slot", &self.next_start)
            .field("segment", &self.k)
            .field("twin", &self.twin)
            .finish()
    }
}

impl<P: Predictor> CodesignEnv<P> {
    /// A session over `traj` (1 ms slots; at least two).
    pub fn new(traj: Arc<[[f64; JOINTS]]>, cfg: EnvConfig, predictor: P) -> Self {
        let twin = Twin::new(cfg.twin, predictor, 0, traj[0]);
        Self {
            channel: Channel::new(cfg.channel, cfg.seed),
            traj,
            cfg,
            twin,
            next_start: 0,
            k: 0,
            pending: VecDeque::new(),
            shown: Vec::new(),
            last_close: 0,
            outages: 0,
            recent: VecDeque::with_capacity(3),
        }
    }

    /// Slots in the trajectory.
    pub fn len_slots(&self) -> u64 {
        self.traj.len() as u64
    }

    /// Whether every slot has been run.
    pub fn done(&self) -> bool {
        self.next_start >= self.len_slots()
    }

    /// The twin.
    pub fn twin(&self) -> &Twin<P> {
        &self.twin
    }

    /// Segments so far that were outages.
    pub fn outages(&self) -> u64 {
        self.outages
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

    /// What the twin showed in each slot so far.
    pub fn shown(&self) -> &[[f64; JOINTS]] {
        &self.shown
    }

    fn apply_closures_due(&mut self, slot: u64) {
        while self.pending.front().is_some_and(|p| p.at_slot <= slot) {
            let Some(p) = self.pending.pop_front() else {
                break;
            };
            if let Closed::Outage(_) = self.twin.close_segment(&p.segment, &p.points) {
                self.outages += 1;
            }
        }
    }

    /// Runs the next segment with `plan` (clipped to the trajectory's end).
    pub fn step(&mut self, plan: SegmentPlan) -> StepResult {
        let start = self.next_start;
        let left = (self.len_slots() - start.min(self.len_slots())).max(1) as u32;
        let w = plan.segment_len_slots.min(left);
        let plan = SegmentPlan { segment_len_slots: w, samples_per_segment: plan.samples_per_segment.min(w) };
        let segment = Segment { index: self.k, start_slot: start, plan };

        // send this segment's samples
        let d_max = u64::from(self.cfg.channel.d_max_slots);
        let mut points = Vec::with_capacity(plan.samples_per_segment as usize);
        let (mut latest, mut all) = (0u64, true);
        let mut last_sample = start;
        for slot in segment.sample_slots() {
            last_sample = slot;
            match self.channel.forward(slot) {
                Delivery::Arrives(at) => {
                    latest = latest.max(at);
                    points.push(Point { slot, q: self.traj[slot as usize] });
                }
                Delivery::Lost | Delivery::Late => all = false,
            }
        }
        let arrived = points.len() as u32;
        let at_slot = if all { latest } else { last_sample + d_max }.max(self.last_close);
        self.last_close = at_slot;
        self.pending.push_back(PendingClose { at_slot, segment, points });

        // walk the segment's slots: closures land when due, the twin shows what it knows
        let shown_from = self.shown.len();
        for slot in start..start + u64::from(w) {
            self.apply_closures_due(slot);
            self.shown.push(self.twin.shown(slot));
        }
        let truth = &self.traj[start as usize..(start + u64::from(w)) as usize];
        let error = tracking_error_deg2(truth, &self.shown[shown_from..]);
        self.next_start = start + u64::from(w);
        self.k += 1;
        self.recent.push_back(segment);
        if self.recent.len() > 2 {
            self.recent.pop_front();
        }
        StepResult {
            segment,
            error,
            observation: error.overall_deg2,
            reward: -plan.load(),
            cost: error.overall_deg2,
            samples_arrived: arrived,
            done: self.done(),
        }
    }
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
    use crate::codesign::channel::{DelayModel, LossModel};
    use crate::codesign::predict::{Hold, LinearExtrapolation};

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
        EnvConfig {
            channel: ChannelConfig {
                forward: DelayModel::Constant { ms: delay_ms },
                feedback: DelayModel::Constant { ms: delay_ms },
                d_max_slots: d_max,
                loss,
            },
            twin: TwinConfig::default(),
            seed: 1,
        }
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
