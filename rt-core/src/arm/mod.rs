//! What the two clients of the arm's network interface share: libfranka-rs for the Panda
//! (protocol 5, feature `franka`, [`crate::franka`]) and franka-rs for the FR3 (protocol 10,
//! feature `fr3`, [`crate::fr3`]). Their settings, their errors, the watchdog on their calls and
//! the bookkeeping of a run (the tick's states and commands, lost states, an abort) are one; what
//! each library calls and returns is its own module's.

pub mod watchdog;

use crate::backend::{AbortCause, BackendError, Command, RobotState, RunReport, Tick, TickOutput, TickTiming};
use franka_facts::fci_wire::reflex_of_error_index;
use franka_facts::model::RobotModel;
use std::net::IpAddr;
use std::time::Duration;
use watchdog::{HangHandler, Watchdog};

pub(crate) const PERIOD_NS: u64 = 1_000_000;

/// libfranka's default cutoff of its command low-pass filter, Hz (both libraries').
pub const DEFAULT_CUTOFF_HZ: f64 = 100.0;

pub use crate::robot_config::{Motion, Realtime};

/// The client library of a model.
pub fn client_of(model: RobotModel) -> &'static str {
    match model {
        RobotModel::Panda => "libfranka-rs 0.9",
        RobotModel::Fr3 => "franka-rs 0.4 (as chosen for an FR3)",
    }
}

/// Which arm speaks which version, for a version mismatch.
fn which_arm(model: RobotModel) -> &'static str {
    match model {
        RobotModel::Panda => {
            "a Panda with system 4.2.1 or later speaks 5; an FR3 speaks 10: set [robot] model = \"fr3\" \
             (--robot-model fr3, rt-core built with the `fr3` feature)"
        }
        RobotModel::Fr3 => {
            "an FR3 with system 5.9 or later speaks 10; a Panda with system 4.2.1 or later speaks 5: \
             set [robot] model = \"panda\""
        }
    }
}

/// Contact and collision thresholds (libfranka's `setCollisionBehavior`, nominal and
/// acceleration phases alike).
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, serde::Serialize)]
pub struct CollisionBehavior {
    /// Contact torque per joint, Nm.
    pub lower_torque_nm: [f64; 7],
    /// Collision torque per joint, Nm.
    pub upper_torque_nm: [f64; 7],
    /// Contact force and torque (x, y, z, R, P, Y), N and Nm.
    pub lower_force: [f64; 6],
    /// Collision force and torque, N and Nm.
    pub upper_force: [f64; 6],
}

impl Default for CollisionBehavior {
    fn default() -> Self {
        // libfranka's `setDefaultBehavior`
        Self { lower_torque_nm: [10.0; 7], upper_torque_nm: [20.0; 7], lower_force: [10.0; 6], upper_force: [20.0; 6] }
    }
}

/// Settings of [`FrankaBackend`].
#[derive(Clone)]
pub struct FrankaConfig {
    /// The robot's address (FCI: TCP 1337).
    pub address: IpAddr,
    /// The arm: the Panda (libfranka-rs, protocol 5) or the FR3 (franka-rs, protocol 10).
    pub model: RobotModel,
    /// Real-time kernel check of the client library.
    pub realtime: Realtime,
    /// The motion each run is.
    pub motion: Motion,
    /// libfranka's own rate limiting of the commands (on by default, as in libfranka).
    pub limit_rate: bool,
    /// Cutoff of libfranka's low-pass filter on the commands, Hz (1000 or more: off).
    pub cutoff_hz: f64,
    /// Collision behaviour set at connect.
    pub collision: CollisionBehavior,
    /// Joint impedance set at connect, Nm/rad.
    pub joint_impedance: [f64; 7],
    /// Longest silence of the robot inside a call before it counts as hung. Above the client's
    /// own 1 s UDP timeout, so that its errors are seen first.
    pub hang_timeout: Duration,
    /// What to do on a hang (default: report and exit the process).
    pub on_hang: HangHandler,
}

impl core::fmt::Debug for FrankaConfig {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("FrankaConfig")
            .field("address", &self.address)
            .field("model", &self.model)
            .field("realtime", &self.realtime)
            .field("motion", &self.motion)
            .field("limit_rate", &self.limit_rate)
            .field("cutoff_hz", &self.cutoff_hz)
            .field("hang_timeout", &self.hang_timeout)
            .finish_non_exhaustive()
    }
}

