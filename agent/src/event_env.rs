//! The learned event-triggered sender's environment: a session walked a period at a time
//! ([`SenderSim`]); before each period the policy sets the sender's threshold and redundancy
//! ([`EventSpace`]) from what the device saw in the last one ([`event_state`]). The reward is
//! minus the readings sent per slot, the cost the twin's error over the period (truth against
//! what the twin showed), the same error and load as the tuned deadband's
//! ([`crate::baselines::window_outcome`]), so the two compare by one definition.

use crate::baselines::{window_outcome, Outcome};
use crate::env::EnvConfig;
use crate::policy::deadband::DeadbandGuard;
use crate::policy::event_trigger::{event_state, EventAction, EventSpace, EVENT_STATE_DIM};
use crate::sender_sim::SenderSim;
use codesign::error::tracking_error_deg2;
use codesign::predict::Predictor;
use codesign::JOINTS;
use std::sync::Arc;

/// What the sender learns or is scored on: its action space, the bound, and the windows errors
/// are taken over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventTask {
    /// How the actor's outputs map to threshold and copies.
    pub space: EventSpace,
    /// The constraint, deg^2 (the state's error is normalised by it too).
    pub bound_deg2: f64,
    /// Slots of the windows the error is averaged over (the deadband's).
    pub window: usize,
}

/// One period's result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventStep {
    /// The knobs the period ran with.
    pub action: EventAction,
    /// The state for the next decision.
    pub state: [f32; EVENT_STATE_DIM],
    /// Minus the readings sent per slot.
    pub reward: f64,
    /// The twin's error over the period, deg^2 (0 where it showed nothing yet).
    pub cost_deg2: f64,
    /// Whether the session is over.
    pub done: bool,
}

/// The environment over one trajectory.
pub struct EventEnv<P: Predictor> {
    sim: SenderSim<P>,
    space: EventSpace,
    bound_deg2: f64,
}

impl<P: Predictor> core::fmt::Debug for EventEnv<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("EventEnv").field("sim", &self.sim).field("space", &self.space).finish()
    }
}

impl<P: Predictor + Clone> EventEnv<P> {
    /// A session over `traj`; the state's error is normalised by `bound_deg2`.
    pub fn new(traj: Arc<[[f64; JOINTS]]>, cfg: &EnvConfig, predictor: &P, space: EventSpace, bound_deg2: f64) -> Self {
        Self::with_missing(traj, cfg, predictor, space, bound_deg2, &[])
    }

    /// [`EventEnv::new`] where the readings of the `missing` slots do not exist (a live session's
    /// lost states): the sender never sees them.
    pub fn with_missing(
        traj: Arc<[[f64; JOINTS]]>,
        cfg: &EnvConfig,
        predictor: &P,
        space: EventSpace,
        bound_deg2: f64,
        missing: &[bool],
    ) -> Self {
        let start = space.decode([-1.0, 0.0]);
        let sim = SenderSim::new(traj, cfg, predictor, start.threshold_deg, DeadbandGuard::NONE, missing);
        Self { sim, space, bound_deg2 }
    }
}

impl<P: Predictor> EventEnv<P> {
    /// Whether the session is over.
    pub fn done(&self) -> bool {
        self.sim.done()
    }

    /// How the policy's outputs map to the sender's knobs.
    pub fn space(&self) -> EventSpace {
        self.space
    }

    /// The simulation (what the twin showed, what was sent).
    pub fn sim(&self) -> &SenderSim<P> {
        &self.sim
    }

    /// Runs the next period with the policy's normalised output `a`.
    pub fn step(&mut self, a: [f32; 2]) -> EventStep {
        let action = self.space.decode(a);
        let guard = self.space.guard(action, self.sim.measured_loss());
        let sender = self.sim.sender_mut();
        sender.set_threshold_deg(action.threshold_deg);
        sender.set_guard(guard);
        let start = self.sim.next_slot();
        self.sim.walk_to(start + u64::from(self.space.period_slots.max(1)));
        let end = self.sim.next_slot();
        let view = self.sim.take_period(end - start);
        let (a_, b_) = (start as usize, end as usize);
        let cost = tracking_error_deg2(&self.sim.truth()[a_..b_], &self.sim.shown()[a_..b_]).overall_deg2;
        EventStep {
            action,
            state: event_state(&view, self.bound_deg2),
            reward: -view.load,
            cost_deg2: if cost.is_finite() { cost } else { 0.0 },
            done: self.done(),
        }
    }

    /// The session's outcome so far, by the deadband's definitions (errors over `window`-slot
    /// windows, load per slot).
    pub fn outcome(&self, window: usize) -> Outcome {
        let walked = self.sim.next_slot() as usize;
        window_outcome(&self.sim.truth()[..walked], self.sim.shown(), self.sim.sent(), window, None)
    }
}

