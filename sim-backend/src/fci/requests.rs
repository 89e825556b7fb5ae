//! The TCP side of the simulated robot: one request in, one response out, against the robot's
//! settings and motion state. Nothing here touches sockets.

use crate::world::SimPanda;
use franka_facts::fci_wire::{
    self as wire, body_f64s, CommandKind, Header, MoveRequest, MoveStatus, Protocol, RecoveryStatus, StopStatus,
};

/// The motion the host started with Move.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Generator {
    /// Joint-position motion generator.
    JointPosition,
    /// Cartesian-pose motion generator.
    CartesianPose,
}

/// A running motion: its generator and the id of the Move request, which gets the final response.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Motion {
    /// Generator.
    pub generator: Generator,
    /// `command_id` of the Move request.
    pub move_id: u32,
    /// Controller (`wire::controller_mode`).
    pub controller: u8,
}

/// Settings the host has made, as the robot holds them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotSettings {
    /// Contact thresholds per joint (nominal), Nm.
    pub lower_torque_nm: [f64; 7],
    /// Collision thresholds per joint (nominal), Nm: above it the arm stops with `joint_reflex`.
    pub upper_torque_nm: [f64; 7],
    /// Joint impedance, Nm/rad.
    pub joint_impedance: [f64; 7],
    /// Cartesian impedance, N/m and Nm/rad.
    pub cartesian_impedance: [f64; 6],
    /// Setter requests accepted.
    pub setters_accepted: u32,
}

impl Default for RobotSettings {
    fn default() -> Self {
        // libfranka's `setDefaultBehavior` values.
        Self {
            lower_torque_nm: [10.0; 7],
            upper_torque_nm: [20.0; 7],
            joint_impedance: [3000.0, 3000.0, 3000.0, 2500.0, 2500.0, 2000.0, 2000.0],
            cartesian_impedance: [3000.0, 3000.0, 3000.0, 300.0, 300.0, 300.0],
            setters_accepted: 0,
        }
    }
}

/// What handling a request asks of the server besides sending `reply`.
#[derive(Debug, Clone, PartialEq)]
pub enum Effect {
    /// Nothing more.
    None,
    /// Close the connection after the reply (wrong version, protocol error).
    Close,
    /// A motion was stopped by StopMove: send the Move response `PREEMPTED` too.
    Preempted(Motion),
}

/// The reply to one request and what follows from it.
#[derive(Debug, Clone, PartialEq)]
pub struct Handled {
    /// Bytes to send, if any.
    pub reply: Option<Vec<u8>>,
    /// Follow-up.
    pub effect: Effect,
}

fn reply(kind: CommandKind, p: Protocol, id: u32, status: u8) -> Handled {
    Handled { reply: Some(wire::response(kind, p, id, status, &[])), effect: Effect::None }
}

/// A status's wire value on `p`, for the statuses every protocol has (the ones this robot
/// sends); `u8::MAX` for another, which no client would take for success.
pub fn status_on(v: Option<u8>) -> u8 {
    v.unwrap_or(u8::MAX)
}

/// A Move response (the first, or the motion's end) of protocol `p`.
pub fn move_response(p: Protocol, id: u32, s: MoveStatus) -> Vec<u8> {
    wire::response(CommandKind::Move, p, id, status_on(s.wire(p)), &[])
}

fn valid(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite() && *v >= 0.0)
}

/// A setter of non-negative values: validated, stored, answered.
fn set<const N: usize>(
    robot: &mut Robot<'_>,
    kind: CommandKind,
    id: u32,
    v: [f64; N],
    store: impl FnOnce(&mut RobotSettings, [f64; N]),
) -> Handled {
    if !valid(&v) {
        return reply(kind, robot.protocol, id, wire::setter_status::INVALID_ARGUMENT_REJECTED);
    }
    store(robot.settings, v);
    robot.settings.setters_accepted += 1;
    reply(kind, robot.protocol, id, wire::setter_status::SUCCESS)
}

/// What the next request of a connection's byte stream is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Framed {
    /// Not all of it has arrived.
    Incomplete,
    /// A size no request has: the connection is closed (a protocol error).
    Bad,
    /// One whole request (its header and all its bytes, header included), taken off the stream.
    Request(Header, Vec<u8>),
}

/// Takes the next whole request off `inbox` (what a client sent on the TCP connection).
pub fn next_request(inbox: &mut Vec<u8>) -> Framed {
    let Some(h) = Header::parse(inbox) else { return Framed::Incomplete };
    let size = h.size as usize;
    if !(wire::HEADER_BYTES..=4096).contains(&size) {
        return Framed::Bad;
    }
    if inbox.len() < size {
        return Framed::Incomplete;
    }
    Framed::Request(h, inbox.drain(..size).collect())
}

