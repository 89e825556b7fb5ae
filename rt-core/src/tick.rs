//! The 1 kHz tick: publish the frame, take the newest target, rate-limit it, watch its age.
//!
//! Everything here is a plain function over fixed-size arrays: no allocation, no lock, no log,
//! no waiting. Timing samples go to the stats thread through a lock-free queue; counters are
//! relaxed atomics.

use crate::backend::{Command, RobotState, Tick, TickOutput, TickTiming};
use crate::envelope::{Envelope, Refusal};
use crate::frames::{status, JointFrame, TargetMode, TeleopTarget, JOINTS};
use crate::limiter::{joint_target_clamped, CartesianRateLimiter, Goal, JointRateLimiter};
use crate::ports::{FrameSink, StampClock, TargetInput};
use crate::stats::{TickSample, TickShared};
use franka_facts::clock::monotonic_ns;
use franka_facts::kinematics::Pose;
use franka_facts::kinematics::{array_to_pose, pose_to_array};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::Arc;

const PERIOD_NS: u64 = 1_000_000;

/// Which clock frame timestamps are on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameClock {
    /// The robot's time is the host's `CLOCK_MONOTONIC`: `sent_ns` is read from it.
    Monotonic,
    /// Virtual time: `sent_ns` equals `stamp_ns`, keeping frames deterministic.
    Virtual,
}

/// Validated settings of the tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TickConfig {
    /// Fraction (0, 1] of the arm's limits the rate limiter uses.
    pub limit_scale: f64,
    /// The arm whose joint limits the rate limiter plans within (the FR3's jerk limit is 5000
    /// rad/s³ on every joint, the Panda's joint 1 7500: a plan for one stops the other).
    pub model: franka_facts::model::RobotModel,
    /// The arm holds when the newest target is older than this, ns.
    pub max_target_age_ns: u64,
    /// Session length in robot time, ns: the tick whose cycle ends at or after it is the last
    /// (`u64::MAX`: until stopped). Lost cycles count: a stalled session still ends on time.
    pub duration_ns: u64,
    /// Clock of the frame timestamps.
    pub clock: FrameClock,
    /// Where targets may take the end effector and how fast (every target passes it).
    pub envelope: Envelope,
}

impl Default for TickConfig {
    fn default() -> Self {
        Self {
            limit_scale: crate::limiter::DEFAULT_LIMIT_SCALE,
            model: franka_facts::model::RobotModel::Panda,
            max_target_age_ns: 50_000_000,
            duration_ns: u64::MAX,
            clock: FrameClock::Virtual,
            envelope: Envelope::default(),
        }
    }
}

#[derive(Debug, Clone, Copy)]
enum ActiveTarget {
    Joint([f64; JOINTS]),
    Cartesian(Pose),
    /// The operator asked the arm to stop (enable released).
    Hold,
}

/// The target in use.
#[derive(Debug, Clone, Copy)]
struct Taken {
    target: ActiveTarget,
    /// Its sender's time in session time, ns: the watchdog measures its age from here.
    made_ns: u64,
    /// Clamped into the joint limits.
    joint_clamped: bool,
    /// Moved into the workspace.
    envelope_clamped: bool,
}

#[derive(Debug, Clone)]
enum Motion {
    None,
    Joint(JointRateLimiter),
    Cartesian(CartesianRateLimiter),
}

/// The control tick, generic over where frames go and where targets come from.
#[derive(Debug)]
pub struct ControlTick<S: FrameSink, I: TargetInput> {
    cfg: TickConfig,
    sink: S,
    input: I,
    shared: Arc<TickShared>,
    stop: Arc<AtomicBool>,
    seq: u64,
    origin_ns: Option<u64>,
    motion: Motion,
    target: Option<Taken>,
    /// The end effector of the last target admitted in this run of fresh targets (a Cartesian
    /// one as asked, before the workspace clamp), for the envelope's jump limit: a jump is
    /// refused against it, so a glitch costs one target and a real jump makes the arm hold until
    /// the watchdog clears it. Cleared by a hold and by the watchdog.
    previous_ee: Option<Pose>,
    was_fresh: bool,
    /// Where a new motion starts: the robot's desired joint angles (noise-free, what its
    /// motion generator compares the first command with) and its end-effector pose.
    last_valid: Option<([f64; JOINTS], [f64; 16])>,
}

impl<S: FrameSink, I: TargetInput> ControlTick<S, I> {
    /// A tick that has seen nothing yet. `stop` ends the loop at the next tick when set.
    pub fn new(cfg: TickConfig, sink: S, input: I, shared: Arc<TickShared>, stop: Arc<AtomicBool>) -> Self {
        Self {
            cfg,
            sink,
            input,
            shared,
            stop,
            seq: 0,
            origin_ns: None,
            motion: Motion::None,
            target: None,
            previous_ee: None,
            was_fresh: false,
            last_valid: None,
        }
    }