impl FrankaConfig {
    /// Defaults for the robot at `address`.
    pub fn new(address: IpAddr) -> Self {
        Self {
            address,
            model: RobotModel::Panda,
            realtime: Realtime::Ignore,
            motion: Motion::JointPosition,
            limit_rate: true,
            cutoff_hz: DEFAULT_CUTOFF_HZ,
            collision: CollisionBehavior::default(),
            joint_impedance: [3000.0, 3000.0, 3000.0, 2500.0, 2500.0, 2000.0, 2000.0],
            hang_timeout: Duration::from_millis(2500),
            on_hang: watchdog::exit_on_hang(),
        }
    }
}

impl FrankaConfig {
    /// From validated session settings (hangs end the process).
    pub fn from_settings(s: &crate::robot_config::FrankaSettings) -> Self {
        Self {
            model: s.model,
            realtime: s.realtime,
            motion: s.motion,
            limit_rate: s.limit_rate,
            cutoff_hz: s.cutoff_hz,
            hang_timeout: s.hang_timeout,
            ..Self::new(s.address)
        }
    }
}

/// Why connecting failed.
#[derive(Debug, thiserror::Error)]
pub enum FrankaError {
    /// `realtime = "enforce"` on a kernel without `/sys/kernel/realtime`.
    #[error(
        "realtime = \"enforce\" needs a real-time kernel that exposes /sys/kernel/realtime, and this one does not; \
         set realtime = \"ignore\" to run with twinsync's own [rt] setup (SCHED_FIFO and mlockall where permitted)"
    )]
    NoRealtimeKernel,
    /// The robot speaks another FCI protocol version.
    #[error(
        "the robot at {address} speaks FCI protocol version {server}, {} only version {library} ({})",
        client_of(*.model),
        which_arm(*.model)
    )]
    VersionMismatch {
        /// Robot.
        address: IpAddr,
        /// The robot's version.
        server: u16,
        /// The client's version.
        library: u16,
        /// The model the client was chosen for.
        model: RobotModel,
    },
    /// No TCP connection to the robot.
    #[error("cannot connect to the robot at {address}:1337: {detail}")]
    Unreachable {
        /// Robot.
        address: IpAddr,
        /// The client's message.
        detail: String,
    },
    /// Connected, but no state came over UDP (libfranka-rs panics on this; caught).
    #[error(
        "connected to the robot at {address}, but no robot state arrived over UDP within 1 s \
         (is UDP from the robot blocked?)"
    )]
    NoState {
        /// Robot.
        address: IpAddr,
    },
    /// The robot refused a setting.
    #[error("the robot at {address} refused {what}: {detail}")]
    Refused {
        /// Robot.
        address: IpAddr,
        /// The setting.
        what: &'static str,
        /// The client's message.
        detail: String,
    },
    /// The watchdog thread could not start.
    #[error("cannot start the watchdog thread: {0}")]
    Watchdog(std::io::Error),
}

/// Per-run bookkeeping shared by the callbacks.
pub(crate) struct RunState {
    first_ms: Option<u64>,
    last_ms: u64,
    pub(crate) report: RunReport,
    pub(crate) abort: Option<AbortCause>,
    hang_timeout_ns: u64,
}

pub(crate) fn blank_state() -> RobotState {
    RobotState {
        time_ns: 0,
        q_rad: [0.0; 7],
        dq_rad_s: [0.0; 7],
        tau_j_nm: [0.0; 7],
        q_d_rad: [0.0; 7],
        dq_d_rad_s: [0.0; 7],
        ddq_d_rad_s2: [0.0; 7],
        o_t_ee: [0.0; 16],
        o_t_ee_c: [0.0; 16],
        o_dp_ee_c: [[0.0; 6]; 2],
        reflex: 0,
    }
}

/// The reflex code for the first libfranka error index set of what stopped the last motion
/// (mapped onto [`franka_facts::Reflex`]; an error twinsync has no name for becomes 1000 + its
/// index; none: 0).
pub(crate) fn reflex_code_of(first_error_index: Option<usize>) -> u32 {
    first_error_index.map_or(0, |index| reflex_of_error_index(index).map_or(1000 + index as u32, |r| r.code()))
}

fn finite(a: &[f64]) -> bool {
    a.iter().all(|v| v.is_finite())
}

impl RunState {
    pub(crate) fn new(hang_timeout: Duration) -> Self {
        Self {
            first_ms: None,
            last_ms: 0,
            report: RunReport { cycles: 0, states_delivered: 0, states_lost: 0, final_state: blank_state() },
            abort: None,
            hang_timeout_ns: hang_timeout.as_nanos() as u64,
        }
    }

