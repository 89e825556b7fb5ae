//! The byte layout of FCI protocol version 5 (Panda system 4.2.1 and later), as libfranka and
//! libfranka-rs 0.9 put it on the wire: little-endian, packed, fixed-size messages.
//!
//! TCP (port 1337) carries requests and responses, each starting with a 12-byte header
//! `{command: u32, command_id: u32, size: u32}` whose `size` counts the whole message, header
//! included. UDP carries the robot state (2373 bytes, once per 1 ms cycle, `message_id` = robot
//! time in ms) and the host's command for it (370 bytes, echoing the state's `message_id`).

use crate::Reflex;

/// The protocol version this server speaks.
pub const VERSION: u16 = 5;
/// The robot's TCP command port.
pub const COMMAND_PORT: u16 = 1337;
/// Bytes of the command header.
pub const HEADER_BYTES: usize = 12;
/// Bytes of the UDP robot state.
pub const STATE_BYTES: usize = 2373;
/// Bytes of the UDP robot command.
pub const COMMAND_BYTES: usize = 370;
/// Offset of `q_d` in the state: after `message_id`, six 4x4 frames, 26 doubles of end effector
/// and load, 4 of elbow, `tau_J`, `tau_J_d`, `dtau_J` and `q`.
const Q_D_AT: usize = 8 + 6 * 128 + 26 * 8 + 4 * 8 + 4 * 56;
/// Errors (and reflex reasons) in the state: libfranka's `Errors`, in index order.
pub const ERROR_COUNT: usize = 41;

/// TCP commands, numbered as on the wire.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u32)]
pub enum CommandKind {
    /// Open a session: version and the host's UDP port.
    Connect = 0,
    /// Start a motion generator.
    Move = 1,
    /// Stop the running motion.
    StopMove = 2,
    /// Read a virtual wall.
    GetCartesianLimit = 3,
    /// Contact and collision thresholds.
    SetCollisionBehavior = 4,
    /// Joint impedance of the internal controller.
    SetJointImpedance = 5,
    /// Cartesian impedance of the internal controller.
    SetCartesianImpedance = 6,
    /// Guiding-mode axes.
    SetGuidingMode = 7,
    /// Stiffness frame.
    SetEeToK = 8,
    /// End-effector frame.
    SetNeToEe = 9,
    /// Payload.
    SetLoad = 10,
    /// Signal filters (deprecated on the arm, still accepted).
    SetFilters = 11,
    /// Clear a reflex.
    AutomaticErrorRecovery = 12,
    /// Download the dynamics model library.
    LoadModelLibrary = 13,
}

impl CommandKind {
    /// The command for a wire number.
    pub fn from_wire(v: u32) -> Option<Self> {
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
        .get(v as usize)
        .copied()
    }

