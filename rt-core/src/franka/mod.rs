//! The real arm through libfranka-rs 0.9 (feature `franka`), behind the same
//! [`RobotBackend`] contract as the simulated Panda.
//!
//! libfranka-rs speaks FCI protocol version 5 only: a Panda with system 4.2.1 or later, not an
//! FR3 (versions 6 to 10). Connecting to anything else fails with
//! [`FrankaError::VersionMismatch`], naming both versions.
//!
//! The backend runs on the calling thread (the tick runs inside libfranka-rs's callback, as
//! libfranka wants). What libfranka-rs does not guard is guarded here:
//! - every call runs under `catch_unwind` (it unwraps a missing first state, a short TCP
//!   message, a broken socket): a panic becomes [`AbortCause::LibraryPanicked`] and the
//!   connection is dropped;
//! - every call runs under a [`watchdog::Watchdog`] deadline, fed once per cycle: its unbounded
//!   waits (the TCP response, which spins forever on a closed connection) end in the
//!   [`watchdog::HangHandler`] — by default a clear message and exit status 3;
//! - a tick's non-finite or wrong-generator command is never handed on (libfranka-rs would
//!   panic): the arm holds, the motion is finished cleanly and the run ends with
//!   [`BackendError::Aborted`].
//!
//! How the tick's commands map onto libfranka's motions: a run is one motion of the configured
//! [`Motion`]. [`Command::Idle`] holds the robot's own desired pose (`q_d`, `O_T_EE_c`), so the
//! tick may start and stop tracking at will inside the motion.
//!
//! libfranka-rs itself allocates a little every cycle (state conversion, UDP buffers); the tick
//! does not.

pub mod watchdog;

use crate::backend::{AbortCause, BackendError, Command, RobotBackend, RobotState, RunReport, Tick, TickTiming};
use franka::exception::FrankaException;
use franka::{CartesianPose, ControllerMode, Finishable, JointPositions, MotionFinished, RealtimeConfig, Robot};
use franka_facts::fci_wire::reflex_of_error_index;
use std::net::IpAddr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Duration;
use watchdog::{Call, HangHandler, Watchdog};

const PERIOD_NS: u64 = 1_000_000;

pub use crate::robot_config::{Motion, Realtime};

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
    /// Real-time kernel check of libfranka-rs.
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
    /// Longest silence of the robot inside a call before it counts as hung. Above libfranka-rs's
    /// own 1 s UDP timeout, so that its errors are seen first.
    pub hang_timeout: Duration,
    /// What to do on a hang (default: report and exit the process).
    pub on_hang: HangHandler,
}

impl core::fmt::Debug for FrankaConfig {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("FrankaConfig")
            .field("address", &self.address)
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
            realtime: Realtime::Ignore,
            motion: Motion::JointPosition,
            limit_rate: true,
            cutoff_hz: franka::DEFAULT_CUTOFF_FREQUENCY,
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
        "the robot at {address} speaks FCI protocol version {server}, libfranka-rs 0.9 only version {library} \
         (a Panda with system 4.2.1 or later; an FR3 speaks 6 to 10 and is not supported)"
    )]
    VersionMismatch {
        /// Robot.
        address: IpAddr,
        /// The robot's version.
        server: u16,
        /// libfranka-rs's version.
        library: u16,
    },
    /// No TCP connection to the robot.
    #[error("cannot connect to the robot at {address}:1337: {detail}")]
    Unreachable {
        /// Robot.
        address: IpAddr,
        /// libfranka-rs's message.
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
        /// libfranka-rs's message.
        detail: String,
    },
    /// The watchdog thread could not start.
    #[error("cannot start the watchdog thread: {0}")]
    Watchdog(std::io::Error),
}

/// The Panda through libfranka-rs.
pub struct FrankaBackend {
    robot: Option<Robot>,
    cfg: FrankaConfig,
    watchdog: Watchdog,
    last_error: Option<String>,
}