    /// The sink (to read a [`crate::ports::MemorySink`] after a run).
    pub fn sink(&self) -> &S {
        &self.sink
    }

    /// Takes the sink out.
    pub fn into_sink(self) -> S {
        self.sink
    }

    /// Ticks run.
    pub fn ticks(&self) -> u64 {
        self.seq
    }

    /// Takes a target that arrived: its age first (from its sender's time), then its mode, then
    /// the envelope. Returns the status bits it earns this tick.
    fn take_target(&mut self, t: &TeleopTarget, elapsed_ns: u64, monotonic_now_ns: u64) -> u32 {
        let c = &self.shared.counters;
        c.targets_received.fetch_add(1, Relaxed);
        let now = match self.input.stamp_clock() {
            StampClock::Elapsed => elapsed_ns,
            StampClock::Monotonic => monotonic_now_ns,
        };
        let max_age = self.cfg.max_target_age_ns;
        // a stamp ahead of rt-core's clock by more than the watchdog age is not on its clock
        let age = match now.checked_sub(t.stamp_ns) {
            Some(age) => age,
            None if t.stamp_ns - now <= max_age => 0,
            None => u64::MAX,
        };
        if age > max_age {
            c.targets_stale.fetch_add(1, Relaxed);
            return status::TARGET_STALE_OR_REFUSED;
        }
        let made_ns = elapsed_ns.saturating_sub(age);
        let candidate = match TargetMode::try_from(t.mode) {
            Ok(TargetMode::Joint) if t.q_rad.iter().all(|v| v.is_finite()) => Some(ActiveTarget::Joint(t.q_rad)),
            Ok(TargetMode::Cartesian) => array_to_pose(&t.o_t_ee).map(ActiveTarget::Cartesian),
            Ok(TargetMode::Hold) => Some(ActiveTarget::Hold),
            _ => None,
        };
        let fits_motion = matches!(
            (&self.motion, &candidate),
            (_, Some(ActiveTarget::Hold))
                | (Motion::None, _)
                | (Motion::Joint(_), Some(ActiveTarget::Joint(_)))
                | (Motion::Cartesian(_), Some(ActiveTarget::Cartesian(_)))
        );
        let Some(candidate) = candidate.filter(|_| fits_motion) else {
            c.targets_rejected.fetch_add(1, Relaxed);
            return status::TARGET_REJECTED;
        };
        let env = self.cfg.envelope;
        let (target, joint_clamped, envelope_clamped) = match candidate {
            ActiveTarget::Hold => {
                c.operator_holds.fetch_add(1, Relaxed);
                self.previous_ee = None;
                (ActiveTarget::Hold, false, false)
            }
            ActiveTarget::Joint(q) => {
                // judged where the arm will go: the target clamped into the joint limits
                let ee = franka_facts::kinematics::forward(&crate::limiter::clamp_joint_target(&q));
                if let Err(why) = env.admit_joint_ee(&ee, self.previous_ee.as_ref()) {
                    return self.refused(why);
                }
                self.previous_ee = Some(ee);
                (ActiveTarget::Joint(q), joint_target_clamped(&q), false)
            }
            ActiveTarget::Cartesian(p) => {
                let from = match &self.motion {
                    Motion::Cartesian(l) => Some(l.pose()),
                    _ => self.last_valid.and_then(|(_, o_t_ee)| array_to_pose(&o_t_ee)),
                };
                let verdict = match &from {
                    Some(from) => env.admit_pose_from(&p, self.previous_ee.as_ref(), from),
                    None => env.admit_pose(&p, self.previous_ee.as_ref()),
                };
                match verdict {
                    Err(why) => return self.refused(why),
                    Ok(a) => {
                        self.previous_ee = Some(p);
                        if a.clamped {
                            c.targets_outside_workspace.fetch_add(1, Relaxed);
                        }
                        (ActiveTarget::Cartesian(a.pose), false, a.clamped)
                    }
                }
            }
        };
        if joint_clamped {
            c.targets_clamped.fetch_add(1, Relaxed);
        }
        self.target = Some(Taken { target, made_ns, joint_clamped, envelope_clamped });
        0
    }

    fn refused(&self, why: Refusal) -> u32 {
        let c = &self.shared.counters;
        c.targets_refused_by_envelope.fetch_add(1, Relaxed);
        if why == Refusal::OutsideWorkspace {
            c.targets_outside_workspace.fetch_add(1, Relaxed);
        }
        status::TARGET_STALE_OR_REFUSED
    }

