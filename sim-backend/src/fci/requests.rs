//! The TCP side of the simulated robot: one request in, one response out, against the robot's
//! settings and motion state. Nothing here touches sockets.

use crate::world::SimPanda;
use franka_facts::fci_wire::{self as wire, body_f64s, CommandKind, Header, MoveRequest};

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

fn reply(kind: CommandKind, id: u32, status: u8) -> Handled {
    Handled { reply: Some(wire::response(kind, id, status, &[])), effect: Effect::None }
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
        return reply(kind, id, wire::setter_status::INVALID_ARGUMENT_REJECTED);
    }
    store(robot.settings, v);
    robot.settings.setters_accepted += 1;
    reply(kind, id, wire::setter_status::SUCCESS)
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
    /// Protocol version the robot speaks.
    pub version: u16,
    /// Whether Connect has been handled on this connection.
    pub connected: &'a mut bool,
}

/// Handles one complete request (`msg` holds exactly `header.size` bytes). A request the robot
/// cannot parse closes the connection, as the arm does.
pub fn handle(robot: &mut Robot<'_>, header: &Header, msg: &[u8]) -> Handled {
    let close = Handled { reply: None, effect: Effect::Close };
    let Some(kind) = CommandKind::from_wire(header.command) else { return close };
    if msg.len() != kind.request_bytes() || (kind == CommandKind::Connect) == *robot.connected {
        return close;
    }
    let id = header.command_id;
    let body = &msg[wire::HEADER_BYTES..];
    let moving = robot.motion.is_some();
    use CommandKind::*;
    match kind {
        Connect => {
            let version = u16::from_le_bytes([body[0], body[1]]);
            let ok = version == robot.version;
            let status =
                if ok { wire::connect_status::SUCCESS } else { wire::connect_status::INCOMPATIBLE_LIBRARY_VERSION };
            *robot.connected = ok;
            Handled {
                reply: Some(wire::response(Connect, id, status, &robot.version.to_le_bytes())),
                effect: if ok { Effect::None } else { Effect::Close },
            }
        }
        Move => start_move(robot, id, body, moving),
        StopMove => {
            let stopped = robot.motion.take();
            let mut h = reply(StopMove, id, wire::stop_status::SUCCESS);
            if let Some(m) = stopped {
                robot.arm.step(Some(&crate::world::Command::Idle));
                h.effect = Effect::Preempted(m);
            }
            h
        }
        AutomaticErrorRecovery => {
            let status = if moving {
                wire::recovery_status::COMMAND_NOT_POSSIBLE_REJECTED
            } else if robot.arm.recover().is_ok() {
                wire::recovery_status::SUCCESS
            } else {
                wire::recovery_status::MANUAL_ERROR_RECOVERY_REQUIRED_REJECTED
            };
            reply(AutomaticErrorRecovery, id, status)
        }
        GetCartesianLimit => Handled {
            // no virtual walls are configured: the id is not one
            reply: Some(wire::response(
                GetCartesianLimit,
                id,
                wire::setter_status::INVALID_ARGUMENT_REJECTED,
                &[0u8; 24 + 128 + 1],
            )),
            effect: Effect::None,
        },
        LoadModelLibrary => reply(LoadModelLibrary, id, 1), // the simulation ships no model library
        _ if moving => reply(kind, id, wire::setter_status::COMMAND_NOT_POSSIBLE_REJECTED),
        SetCollisionBehavior => set_collision_behavior(robot, id, body),
        SetJointImpedance => set(robot, kind, id, body_f64s::<7>(body), |s, v| s.joint_impedance = v),
        SetCartesianImpedance => set(robot, kind, id, body_f64s::<6>(body), |s, v| s.cartesian_impedance = v),
        SetGuidingMode | SetEeToK | SetNeToEe | SetLoad | SetFilters => {
            robot.settings.setters_accepted += 1;
            reply(kind, id, wire::setter_status::SUCCESS)
        }
    }
}