    /// Hands one state (the library's, converted) to the tick; returns its output.
    pub(crate) fn deliver<T: Tick>(&mut self, state: RobotState, watchdog: &Watchdog, tick: &mut T) -> TickOutput {
        watchdog.feed(self.hang_timeout_ns);
        let ms = state.time_ns / PERIOD_NS;
        let first = *self.first_ms.get_or_insert(ms);
        let period_ms = if self.report.states_delivered == 0 { 1 } else { ms.saturating_sub(self.last_ms).max(1) };
        self.report.states_lost += period_ms - 1;
        self.report.cycles = ms - first + 1;
        self.last_ms = ms;
        let out = tick.on_state(
            &state,
            &TickTiming { period_ns: period_ms * PERIOD_NS, lateness_ns: None, overdue: false, backend_ns: None },
        );
        self.report.states_delivered += 1;
        self.report.final_state = state;
        out
    }

    /// The joint-position command for `state` and whether it finishes the motion: the tick's,
    /// or the robot's own desired angles (`Idle`, or held and finished after an abort: a
    /// non-finite command or the other generator's is never handed on).
    pub(crate) fn joint<T: Tick>(&mut self, state: RobotState, watchdog: &Watchdog, tick: &mut T) -> ([f64; 7], bool) {
        let hold = state.q_d_rad;
        if self.abort.is_some() {
            return (hold, true);
        }
        let out = self.deliver(state, watchdog, tick);
        match out.command {
            Command::Idle => (hold, out.finished),
            Command::JointPositions(q) if finite(&q) => (q, out.finished),
            Command::JointPositions(_) => self.stop(AbortCause::CommandNotFinite, hold),
            Command::CartesianPose(_) => self.stop(AbortCause::WrongGenerator, hold),
        }
    }

    /// The Cartesian-pose command for `state` and whether it finishes the motion (as
    /// [`Self::joint`], holding the last commanded pose).
    pub(crate) fn cartesian<T: Tick>(
        &mut self,
        state: RobotState,
        watchdog: &Watchdog,
        tick: &mut T,
    ) -> ([f64; 16], bool) {
        let hold = state.o_t_ee_c;
        if self.abort.is_some() {
            return (hold, true);
        }
        let out = self.deliver(state, watchdog, tick);
        match out.command {
            Command::Idle => (hold, out.finished),
            Command::CartesianPose(p) if franka_facts::kinematics::array_to_pose(&p).is_some() => (p, out.finished),
            Command::CartesianPose(_) => self.stop(AbortCause::CommandNotFinite, hold),
            Command::JointPositions(_) => self.stop(AbortCause::WrongGenerator, hold),
        }
    }

    fn stop<C>(&mut self, cause: AbortCause, hold: C) -> (C, bool) {
        self.abort = Some(cause);
        (hold, true)
    }

    /// A loop that returned without an error: its report, or the abort it was finished for.
    #[allow(clippy::result_large_err)]
    pub(crate) fn finished(self) -> Result<RunReport, BackendError> {
        match self.abort {
            Some(cause) => Err(BackendError::Aborted { cause, report: self.report }),
            None => Ok(self.report),
        }
    }

    /// A motion a reflex stopped: the state read after it (carrying reflex `code`) is handed to
    /// the tick (the contract: the tick sees the state that carries the reflex), and the error.
    pub(crate) fn reflex<T: Tick>(self, mut state: RobotState, code: u32, tick: &mut T) -> BackendError {
        let mut report = self.report;
        state.reflex = code;
        let period_ms = (state.time_ns / PERIOD_NS).saturating_sub(self.last_ms).max(1);
        tick.on_state(
            &state,
            &TickTiming { period_ns: period_ms * PERIOD_NS, lateness_ns: None, overdue: false, backend_ns: None },
        );
        report.states_delivered += 1;
        report.states_lost += period_ms - 1;
        report.final_state = state;
        BackendError::Reflex { code, at_ns: state.time_ns, report }
    }
}

/// The contract's state from a state of either library, which both name after libfranka's
/// fields (`$time_ns`: its robot time, ns).
macro_rules! contract_state {
    ($s:expr, $time_ns:expr) => {
        $crate::backend::RobotState {
            time_ns: $time_ns,
            q_rad: $s.q,
            dq_rad_s: $s.dq,
            tau_j_nm: $s.tau_J,
            q_d_rad: $s.q_d,
            dq_d_rad_s: $s.dq_d,
            ddq_d_rad_s2: $s.ddq_d,
            o_t_ee: $s.O_T_EE,
            o_t_ee_c: $s.O_T_EE_c,
            o_dp_ee_c: [$s.O_dP_EE_c, $s.O_ddP_EE_c],
            reflex: 0,
        }
    };
}
pub(crate) use contract_state;