    /// The next command. After a gap (`cycles` > 1: lost or stalled states) the robot's motion
    /// generator went on at constant acceleration (FCI's model of a lost command), so the limiter
    /// continues from the robot's reported command state (`q_d`, `dq_d`, `ddq_d`, or `O_T_EE_c`,
    /// `O_dP_EE_c`, `O_ddP_EE_c`), as libfranka's rate limiter does, ahead of it by the lead
    /// the limiter's commands had over it before the gap (libfranka's filter lag on the FCI
    /// path), which every cycle without a gap notes.
    fn command(&mut self, fresh: bool, state: &RobotState, cycles: u64) -> Command {
        if state.reflex != 0 {
            // The arm stopped; a new motion must start from wherever it is.
            self.motion = Motion::None;
            return Command::Idle;
        }
        let target = self.target.filter(|_| fresh).map(|t| t.target);
        let mut cycles = cycles;
        // a motion that began this cycle has no command the robot answered yet
        let mut began = false;
        if let (Motion::None, Some(t), Some((q, pose))) = (&self.motion, target, self.last_valid) {
            began = true;
            // A new motion starts where the robot is: nothing to carry across a gap, and the
            // generator refuses a first command away from its current pose.
            cycles = 1;
            self.motion = match t {
                ActiveTarget::Joint(_) => {
                    Motion::Joint(JointRateLimiter::with_limits(q, self.cfg.limit_scale, self.cfg.model.limits()))
                }
                ActiveTarget::Cartesian(_) => match array_to_pose(&pose) {
                    Some(p) => Motion::Cartesian(CartesianRateLimiter::in_envelope(
                        &p,
                        self.cfg.limit_scale,
                        &self.cfg.envelope,
                    )),
                    None => Motion::None,
                },
                ActiveTarget::Hold => Motion::None,
            };
        }
        match &mut self.motion {
            Motion::None => Command::Idle,
            Motion::Joint(l) => {
                let goal = match target {
                    Some(ActiveTarget::Joint(q)) => Goal::Track(q),
                    _ => Goal::Stop,
                };
                if cycles > 1 {
                    l.resync(&state.q_d_rad, &state.dq_d_rad_s, &state.ddq_d_rad_s2);
                } else if !began {
                    l.observe(&state.q_d_rad, &state.dq_d_rad_s, &state.ddq_d_rad_s2);
                }
                Command::JointPositions(l.step(&goal))
            }
            Motion::Cartesian(l) => {
                let goal = match &target {
                    Some(ActiveTarget::Cartesian(p)) => Some(p),
                    _ => None,
                };
                if let Some(c) = array_to_pose(&state.o_t_ee_c) {
                    if cycles > 1 {
                        l.resync(&c, &state.o_dp_ee_c[0], &state.o_dp_ee_c[1]);
                    } else if !began {
                        l.observe(&c, &state.o_dp_ee_c[0], &state.o_dp_ee_c[1]);
                    }
                }
                Command::CartesianPose(pose_to_array(&l.step(goal)))
            }
        }
    }
}

fn finite(a: &[f64]) -> bool {
    a.iter().all(|v| v.is_finite())
}

impl<S: FrameSink, I: TargetInput> ControlTick<S, I> {
    /// The state's own status bits: invalid (and the last valid pose kept otherwise), a gap
    /// before it, a late wake-up, a reflex.
    #[inline]
    fn state_bits(&mut self, state: &RobotState, timing: &TickTiming) -> u32 {
        let mut bits = 0u32;
        if finite(&state.q_rad) && finite(&state.dq_rad_s) && finite(&state.tau_j_nm) && finite(&state.o_t_ee) {
            self.last_valid = Some((state.q_d_rad, state.o_t_ee));
        } else {
            bits |= status::STATE_INVALID;
            self.shared.counters.invalid_states.fetch_add(1, Relaxed);
        }
        if timing.period_ns > PERIOD_NS {
            bits |= status::GAP;
        }
        if timing.lateness_ns.is_some_and(|l| l > PERIOD_NS) {
            bits |= status::LATE;
        }
        if state.reflex != 0 {
            bits |= status::REFLEX;
        }
        bits
    }