    /// Size of the request, header included, as the client sends it.
    pub fn request_bytes(self) -> usize {
        use CommandKind::*;
        HEADER_BYTES
            + match self {
                Connect => 4,
                Move => 4 + 4 + 2 * 24,
                StopMove | AutomaticErrorRecovery => 0,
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

/// Status of a Move response.
pub mod move_status {
    /// The motion ended as commanded.
    pub const SUCCESS: u8 = 0;
    /// The motion generator is running (first response to Move).
    pub const MOTION_STARTED: u8 = 1;
    /// Stopped by a StopMove.
    pub const PREEMPTED: u8 = 2;
    /// Not possible now (a reflex is active, a motion is running).
    pub const COMMAND_NOT_POSSIBLE_REJECTED: u8 = 3;
    /// A mode the arm (here: the simulation) does not offer.
    pub const INVALID_ARGUMENT_REJECTED: u8 = 5;
    /// Stopped by a reflex.
    pub const REFLEX_ABORTED: u8 = 6;
}

/// Status of a StopMove response.
pub mod stop_status {
    /// Stopped (or nothing was moving).
    pub const SUCCESS: u8 = 0;
}

/// Status of an AutomaticErrorRecovery response.
pub mod recovery_status {
    /// The reflex is cleared.
    pub const SUCCESS: u8 = 0;
    /// Not possible now (a motion is running).
    pub const COMMAND_NOT_POSSIBLE_REJECTED: u8 = 1;
    /// The arm is outside its joint limits: it must be guided back by hand.
    pub const MANUAL_ERROR_RECOVERY_REQUIRED_REJECTED: u8 = 2;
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
    /// 0 joint position, 1 joint velocity, 2 Cartesian position, 3 Cartesian velocity.
    pub generator_mode: u32,
}

impl MoveRequest {
    /// Reads the request after its header.
    pub fn parse(body: &[u8]) -> Self {
        let mut r = Reader::new(body);
        Self { controller_mode: r.u32(), generator_mode: r.u32() }
    }
}

/// The host's UDP command for one cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotCommand {
    /// The `message_id` of the state this answers.
    pub message_id: u64,
    /// Commanded joint angles, rad.
    pub q_c: [f64; 7],
    /// Commanded joint velocities, rad/s.
    pub dq_c: [f64; 7],
    /// Commanded `O_T_EE`, column-major.
    pub o_t_ee_c: [f64; 16],
    /// Whether this is the motion's last command.
    pub motion_finished: bool,
}

impl RobotCommand {
    /// Reads a datagram; `None` unless it is exactly one command with valid booleans.
    pub fn parse(b: &[u8]) -> Option<Self> {
        if b.len() != COMMAND_BYTES {
            return None;
        }
        let mut r = Reader::new(b);
        let message_id = r.u64();
        let q_c = r.f64s::<7>();
        let dq_c = r.f64s::<7>();
        let o_t_ee_c = r.f64s::<16>();
        let _o_dp_ee_c = r.f64s::<6>();
        let _elbow_c = r.f64s::<2>();
        let _valid_elbow = r.bool()?;
        let motion_finished = r.bool()?;
        Some(Self { message_id, q_c, dq_c, o_t_ee_c, motion_finished })
    }

    /// Writes the datagram (what a client sends; used by tests of the server).
    pub fn encode(&self) -> [u8; COMMAND_BYTES] {
        let mut out = [0u8; COMMAND_BYTES];
        let mut w = Writer::new(&mut out);
        w.u64(self.message_id);
        w.f64s(&self.q_c);
        w.f64s(&self.dq_c);
        w.f64s(&self.o_t_ee_c);
        w.f64s(&[0.0; 6 + 2]);
        w.u8(0);
        w.u8(u8::from(self.motion_finished));
        out
    }
}

/// The part of the robot state the simulation fills; the rest goes out as zeros.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WireState {
    /// Robot time, ms.
    pub message_id: u64,
    /// Measured `O_T_EE`.
    pub o_t_ee: [f64; 16],
    /// `O_T_EE` of the desired joint angles.
    pub o_t_ee_d: [f64; 16],
    /// Last commanded `O_T_EE`.
    pub o_t_ee_c: [f64; 16],
    /// Last commanded end-effector twist, and its rate.
    pub o_dp_ee_c: [[f64; 6]; 2],
    /// Measured link-side torques, Nm.
    pub tau_j: [f64; 7],
    /// Measured joint angles, rad.
    pub q: [f64; 7],
    /// Desired joint angles (the last accepted command), rad.
    pub q_d: [f64; 7],
    /// Measured joint velocities, rad/s.
    pub dq: [f64; 7],
    /// Desired joint velocities, rad/s.
    pub dq_d: [f64; 7],
    /// Desired joint accelerations, rad/s^2.
    pub ddq_d: [f64; 7],
    /// Estimated external torques, Nm.
    pub tau_ext: [f64; 7],
    /// Joints whose external torque is above the contact threshold.
    pub joint_contact: [bool; 7],
    /// Joints whose external torque is above the collision threshold.
    pub joint_collision: [bool; 7],
    /// `MotionGeneratorMode`.
    pub generator_mode: u8,
    /// `ControllerMode`.
    pub controller_mode: u8,
    /// Errors active now, by libfranka index.
    pub errors: [bool; ERROR_COUNT],
    /// Errors that stopped the last motion, by libfranka index.
    pub reflex_reason: [bool; ERROR_COUNT],
    /// `RobotMode`.
    pub robot_mode: u8,
    /// Share of the last 100 cycles whose command arrived.
    pub control_command_success_rate: f64,
}

const IDENTITY: [f64; 16] = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];

