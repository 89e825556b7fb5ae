//! The byte layout of the Franka Control Interface, protocol 5 (the Panda, system 4.2.1 and
//! later: libfranka 0.9–0.10, libfranka-rs 0.9) and protocol 10 (the FR3, system 5.9 and later:
//! libfranka 0.18–0.21), as libfranka-common's `research_interface` headers lay it out:
//! little-endian, packed (`#pragma pack(1)`).
//!
//! TCP (port 1337) carries requests and responses, each starting with a 12-byte header
//! `{command: u32, command_id: u32, size: u32}` whose `size` counts the whole message, header
//! included. UDP carries the robot state (once per 1 ms cycle, `message_id` = robot time in ms) and
//! the host's command for it (echoing the state's `message_id`).
//!
//! What protocol 10 changed, each checked against libfranka-common at 0.21 (`d96c221`) beside
//! 0.9 (`e6aa0fc`):
//! - commands renumbered: GetCartesianLimit, SetFilters and LoadModelLibrary gone, GetRobotModel
//!   (the URDF) added as 11 ([`CommandKind::from_wire`]);
//! - `kCommandRejectedDueToActivatedSafetyFunctions` and, for Move,
//!   `kPreemptedDueToActivatedSafetyFunctions` inserted into the statuses, shifting the later
//!   values of Move, StopMove and AutomaticErrorRecovery ([`MoveStatus`], [`RecoveryStatus`],
//!   [`StopStatus`]; the setters' new status is appended, so theirs keep their numbers);
//! - Move grown from 56 to 113 bytes after its header (the asynchronous generator's flag and 7
//!   maximum velocities) and a `kNone` generator mode;
//! - the state in floats with two accelerometer arrays (2373 → 1377 bytes, [`state`]); the
//!   command one byte longer (`torque_command_finished`, 370 → 371, [`command`]).
//!
//! The Connect request and response are laid out alike on both (`{version u16, udp_port u16}` →
//! `{status u8, version u16}`): a robot answers a client of the other protocol with
//! `kIncompatibleLibraryVersion` and its own version, so a client can try 10 and then 5.

mod bytes;
pub mod command;
pub mod state;

pub use command::RobotCommand;
pub use state::{peek_state, WireState};

use crate::Reflex;
use bytes::Reader;

/// A protocol version of the interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Protocol {
    /// Version 5: the Panda.
    #[default]
    V5,
    /// Version 10: the FR3.
    V10,
}

impl Protocol {
    /// Both, oldest first.
    pub const ALL: [Protocol; 2] = [Protocol::V5, Protocol::V10];

    /// The version number on the wire.
    pub fn version(self) -> u16 {
        match self {
            Protocol::V5 => 5,
            Protocol::V10 => 10,
        }
    }

    /// The protocol of a version number, if it is one of these.
    pub fn of_version(v: u16) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.version() == v)
    }

    /// Bytes of the UDP robot state.
    pub fn state_bytes(self) -> usize {
        match self {
            Protocol::V5 => STATE_BYTES,
            Protocol::V10 => 1377,
        }
    }

    /// Bytes of the UDP robot command.
    pub fn command_bytes(self) -> usize {
        match self {
            Protocol::V5 => COMMAND_BYTES,
            Protocol::V10 => 371,
        }
    }
}

/// The Panda's protocol version (5).
pub const VERSION: u16 = 5;
/// The robot's TCP command port.
pub const COMMAND_PORT: u16 = 1337;
/// Bytes of the command header.
pub const HEADER_BYTES: usize = 12;
/// Bytes of the Panda's UDP robot state.
pub const STATE_BYTES: usize = 2373;
/// Bytes of the Panda's UDP robot command.
pub const COMMAND_BYTES: usize = 370;
/// The larger state of the two protocols (a buffer for either).
pub const MAX_STATE_BYTES: usize = STATE_BYTES;
/// The larger command of the two protocols.
pub const MAX_COMMAND_BYTES: usize = 371;
/// Errors (and reflex reasons) in the state: libfranka's `Errors`, in index order (41 on both).
pub const ERROR_COUNT: usize = 41;

