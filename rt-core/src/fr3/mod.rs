//! The FR3 through franka-rs 0.4 (feature `fr3`), behind the same [`RobotBackend`] contract as
//! the Panda's libfranka-rs path ([`crate::franka`]) and the simulated arm.
//!
//! Why franka-rs and not a client of our own on `franka_facts::fci_wire`: a client is far more
//! than the wire layout (libfranka's control loop, its rate limiter, the FR3's position-based
//! velocity envelope read from the robot's URDF, its error texts), and franka-rs is a pure-Rust
//! port of libfranka 0.21.2 that does all of it, Apache-2.0, tested against libfranka's own wire
//! layouts. Our layout serves the simulated FR3; that the two were written apart is what makes
//! each a check of the other (`tests/tests/fr3_client.rs`).
//!
//! It speaks protocol 10 only here (`VersionPolicy::Exact`): the model is chosen by the session
//! (`[robot] model = "fr3"`), and a Panda answering version 5 is a clear error naming both, not a
//! silent fallback to another arm's limits.
//!
//! The guards are the Panda backend's ([`crate::arm`]): every call under `catch_unwind` and the
//! watchdog (franka-rs waits for a TCP response without a timeout, as libfranka does); a tick's
//! non-finite or wrong-generator command is never handed on. franka-rs allocates a little per
//! cycle (state decoding); the tick does not.

pub use crate::arm::watchdog;
pub use crate::arm::{CollisionBehavior, FrankaConfig, FrankaError, Motion, Realtime};

use crate::arm::{reflex_code_of, Guarded, Library, Step};
use crate::backend::{BackendError, RobotBackend, RobotState, RunReport, Tick};
use fr3_client::{
    CartesianPose, ControllerMode, FciVersion, FrankaError as ClientError, JointPositions, RealtimeConfig, Robot,
    RobotOptions, VersionPolicy,
};
use franka_facts::model::RobotModel;
use std::panic::catch_unwind;
use std::time::Duration;
use watchdog::{Call, Watchdog};

/// The FR3 through franka-rs.
#[derive(Debug)]
pub struct Fr3Backend(Guarded<Robot>);

impl Library for Robot {
    type State = fr3_client::RobotState;
    type Error = ClientError;
    const NAME: &'static str = "franka-rs";
    fn set_collision_behavior(&mut self, c: &CollisionBehavior) -> Result<(), ClientError> {
        crate::arm::set_collision_behavior!(Robot, self, c)
    }
    fn set_joint_impedance(&mut self, k: [f64; 7]) -> Result<(), ClientError> {
        Robot::set_joint_impedance(self, k)
    }
    fn read_once(&mut self) -> Result<fr3_client::RobotState, ClientError> {
        Robot::read_once(self)
    }
    fn recover(&mut self) -> Result<(), ClientError> {
        self.automatic_error_recovery()
    }
    fn convert(s: &fr3_client::RobotState) -> RobotState {
        crate::arm::contract_state!(s, s.time.as_millis() * 1_000_000)
    }
    fn reflex_code(s: &fr3_client::RobotState) -> u32 {
        let errors = if s.last_motion_errors.any() { &s.last_motion_errors } else { &s.current_errors };
        reflex_code_of(errors.0.iter().position(|e| *e))
    }
    fn is_network(e: &ClientError) -> bool {
        matches!(e, ClientError::Network(_))
    }
    fn is_command(e: &ClientError) -> bool {
        matches!(e, ClientError::Command(_))
    }
    fn motion(
        &mut self,
        m: Motion,
        limit_rate: bool,
        cutoff_hz: f64,
        step: &mut dyn FnMut(&fr3_client::RobotState) -> Step,
    ) -> Result<(), ClientError> {
        match m {
            Motion::Monitor => self.read(|s| matches!(step(s), Step::Continue(true))),
            Motion::JointPosition => self.control_joint_positions(
                |s, _| match step(s) {
                    Step::Joint(q, finished) => JointPositions { motion_finished: finished, ..JointPositions::new(q) },
                    _ => JointPositions { motion_finished: true, ..JointPositions::new(s.q_d) },
                },
                ControllerMode::JointImpedance,
                limit_rate,
                cutoff_hz,
            ),
            Motion::CartesianPose => self.control_cartesian_pose(
                |s, _| match step(s) {
                    Step::Cartesian(pose, finished) => {
                        CartesianPose { motion_finished: finished, ..CartesianPose::new(pose) }
                    }
                    _ => CartesianPose { motion_finished: true, ..CartesianPose::new(s.O_T_EE_c) },
                },
                ControllerMode::CartesianImpedance,
                limit_rate,
                cutoff_hz,
            ),
        }
    }
}

impl Fr3Backend {
    /// Connects on protocol 10 (the first state, then the robot's URDF for its velocity limits)
    /// and applies the collision behaviour and impedance.
    pub fn connect(cfg: FrankaConfig) -> Result<Self, FrankaError> {
        if cfg.realtime == Realtime::Enforce && !std::path::Path::new("/sys/kernel/realtime").exists() {
            return Err(FrankaError::NoRealtimeKernel);
        }
        let address = cfg.address;
        let watchdog =
            Watchdog::spawn(address.to_string(), "franka-rs", cfg.on_hang.clone()).map_err(FrankaError::Watchdog)?;
        let options = RobotOptions {
            realtime_config: match cfg.realtime {
                Realtime::Enforce => RealtimeConfig::Enforce,
                Realtime::Ignore => RealtimeConfig::Ignore,
            },
            version: VersionPolicy::Exact(FciVersion::V10),
            log_size: 1,
        };
        watchdog.arm(Call::Connect, cfg.hang_timeout + Duration::from_secs(1));
        let connected = catch_unwind(|| Robot::with_options(&address.to_string(), options));
        watchdog.disarm();
        let robot = match connected {
            Ok(Ok(r)) => r,
            Ok(Err(ClientError::IncompatibleVersion { server_version, library_version })) => {
                return Err(FrankaError::VersionMismatch {
                    address,
                    server: server_version,
                    library: library_version,
                    model: RobotModel::Fr3,
                })
            }
            Ok(Err(ClientError::Network(detail))) if detail.contains("UDP") || detail.contains("timeout") => {
                return Err(FrankaError::NoState { address })
            }
            Ok(Err(e)) => return Err(FrankaError::Unreachable { address, detail: e.to_string() }),
            Err(_) => return Err(FrankaError::NoState { address }),
        };
        Guarded::configure(robot, cfg, watchdog).map(Self)
    }

    /// franka-rs's message for the last failure, if any.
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

impl RobotBackend for Fr3Backend {
    #[allow(clippy::result_large_err)]
    fn run<T: Tick>(&mut self, tick: &mut T) -> Result<RunReport, BackendError> {
        self.0.run(tick)
    }

    fn recover(&mut self) -> bool {
        self.0.recover()
    }
}
