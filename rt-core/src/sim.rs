//! The simulated Panda behind the backend contract: [`sim_backend::world::SimPanda`] paced by a
//! virtual clock or real time, with a [`FaultPlan`] applied to the link between arm and host.

use crate::backend::{BackendError, Command, RobotBackend, RobotState, RunReport, Tick, TickTiming};
use franka_facts::clock::monotonic_ns;
use franka_facts::Reflex;
use sim_backend::clock::{Pacer, Pacing};
use sim_backend::faults::{Fault, FaultPlan};
use sim_backend::world::{self, SimConfig, SimPanda};

const PERIOD_NS: u64 = 1_000_000;

use franka_facts::kinematics::{array_to_pose, pose_to_array};

/// Settings of [`SimBackend`].
#[derive(Debug, Clone)]
pub struct SimBackendConfig {
    /// The simulated arm.
    pub world: SimConfig,
    /// Virtual clock or real time.
    pub pacing: Pacing,
    /// What goes wrong on the link, and when.
    pub faults: FaultPlan,
    /// Silence after which the run ends with [`BackendError::LinkLost`], ms.
    pub link_timeout_ms: u64,
}

impl Default for SimBackendConfig {
    fn default() -> Self {
        Self { world: SimConfig::default(), pacing: Pacing::Virtual, faults: FaultPlan::none(), link_timeout_ms: 100 }
    }
}

/// The simulated Panda as a [`RobotBackend`].
#[derive(Debug)]
pub struct SimBackend {
    arm: SimPanda,
    cfg: SimBackendConfig,
    /// The robot's clock: it keeps running across runs (after a recovery, time goes on).
    pacer: Option<Pacer>,
    last_delivery_cycle: u64,
    live: Option<std::sync::mpsc::Receiver<Fault>>,
}

impl SimBackend {
    /// A backend around a fresh simulated arm.
    pub fn new(cfg: SimBackendConfig) -> Self {
        Self { arm: SimPanda::new(cfg.world.clone()), cfg, pacer: None, last_delivery_cycle: 0, live: None }
    }

    /// A handle that injects faults while the backend runs (from the tick or another thread):
    /// each takes effect at the next cycle, as one of the fault plan's would.
    pub fn fault_injector(&mut self) -> std::sync::mpsc::Sender<Fault> {
        let (tx, rx) = std::sync::mpsc::channel();
        self.live = Some(rx);
        tx
    }

    /// The simulated arm (for inspection after a run).
    pub fn arm(&self) -> &SimPanda {
        &self.arm
    }

    fn robot_state(&self, time_ns: u64) -> RobotState {
        let s = self.arm.state();
        let (_, dq_d, ddq_d) = self.arm.commanded();
        let pose_c = self.arm.commanded_pose();
        let (twist, rate) = if pose_c.is_some() { self.arm.commanded_cartesian() } else { ([0.0; 6], [0.0; 6]) };
        RobotState {
            time_ns,
            q_rad: s.q_rad,
            dq_rad_s: s.dq_rad_s,
            tau_j_nm: s.tau_j_nm,
            q_d_rad: s.q_d_rad,
            dq_d_rad_s: dq_d,
            ddq_d_rad_s2: ddq_d,
            o_t_ee: pose_to_array(&s.o_t_ee),
            o_t_ee_c: pose_to_array(&pose_c.unwrap_or(s.o_t_ee)),
            o_dp_ee_c: [twist, rate],
            reflex: s.reflex.map_or(0, Reflex::code),
        }
    }
}

fn to_world(c: &Command) -> world::Command {
    match c {
        Command::Idle => world::Command::Idle,
        Command::JointPositions(q) => world::Command::JointPositions(*q),
        Command::CartesianPose(m) => match array_to_pose(m) {
            Some(p) => world::Command::CartesianPose(p),
            // Not a pose: the robot refuses it like a NaN command.
            None => world::Command::JointPositions([f64::NAN; franka_facts::limits::JOINTS]),
        },
    }
}

impl RobotBackend for SimBackend {
    #[allow(clippy::result_large_err)]
    fn run<T: Tick>(&mut self, tick: &mut T) -> Result<RunReport, BackendError> {
        let mut pacer = self.pacer.take().unwrap_or_else(|| Pacer::new(self.cfg.pacing, PERIOD_NS));
        let result = self.run_with(&mut pacer, tick);
        self.pacer = Some(pacer);
        result
    }

    fn recover(&mut self) -> bool {
        self.arm.recover().is_ok()
    }
}

