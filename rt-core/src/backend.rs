//! The backend contract. As with libfranka, the robot is the clock: the backend owns the 1 kHz
//! loop and calls [`Tick::on_state`] once per cycle with the newest state, and applies the command
//! the tick returns, until the tick says it has finished.
//!
//! The same contract is implemented by [`crate::sim::SimBackend`] (the simulated Panda) and, with
//! the `franka` feature, by `crate::franka::FrankaBackend` (libfranka-rs, FCI protocol 5, the
//! Panda) and with `fr3` by `crate::fr3::Fr3Backend` (franka-rs, protocol 10, the FR3).

use crate::frames::JOINTS;

/// The robot state handed to the tick (the part of libfranka's `RobotState` twinsync uses).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotState {
    /// Robot time, ns (real time: `CLOCK_MONOTONIC` at the cycle's deadline; virtual clock: since
    /// the start). Strictly increasing.
    pub time_ns: u64,
    /// Measured joint angles, rad. May be non-finite when the sensor data is corrupt.
    pub q_rad: [f64; JOINTS],
    /// Measured joint velocities, rad/s.
    pub dq_rad_s: [f64; JOINTS],
    /// Measured link-side torques, Nm.
    pub tau_j_nm: [f64; JOINTS],
    /// Joint angles the robot's controller tracks (its last accepted command, or after a lost one
    /// its extrapolation), rad.
    pub q_d_rad: [f64; JOINTS],
    /// The robot's motion generator's velocity (libfranka's `dq_d`), rad/s.
    pub dq_d_rad_s: [f64; JOINTS],
    /// The robot's motion generator's acceleration (libfranka's `ddq_d`), rad/s^2. After lost
    /// commands the generator goes on at constant acceleration from here.
    pub ddq_d_rad_s2: [f64; JOINTS],
    /// Measured end-effector pose `O_T_EE`, column-major 4x4.
    pub o_t_ee: [f64; 16],
    /// The Cartesian generator's commanded pose (`O_T_EE_c`), or `o_t_ee` when it does not run.
    pub o_t_ee_c: [f64; 16],
    /// Its twist (`O_dP_EE_c`: m/s, then rad/s, base frame) and the twist's rate (`O_ddP_EE_c`).
    pub o_dp_ee_c: [[f64; 6]; 2],
    /// Reflex code (`franka_facts::Reflex` as integer), 0 when none.
    pub reflex: u32,
}

/// What the tick asks of the robot for the next cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Command {
    /// No motion generator: the arm holds still.
    Idle,
    /// Joint-position motion generator, rad.
    JointPositions([f64; JOINTS]),
    /// Cartesian-pose motion generator, `O_T_EE` column-major.
    CartesianPose([f64; 16]),
}

/// The tick's answer: a command, and whether this was the last cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TickOutput {
    /// Command for the next cycle.
    pub command: Command,
    /// End the loop after applying `command` (libfranka's `motion_finished`).
    pub finished: bool,
}

/// When the current cycle started, as far as the backend knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TickTiming {
    /// Time since the previous delivered state, ns (1 ms normally; more after lost states).
    pub period_ns: u64,
    /// Wake-up lateness against the cycle's absolute deadline, ns; `None` when unknown (virtual
    /// clock, or a backend that only sees arrival times).
    pub lateness_ns: Option<u64>,
    /// The previous cycle's work ran past this cycle's deadline, so the wake-up's lateness is the
    /// loop's own rather than the timer's, the scheduler's or the host's (false when unknown).
    pub overdue: bool,
    /// The backend's own work on the real-time thread since the previous tick ended, ns: the
    /// simulated arm's step on the previous command, the steps of lost cycles, the state's
    /// assembly (not the sleep). `None` when the backend cannot see it (libfranka's loop).
    pub backend_ns: Option<u64>,
}

/// The per-cycle callback.
///
/// Contract: `on_state` runs on the real-time thread once per cycle. It must not allocate, lock,
/// log, make syscalls that block, or wait for another process; its budget is about 300 µs.
pub trait Tick {
    /// Handles one state and returns the command for the next cycle.
    fn on_state(&mut self, state: &RobotState, timing: &TickTiming) -> TickOutput;
}