/// libfranka's `setCollisionBehavior` on either library's robot, the same thresholds in the
/// acceleration and nominal phases.
macro_rules! set_collision_behavior {
    ($robot:ty, $this:expr, $c:expr) => {
        <$robot>::set_collision_behavior(
            $this,
            $c.lower_torque_nm,
            $c.upper_torque_nm,
            $c.lower_torque_nm,
            $c.upper_torque_nm,
            $c.lower_force,
            $c.upper_force,
            $c.lower_force,
            $c.upper_force,
        )
    };
}
pub(crate) use set_collision_behavior;

/// What a client library of the arm offers the guarded flow both backends share
/// ([`Guarded`]): its settings, reading a state and recovering, and how to read its states and
/// errors.
pub(crate) trait Library: Sized {
    /// Its robot state.
    type State;
    /// Its error.
    type Error: std::fmt::Display;
    /// Its name in messages (`libfranka-rs`, `franka-rs`).
    const NAME: &'static str;
    /// `setCollisionBehavior`, the same thresholds in the acceleration and nominal phases.
    fn set_collision_behavior(&mut self, c: &CollisionBehavior) -> Result<(), Self::Error>;
    /// `setJointImpedance`.
    fn set_joint_impedance(&mut self, k: [f64; 7]) -> Result<(), Self::Error>;
    /// One state.
    fn read_once(&mut self) -> Result<Self::State, Self::Error>;
    /// `automaticErrorRecovery`.
    fn recover(&mut self) -> Result<(), Self::Error>;
    /// Its state as the contract's.
    fn convert(s: &Self::State) -> RobotState;
    /// The reflex code of what stopped the last motion (0: none).
    fn reflex_code(s: &Self::State) -> u32;
    /// The link died (the library gave up waiting for the robot).
    fn is_network(e: &Self::Error) -> bool;
    /// The robot refused a command.
    fn is_command(e: &Self::Error) -> bool;
    /// Runs one motion of kind `m` (with the library's rate limiter if `limit_rate`, its
    /// low-pass filter at `cutoff_hz`), asking `step` for each state's command: `Continue`
    /// for a reading loop, `Joint` or `Cartesian` for the generators (the other kind never
    /// comes for a motion).
    fn motion(
        &mut self,
        m: Motion,
        limit_rate: bool,
        cutoff_hz: f64,
        step: &mut dyn FnMut(&Self::State) -> Step,
    ) -> Result<(), Self::Error>;
}

/// What the tick made of one state, for [`Library::motion`].
pub(crate) enum Step {
    /// A reading loop: whether it goes on.
    Continue(bool),
    /// Joint angles, and whether they finish the motion.
    Joint([f64; 7], bool),
    /// A pose (`O_T_EE`, column-major), and whether it finishes the motion.
    Cartesian([f64; 16], bool),
}

/// A connected client library under the guards: every call under `catch_unwind` and the watchdog.
pub(crate) struct Guarded<L> {
    pub(crate) robot: Option<L>,
    pub(crate) cfg: FrankaConfig,
    pub(crate) watchdog: Watchdog,
    pub(crate) last_error: Option<String>,
}