/// Robot-side state the requests act on.
#[derive(Debug)]
pub struct Robot<'a> {
    /// The arm.
    pub arm: &'a mut SimPanda,
    /// The running motion.
    pub motion: &'a mut Option<Motion>,
    /// Settings.
    pub settings: &'a mut RobotSettings,
    /// The protocol the robot speaks.
    pub protocol: Protocol,
    /// Whether Connect has been handled on this connection.
    pub connected: &'a mut bool,
}

/// Handles one complete request (`msg` holds exactly `header.size` bytes). A request the robot
/// cannot parse closes the connection, as the arm does.
pub fn handle(robot: &mut Robot<'_>, header: &Header, msg: &[u8]) -> Handled {
    let close = Handled { reply: None, effect: Effect::Close };
    let p = robot.protocol;
    // Connect is command 0 of the same layout on every protocol: a client of another one is
    // answered (with this robot's version), not dropped
    let Some(kind) = CommandKind::from_wire(header.command, p) else { return close };
    if msg.len() != kind.request_bytes(p) || (kind == CommandKind::Connect) == *robot.connected {
        return close;
    }
    let id = header.command_id;
    let body = &msg[wire::HEADER_BYTES..];
    let moving = robot.motion.is_some();
    use CommandKind::*;
    match kind {
        Connect => {
            let version = u16::from_le_bytes([body[0], body[1]]);
            let ok = version == p.version();
            let status =
                if ok { wire::connect_status::SUCCESS } else { wire::connect_status::INCOMPATIBLE_LIBRARY_VERSION };
            *robot.connected = ok;
            Handled {
                reply: Some(wire::response(Connect, p, id, status, &p.version().to_le_bytes())),
                effect: if ok { Effect::None } else { Effect::Close },
            }
        }
        Move => start_move(robot, id, body, moving),
        StopMove => {
            let stopped = robot.motion.take();
            let mut h = reply(StopMove, p, id, status_on(StopStatus::Success.wire(p)));
            if let Some(m) = stopped {
                robot.arm.step(Some(&crate::world::Command::Idle));
                h.effect = Effect::Preempted(m);
            }
            h
        }
        AutomaticErrorRecovery => {
            let status = if moving {
                RecoveryStatus::CommandNotPossibleRejected
            } else if robot.arm.recover().is_ok() {
                RecoveryStatus::Success
            } else {
                RecoveryStatus::ManualErrorRecoveryRequiredRejected
            };
            reply(AutomaticErrorRecovery, p, id, status_on(status.wire(p)))
        }
        GetCartesianLimit => Handled {
            // no virtual walls are configured: the id is not one
            reply: Some(wire::response(
                GetCartesianLimit,
                p,
                id,
                wire::setter_status::INVALID_ARGUMENT_REJECTED,
                &[0u8; 24 + 128 + 1],
            )),
            effect: Effect::None,
        },
        LoadModelLibrary => reply(LoadModelLibrary, p, id, 1), // the simulation ships no model library
        GetRobotModel => Handled {
            // the arm's own description, as an FR3 serves it (libfranka 0.21 reads its joints'
            // limits and position-based velocity limits from it)
            reply: Some(wire::response(
                GetRobotModel,
                p,
                id,
                wire::setter_status::SUCCESS,
                franka_facts::model::kinematic_urdf(robot.arm.config().model).as_bytes(),
            )),
            effect: Effect::None,
        },
        _ if moving => reply(kind, p, id, wire::setter_status::COMMAND_NOT_POSSIBLE_REJECTED),
        SetCollisionBehavior => set_collision_behavior(robot, id, body),
        SetJointImpedance => set(robot, kind, id, body_f64s::<7>(body), |s, v| s.joint_impedance = v),
        SetCartesianImpedance => set(robot, kind, id, body_f64s::<6>(body), |s, v| s.cartesian_impedance = v),
        SetGuidingMode | SetEeToK | SetNeToEe | SetLoad | SetFilters => {
            robot.settings.setters_accepted += 1;
            reply(kind, p, id, wire::setter_status::SUCCESS)
        }
    }
}

