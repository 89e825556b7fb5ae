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