impl<L: Library> Guarded<L> {
    /// The connected `robot`, with the collision behaviour and impedance of `cfg` applied.
    pub(crate) fn configure(mut robot: L, cfg: FrankaConfig, watchdog: Watchdog) -> Result<Self, FrankaError> {
        use std::panic::{catch_unwind, AssertUnwindSafe};
        let address = cfg.address;
        let set = |what: &'static str, r: Result<Result<(), L::Error>, _>| match r {
            Ok(Ok(())) => Ok(()),
            Ok(Err(e)) => Err(FrankaError::Refused { address, what, detail: e.to_string() }),
            Err(_) => Err(FrankaError::Refused { address, what, detail: format!("{} panicked", L::NAME) }),
        };
        watchdog.arm(watchdog::Call::Setter, cfg.hang_timeout);
        let c = cfg.collision;
        set("the collision behaviour", catch_unwind(AssertUnwindSafe(|| robot.set_collision_behavior(&c))))?;
        let k = cfg.joint_impedance;
        set("the joint impedance", catch_unwind(AssertUnwindSafe(|| robot.set_joint_impedance(k))))?;
        watchdog.disarm();
        Ok(Self { robot: Some(robot), cfg, watchdog, last_error: None })
    }

    /// `automatic_error_recovery` under the guards; whether it succeeded.
    pub(crate) fn recover(&mut self) -> bool {
        use std::panic::{catch_unwind, AssertUnwindSafe};
        let Some(robot) = self.robot.as_mut() else { return false };
        self.watchdog.arm(watchdog::Call::Recovery, self.cfg.hang_timeout);
        let r = catch_unwind(AssertUnwindSafe(|| robot.recover()));
        self.watchdog.disarm();
        match r {
            Ok(Ok(())) => true,
            Ok(Err(e)) => {
                self.last_error = Some(e.to_string());
                false
            }
            Err(_) => {
                self.robot = None;
                self.last_error = Some(format!("{} panicked during error recovery", L::NAME));
                false
            }
        }
    }

    /// One run: a motion of the configured kind with the tick inside the library's callback.
    #[allow(clippy::result_large_err)]
    pub(crate) fn run<T: Tick>(&mut self, tick: &mut T) -> Result<RunReport, BackendError> {
        use std::panic::{catch_unwind, AssertUnwindSafe};
        let mut run = RunState::new(self.cfg.hang_timeout);
        let Some(robot) = self.robot.as_mut() else {
            return Err(BackendError::Aborted { cause: AbortCause::Disconnected, report: run.report });
        };
        let wd = &self.watchdog;
        let (motion, limit_rate, cutoff) = (self.cfg.motion, self.cfg.limit_rate, self.cfg.cutoff_hz);
        wd.arm(watchdog::Call::Loop, self.cfg.hang_timeout);
        let result = catch_unwind(AssertUnwindSafe(|| {
            robot.motion(motion, limit_rate, cutoff, &mut |s| {
                let state = L::convert(s);
                match motion {
                    Motion::Monitor => Step::Continue(!run.deliver(state, wd, tick).finished),
                    Motion::JointPosition => {
                        let (q, finished) = run.joint(state, wd, tick);
                        Step::Joint(q, finished)
                    }
                    Motion::CartesianPose => {
                        let (pose, finished) = run.cartesian(state, wd, tick);
                        Step::Cartesian(pose, finished)
                    }
                }
            })
        }));
        wd.disarm();
        match result {
            Ok(Ok(())) => run.finished(),
            Ok(Err(e)) => self.after_error(e, run, tick),
            Err(_) => {
                self.robot = None;
                self.last_error = Some(format!("{} panicked during the motion", L::NAME));
                Err(BackendError::Aborted { cause: AbortCause::LibraryPanicked, report: run.report })
            }
        }
    }

    /// A motion ended with an error: find out from the robot's state whether a reflex stopped it.
    #[allow(clippy::result_large_err)]
    pub(crate) fn after_error<T: Tick>(
        &mut self,
        e: L::Error,
        run: RunState,
        tick: &mut T,
    ) -> Result<RunReport, BackendError> {
        use std::panic::{catch_unwind, AssertUnwindSafe};
        self.last_error = Some(e.to_string());
        if L::is_network(&e) {
            // the library gave up after its UDP timeout, or the connection closed
            return Err(BackendError::LinkLost { silent_ms: 1000, report: run.report });
        }
        let Some(robot) = self.robot.as_mut() else {
            return Err(BackendError::Aborted { cause: AbortCause::Disconnected, report: run.report });
        };
        self.watchdog.arm(watchdog::Call::ReadState, self.cfg.hang_timeout);
        let state = catch_unwind(AssertUnwindSafe(|| robot.read_once()));
        self.watchdog.disarm();
        match state {
            Ok(Ok(s)) => match L::reflex_code(&s) {
                0 => {
                    let cause = if L::is_command(&e) { AbortCause::MotionRejected } else { AbortCause::LibraryFailed };
                    Err(BackendError::Aborted { cause, report: run.report })
                }
                code => Err(run.reflex(L::convert(&s), code, tick)),
            },
            Ok(Err(_)) => Err(BackendError::LinkLost { silent_ms: 1000, report: run.report }),
            Err(_) => {
                self.robot = None;
                Err(BackendError::Aborted { cause: AbortCause::LibraryPanicked, report: run.report })
            }
        }
    }
}

impl<L> core::fmt::Debug for Guarded<L> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Guarded")
            .field("cfg", &self.cfg)
            .field("connected", &self.robot.is_some())
            .field("last_error", &self.last_error)
            .finish()
    }
}