/// TCP commands (what each is; its number depends on the protocol: [`CommandKind::from_wire`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CommandKind {
    /// Open a session: version and the host's UDP port.
    Connect,
    /// Start a motion generator.
    Move,
    /// Stop the running motion.
    StopMove,
    /// Read a virtual wall (protocol 5 only).
    GetCartesianLimit,
    /// Contact and collision thresholds.
    SetCollisionBehavior,
    /// Joint impedance of the internal controller.
    SetJointImpedance,
    /// Cartesian impedance of the internal controller.
    SetCartesianImpedance,
    /// Guiding-mode axes.
    SetGuidingMode,
    /// Stiffness frame.
    SetEeToK,
    /// End-effector frame.
    SetNeToEe,
    /// Payload.
    SetLoad,
    /// Signal filters (protocol 5 only; deprecated on the arm, still accepted).
    SetFilters,
    /// Clear a reflex.
    AutomaticErrorRecovery,
    /// Download the dynamics model library (protocol 5 only).
    LoadModelLibrary,
    /// The robot's URDF (protocol 10 only).
    GetRobotModel,
}

/// Protocol 5's commands in wire order (libfranka-common 0.9's `Command`).
const V5_COMMANDS: [CommandKind; 14] = {
    use CommandKind::*;
    [
        Connect,
        Move,
        StopMove,
        GetCartesianLimit,
        SetCollisionBehavior,
        SetJointImpedance,
        SetCartesianImpedance,
        SetGuidingMode,
        SetEeToK,
        SetNeToEe,
        SetLoad,
        SetFilters,
        AutomaticErrorRecovery,
        LoadModelLibrary,
    ]
};

/// Protocol 10's (libfranka-common 0.21's `Command`).
const V10_COMMANDS: [CommandKind; 12] = {
    use CommandKind::*;
    [
        Connect,
        Move,
        StopMove,
        SetCollisionBehavior,
        SetJointImpedance,
        SetCartesianImpedance,
        SetGuidingMode,
        SetEeToK,
        SetNeToEe,
        SetLoad,
        AutomaticErrorRecovery,
        GetRobotModel,
    ]
};

impl CommandKind {
    fn table(p: Protocol) -> &'static [CommandKind] {
        match p {
            Protocol::V5 => &V5_COMMANDS,
            Protocol::V10 => &V10_COMMANDS,
        }
    }

    /// The command for a wire number of protocol `p`.
    pub fn from_wire(v: u32, p: Protocol) -> Option<Self> {
        Self::table(p).get(v as usize).copied()
    }

    /// Its wire number on protocol `p`, if `p` has it.
    pub fn wire(self, p: Protocol) -> Option<u32> {
        Self::table(p).iter().position(|k| *k == self).map(|i| i as u32)
    }

    /// Size of the request on protocol `p`, header included, as the client sends it (a
    /// GetRobotModel request is its header alone).
    pub fn request_bytes(self, p: Protocol) -> usize {
        use CommandKind::*;
        HEADER_BYTES
            + match self {
                Connect => 4,
                Move if p == Protocol::V10 => MOVE_BYTES_V5 + 1 + 7 * 8,
                Move => MOVE_BYTES_V5,
                StopMove | AutomaticErrorRecovery | GetRobotModel => 0,
                GetCartesianLimit => 4,
                SetCollisionBehavior => (4 * 7 + 4 * 6) * 8,
                SetJointImpedance => 7 * 8,
                SetCartesianImpedance => 6 * 8,
                SetGuidingMode => 7,
                SetEeToK | SetNeToEe => 16 * 8,
                SetLoad => (1 + 3 + 9) * 8,
                SetFilters => 5 * 8,
                LoadModelLibrary => 2,
            }
    }
}

/// Move's body on protocol 5: controller and generator modes and the two deviations.
const MOVE_BYTES_V5: usize = 4 + 4 + 2 * 24;

/// A request header.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Header {
    /// Wire number of the command.
    pub command: u32,
    /// The client's id for the request, echoed by the response.
    pub command_id: u32,
    /// Message size, header included.
    pub size: u32,
}

impl Header {
    /// Reads a header from the first 12 bytes.
    pub fn parse(b: &[u8]) -> Option<Self> {
        let mut r = Reader::new(b.get(..HEADER_BYTES)?);
        Some(Self { command: r.u32(), command_id: r.u32(), size: r.u32() })
    }
}

/// Status of a Connect response.
pub mod connect_status {
    /// Accepted.
    pub const SUCCESS: u8 = 0;
    /// The client's protocol version is not the server's.
    pub const INCOMPATIBLE_LIBRARY_VERSION: u8 = 1;
}