impl core::fmt::Debug for FrankaBackend {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("FrankaBackend")
            .field("cfg", &self.cfg)
            .field("connected", &self.robot.is_some())
            .field("last_error", &self.last_error)
            .finish()
    }
}

impl FrankaBackend {
    /// Connects (version check, first state) and applies the collision behaviour and impedance.
    pub fn connect(cfg: FrankaConfig) -> Result<Self, FrankaError> {
        if cfg.realtime == Realtime::Enforce && !std::path::Path::new("/sys/kernel/realtime").exists() {
            return Err(FrankaError::NoRealtimeKernel);
        }
        let address = cfg.address;
        if address.is_ipv6() {
            // libfranka-rs formats "address:port" and binds its UDP socket on 0.0.0.0
            return Err(FrankaError::Unreachable { address, detail: "libfranka-rs speaks IPv4 only".into() });
        }
        let watchdog = Watchdog::spawn(address.to_string(), cfg.on_hang.clone()).map_err(FrankaError::Watchdog)?;
        let realtime = match cfg.realtime {
            Realtime::Enforce => RealtimeConfig::Enforce,
            Realtime::Ignore => RealtimeConfig::Ignore,
        };
        // The whole handshake may take libfranka-rs's 1 s UDP timeout; allow it on top.
        watchdog.arm(Call::Connect, cfg.hang_timeout + Duration::from_secs(1));
        let connected = catch_unwind(|| Robot::new(&address.to_string(), realtime, 1));
        watchdog.disarm();
        let mut robot = match connected {
            Ok(Ok(r)) => r,
            Ok(Err(FrankaException::IncompatibleLibraryVersionError { server_version, library_version })) => {
                return Err(FrankaError::VersionMismatch { address, server: server_version, library: library_version })
            }
            Ok(Err(e)) => return Err(FrankaError::Unreachable { address, detail: e.to_string() }),
            Err(_) => return Err(FrankaError::NoState { address }),
        };
        let c = cfg.collision;
        let set = |what: &'static str, r: Result<franka::FrankaResult<()>, _>| match r {
            Ok(Ok(())) => Ok(()),
            Ok(Err(e)) => Err(FrankaError::Refused { address, what, detail: e.to_string() }),
            Err(_) => Err(FrankaError::Refused { address, what, detail: "libfranka-rs panicked".into() }),
        };
        watchdog.arm(Call::Setter, cfg.hang_timeout);
        let r = catch_unwind(AssertUnwindSafe(|| {
            robot.set_collision_behavior(
                c.lower_torque_nm,
                c.upper_torque_nm,
                c.lower_torque_nm,
                c.upper_torque_nm,
                c.lower_force,
                c.upper_force,
                c.lower_force,
                c.upper_force,
            )
        }));
        set("the collision behaviour", r)?;
        let k = cfg.joint_impedance;
        set("the joint impedance", catch_unwind(AssertUnwindSafe(|| robot.set_joint_impedance(k))))?;
        watchdog.disarm();
        Ok(Self { robot: Some(robot), cfg, watchdog, last_error: None })
    }

    /// libfranka-rs's message for the last failure, if any.
    pub fn last_error(&self) -> Option<&str> {
        self.last_error.as_deref()
    }

    /// Whether the connection is still usable.
    pub fn is_connected(&self) -> bool {
        self.robot.is_some()
    }

    /// The settings.
    pub fn config(&self) -> &FrankaConfig {
        &self.cfg
    }
}

/// Per-run bookkeeping shared by the callbacks.
struct RunState {
    first_ms: Option<u64>,
    last_ms: u64,
    report: RunReport,
    abort: Option<AbortCause>,
    hang_timeout_ns: u64,
}