impl WireState {
    /// Writes the datagram.
    pub fn encode(&self, out: &mut [u8; STATE_BYTES]) {
        let mut w = Writer::new(out);
        w.u64(self.message_id);
        w.f64s(&self.o_t_ee);
        w.f64s(&self.o_t_ee_d);
        for _ in 0..4 {
            w.f64s(&IDENTITY); // F_T_EE, EE_T_K, F_T_NE, NE_T_EE
        }
        w.f64s(&[0.0; 1 + 9 + 3 + 1 + 9 + 3]); // end effector and load: none
        w.f64s(&[self.q[2], -1.0]); // elbow: joint 3 and the sign of joint 4
        w.f64s(&[self.q_d[2], -1.0]);
        w.f64s(&self.tau_j);
        w.f64s(&self.tau_j); // tau_J_d: gravity-compensated, the controller tracks the measurement
        w.f64s(&[0.0; 7]); // dtau_J
        w.f64s(&self.q);
        w.f64s(&self.q_d);
        w.f64s(&self.dq);
        w.f64s(&self.dq_d);
        w.f64s(&self.ddq_d);
        w.flags(&self.joint_contact);
        w.f64s(&[0.0; 6]);
        w.flags(&self.joint_collision);
        w.f64s(&[0.0; 6]);
        w.f64s(&self.tau_ext);
        w.f64s(&[0.0; 6 + 6 + 6 + 3]); // O_F_ext_hat_K, K_F_ext_hat_K, O_dP_EE_d, O_ddP_O
        w.f64s(&[self.q_d[2], -1.0, 0.0, 0.0, 0.0, 0.0]); // elbow_c, delbow_c, ddelbow_c
        w.f64s(&self.o_t_ee_c);
        w.f64s(&self.o_dp_ee_c[0]);
        w.f64s(&self.o_dp_ee_c[1]);
        w.f64s(&self.q); // theta: motor side = link side (rigid joints)
        w.f64s(&self.dq);
        w.u8(self.generator_mode);
        w.u8(self.controller_mode);
        for b in self.errors.iter().chain(self.reflex_reason.iter()) {
            w.u8(u8::from(*b));
        }
        w.u8(self.robot_mode);
        w.f64(self.control_command_success_rate);
        debug_assert_eq!(w.at, STATE_BYTES);
    }
}

/// `message_id` and desired joint angles `q_d` of a state datagram (what a minimal client needs to
/// answer it); `None` for a datagram of another size.
pub fn peek_state(b: &[u8]) -> Option<(u64, [f64; 7])> {
    if b.len() != STATE_BYTES {
        return None;
    }
    let mut r = Reader::new(&b[Q_D_AT..]);
    Some((u64::from_le_bytes(b[..8].try_into().ok()?), r.f64s::<7>()))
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

/// Reads little-endian values from a slice the caller has sized (reads past the end give 0).
struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn new(b: &'a [u8]) -> Self {
        Self { b, at: 0 }
    }
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0u8; N];
        if let Some(s) = self.b.get(self.at..self.at + N) {
            out.copy_from_slice(s);
        }
        self.at += N;
        out
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    fn f64s<const N: usize>(&mut self) -> [f64; N] {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = f64::from_le_bytes(self.take());
        }
        out
    }
    fn bool(&mut self) -> Option<bool> {
        match self.take::<1>()[0] {
            0 => Some(false),
            1 => Some(true),
            _ => None,
        }
    }
}

/// Reads the `N` doubles after a header (request bodies).
pub fn body_f64s<const N: usize>(body: &[u8]) -> [f64; N] {
    Reader::new(body).f64s()
}

/// Writes little-endian values into a buffer of exactly the message's size.
struct Writer<'a> {
    b: &'a mut [u8],
    at: usize,
}

