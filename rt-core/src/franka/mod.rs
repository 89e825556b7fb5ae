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

pub use crate::arm::watchdog;
pub use crate::arm::{CollisionBehavior, FrankaConfig, FrankaError, Motion, Realtime};

use crate::arm::{reflex_code_of, RunState};
use crate::backend::{AbortCause, BackendError, RobotBackend, RobotState, RunReport, Tick};
use franka::exception::FrankaException;
use franka::{CartesianPose, ControllerMode, Finishable, JointPositions, MotionFinished, RealtimeConfig, Robot};
use franka_facts::model::RobotModel;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Duration;
use watchdog::{Call, Watchdog};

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
        let watchdog =
            Watchdog::spawn(address.to_string(), "libfranka-rs", cfg.on_hang.clone()).map_err(FrankaError::Watchdog)?;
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
                return Err(FrankaError::VersionMismatch {
                    address,
                    server: server_version,
                    library: library_version,
                    model: RobotModel::Panda,
                })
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

/// The reflex code for what stopped the last motion.
fn reflex_code(s: &franka::RobotState) -> u32 {
    let errors = if s.last_motion_errors.franka_errors.is_empty() { &s.current_errors } else { &s.last_motion_errors };
    reflex_code_of(errors.franka_errors.first().map(|e| *e as usize))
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

fn finish<C: Finishable + MotionFinished>(c: C, finished: bool) -> C {
    if finished {
        c.motion_finished()
    } else {
        c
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
            Motion::Monitor => robot.read(|s| !run.deliver(convert(s), wd, tick).finished),
            Motion::JointPosition => robot.control_joint_positions(
                |s, _| {
                    let (q, finished) = run.joint(convert(s), wd, tick);
                    finish(JointPositions::new(q), finished)
                },
                ControllerMode::JointImpedance,
                limit_rate,
                cutoff,
            ),
            Motion::CartesianPose => robot.control_cartesian_pose(
                |s, _| {
                    let (pose, finished) = run.cartesian(convert(s), wd, tick);
                    finish(CartesianPose::new(pose, None), finished)
                },
                ControllerMode::CartesianImpedance,
                limit_rate,
                cutoff,
            ),
        }));
        wd.disarm();
        match result {
            Ok(Ok(())) => run.finished(),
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
        let network = matches!(e, FrankaException::NetworkException { .. });
        self.last_error = Some(e.to_string());
        if network {
            // libfranka-rs gave up after its 1 s UDP timeout
            return Err(BackendError::LinkLost { silent_ms: 1000, report: run.report });
        }
        let Some(robot) = self.robot.as_mut() else {
            return Err(BackendError::Aborted { cause: AbortCause::Disconnected, report: run.report });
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
                    return Err(BackendError::Aborted { cause, report: run.report });
                }
                Err(run.reflex(convert(&s), code, tick))
            }
            Ok(Err(_)) => Err(BackendError::LinkLost { silent_ms: 1000, report: run.report }),
            Err(_) => {
                self.robot = None;
                Err(BackendError::Aborted { cause: AbortCause::LibraryPanicked, report: run.report })
            }
        }
    }
}