impl SimBackend {
    #[allow(clippy::result_large_err)]
    fn run_with<T: Tick>(&mut self, pacer: &mut Pacer, tick: &mut T) -> Result<RunReport, BackendError> {
        let mut report = RunReport { cycles: 0, states_delivered: 0, states_lost: 0, final_state: self.robot_state(0) };
        let mut link = LinkFaults::default();
        // when the previous tick returned: the backend's work is timed from there (real time only)
        let mut tick_ended_ns: Option<u64> = None;
        let real_time = pacer.pacing() == Pacing::RealTime;
        let time_of = |pacer: &Pacer, deadline_ns: u64| match pacer.pacing() {
            Pacing::Virtual => pacer.cycles() * PERIOD_NS,
            Pacing::RealTime => deadline_ns,
        };
        loop {
            let wake = pacer.wait_next();
            let woke_ns = wake.deadline_ns + wake.lateness_ns.unwrap_or(0);
            // the previous command's step ran between the tick's return and the wait
            let stepped_ns = tick_ended_ns.take().map_or(0, |t| wake.waited_from_ns.saturating_sub(t));
            let backend_ns = |at: u64| real_time.then(|| stepped_ns + at.saturating_sub(woke_ns));
            report.cycles += 1;
            // Woke a period or more late: the robot's states of the cycles in between are gone
            // (libfranka keeps only the newest datagram) and the arm ran them on the last command.
            let missed = pacer.drop_missed(wake.lateness_ns.unwrap_or(0));
            for _ in 0..missed {
                self.arm.step(None);
            }
            report.cycles += missed;
            report.states_lost += missed;
            self.take_faults(pacer, &mut link, &mut report);
            let now_ns = time_of(pacer, wake.deadline_ns + missed * PERIOD_NS);
            if link.dead || link.drop_states > 0 {
                link.drop_states = link.drop_states.saturating_sub(1);
                self.arm.step(None);
                report.states_lost += 1;
                link.silent_ms += 1;
                if link.silent_ms > self.cfg.link_timeout_ms {
                    return Err(BackendError::LinkLost { silent_ms: link.silent_ms, report });
                }
                continue;
            }
            if let Some(r) = self.arm.state().reflex {
                let mut state = self.robot_state(now_ns);
                state.reflex = r.code();
                let timing = self.timing(pacer, &wake, backend_ns(monotonic_ns()));
                tick.on_state(&state, &timing);
                self.last_delivery_cycle = pacer.cycles();
                report.states_delivered += 1;
                report.final_state = state;
                return Err(BackendError::Reflex { code: r.code(), at_ns: now_ns, report });
            }
            link.silent_ms = 0;
            let mut state = self.robot_state(now_ns);
            if link.nan_states > 0 {
                link.nan_states -= 1;
                state.q_rad = [f64::NAN; franka_facts::limits::JOINTS];
                state.tau_j_nm = [f64::NAN; franka_facts::limits::JOINTS];
            }
            let timing = self.timing(pacer, &wake, backend_ns(monotonic_ns()));
            self.last_delivery_cycle = pacer.cycles();
            let out = tick.on_state(&state, &timing);
            if real_time {
                tick_ended_ns = Some(monotonic_ns());
            }
            report.states_delivered += 1;
            report.final_state = state;
            if link.drop_commands > 0 {
                // lost on the way: the arm runs the cycle on its last command
                link.drop_commands -= 1;
                self.arm.step(None);
            } else {
                self.arm.step(Some(&to_world(&out.command)));
            }
            if out.finished {
                return Ok(report);
            }
        }
    }

    /// Applies the faults due this cycle, the plan's and those sent while it runs: a stall runs
    /// the arm on through its cycles at once; the others are left for the cycles they last.
    fn take_faults(&mut self, pacer: &mut Pacer, link: &mut LinkFaults, report: &mut RunReport) {
        let live = &self.live;
        while let Some(f) =
            self.cfg.faults.due(pacer.cycles()).or_else(|| live.as_ref().and_then(|rx| rx.try_recv().ok()))
        {
            match f {
                Fault::Stall { cycles } => {
                    for _ in 0..cycles {
                        self.arm.step(None);
                    }
                    report.states_lost += u64::from(cycles);
                    report.cycles += u64::from(cycles);
                    link.silent_ms += u64::from(cycles);
                    pacer.skip(u64::from(cycles));
                }
                Fault::DropStates { count } => link.drop_states += count,
                Fault::DropCommands { count } => link.drop_commands += count,
                Fault::DeadLink => link.dead = true,
                Fault::Reflex(r) => self.arm.inject_reflex(r),
                Fault::NanState { count } => link.nan_states += count,
            }
        }
    }