/// Runs a policy (state in, normalised output out) over a whole session for `task`, the
/// readings of the `missing` slots absent; returns the outcome and the knobs of every period.
pub fn run_event_policy<P: Predictor + Clone>(
    traj: &Arc<[[f64; JOINTS]]>,
    cfg: &EnvConfig,
    predictor: &P,
    task: EventTask,
    missing: &[bool],
    mut policy: impl FnMut(&[f32; EVENT_STATE_DIM]) -> [f32; 2],
) -> (Outcome, Vec<EventAction>) {
    let EventTask { space, bound_deg2, window } = task;
    let mut env = EventEnv::with_missing(traj.clone(), cfg, predictor, space, bound_deg2, missing);
    let mut state = [0f32; EVENT_STATE_DIM];
    let mut actions = Vec::new();
    while !env.done() {
        let s = env.step(policy(&state));
        actions.push(s.action);
        state = s.state;
    }
    (env.outcome(window), actions)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::baselines::deadband_guarded;
    use codesign::channel::{ChannelConfig, LossModel};
    use codesign::predict::LinearExtrapolation;
    use codesign::twin::TwinConfig;

    fn traj() -> Arc<[[f64; JOINTS]]> {
        (0..4000)
            .map(|i| {
                let t = i as f64 * 1e-3;
                // still for a second, then moving
                core::array::from_fn(|j| if t < 1.0 { 0.0 } else { 0.3 * ((t - 1.0) * (1.0 + 0.3 * j as f64)).sin() })
            })
            .collect()
    }

    fn cfg(loss: LossModel) -> EnvConfig {
        let mut ch = ChannelConfig::table2();
        ch.loss = loss;
        EnvConfig::new(ch, TwinConfig::default(), 7)
    }

    fn task(space: EventSpace) -> EventTask {
        EventTask { space, bound_deg2: 0.01, window: 50 }
    }

    /// The output that decodes to `threshold_deg` and one copy.
    fn output_for(space: &EventSpace, threshold_deg: f64) -> [f32; 2] {
        let (lo, hi) = (space.threshold_min_deg.ln(), space.threshold_max_deg.ln());
        [((threshold_deg.ln() - lo) / (hi - lo) * 2.0 - 1.0) as f32, 0.0]
    }

    #[test]
    fn a_constant_policy_is_the_tuned_deadband_exactly() {
        let (t, c, p) = (traj(), cfg(LossModel::None), LinearExtrapolation::default());
        let space = EventSpace::default();
        let a = output_for(&space, 0.3);
        let th = space.decode(a).threshold_deg;
        let (learned, actions) = run_event_policy(&t, &c, &p, task(space), &[], |_| a);
        let fixed = deadband_guarded(&t, &c, &p, th, DeadbandGuard::NONE, 50, &[]);
        assert_eq!(actions.len(), 40);
        assert_eq!(learned.load, fixed.load);
        assert_eq!(learned.segment_errors_deg2, fixed.segment_errors_deg2);
    }

    #[test]
    fn the_state_shows_motion_loss_and_what_was_sent() {
        let (t, p) = (traj(), LinearExtrapolation::default());
        let space = EventSpace::default();
        let mut env = EventEnv::new(t.clone(), &cfg(LossModel::Bernoulli { p: 0.3 }), &p, space, 0.01);
        let still = env.step(output_for(&space, 0.1));
        assert_eq!(still.state[2], 0.0, "a still arm has no speed");
        assert_eq!(still.reward, 0.0, "and a still arm is not sent");
        let mut last = still;
        for _ in 0..20 {
            last = env.step(output_for(&space, 0.1));
        }
        assert!(last.state[2] > 0.0, "moving");
        assert!(last.reward < 0.0, "a moving arm is sent");
        let loss = f64::from(last.state[1]) / 10.0;
        assert!((0.1..0.6).contains(&loss), "30 % loss measured as {loss}");
        assert!(!last.done);
        let mut n = 21;
        while !env.step(output_for(&space, 0.1)).done {
            n += 1;
        }
        assert_eq!(n + 1, 40, "one step a period");
    }

    #[test]
    fn a_finer_threshold_costs_load_and_buys_accuracy() {
        let (t, c, p) = (traj(), cfg(LossModel::None), LinearExtrapolation::default());
        let space = EventSpace::default();
        let run = |th| run_event_policy(&t, &c, &p, task(space), &[], |_| output_for(&space, th)).0;
        let (fine, coarse) = (run(0.05), run(1.0));
        assert!(fine.load > coarse.load);
        assert!(fine.avg_error_deg2 < coarse.avg_error_deg2);
    }
}