/// Move: a joint-position or Cartesian-pose generator under the joint-impedance or Cartesian
/// controller starts, if the arm is still and has no reflex; anything else is rejected.
fn start_move(robot: &mut Robot<'_>, id: u32, body: &[u8], moving: bool) -> Handled {
    let m = MoveRequest::parse(body);
    let generator = match m.generator_mode {
        0 => Some(Generator::JointPosition),
        2 => Some(Generator::CartesianPose),
        _ => None, // velocity generators are not simulated
    };
    match generator {
        Some(generator) if !moving && robot.arm.state().reflex.is_none() && m.controller_mode <= 1 => {
            *robot.motion = Some(Motion { generator, move_id: id, controller: m.controller_mode as u8 });
            reply(CommandKind::Move, id, wire::move_status::MOTION_STARTED)
        }
        _ => reply(CommandKind::Move, id, wire::move_status::COMMAND_NOT_POSSIBLE_REJECTED),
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
        return reply(CommandKind::SetCollisionBehavior, id, wire::setter_status::INVALID_ARGUMENT_REJECTED);
    }
    robot.settings.lower_torque_nm.copy_from_slice(lower);
    robot.settings.upper_torque_nm.copy_from_slice(upper);
    robot.settings.setters_accepted += 1;
    reply(CommandKind::SetCollisionBehavior, id, wire::setter_status::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::SimConfig;

    fn request(kind: CommandKind, id: u32, body: &[u8]) -> (Header, Vec<u8>) {
        let size = (wire::HEADER_BYTES + body.len()) as u32;
        let mut m = Vec::new();
        for v in [kind as u32, id, size] {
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
    }

    impl Fixture {
        fn new() -> Self {
            Self {
                arm: SimPanda::new(SimConfig::default()),
                motion: None,
                settings: RobotSettings::default(),
                connected: false,
            }
        }
        fn send(&mut self, kind: CommandKind, id: u32, body: &[u8]) -> Handled {
            let (h, m) = request(kind, id, body);
            let mut r = Robot {
                arm: &mut self.arm,
                motion: &mut self.motion,
                settings: &mut self.settings,
                version: wire::VERSION,
                connected: &mut self.connected,
            };
            handle(&mut r, &h, &m)
        }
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
        assert_eq!(status(&f.send(CommandKind::Move, 2, &body)), wire::move_status::MOTION_STARTED);
        assert_eq!(f.motion.map(|m| m.move_id), Some(2));
        // a second motion, or a setter, while one runs
        assert_eq!(status(&f.send(CommandKind::Move, 3, &body)), wire::move_status::COMMAND_NOT_POSSIBLE_REJECTED);
        let k = f64_body(&[1000.0; 7]);
        assert_eq!(
            status(&f.send(CommandKind::SetJointImpedance, 4, &k)),
            wire::setter_status::COMMAND_NOT_POSSIBLE_REJECTED
        );
        let h = f.send(CommandKind::StopMove, 5, &[]);
        assert_eq!(status(&h), wire::stop_status::SUCCESS);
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
        assert_eq!(status(&f.send(CommandKind::Move, 8, &body)), wire::move_status::COMMAND_NOT_POSSIBLE_REJECTED);
        assert_eq!(status(&f.send(CommandKind::AutomaticErrorRecovery, 9, &[])), wire::recovery_status::SUCCESS);
        assert_eq!(status(&f.send(CommandKind::Move, 10, &body)), wire::move_status::MOTION_STARTED);
        // torque control and velocity generators are not simulated
        f.motion = None;
        let external = [[2u32.to_le_bytes(), 0u32.to_le_bytes()].concat(), vec![0; 48]].concat();
        assert_eq!(status(&f.send(CommandKind::Move, 11, &external)), wire::move_status::COMMAND_NOT_POSSIBLE_REJECTED);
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
            let mut r = Robot {
                arm: &mut f.arm,
                motion: &mut f.motion,
                settings: &mut f.settings,
                version: wire::VERSION,
                connected: &mut f.connected,
            };
            assert_ne!(handle(&mut r, &h, &m).effect, Effect::Close, "request {} of the seed", h.command_id);
        }
        assert!(inbox.is_empty());
        fuzz_seed("fci_requests/connect-and-move", &stream);
    }
}