    /// The timing of a state delivered on `wake`.
    fn timing(&self, pacer: &Pacer, wake: &sim_backend::clock::Wake, backend_ns: Option<u64>) -> TickTiming {
        TickTiming {
            period_ns: (pacer.cycles() - self.last_delivery_cycle) * PERIOD_NS,
            lateness_ns: wake.lateness_ns,
            overdue: wake.overdue(),
            backend_ns,
        }
    }
}

/// What the link's faults still hold back: states and commands to drop, states to spoil, and how
/// long the arm has been silent.
#[derive(Debug, Default)]
struct LinkFaults {
    drop_states: u32,
    nan_states: u32,
    drop_commands: u32,
    dead: bool,
    silent_ms: u64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::TickOutput;

    struct Hold {
        seen: Vec<(RobotState, TickTiming)>,
        stop_after: usize,
    }

    impl Tick for Hold {
        fn on_state(&mut self, state: &RobotState, timing: &TickTiming) -> TickOutput {
            self.seen.push((*state, *timing));
            TickOutput {
                command: Command::JointPositions(self.seen[0].0.q_rad),
                finished: self.seen.len() >= self.stop_after,
            }
        }
    }

    fn backend(faults: Vec<sim_backend::faults::FaultEvent>) -> SimBackend {
        SimBackend::new(SimBackendConfig { faults: FaultPlan::new(faults), ..SimBackendConfig::default() })
    }

    #[test]
    fn the_backend_calls_the_tick_every_millisecond_until_finished() {
        let mut b = backend(vec![]);
        let mut t = Hold { seen: Vec::new(), stop_after: 10 };
        let r = b.run(&mut t).expect("clean run");
        assert_eq!(r.states_delivered, 10);
        let times: Vec<u64> = t.seen.iter().map(|(s, _)| s.time_ns).collect();
        assert_eq!(times, (1..=10).map(|k| k * 1_000_000).collect::<Vec<_>>());
        assert!(t.seen.iter().all(|(_, tm)| tm.period_ns == 1_000_000 && tm.lateness_ns.is_none()));
    }

    /// A tick that works `busy_ns` on its `slow_at`-th call.
    struct Slow {
        seen: Vec<TickTiming>,
        slow_at: usize,
        busy_ns: u64,
    }

    impl Tick for Slow {
        fn on_state(&mut self, state: &RobotState, timing: &TickTiming) -> TickOutput {
            self.seen.push(*timing);
            if self.seen.len() == self.slow_at {
                let until = monotonic_ns() + self.busy_ns;
                while monotonic_ns() < until {}
            }
            TickOutput { command: Command::JointPositions(state.q_d_rad), finished: self.seen.len() >= 8 }
        }
    }

    #[test]
    fn on_the_real_clock_the_backend_times_its_own_work_and_tells_an_overdue_cycle() {
        let mut b = SimBackend::new(SimBackendConfig { pacing: Pacing::RealTime, ..SimBackendConfig::default() });
        let mut t = Slow { seen: Vec::new(), slow_at: 3, busy_ns: 2_500_000 };
        b.run(&mut t).expect("clean run");
        assert!(t.seen.iter().all(|tm| tm.backend_ns.is_some() && tm.lateness_ns.is_some()), "{:?}", t.seen);
        // the 3rd tick ran 2.5 ms: the 4th cycle's deadline had passed before its wait began
        assert!(t.seen[3].overdue, "{:?}", t.seen[3]);
        assert!(t.seen[3].lateness_ns.is_some_and(|l| l >= 1_000_000), "{:?}", t.seen[3]);
        // on the virtual clock there is nothing to time
        let mut v = backend(vec![]);
        let mut h = Hold { seen: Vec::new(), stop_after: 3 };
        v.run(&mut h).expect("clean run");
        assert!(h.seen.iter().all(|(_, tm)| tm.backend_ns.is_none() && !tm.overdue));
    }

    #[test]
    fn dropped_states_show_as_a_longer_period() {
        use sim_backend::faults::{Fault, FaultEvent};
        let mut b = backend(vec![FaultEvent { at_ms: 3, fault: Fault::DropStates { count: 2 } }]);
        let mut t = Hold { seen: Vec::new(), stop_after: 5 };
        let r = b.run(&mut t).expect("clean run");
        assert_eq!(r.states_lost, 2);
        assert_eq!(t.seen[2].1.period_ns, 3_000_000);
        assert_eq!(t.seen[2].0.time_ns, 5_000_000);
    }