/// Move: a joint-position or Cartesian-pose generator under the joint-impedance or Cartesian
/// controller starts, if the arm is still and has no reflex; anything else (velocity generators,
/// torques alone, protocol 10's asynchronous generator) is rejected. A Move whose flag is not a
/// boolean closes the connection.
fn start_move(robot: &mut Robot<'_>, id: u32, body: &[u8], moving: bool) -> Handled {
    let p = robot.protocol;
    let Some(m) = MoveRequest::parse(body, p) else { return Handled { reply: None, effect: Effect::Close } };
    let generator = match m.generator_mode {
        0 => Some(Generator::JointPosition),
        2 => Some(Generator::CartesianPose),
        _ => None, // velocity generators are not simulated
    };
    match generator {
        Some(generator)
            if !moving && !m.asynchronous && robot.arm.state().reflex.is_none() && m.controller_mode <= 1 =>
        {
            *robot.motion = Some(Motion { generator, move_id: id, controller: m.controller_mode as u8 });
            Handled { reply: Some(move_response(p, id, MoveStatus::MotionStarted)), effect: Effect::None }
        }
        _ => {
            Handled { reply: Some(move_response(p, id, MoveStatus::CommandNotPossibleRejected)), effect: Effect::None }
        }
    }
}

/// SetCollisionBehavior: 52 thresholds, finite, each lower at most its upper; the torque ones
/// kept for the arm's reflexes.
fn set_collision_behavior(robot: &mut Robot<'_>, id: u32, body: &[u8]) -> Handled {
    let v = body_f64s::<52>(body);
    let (lower, upper) = (&v[14..21], &v[21..28]);
    let ordered = v[..28].chunks(14).all(|c| c[..7].iter().zip(&c[7..]).all(|(lo, up)| lo <= up))
        && v[28..].chunks(12).all(|c| c[..6].iter().zip(&c[6..]).all(|(lo, up)| lo <= up));
    if !(valid(&v) && ordered) {
        return reply(
            CommandKind::SetCollisionBehavior,
            robot.protocol,
            id,
            wire::setter_status::INVALID_ARGUMENT_REJECTED,
        );
    }
    robot.settings.lower_torque_nm.copy_from_slice(lower);
    robot.settings.upper_torque_nm.copy_from_slice(upper);
    robot.settings.setters_accepted += 1;
    reply(CommandKind::SetCollisionBehavior, robot.protocol, id, wire::setter_status::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::SimConfig;

    fn request(kind: CommandKind, id: u32, body: &[u8]) -> (Header, Vec<u8>) {
        request_on(Protocol::V5, kind, id, body)
    }

    fn request_on(p: Protocol, kind: CommandKind, id: u32, body: &[u8]) -> (Header, Vec<u8>) {
        let size = (wire::HEADER_BYTES + body.len()) as u32;
        let mut m = Vec::new();
        for v in [kind.wire(p).expect("a command of the protocol"), id, size] {
            m.extend_from_slice(&v.to_le_bytes());
        }
        m.extend_from_slice(body);
        (Header::parse(&m).expect("a header"), m)
    }

    fn f64_body(v: &[f64]) -> Vec<u8> {
        v.iter().flat_map(|x| x.to_le_bytes()).collect()
    }

    struct Fixture {
        arm: SimPanda,
        motion: Option<Motion>,
        settings: RobotSettings,
        connected: bool,
        protocol: Protocol,
    }

    impl Fixture {
        fn new() -> Self {
            Self::of(franka_facts::model::RobotModel::Panda)
        }
        fn of(model: franka_facts::model::RobotModel) -> Self {
            Self {
                arm: SimPanda::new(SimConfig { model, ..SimConfig::default() }),
                motion: None,
                settings: RobotSettings::default(),
                connected: false,
                protocol: model.protocol(),
            }
        }
        fn send(&mut self, kind: CommandKind, id: u32, body: &[u8]) -> Handled {
            let (h, m) = request_on(self.protocol, kind, id, body);
            self.handle(&h, &m)
        }
        fn handle(&mut self, h: &Header, m: &[u8]) -> Handled {
            let mut r = Robot {
                arm: &mut self.arm,
                motion: &mut self.motion,
                settings: &mut self.settings,
                protocol: self.protocol,
                connected: &mut self.connected,
            };
            handle(&mut r, h, m)
        }
    }

    fn mv(s: MoveStatus) -> u8 {
        status_on(s.wire(Protocol::V5))
    }

    fn status(h: &Handled) -> u8 {
        h.reply.as_ref().expect("a reply")[wire::HEADER_BYTES]
    }

    #[test]
    fn connect_checks_the_version_and_must_come_first() {
        let mut f = Fixture::new();
        assert_eq!(f.send(CommandKind::StopMove, 0, &[]).effect, Effect::Close);
        let h = f.send(CommandKind::Connect, 1, &[4, 0, 0x39, 0x30]);
        assert_eq!(status(&h), wire::connect_status::INCOMPATIBLE_LIBRARY_VERSION);
        assert_eq!(h.effect, Effect::Close);
        let h = f.send(CommandKind::Connect, 2, &[5, 0, 0x39, 0x30]);
        assert_eq!(status(&h), wire::connect_status::SUCCESS);
        assert_eq!(&h.reply.expect("a reply")[13..], &5u16.to_le_bytes());
        assert_eq!(f.send(CommandKind::Connect, 3, &[5, 0, 0, 0]).effect, Effect::Close);
    }

    #[test]
    fn moves_setters_and_recovery_follow_the_robot_mode() {
        let mut f = Fixture::new();
        f.send(CommandKind::Connect, 1, &[5, 0, 0, 0]);
        let joint_move = [0u32.to_le_bytes(), 0u32.to_le_bytes()].concat();
        let body = [joint_move.clone(), vec![0; 48]].concat();
        assert_eq!(status(&f.send(CommandKind::Move, 2, &body)), mv(MoveStatus::MotionStarted));
        assert_eq!(f.motion.map(|m| m.move_id), Some(2));
        // a second motion, or a setter, while one runs
        assert_eq!(status(&f.send(CommandKind::Move, 3, &body)), mv(MoveStatus::CommandNotPossibleRejected));
        let k = f64_body(&[1000.0; 7]);
        assert_eq!(
            status(&f.send(CommandKind::SetJointImpedance, 4, &k)),
            wire::setter_status::COMMAND_NOT_POSSIBLE_REJECTED
        );
        let h = f.send(CommandKind::StopMove, 5, &[]);
        assert_eq!(status(&h), 0);
        assert!(matches!(h.effect, Effect::Preempted(m) if m.move_id == 2));
        assert_eq!(status(&f.send(CommandKind::SetJointImpedance, 6, &k)), wire::setter_status::SUCCESS);
        assert_eq!(f.settings.joint_impedance, [1000.0; 7]);
        let bad = f64_body(&[f64::NAN; 7]);
        assert_eq!(
            status(&f.send(CommandKind::SetJointImpedance, 7, &bad)),
            wire::setter_status::INVALID_ARGUMENT_REJECTED
        );
        // a reflex refuses motions until recovered
        f.arm.inject_reflex(franka_facts::Reflex::CartesianReflex);
        assert_eq!(status(&f.send(CommandKind::Move, 8, &body)), mv(MoveStatus::CommandNotPossibleRejected));
        assert_eq!(status(&f.send(CommandKind::AutomaticErrorRecovery, 9, &[])), 0);
        assert_eq!(status(&f.send(CommandKind::Move, 10, &body)), mv(MoveStatus::MotionStarted));
        // torque control and velocity generators are not simulated
        f.motion = None;
        let external = [[2u32.to_le_bytes(), 0u32.to_le_bytes()].concat(), vec![0; 48]].concat();
        assert_eq!(status(&f.send(CommandKind::Move, 11, &external)), mv(MoveStatus::CommandNotPossibleRejected));
    }

    #[test]
    fn collision_thresholds_must_be_ordered() {
        let mut f = Fixture::new();
        f.send(CommandKind::Connect, 1, &[5, 0, 0, 0]);
        let mut v = vec![10.0; 14];
        v.extend([5.0; 7]); // lower nominal
        v.extend([8.0; 7]); // upper nominal
        v.extend([10.0; 24]);
        assert_eq!(status(&f.send(CommandKind::SetCollisionBehavior, 2, &f64_body(&v))), 0);
        assert_eq!(f.settings.upper_torque_nm, [8.0; 7]);
        v[14] = 9.0; // lower above upper
        assert_eq!(
            status(&f.send(CommandKind::SetCollisionBehavior, 3, &f64_body(&v))),
            wire::setter_status::INVALID_ARGUMENT_REJECTED
        );
        // a message whose size does not match its command closes the connection
        assert_eq!(f.send(CommandKind::SetCollisionBehavior, 4, &[0; 8]).effect, Effect::Close);
    }

    #[test]
    fn an_fr3_speaks_protocol_10_and_tells_a_panda_client_its_version() {
        use franka_facts::model::RobotModel;
        let mut f = Fixture::of(RobotModel::Fr3);
        // a libfranka 0.9 client (version 5) is answered with the FR3's version and let go
        let h = f.send(CommandKind::Connect, 1, &[5, 0, 0x39, 0x30]);
        assert_eq!(status(&h), wire::connect_status::INCOMPATIBLE_LIBRARY_VERSION);
        assert_eq!(&h.reply.as_ref().expect("a reply")[13..], &10u16.to_le_bytes());
        assert_eq!(h.effect, Effect::Close);
        let h = f.send(CommandKind::Connect, 2, &[10, 0, 0x39, 0x30]);
        assert_eq!(status(&h), wire::connect_status::SUCCESS);
        // the URDF, with every joint's position-based velocity limits
        let h = f.send(CommandKind::GetRobotModel, 3, &[]);
        let reply = h.reply.expect("a reply");
        assert_eq!(reply[..4], 11u32.to_le_bytes(), "GetRobotModel is command 11");
        assert_eq!(u32::from_le_bytes(reply[8..12].try_into().expect("4 bytes")) as usize, reply.len());
        let urdf = std::str::from_utf8(&reply[13..]).expect("UTF-8");
        assert_eq!(urdf.matches("<position_based_velocity_limits").count(), 7);
        // Move is 113 bytes after its header; its statuses shifted by the two safety ones
        let mut body = [0u32.to_le_bytes(), 0u32.to_le_bytes()].concat();
        body.extend([0u8; 48 + 1 + 56]);
        let v10 = |s: MoveStatus| status_on(s.wire(Protocol::V10));
        assert_eq!(status(&f.send(CommandKind::Move, 4, &body)), v10(MoveStatus::MotionStarted));
        assert_eq!(status(&f.send(CommandKind::Move, 5, &body)), 5, "kCommandNotPossibleRejected is 5 on 10");
        f.motion = None;
        // the asynchronous generator is not simulated; a flag that is not a boolean is a protocol error
        body[56] = 1;
        assert_eq!(status(&f.send(CommandKind::Move, 6, &body)), 5);
        body[56] = 3;
        assert_eq!(f.send(CommandKind::Move, 7, &body).effect, Effect::Close);
        // a protocol 5 Move (56 bytes) is the wrong size on 10
        let mut g = Fixture::of(RobotModel::Fr3);
        g.send(CommandKind::Connect, 1, &[10, 0, 0, 0]);
        assert_eq!(g.send(CommandKind::Move, 2, &body[..56]).effect, Effect::Close);
        // protocol 5's commands it does not have are protocol errors (11 is GetRobotModel, 12 nothing)
        let mut h = Fixture::of(RobotModel::Fr3);
        h.send(CommandKind::Connect, 1, &[10, 0, 0, 0]);
        let (hd, m) = request(CommandKind::AutomaticErrorRecovery, 2, &[]); // 12 on protocol 5
        assert_eq!(h.handle(&hd, &m).effect, Effect::Close);
    }

    /// Writes (`TWINSYNC_WRITE_FUZZ_SEEDS=1`) or checks a fuzzer's seed in `fuzz/seeds/`.
    fn fuzz_seed(name: &str, bytes: &[u8]) {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/seeds").join(name);
        if std::env::var_os("TWINSYNC_WRITE_FUZZ_SEEDS").is_some() {
            std::fs::create_dir_all(path.parent().expect("a folder")).expect("seed folder");
            std::fs::write(&path, bytes).expect("write a seed");
        }
        let committed =
            std::fs::read(&path).unwrap_or_else(|e| panic!("seed {name}: {e} (TWINSYNC_WRITE_FUZZ_SEEDS=1 writes it)"));
        assert_eq!(committed, bytes, "seed {name} is not the message it stands for");
    }

    /// The `fci_requests` fuzzer's seed: what libfranka sends on connecting and starting a joint
    /// motion (Connect, SetCollisionBehavior, SetJointImpedance, Move, StopMove), one TCP stream.
    #[test]
    fn the_fuzz_seed_is_a_real_client_stream() {
        let joint_move = [0u32.to_le_bytes(), 0u32.to_le_bytes()].concat();
        let stream: Vec<u8> = [
            request(CommandKind::Connect, 1, &[5, 0, 0x39, 0x30]).1,
            request(CommandKind::SetCollisionBehavior, 2, &f64_body(&[20.0; 52])).1,
            request(CommandKind::SetJointImpedance, 3, &f64_body(&[3000.0; 7])).1,
            request(CommandKind::Move, 4, &[joint_move, vec![0; 48]].concat()).1,
            request(CommandKind::StopMove, 5, &[]).1,
        ]
        .concat();
        let mut f = Fixture::new();
        let mut inbox = stream.clone();
        while let Framed::Request(h, m) = next_request(&mut inbox) {
            assert_ne!(f.handle(&h, &m).effect, Effect::Close, "request {} of the seed", h.command_id);
        }
        assert!(inbox.is_empty());
        fuzz_seed("fci_requests/connect-and-move", &stream);
    }
}