/// Status of a Move response (what it says; [`MoveStatus::wire`] numbers it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MoveStatus {
    /// The motion ended as commanded.
    Success,
    /// The motion generator is running (first response to Move).
    MotionStarted,
    /// Stopped by a StopMove.
    Preempted,
    /// Stopped by the arm's safety functions (protocol 10).
    PreemptedDueToActivatedSafetyFunctions,
    /// Refused by the arm's safety functions (protocol 10).
    CommandRejectedDueToActivatedSafetyFunctions,
    /// Not possible now (a reflex is active, a motion is running).
    CommandNotPossibleRejected,
    /// The start pose is singular.
    StartAtSingularPoseRejected,
    /// A mode the arm (here: the simulation) does not offer.
    InvalidArgumentRejected,
    /// Stopped by a reflex.
    ReflexAborted,
    /// Stopped by the emergency stop.
    EmergencyAborted,
    /// Stopped by an input error.
    InputErrorAborted,
    /// Stopped otherwise.
    Aborted,
}

impl MoveStatus {
    /// The wire value on protocol `p`, if `p` has this status (the two safety ones are
    /// protocol 10's, inserted after `Preempted`).
    pub fn wire(self, p: Protocol) -> Option<u8> {
        use MoveStatus::*;
        let v5 = [
            Success,
            MotionStarted,
            Preempted,
            CommandNotPossibleRejected,
            StartAtSingularPoseRejected,
            InvalidArgumentRejected,
            ReflexAborted,
            EmergencyAborted,
            InputErrorAborted,
            Aborted,
        ];
        let v10 = [
            Success,
            MotionStarted,
            Preempted,
            PreemptedDueToActivatedSafetyFunctions,
            CommandRejectedDueToActivatedSafetyFunctions,
            CommandNotPossibleRejected,
            StartAtSingularPoseRejected,
            InvalidArgumentRejected,
            ReflexAborted,
            EmergencyAborted,
            InputErrorAborted,
            Aborted,
        ];
        let table: &[MoveStatus] = if p == Protocol::V5 { &v5 } else { &v10 };
        table.iter().position(|s| *s == self).map(|i| i as u8)
    }
}

/// Status of a StopMove response.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopStatus {
    /// Stopped (or nothing was moving).
    Success,
    /// Not possible now.
    CommandNotPossibleRejected,
    /// Refused by the arm's safety functions (protocol 10, inserted second).
    CommandRejectedDueToActivatedSafetyFunctions,
}

impl StopStatus {
    /// The wire value on protocol `p`, if `p` has it.
    pub fn wire(self, p: Protocol) -> Option<u8> {
        match (self, p) {
            (StopStatus::Success, _) => Some(0),
            (StopStatus::CommandNotPossibleRejected, _) => Some(1),
            (StopStatus::CommandRejectedDueToActivatedSafetyFunctions, Protocol::V10) => Some(2),
            (StopStatus::CommandRejectedDueToActivatedSafetyFunctions, Protocol::V5) => None,
        }
    }
}

/// Status of an AutomaticErrorRecovery response.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RecoveryStatus {
    /// The reflex is cleared.
    Success,
    /// Not possible now (a motion is running).
    CommandNotPossibleRejected,
    /// Refused by the arm's safety functions (protocol 10, inserted third).
    CommandRejectedDueToActivatedSafetyFunctions,
    /// The arm is outside its joint limits: it must be guided back by hand.
    ManualErrorRecoveryRequiredRejected,
}

impl RecoveryStatus {
    /// The wire value on protocol `p`, if `p` has it.
    pub fn wire(self, p: Protocol) -> Option<u8> {
        use RecoveryStatus::*;
        match (self, p) {
            (Success, _) => Some(0),
            (CommandNotPossibleRejected, _) => Some(1),
            (CommandRejectedDueToActivatedSafetyFunctions, Protocol::V10) => Some(2),
            (CommandRejectedDueToActivatedSafetyFunctions, Protocol::V5) => None,
            (ManualErrorRecoveryRequiredRejected, Protocol::V5) => Some(2),
            (ManualErrorRecoveryRequiredRejected, Protocol::V10) => Some(3),
        }
    }
}

/// Status of setter responses.
pub mod setter_status {
    /// Applied.
    pub const SUCCESS: u8 = 0;
    /// Not while a motion runs.
    pub const COMMAND_NOT_POSSIBLE_REJECTED: u8 = 1;
    /// A value out of range.
    pub const INVALID_ARGUMENT_REJECTED: u8 = 2;
}

/// `MotionGeneratorMode` in the state.
pub mod generator_mode {
    /// No motion generator.
    pub const IDLE: u8 = 0;
    /// Joint positions.
    pub const JOINT_POSITION: u8 = 1;
    /// Joint velocities.
    pub const JOINT_VELOCITY: u8 = 2;
    /// Cartesian pose.
    pub const CARTESIAN_POSITION: u8 = 3;
    /// Cartesian velocity.
    pub const CARTESIAN_VELOCITY: u8 = 4;
}