fn blank_state() -> RobotState {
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

/// The reflex code for what stopped the last motion (libfranka error index, mapped onto
/// [`franka_facts::Reflex`]; an error twinsync has no name for becomes 1000 + its index).
fn reflex_code(s: &franka::RobotState) -> u32 {
    let errors = if s.last_motion_errors.franka_errors.is_empty() { &s.current_errors } else { &s.last_motion_errors };
    errors.franka_errors.first().map_or(0, |e| {
        let index = *e as usize;
        reflex_of_error_index(index).map_or(1000 + index as u32, |r| r.code())
    })
}

fn convert(s: &franka::RobotState) -> RobotState {
    RobotState {
        time_ns: s.time.as_nanos() as u64,
        q_rad: s.q,
        dq_rad_s: s.dq,
        tau_j_nm: s.tau_J,
        q_d_rad: s.q_d,
        dq_d_rad_s: s.dq_d,
        ddq_d_rad_s2: s.ddq_d,
        o_t_ee: s.O_T_EE,
        o_t_ee_c: s.O_T_EE_c,
        o_dp_ee_c: [s.O_dP_EE_c, s.O_ddP_EE_c],
        reflex: 0,
    }
}

fn finite(a: &[f64]) -> bool {
    a.iter().all(|v| v.is_finite())
}

impl RunState {
    fn new(hang_timeout: Duration) -> Self {
        Self {
            first_ms: None,
            last_ms: 0,
            report: RunReport { cycles: 0, states_delivered: 0, states_lost: 0, final_state: blank_state() },
            abort: None,
            hang_timeout_ns: hang_timeout.as_nanos() as u64,
        }
    }

    /// Hands one state to the tick; returns its output.
    fn deliver<T: Tick>(
        &mut self,
        s: &franka::RobotState,
        watchdog: &Watchdog,
        tick: &mut T,
    ) -> crate::backend::TickOutput {
        watchdog.feed(self.hang_timeout_ns);
        let state = convert(s);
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

    fn joint<T: Tick>(&mut self, s: &franka::RobotState, watchdog: &Watchdog, tick: &mut T) -> JointPositions {
        let hold = JointPositions::new(s.q_d);
        if self.abort.is_some() {
            return hold.motion_finished();
        }
        let out = self.deliver(s, watchdog, tick);
        let q = match out.command {
            Command::Idle => s.q_d,
            Command::JointPositions(q) if finite(&q) => q,
            Command::JointPositions(_) => return self.stop(AbortCause::CommandNotFinite, hold),
            Command::CartesianPose(_) => return self.stop(AbortCause::WrongGenerator, hold),
        };
        let c = JointPositions::new(q);
        if out.finished {
            c.motion_finished()
        } else {
            c
        }
    }

    fn cartesian<T: Tick>(&mut self, s: &franka::RobotState, watchdog: &Watchdog, tick: &mut T) -> CartesianPose {
        let hold = CartesianPose::new(s.O_T_EE_c, None);
        if self.abort.is_some() {
            return hold.motion_finished();
        }
        let out = self.deliver(s, watchdog, tick);
        let pose = match out.command {
            Command::Idle => s.O_T_EE_c,
            Command::CartesianPose(p) if franka_facts::kinematics::array_to_pose(&p).is_some() => p,
            Command::CartesianPose(_) => return self.stop(AbortCause::CommandNotFinite, hold),
            Command::JointPositions(_) => return self.stop(AbortCause::WrongGenerator, hold),
        };
        let c = CartesianPose::new(pose, None);
        if out.finished {
            c.motion_finished()
        } else {
            c
        }
    }

    fn stop<C: Finishable + MotionFinished>(&mut self, cause: AbortCause, hold: C) -> C {
        self.abort = Some(cause);
        hold.motion_finished()
    }
}

impl RobotBackend for FrankaBackend {
    #[allow(clippy::result_large_err)]
    fn run<T: Tick>(&mut self, tick: &mut T) -> Result<RunReport, BackendError> {
        let mut run = RunState::new(self.cfg.hang_timeout);
        let Some(robot) = self.robot.as_mut() else {
            return Err(BackendError::Aborted { cause: AbortCause::Disconnected, report: run.report });
        };
        let wd = &self.watchdog;
        let (limit_rate, cutoff) = (self.cfg.limit_rate, self.cfg.cutoff_hz);
        wd.arm(Call::Loop, self.cfg.hang_timeout);
        let result = catch_unwind(AssertUnwindSafe(|| match self.cfg.motion {
            Motion::Monitor => robot.read(|s| !run.deliver(s, wd, tick).finished),
            Motion::JointPosition => robot.control_joint_positions(
                |s, _| run.joint(s, wd, tick),
                ControllerMode::JointImpedance,
                limit_rate,
                cutoff,
            ),
            Motion::CartesianPose => robot.control_cartesian_pose(
                |s, _| run.cartesian(s, wd, tick),
                ControllerMode::CartesianImpedance,
                limit_rate,
                cutoff,
            ),
        }));
        wd.disarm();
        match result {
            Ok(Ok(())) => match run.abort {
                Some(cause) => Err(BackendError::Aborted { cause, report: run.report }),
                None => Ok(run.report),
            },
            Ok(Err(e)) => self.after_error(e, run, tick),
            Err(_) => {
                self.robot = None;
                self.last_error = Some("libfranka-rs panicked during the motion".into());
                Err(BackendError::Aborted { cause: AbortCause::LibraryPanicked, report: run.report })
            }
        }
    }

    fn recover(&mut self) -> bool {
        let Some(robot) = self.robot.as_mut() else { return false };
        self.watchdog.arm(Call::Recovery, self.cfg.hang_timeout);
        let r = catch_unwind(AssertUnwindSafe(|| robot.automatic_error_recovery()));
        self.watchdog.disarm();
        match r {
            Ok(Ok(())) => true,
            Ok(Err(e)) => {
                self.last_error = Some(e.to_string());
                false
            }
            Err(_) => {
                self.robot = None;
                self.last_error = Some("libfranka-rs panicked during error recovery".into());
                false
            }
        }
    }
}

impl FrankaBackend {
    /// A motion ended with an error: find out from the robot's state whether a reflex stopped it.
    #[allow(clippy::result_large_err)]
    fn after_error<T: Tick>(
        &mut self,
        e: FrankaException,
        run: RunState,
        tick: &mut T,
    ) -> Result<RunReport, BackendError> {
        let mut report = run.report;
        let network = matches!(e, FrankaException::NetworkException { .. });
        self.last_error = Some(e.to_string());
        if network {
            // libfranka-rs gave up after its 1 s UDP timeout
            return Err(BackendError::LinkLost { silent_ms: 1000, report });
        }
        let Some(robot) = self.robot.as_mut() else {
            return Err(BackendError::Aborted { cause: AbortCause::Disconnected, report });
        };
        self.watchdog.arm(Call::ReadState, self.cfg.hang_timeout);
        let state = catch_unwind(AssertUnwindSafe(|| robot.read_once()));
        self.watchdog.disarm();
        match state {
            Ok(Ok(s)) => {
                let code = reflex_code(&s);
                if code == 0 {
                    let cause = match e {
                        FrankaException::CommandException { .. } => AbortCause::MotionRejected,
                        _ => AbortCause::LibraryFailed,
                    };
                    return Err(BackendError::Aborted { cause, report });
                }
                let mut state = convert(&s);
                state.reflex = code;
                let period_ms = (state.time_ns / PERIOD_NS).saturating_sub(run.last_ms).max(1);
                tick.on_state(
                    &state,
                    &TickTiming {
                        period_ns: period_ms * PERIOD_NS,
                        lateness_ns: None,
                        overdue: false,
                        backend_ns: None,
                    },
                );
                report.states_delivered += 1;
                report.states_lost += period_ms - 1;
                report.final_state = state;
                Err(BackendError::Reflex { code, at_ns: state.time_ns, report })
            }
            Ok(Err(_)) => Err(BackendError::LinkLost { silent_ms: 1000, report }),
            Err(_) => {
                self.robot = None;
                Err(BackendError::Aborted { cause: AbortCause::LibraryPanicked, report })
            }
        }
    }
}