    #[test]
    fn a_dropped_command_is_not_told_to_the_tick_and_the_arm_runs_on() {
        use sim_backend::faults::{Fault, FaultEvent};
        let mut b = backend(vec![FaultEvent { at_ms: 3, fault: Fault::DropCommands { count: 2 } }]);
        let mut t = Moving { seen: Vec::new(), sent: Vec::new(), stop_after: 8 };
        let r = b.run(&mut t).expect("clean run");
        assert_eq!((r.states_lost, r.states_delivered), (0, 8));
        assert!(t.seen.iter().all(|(_, timing)| timing.period_ns == 1_000_000), "every state reached the tick");
        // the arm's desired position is the command it took; the commands answering the states
        // at 3 and 4 ms never arrived, and it extrapolated instead
        let took = |i: usize| t.seen[i + 1].0.q_d_rad[0] == t.sent[i];
        assert_eq!((0..7).map(took).collect::<Vec<_>>(), [true, true, false, false, true, true, true]);
    }

    /// Commands joint 0 along a cubic from where the arm stands (which extrapolating at constant
    /// acceleration does not follow).
    struct Moving {
        seen: Vec<(RobotState, TickTiming)>,
        sent: Vec<f64>,
        stop_after: usize,
    }

    impl Tick for Moving {
        fn on_state(&mut self, state: &RobotState, timing: &TickTiming) -> TickOutput {
            self.seen.push((*state, *timing));
            let mut q = self.seen[0].0.q_d_rad;
            q[0] += 1e-9 * (self.seen.len() as f64).powi(3);
            self.sent.push(q[0]);
            TickOutput { command: Command::JointPositions(q), finished: self.seen.len() >= self.stop_after }
        }
    }

    #[test]
    fn a_dead_link_ends_the_run_with_an_error() {
        use sim_backend::faults::{Fault, FaultEvent};
        let mut b = backend(vec![FaultEvent { at_ms: 5, fault: Fault::DeadLink }]);
        let mut t = Hold { seen: Vec::new(), stop_after: usize::MAX };
        match b.run(&mut t) {
            Err(BackendError::LinkLost { silent_ms, report }) => {
                assert_eq!(silent_ms, 101);
                assert_eq!(report.states_delivered, 4);
            }
            other => panic!("expected a lost link, got {other:?}"),
        }
        // behind the dead link the arm stopped itself after 20 lost commands, as the Panda does
        assert_eq!(b.arm().state().reflex, Some(Reflex::CommunicationConstraintsViolation));
    }

    #[test]
    fn an_injected_reflex_is_delivered_once_then_the_run_ends() {
        use sim_backend::faults::{Fault, FaultEvent};
        let mut b = backend(vec![FaultEvent { at_ms: 4, fault: Fault::Reflex(Reflex::CartesianReflex) }]);
        let mut t = Hold { seen: Vec::new(), stop_after: usize::MAX };
        let e = b.run(&mut t).expect_err("reflex");
        assert!(matches!(e, BackendError::Reflex { code, .. } if code == Reflex::CartesianReflex.code()));
        assert_eq!(t.seen.last().map(|(s, _)| s.reflex), Some(Reflex::CartesianReflex.code()));
        assert!(e.to_string().contains("cartesian_reflex"), "{e}");
    }

    #[test]
    fn nan_states_reach_the_tick() {
        use sim_backend::faults::{Fault, FaultEvent};
        let mut b = backend(vec![FaultEvent { at_ms: 2, fault: Fault::NanState { count: 1 } }]);
        let mut t = Hold { seen: Vec::new(), stop_after: 3 };
        b.run(&mut t).expect("clean run");
        assert!(t.seen[1].0.q_rad[0].is_nan());
        assert!(t.seen[2].0.q_rad[0].is_finite());
    }

    #[test]
    fn poses_round_trip_through_arrays_and_garbage_is_refused() {
        let p = franka_facts::kinematics::forward(&franka_facts::limits::Q_HOME_RAD);
        let back = array_to_pose(&pose_to_array(&p)).expect("a pose");
        assert!(franka_facts::kinematics::pose_error(&p, &back).norm() < 1e-12);
        assert!(array_to_pose(&[0.0; 16]).is_none());
        assert!(array_to_pose(&[f64::NAN; 16]).is_none());
    }
}
