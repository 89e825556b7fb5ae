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

use crate::arm::{reflex_code_of, RunState};
use crate::backend::{AbortCause, BackendError, RobotBackend, RobotState, RunReport, Tick};
use fr3_client::{
    CartesianPose, ControllerMode, FciVersion, FrankaError as ClientError, JointPositions, RealtimeConfig, Robot,
    RobotOptions, VersionPolicy,
};
use franka_facts::model::RobotModel;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Duration;
use watchdog::{Call, Watchdog};

/// The FR3 through franka-rs.
pub struct Fr3Backend {
    robot: Option<Robot>,
    cfg: FrankaConfig,
    watchdog: Watchdog,
    last_error: Option<String>,
}

impl core::fmt::Debug for Fr3Backend {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Fr3Backend")
            .field("cfg", &self.cfg)
            .field("connected", &self.robot.is_some())
            .field("last_error", &self.last_error)
            .finish()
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
        let c = cfg.collision;
        let set = |what: &'static str, r: Result<fr3_client::FrankaResult<()>, _>| match r {
            Ok(Ok(())) => Ok(()),
            Ok(Err(e)) => Err(FrankaError::Refused { address, what, detail: e.to_string() }),
            Err(_) => Err(FrankaError::Refused { address, what, detail: "franka-rs panicked".into() }),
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

    /// franka-rs's message for the last failure, if any.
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
fn reflex_code(s: &fr3_client::RobotState) -> u32 {
    let errors = if s.last_motion_errors.any() { &s.last_motion_errors } else { &s.current_errors };
    reflex_code_of(errors.0.iter().position(|e| *e))
}

fn convert(s: &fr3_client::RobotState) -> RobotState {
    RobotState {
        time_ns: s.time.as_millis() * 1_000_000,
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

impl RobotBackend for Fr3Backend {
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
                    JointPositions { motion_finished: finished, ..JointPositions::new(q) }
                },
                ControllerMode::JointImpedance,
                limit_rate,
                cutoff,
            ),
            Motion::CartesianPose => robot.control_cartesian_pose(
                |s, _| {
                    let (pose, finished) = run.cartesian(convert(s), wd, tick);
                    CartesianPose { motion_finished: finished, ..CartesianPose::new(pose) }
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
                self.last_error = Some("franka-rs panicked during the motion".into());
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
                self.last_error = Some("franka-rs panicked during error recovery".into());
                false
            }
        }
    }
}

impl Fr3Backend {
    /// A motion ended with an error: find out from the robot's state whether a reflex stopped it.
    #[allow(clippy::result_large_err)]
    fn after_error<T: Tick>(&mut self, e: ClientError, run: RunState, tick: &mut T) -> Result<RunReport, BackendError> {
        let network = matches!(e, ClientError::Network(_));
        self.last_error = Some(e.to_string());
        if network {
            // franka-rs gave up after its UDP timeout, or the connection closed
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
                        ClientError::Command(_) => AbortCause::MotionRejected,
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