impl<'a> Writer<'a> {
    fn new(b: &'a mut [u8]) -> Self {
        Self { b, at: 0 }
    }
    fn put(&mut self, bytes: &[u8]) {
        self.b[self.at..self.at + bytes.len()].copy_from_slice(bytes);
        self.at += bytes.len();
    }
    fn u8(&mut self, v: u8) {
        self.put(&[v]);
    }
    fn u64(&mut self, v: u64) {
        self.put(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.put(&v.to_le_bytes());
    }
    fn f64s(&mut self, v: &[f64]) {
        for x in v {
            self.f64(*x);
        }
    }
    fn flags(&mut self, v: &[bool; 7]) {
        for b in v {
            self.f64(if *b { 1.0 } else { 0.0 });
        }
    }
}

/// A response: header, status byte, then `extra` bytes.
pub fn response(kind: CommandKind, command_id: u32, status: u8, extra: &[u8]) -> Vec<u8> {
    let size = HEADER_BYTES + 1 + extra.len();
    let mut out = Vec::with_capacity(size);
    out.extend_from_slice(&(kind as u32).to_le_bytes());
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
    fn the_state_is_laid_out_as_libfranka_reads_it() {
        let mut s = WireState {
            message_id: 0x0102_0304_0506_0708,
            o_t_ee: [0.0; 16],
            o_t_ee_d: [0.0; 16],
            o_t_ee_c: [0.0; 16],
            o_dp_ee_c: [[0.0; 6]; 2],
            tau_j: [0.0; 7],
            q: [0.0; 7],
            q_d: [0.0; 7],
            dq: [0.0; 7],
            dq_d: [0.0; 7],
            ddq_d: [0.0; 7],
            tau_ext: [0.0; 7],
            joint_contact: [false; 7],
            joint_collision: [false; 7],
            generator_mode: generator_mode::JOINT_POSITION,
            controller_mode: controller_mode::JOINT_IMPEDANCE,
            errors: [false; ERROR_COUNT],
            reflex_reason: [false; ERROR_COUNT],
            robot_mode: robot_mode::MOVE,
            control_command_success_rate: 0.5,
        };
        s.q[0] = 1.5;
        s.reflex_reason[25] = true;
        let mut b = [0u8; STATE_BYTES];
        s.encode(&mut b);
        assert_eq!(&b[..8], &0x0102_0304_0506_0708u64.to_le_bytes());
        let q_at = Q_D_AT - 56;
        assert_eq!(f64::from_le_bytes(b[q_at..q_at + 8].try_into().expect("8 bytes")), 1.5);
        let modes_at = STATE_BYTES - 8 - 1 - 2 * ERROR_COUNT - 2;
        assert_eq!(b[modes_at], generator_mode::JOINT_POSITION);
        assert_eq!(b[modes_at + 2 + ERROR_COUNT + 25], 1);
        assert_eq!(b[STATE_BYTES - 9], robot_mode::MOVE);
        assert_eq!(f64::from_le_bytes(b[STATE_BYTES - 8..].try_into().expect("8 bytes")), 0.5);
        s.q_d[6] = -0.25;
        s.encode(&mut b);
        assert_eq!(peek_state(&b).map(|(id, q_d)| (id, q_d[6])), Some((0x0102_0304_0506_0708, -0.25)));
        assert_eq!(peek_state(&b[1..]), None);
    }

    #[test]
    fn commands_round_trip_and_bad_datagrams_are_refused() {
        let c = RobotCommand {
            message_id: 42,
            q_c: [0.1, 0.2, 0.3, -1.0, 0.5, 1.6, 0.7],
            dq_c: [0.0; 7],
            o_t_ee_c: IDENTITY,
            motion_finished: true,
        };
        let b = c.encode();
        assert_eq!(RobotCommand::parse(&b), Some(c));
        assert_eq!(RobotCommand::parse(&b[..COMMAND_BYTES - 1]), None);
        let mut bad = b;
        bad[COMMAND_BYTES - 1 - 56] = 7; // motion_finished is neither 0 nor 1
        assert_eq!(RobotCommand::parse(&bad), None);
    }

    #[test]
    fn headers_and_request_sizes() {
        let mut b = Vec::new();
        for v in [1u32, 9, 68] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        assert_eq!(Header::parse(&b), Some(Header { command: 1, command_id: 9, size: 68 }));
        assert_eq!(CommandKind::from_wire(1).map(CommandKind::request_bytes), Some(68));
        assert_eq!(CommandKind::SetCollisionBehavior.request_bytes(), 428);
        assert_eq!(CommandKind::from_wire(14), None);
        assert_eq!(Header::parse(&b[..11]), None);
        let r = response(CommandKind::Connect, 3, connect_status::SUCCESS, &VERSION.to_le_bytes());
        assert_eq!(r.len(), 15);
        assert_eq!(Header::parse(&r).map(|h| h.size), Some(15));
    }
}