/// `ControllerMode` in the state.
pub mod controller_mode {
    /// Joint impedance.
    pub const JOINT_IMPEDANCE: u8 = 0;
    /// Cartesian impedance.
    pub const CARTESIAN_IMPEDANCE: u8 = 1;
    /// Torques from the host.
    pub const EXTERNAL_CONTROLLER: u8 = 2;
}

/// `RobotMode` in the state.
pub mod robot_mode {
    /// Ready, no motion.
    pub const IDLE: u8 = 1;
    /// A motion runs.
    pub const MOVE: u8 = 2;
    /// Stopped by a reflex.
    pub const REFLEX: u8 = 4;
}

/// Controller and generator of a Move request (wire numbers of `MoveControllerMode` and
/// `MoveMotionGeneratorMode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MoveRequest {
    /// 0 joint impedance, 1 Cartesian impedance, 2 external controller.
    pub controller_mode: u32,
    /// 0 joint position, 1 joint velocity, 2 Cartesian position, 3 Cartesian velocity, 4 none
    /// (protocol 10: torques alone).
    pub generator_mode: u32,
    /// Protocol 10's asynchronous (low-rate) motion generator; false on 5.
    pub asynchronous: bool,
}

impl MoveRequest {
    /// Reads the request after its header (`body` sized by [`CommandKind::request_bytes`]); a
    /// flag that is neither 0 nor 1 is `None`.
    pub fn parse(body: &[u8], p: Protocol) -> Option<Self> {
        let mut r = Reader::new(body);
        let (controller_mode, generator_mode) = (r.u32(), r.u32());
        let asynchronous = if p == Protocol::V10 {
            let _deviations = r.f64s::<6>();
            r.bool()?
        } else {
            false
        };
        Some(Self { controller_mode, generator_mode, asynchronous })
    }
}

/// libfranka's error index for a reflex of the simulation.
pub fn error_index(r: Reflex) -> usize {
    match r {
        Reflex::JointPositionLimitsViolation => 0,
        Reflex::SelfCollisionAvoidanceViolation => 2,
        Reflex::JointVelocityViolation => 3,
        Reflex::JointReflex => 6,
        Reflex::CartesianReflex => 7,
        Reflex::JointPositionMotionGeneratorStartPoseInvalid => 11,
        Reflex::JointMotionGeneratorPositionLimitsViolation => 12,
        Reflex::JointMotionGeneratorVelocityLimitsViolation => 13,
        Reflex::JointMotionGeneratorVelocityDiscontinuity => 14,
        Reflex::JointMotionGeneratorAccelerationDiscontinuity => 15,
        Reflex::CartesianPositionMotionGeneratorStartPoseInvalid => 16,
        Reflex::CartesianMotionGeneratorVelocityLimitsViolation => 18,
        Reflex::CartesianMotionGeneratorVelocityDiscontinuity => 19,
        Reflex::CartesianMotionGeneratorAccelerationDiscontinuity => 20,
        Reflex::CommunicationConstraintsViolation => 25,
        Reflex::PowerLimitViolation => 26,
        Reflex::CartesianMotionGeneratorJointPositionLimitsViolation => 27,
        Reflex::CartesianMotionGeneratorJointVelocityLimitsViolation => 28,
        // A non-finite joint command never reaches a real arm (libfranka refuses to send it); a
        // non-finite pose is not a valid transformation.
        Reflex::CommandNotFinite => 31,
        Reflex::TauJRangeViolation => 34,
    }
}

/// The reflex of the simulation for a libfranka error index, where there is one.
pub fn reflex_of_error_index(index: usize) -> Option<Reflex> {
    Reflex::ALL.iter().copied().find(|r| error_index(*r) == index)
}

/// Reads the `N` doubles after a header (request bodies).
pub fn body_f64s<const N: usize>(body: &[u8]) -> [f64; N] {
    Reader::new(body).f64s()
}