/// How a run ended well.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunReport {
    /// Cycles the robot ran.
    pub cycles: u64,
    /// States delivered to the tick.
    pub states_delivered: u64,
    /// States lost on the way (dropped or during stalls).
    pub states_lost: u64,
    /// The last state delivered.
    pub final_state: RobotState,
}

/// How a run ended badly. `Copy` and free of strings: it is produced on the real-time path.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum BackendError {
    /// The arm stopped with a reflex.
    #[error("the arm stopped with reflex {}", reflex_name(*.code))]
    Reflex {
        /// Reflex code.
        code: u32,
        /// Robot time of the reflex, ns.
        at_ns: u64,
        /// The run so far.
        report: RunReport,
    },
    /// No state arrived for longer than the link timeout.
    #[error("no robot state for {silent_ms} ms: the link is lost")]
    LinkLost {
        /// Milliseconds without a state.
        silent_ms: u64,
        /// The run so far.
        report: RunReport,
    },
    /// The motion ended without a reflex of the arm: refused by the robot, or stopped by the
    /// backend because it could not go on safely.
    #[error("the motion was aborted: {cause}")]
    Aborted {
        /// Why.
        cause: AbortCause,
        /// The run so far.
        report: RunReport,
    },
}

/// Why a run was aborted (see [`BackendError::Aborted`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AbortCause {
    /// The robot refused to start the motion (another one runs, or the mode does not allow it).
    MotionRejected,
    /// The tick commanded a value that is not a number; it was not sent and the arm holds.
    CommandNotFinite,
    /// The tick commanded another motion generator than the one running; the arm holds.
    WrongGenerator,
    /// The robot library panicked; the connection is closed.
    LibraryPanicked,
    /// The robot library failed (see the backend's last error); the connection is closed.
    LibraryFailed,
    /// An earlier failure left the connection unusable: connect again.
    Disconnected,
}

impl core::fmt::Display for AbortCause {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            AbortCause::MotionRejected => "the robot refused to start the motion",
            AbortCause::CommandNotFinite => "the tick commanded a non-finite value (not sent; the arm holds)",
            AbortCause::WrongGenerator => "the tick commanded another motion generator than the running one",
            AbortCause::LibraryPanicked => "libfranka-rs panicked; the connection is closed",
            AbortCause::LibraryFailed => "libfranka-rs failed; the connection is closed",
            AbortCause::Disconnected => "the robot connection is unusable after an earlier failure",
        })
    }
}

impl BackendError {
    /// The run so far, whatever ended it.
    pub fn report(&self) -> &RunReport {
        match self {
            BackendError::Reflex { report, .. }
            | BackendError::LinkLost { report, .. }
            | BackendError::Aborted { report, .. } => report,
        }
    }

    /// The run so far, to add earlier runs' counts to.
    pub fn report_mut(&mut self) -> &mut RunReport {
        match self {
            BackendError::Reflex { report, .. }
            | BackendError::LinkLost { report, .. }
            | BackendError::Aborted { report, .. } => report,
        }
    }
}

impl RunReport {
    /// Adds the counts of an earlier run of the same session (one that ended in a reflex the
    /// session recovered from) to this one's; the last state stays this run's.
    pub fn add_earlier(&mut self, earlier: &RunReport) {
        self.cycles += earlier.cycles;
        self.states_delivered += earlier.states_delivered;
        self.states_lost += earlier.states_lost;
    }
}

/// libfranka's name for a reflex code.
pub fn reflex_name(code: u32) -> &'static str {
    franka_facts::Reflex::try_from(code).map_or("unknown_reflex", |r| r.name())
}

/// A robot that owns the loop.
pub trait RobotBackend {
    /// Runs the loop: calls `tick.on_state` every cycle until it returns `finished`, the arm
    /// stops with a reflex, or the link is lost. After a reflex the tick is called once more
    /// with the state that carries it (so it can be published), and its command is ignored.
    // The error carries the run report by value: it is made once, on the RT thread, where boxing
    // would allocate.
    #[allow(clippy::result_large_err)]
    fn run<T: Tick>(&mut self, tick: &mut T) -> Result<RunReport, BackendError>;

    /// Clears a reflex (libfranka's `automaticErrorRecovery`) so that `run` can be called again;
    /// the robot's clock goes on. Returns whether the arm is ready. Not RT: call between runs.
    fn recover(&mut self) -> bool;
}