    /// Takes a new target if one came, then the watchdog: whether the target is fresh, and the
    /// target's status bits (holding, the operator's hold, clamped by the limits or the envelope).
    #[inline]
    fn target_bits(&mut self, elapsed_ns: u64, t0: u64) -> (bool, u32) {
        let mut bits = 0u32;
        if let Some(t) = self.input.poll(elapsed_ns) {
            bits |= self.take_target(&t, elapsed_ns, t0);
        }
        let fresh = self.target.is_some_and(|t| elapsed_ns.saturating_sub(t.made_ns) <= self.cfg.max_target_age_ns);
        let operator_hold = fresh && self.target.is_some_and(|t| matches!(t.target, ActiveTarget::Hold));
        if !fresh || operator_hold {
            bits |= status::HOLDING;
            self.shared.counters.holding_ticks.fetch_add(1, Relaxed);
        }
        if operator_hold {
            bits |= status::OPERATOR_HOLD;
        }
        if !fresh && self.was_fresh {
            self.shared.counters.watchdog_trips.fetch_add(1, Relaxed);
            self.previous_ee = None;
        }
        self.was_fresh = fresh;
        if let Some(t) = self.target.filter(|_| fresh) {
            if t.joint_clamped {
                bits |= status::TARGET_CLAMPED;
            }
            if t.envelope_clamped {
                bits |= status::ENVELOPE_CLAMPED;
            }
        }
        (fresh, bits)
    }

    /// Publishes the frame of this state and command; when the publish began.
    #[inline]
    fn publish_frame(&mut self, state: &RobotState, q_cmd_rad: [f64; JOINTS], bits: u32) -> u64 {
        let p0 = monotonic_ns();
        let frame = JointFrame {
            seq: self.seq,
            stamp_ns: state.time_ns,
            sent_ns: match self.cfg.clock {
                FrameClock::Monotonic => p0,
                FrameClock::Virtual => state.time_ns,
            },
            q_rad: state.q_rad,
            dq_rad_s: state.dq_rad_s,
            tau_measured_nm: state.tau_j_nm,
            q_cmd_rad,
            status: bits,
            reflex: state.reflex,
        };
        match self.sink.publish(&frame) {
            Ok(()) => self.shared.counters.frames_published.fetch_add(1, Relaxed),
            Err(_) => self.shared.counters.publish_failures.fetch_add(1, Relaxed),
        };
        p0
    }

    /// Counts the tick (an overrun, a late wake-up, the reflex) and hands its timing to the stats
    /// thread (`t0` its start, `p0` its publish's, `t1` its end).
    #[inline]
    fn account(&mut self, state: &RobotState, timing: &TickTiming, (t0, p0, t1): (u64, u64, u64)) {
        self.seq += 1;
        self.shared.counters.ticks.fetch_add(1, Relaxed);
        let tick_ns = t1.saturating_sub(t0);
        // An overrun is a tick that ends after the next deadline: only meaningful against a real
        // deadline (on the virtual clock a preempted test machine is not an overrun).
        if timing.lateness_ns.is_some_and(|l| l + tick_ns > PERIOD_NS) {
            self.shared.counters.overruns.fetch_add(1, Relaxed);
        }
        if timing.lateness_ns.is_some_and(|l| l > PERIOD_NS) {
            self.shared.counters.late_wakeups.fetch_add(1, Relaxed);
            if timing.overdue {
                self.shared.counters.late_overdue.fetch_add(1, Relaxed);
            }
        }
        self.shared.counters.reflex.store(state.reflex, Relaxed);
        let sample = TickSample {
            lateness_ns: timing.lateness_ns.unwrap_or(u64::MAX),
            tick_ns,
            publish_ns: t1.saturating_sub(p0),
            backend_ns: timing.backend_ns.unwrap_or(u64::MAX),
        };
        if self.shared.samples.push(sample).is_err() {
            self.shared.counters.samples_dropped.fetch_add(1, Relaxed);
        }
    }
}

impl<S: FrameSink, I: TargetInput> Tick for ControlTick<S, I> {
    fn on_state(&mut self, state: &RobotState, timing: &TickTiming) -> TickOutput {
        let t0 = monotonic_ns();
        let origin = *self.origin_ns.get_or_insert(state.time_ns);
        let elapsed_ns = state.time_ns.saturating_sub(origin);
        let mut bits = self.state_bits(state, timing);
        let (fresh, target_bits) = self.target_bits(elapsed_ns, t0);
        bits |= target_bits;

        // The robot stops after 20 lost cycles, so a longer gap is never bridged.
        let cycles = (timing.period_ns / PERIOD_NS).clamp(1, u64::from(franka_facts::limits::MAX_LOST_COMMANDS));
        let command = self.command(fresh, state, cycles);
        let q_cmd_rad = match &command {
            Command::JointPositions(q) => *q,
            _ => state.q_d_rad,
        };
        match self.motion {
            Motion::None => {}
            Motion::Joint(_) => bits |= status::MOTION,
            Motion::Cartesian(_) => bits |= status::MOTION | status::CARTESIAN,
        }

        let p0 = self.publish_frame(state, q_cmd_rad, bits);
        let t1 = monotonic_ns();
        self.account(state, timing, (t0, p0, t1));
        let finished = elapsed_ns.saturating_add(PERIOD_NS) >= self.cfg.duration_ns || self.stop.load(Relaxed);
        TickOutput { command, finished }
    }
}
