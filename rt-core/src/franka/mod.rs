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

use crate::arm::{reflex_code_of, Guarded, Library, Step};
use crate::backend::{BackendError, RobotBackend, RobotState, RunReport, Tick};
use franka::exception::FrankaException;
use franka::{CartesianPose, ControllerMode, Finishable, JointPositions, MotionFinished, RealtimeConfig, Robot};
use franka_facts::model::RobotModel;
use std::panic::catch_unwind;
use std::time::Duration;
use watchdog::{Call, Watchdog};

/// The Panda through libfranka-rs.
#[derive(Debug)]
pub struct FrankaBackend(Guarded<Robot>);

impl Library for Robot {
    type State = franka::RobotState;
    type Error = FrankaException;
    const NAME: &'static str = "libfranka-rs";
    fn set_collision_behavior(&mut self, c: &CollisionBehavior) -> Result<(), FrankaException> {
        crate::arm::set_collision_behavior!(Robot, self, c)
    }
    fn set_joint_impedance(&mut self, k: [f64; 7]) -> Result<(), FrankaException> {
        Robot::set_joint_impedance(self, k)
    }
    fn read_once(&mut self) -> Result<franka::RobotState, FrankaException> {
        Robot::read_once(self)
    }
    fn recover(&mut self) -> Result<(), FrankaException> {
        self.automatic_error_recovery()
    }
    fn convert(s: &franka::RobotState) -> RobotState {
        crate::arm::contract_state!(s, s.time.as_nanos() as u64)
    }
    fn reflex_code(s: &franka::RobotState) -> u32 {
        let errors =
            if s.last_motion_errors.franka_errors.is_empty() { &s.current_errors } else { &s.last_motion_errors };
        reflex_code_of(errors.franka_errors.first().map(|e| *e as usize))
    }
    fn is_network(e: &FrankaException) -> bool {
        matches!(e, FrankaException::NetworkException { .. })
    }
    fn is_command(e: &FrankaException) -> bool {
        matches!(e, FrankaException::CommandException { .. })
    }
    fn motion(
        &mut self,
        m: Motion,
        limit_rate: bool,
        cutoff_hz: f64,
        step: &mut dyn FnMut(&franka::RobotState) -> Step,
    ) -> Result<(), FrankaException> {
        match m {
            Motion::Monitor => self.read(|s| matches!(step(s), Step::Continue(true))),
            Motion::JointPosition => self.control_joint_positions(
                |s, _| match step(s) {
                    Step::Joint(q, finished) => finish(JointPositions::new(q), finished),
                    _ => JointPositions::new(s.q_d).motion_finished(),
                },
                ControllerMode::JointImpedance,
                limit_rate,
                cutoff_hz,
            ),
            Motion::CartesianPose => self.control_cartesian_pose(
                |s, _| match step(s) {
                    Step::Cartesian(pose, finished) => finish(CartesianPose::new(pose, None), finished),
                    _ => CartesianPose::new(s.O_T_EE_c, None).motion_finished(),
                },
                ControllerMode::CartesianImpedance,
                limit_rate,
                cutoff_hz,
            ),
        }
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
        let robot = match connected {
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
        Guarded::configure(robot, cfg, watchdog).map(Self)
    }

    /// libfranka-rs's message for the last failure, if any.
    pub fn last_error(&self) -> Option<&str> {
        self.0.last_error.as_deref()
    }

    /// Whether the connection is still usable.
    pub fn is_connected(&self) -> bool {
        self.0.robot.is_some()
    }

    /// The settings.
    pub fn config(&self) -> &FrankaConfig {
        &self.0.cfg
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
        self.0.run(tick)
    }

    fn recover(&mut self) -> bool {
        self.0.recover()
    }
}