/// A response of protocol `p`: header (echoing `kind`'s number on `p`), status byte, then
/// `extra` bytes. A kind `p` has no number for is sent as `u32::MAX` (no client waits for it).
pub fn response(kind: CommandKind, p: Protocol, command_id: u32, status: u8, extra: &[u8]) -> Vec<u8> {
    let size = HEADER_BYTES + 1 + extra.len();
    let mut out = Vec::with_capacity(size);
    out.extend_from_slice(&kind.wire(p).unwrap_or(u32::MAX).to_le_bytes());
    out.extend_from_slice(&command_id.to_le_bytes());
    out.extend_from_slice(&(size as u32).to_le_bytes());
    out.push(status);
    out.extend_from_slice(extra);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_reflex_has_its_own_libfranka_index() {
        for r in Reflex::ALL {
            assert_eq!(reflex_of_error_index(error_index(r)), Some(r), "{r}");
            assert!(error_index(r) < ERROR_COUNT);
        }
        assert_eq!(reflex_of_error_index(40), None);
    }

    #[test]
    fn headers_and_request_sizes() {
        let mut b = Vec::new();
        for v in [1u32, 9, 68] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        assert_eq!(Header::parse(&b), Some(Header { command: 1, command_id: 9, size: 68 }));
        let v5 = Protocol::V5;
        assert_eq!(CommandKind::from_wire(1, v5).map(|k| k.request_bytes(v5)), Some(68));
        assert_eq!(CommandKind::SetCollisionBehavior.request_bytes(v5), 428);
        assert_eq!(CommandKind::from_wire(14, v5), None);
        assert_eq!(Header::parse(&b[..11]), None);
        let r = response(CommandKind::Connect, v5, 3, connect_status::SUCCESS, &VERSION.to_le_bytes());
        assert_eq!(r.len(), 15);
        assert_eq!(Header::parse(&r).map(|h| h.size), Some(15));
    }

    #[test]
    fn protocol_10_renumbers_the_commands_and_grows_move() {
        use CommandKind::*;
        let (v5, v10) = (Protocol::V5, Protocol::V10);
        // libfranka-common 0.21: SetCollisionBehavior 3 ... AutomaticErrorRecovery 10, GetRobotModel 11
        assert_eq!(SetCollisionBehavior.wire(v10), Some(3));
        assert_eq!(SetCollisionBehavior.wire(v5), Some(4));
        assert_eq!(AutomaticErrorRecovery.wire(v10), Some(10));
        assert_eq!(AutomaticErrorRecovery.wire(v5), Some(12));
        assert_eq!(GetRobotModel.wire(v10), Some(11));
        for gone in [GetCartesianLimit, SetFilters, LoadModelLibrary] {
            assert_eq!(gone.wire(v10), None, "{gone:?}");
        }
        assert_eq!(GetRobotModel.wire(v5), None);
        assert_eq!(CommandKind::from_wire(11, v10), Some(GetRobotModel));
        assert_eq!(CommandKind::from_wire(11, v5), Some(SetFilters));
        assert_eq!(CommandKind::from_wire(12, v10), None);
        for p in Protocol::ALL {
            for (i, k) in CommandKind::table(p).iter().enumerate() {
                assert_eq!(CommandKind::from_wire(i as u32, p), Some(*k));
                assert_eq!(k.wire(p), Some(i as u32));
            }
        }
        // Move: 113 bytes after the header on 10 (the asynchronous generator and 7 velocities)
        assert_eq!(Move.request_bytes(v10) - HEADER_BYTES, 113);
        assert_eq!(Move.request_bytes(v5) - HEADER_BYTES, 56);
        assert_eq!(GetRobotModel.request_bytes(v10), HEADER_BYTES);
        assert_eq!(response(GetRobotModel, v10, 7, 0, b"<robot/>")[..4], 11u32.to_le_bytes());
    }

    #[test]
    fn protocol_10_shifts_the_statuses_after_its_safety_ones() {
        let (v5, v10) = (Protocol::V5, Protocol::V10);
        assert_eq!(MoveStatus::MotionStarted.wire(v5), Some(1));
        assert_eq!(MoveStatus::MotionStarted.wire(v10), Some(1));
        assert_eq!(MoveStatus::CommandNotPossibleRejected.wire(v5), Some(3));
        assert_eq!(MoveStatus::CommandNotPossibleRejected.wire(v10), Some(5));
        assert_eq!(MoveStatus::ReflexAborted.wire(v5), Some(6));
        assert_eq!(MoveStatus::ReflexAborted.wire(v10), Some(8));
        assert_eq!(MoveStatus::Aborted.wire(v10), Some(11));
        assert_eq!(MoveStatus::PreemptedDueToActivatedSafetyFunctions.wire(v5), None);
        assert_eq!(RecoveryStatus::ManualErrorRecoveryRequiredRejected.wire(v5), Some(2));
        assert_eq!(RecoveryStatus::ManualErrorRecoveryRequiredRejected.wire(v10), Some(3));
        assert_eq!(StopStatus::CommandRejectedDueToActivatedSafetyFunctions.wire(v10), Some(2));
        assert_eq!(Protocol::of_version(10), Some(v10));
        assert_eq!(Protocol::of_version(4), None);
        assert_eq!(
            (v5.state_bytes(), v10.state_bytes(), v5.command_bytes(), v10.command_bytes()),
            (2373, 1377, 370, 371)
        );
    }
}
