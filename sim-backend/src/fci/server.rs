//! The simulated Panda behind its network interface: a TCP command channel and a 1 kHz UDP state
//! and command stream on one address, as the arm's control unit offers them.
//!
//! Each 1 ms cycle the server takes the host's command for the last state it sent (a command for
//! an older state, or none, is lost), steps the [`SimPanda`] with it, and sends the new state.
//! Twenty lost commands in a row during a motion stop the arm with
//! `communication_constraints_violation`. The server's own late wake-ups are not counted against
//! the host (the robot's clock slips instead): a real arm does not stall.

use super::requests::{self, Effect, Generator, Motion, RobotSettings};
use crate::clock::{Pacer, Pacing};
use crate::world::{Command, SimConfig, SimPanda};
use franka_facts::fci_wire::{self as wire, RobotCommand, WireState};
use franka_facts::kinematics::{array_to_pose, forward, pose_to_array};
use franka_facts::Reflex;
use std::io::{ErrorKind, Read, Write};
use std::net::{IpAddr, SocketAddr, TcpListener, TcpStream, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, Sender};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

/// Settings of the server.
#[derive(Debug, Clone)]
pub struct FciServerConfig {
    /// Address to serve on (loopback: 127.0.0.x, one per server, as the port is fixed).
    pub address: IpAddr,
    /// TCP port (libfranka-rs always connects to 1337).
    pub port: u16,
    /// The simulated arm; its model sets the protocol the robot speaks (the Panda 5, the FR3 10)
    /// and its limits.
    pub world: SimConfig,
    /// SCHED_FIFO priority of the server thread, if permitted.
    pub fifo_priority: Option<u8>,
}

impl Default for FciServerConfig {
    fn default() -> Self {
        Self {
            address: IpAddr::from([127, 0, 0, 1]),
            port: wire::COMMAND_PORT,
            world: SimConfig::default(),
            fifo_priority: None,
        }
    }
}

/// Something going wrong on the link or at the arm, injected while the server runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LinkFault {
    /// The next `n` commands from the host are lost.
    DropCommands(u32),
    /// The next `n` states to the host are lost.
    DropStates(u32),
    /// No more UDP in either direction (the TCP connection stays).
    Silence,
    /// The TCP connection is closed and the UDP stream stops.
    CloseConnection,
    /// The server stops answering TCP requests (it still reads them).
    IgnoreRequests,
    /// The next response is malformed (an undefined status byte).
    MalformedResponse,
    /// The arm stops with this reflex.
    Reflex(Reflex),
    /// Someone pushes a joint with `torque_nm` for `cycles` ms: seen as external torque, a
    /// contact above the lower threshold and a collision (`joint_reflex`) above the upper one.
    Push {
        /// Joint index 0..7.
        joint: usize,
        /// External torque, Nm.
        torque_nm: f64,
        /// Duration, ms.
        cycles: u32,
    },
}

/// What the server has seen, for tests and logs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ServerStats {
    /// Cycles run (robot time, ms).
    pub cycles: u64,
    /// TCP connections accepted.
    pub connections: u32,
    /// Connections refused for their protocol version.
    pub version_refusals: u32,
    /// Connections closed for a request the robot could not parse.
    pub protocol_errors: u32,
    /// Commands used.
    pub commands_used: u64,
    /// Cycles of a motion without a command (lost or late).
    pub commands_lost: u64,
    /// Longest run of lost commands during a motion.
    pub max_lost_in_a_row: u32,
    /// UDP datagrams that were not a command.
    pub bad_datagrams: u64,
    /// States sent.
    pub states_sent: u64,
    /// Motions started, and ended by the host, by a stop or by a reflex.
    pub motions_started: u32,
    /// Motions the host finished.
    pub motions_finished: u32,
    /// Motions ended by StopMove.
    pub motions_preempted: u32,
    /// Motions ended by a reflex.
    pub motions_aborted: u32,
    /// The last reflex.
    pub last_reflex: Option<Reflex>,
    /// Settings the host made.
    pub settings: Option<RobotSettings>,
    /// Round trips from a state to the command answering it (during motions).
    pub round_trip_us: RoundTrips,
    /// Faults injected and applied.
    pub faults_applied: u32,
    /// Whether SCHED_FIFO was granted.
    pub fifo: bool,
}

/// Injects faults into a running server.
#[derive(Debug, Clone)]
pub struct FaultInjector(Sender<LinkFault>);

impl FaultInjector {
    /// Injects a fault; it takes effect at the next cycle.
    pub fn inject(&self, fault: LinkFault) {
        let _ = self.0.send(fault);
    }
}

const ROUND_TRIP_BUCKETS: usize = 1001;
const LOST_LOG: usize = 4096;

/// Percentiles of the state-to-command round trip, µs (1 µs resolution; 1000 means 1 ms or
/// more: a command the robot took at the next cycle, or lost).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RoundTrips {
    /// Round trips timed.
    pub count: u64,
    /// Median.
    pub p50: u32,
    /// 99th percentile.
    pub p99: u32,
    /// 99.9th percentile.
    pub p999: u32,
    /// Largest.
    pub max: u32,
}

impl RoundTrips {
    fn from_histogram(h: &[u64; ROUND_TRIP_BUCKETS]) -> Self {
        let count: u64 = h.iter().sum();
        let at = |q: f64| {
            let rank = ((count as f64 * q).ceil() as u64).max(1);
            let mut seen = 0;
            h.iter()
                .position(|n| {
                    seen += n;
                    seen >= rank
                })
                .unwrap_or(0) as u32
        };
        if count == 0 {
            return Self::default();
        }
        Self { count, p50: at(0.5), p99: at(0.99), p999: at(0.999), max: at(1.0) }
    }
}

/// A running server. Dropping it stops the robot.
#[derive(Debug)]
pub struct FciServer {
    address: SocketAddr,
    stop: Arc<AtomicBool>,
    faults: Sender<LinkFault>,
    stats: Arc<Mutex<ServerStats>>,
    lost: Arc<Mutex<Vec<u64>>>,
    thread: Option<JoinHandle<()>>,
}

impl FciServer {
    /// Binds the command port and starts the robot's cycle.
    pub fn start(cfg: FciServerConfig) -> std::io::Result<Self> {
        let listener = TcpListener::bind((cfg.address, cfg.port))?;
        listener.set_nonblocking(true)?;
        let udp = UdpSocket::bind((cfg.address, 0))?;
        udp.set_nonblocking(true)?;
        let address = listener.local_addr()?;
        let stop = Arc::new(AtomicBool::new(false));
        let stats = Arc::new(Mutex::new(ServerStats::default()));
        let (faults, fault_rx) = mpsc::channel();
        let mut robot = Robot::new(cfg, listener, udp, fault_rx);
        let lost = Arc::new(Mutex::new(Vec::new()));
        let (stop2, stats2, lost2) = (stop.clone(), stats.clone(), lost.clone());
        let thread = std::thread::Builder::new().name("fci-server".into()).spawn(move || {
            robot.stats.fifo = robot.cfg.fifo_priority.is_some_and(set_fifo);
            let mut pacer = Pacer::new(Pacing::RealTime, 1_000_000);
            while !stop2.load(Ordering::Relaxed) {
                let wake = pacer.wait_next();
                let missed = pacer.drop_missed(wake.lateness_ns.unwrap_or(0));
                robot.cycle(wake.deadline_ns + (missed + 1) * 1_000_000);
                if let Ok(mut s) = stats2.lock() {
                    *s = robot.stats;
                }
                if robot.lost_log.len() != robot.lost_logged {
                    if let Ok(mut l) = lost2.lock() {
                        l.extend_from_slice(&robot.lost_log[robot.lost_logged..]);
                        robot.lost_logged = robot.lost_log.len();
                    }
                }
            }
        })?;
        Ok(Self { address, stop, faults, stats, lost, thread: Some(thread) })
    }

    /// The command channel's address.
    pub fn address(&self) -> SocketAddr {
        self.address
    }

    /// Injects a fault; it takes effect at the next cycle.
    pub fn inject(&self, fault: LinkFault) {
        let _ = self.faults.send(fault);
    }

    /// Injects a fault and returns once the robot has applied it (within a few cycles).
    pub fn inject_now(&self, fault: LinkFault) {
        let before = self.stats().faults_applied;
        self.inject(fault);
        let end = std::time::Instant::now() + std::time::Duration::from_secs(5);
        while self.stats().faults_applied == before && std::time::Instant::now() < end {
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
    }

    /// A handle that injects faults from elsewhere (a tick, another thread).
    pub fn injector(&self) -> FaultInjector {
        FaultInjector(self.faults.clone())
    }

    /// What the server has seen so far.
    pub fn stats(&self) -> ServerStats {
        self.stats.lock().map(|s| *s).unwrap_or_default()
    }

    /// Robot times (ms) of the cycles whose command was lost, after each motion's first command
    /// (the first 4096).
    pub fn lost_commands_ms(&self) -> Vec<u64> {
        self.lost.lock().map(|l| l.clone()).unwrap_or_default()
    }

    /// Stops the robot and returns its final statistics.
    pub fn stop(mut self) -> ServerStats {
        self.shutdown();
        self.stats()
    }

    fn shutdown(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for FciServer {
    fn drop(&mut self) {
        self.shutdown();
    }
}

fn set_fifo(priority: u8) -> bool {
    let param = libc::sched_param { sched_priority: i32::from(priority.clamp(1, 99)) };
    // SAFETY: plain call on the current thread with a valid parameter.
    unsafe { libc::pthread_setschedparam(libc::pthread_self(), libc::SCHED_FIFO, &param) == 0 }
}

struct Connection {
    tcp: TcpStream,
    peer: IpAddr,
    client_udp: Option<SocketAddr>,
    inbox: Vec<u8>,
}

struct Robot {
    cfg: FciServerConfig,
    listener: TcpListener,
    udp: UdpSocket,
    fault_rx: Receiver<LinkFault>,
    arm: SimPanda,
    motion: Option<Motion>,
    settings: RobotSettings,
    conn: Option<Connection>,
    connected: bool,
    /// `message_id` of the last state sent.
    last_sent: u64,
    /// The command answering it, if it arrived.
    pending: Option<RobotCommand>,
    reflex_reason: [bool; wire::ERROR_COUNT],
    lost_in_a_row: u32,
    /// Whether each of the last 100 motion cycles had its command.
    success: [bool; 100],
    drop_commands: u32,
    drop_states: u32,
    silent: bool,
    ignore_requests: bool,
    malformed: bool,
    push: ([f64; 7], u32),
    /// Whether the running motion has had a command yet.
    commanded: bool,
    /// Robot times of lost commands (bounded), and how many the shared copy has.
    lost_log: Vec<u64>,
    lost_logged: usize,
    /// Histogram of state-to-command round trips, 1 µs buckets (the last: 1 ms or more).
    round_trip_us: Box<[u64; ROUND_TRIP_BUCKETS]>,
    stats: ServerStats,
    out: Box<[u8; wire::MAX_STATE_BYTES]>,
    protocol: wire::Protocol,
}

impl Robot {
    fn new(cfg: FciServerConfig, listener: TcpListener, udp: UdpSocket, fault_rx: Receiver<LinkFault>) -> Self {
        let arm = SimPanda::new(cfg.world.clone());
        let protocol = cfg.world.model.protocol();
        Self {
            protocol,
            cfg,
            listener,
            udp,
            fault_rx,
            arm,
            motion: None,
            settings: RobotSettings::default(),
            conn: None,
            connected: false,
            last_sent: 0,
            pending: None,
            reflex_reason: [false; wire::ERROR_COUNT],
            lost_in_a_row: 0,
            success: [true; 100],
            drop_commands: 0,
            drop_states: 0,
            silent: false,
            ignore_requests: false,
            malformed: false,
            push: ([0.0; 7], 0),
            round_trip_us: Box::new([0; ROUND_TRIP_BUCKETS]),
            commanded: false,
            lost_log: Vec::with_capacity(LOST_LOG),
            lost_logged: 0,
            stats: ServerStats::default(),
            out: Box::new([0u8; wire::MAX_STATE_BYTES]),
        }
    }

    /// One cycle; the next is due at `next_deadline_ns`.
    fn cycle(&mut self, next_deadline_ns: u64) {
        self.accept();
        self.serve_tcp();
        self.receive_udp();
        while let Ok(f) = self.fault_rx.try_recv() {
            self.apply(f);
        }
        self.step();
        let sent_ns = crate::clock::monotonic_ns();
        self.send_state();
        self.push.1 = self.push.1.saturating_sub(1);
        if self.motion.is_some() {
            self.await_command(sent_ns, next_deadline_ns);
        }
        self.stats.cycles = self.arm.state().time_ns / 1_000_000;
        if self.stats.cycles.is_multiple_of(100) {
            self.stats.round_trip_us = RoundTrips::from_histogram(&self.round_trip_us);
        }
        self.stats.settings = Some(self.settings);
    }

    fn apply(&mut self, f: LinkFault) {
        self.stats.faults_applied += 1;
        match f {
            LinkFault::DropCommands(n) => self.drop_commands += n,
            LinkFault::DropStates(n) => self.drop_states += n,
            LinkFault::Silence => self.silent = true,
            LinkFault::CloseConnection => self.close(),
            LinkFault::IgnoreRequests => self.ignore_requests = true,
            LinkFault::MalformedResponse => self.malformed = true,
            LinkFault::Reflex(r) => self.arm.inject_reflex(r),
            LinkFault::Push { joint, torque_nm, cycles } => {
                let mut t = [0.0; 7];
                if let Some(x) = t.get_mut(joint) {
                    *x = torque_nm;
                }
                self.push = (t, cycles);
            }
        }
    }

    fn accept(&mut self) {
        if self.conn.is_some() {
            return;
        }
        if let Ok((tcp, peer)) = self.listener.accept() {
            if tcp.set_nonblocking(true).is_ok() {
                let _ = tcp.set_nodelay(true);
                self.conn = Some(Connection { tcp, peer: peer.ip(), client_udp: None, inbox: Vec::new() });
                self.connected = false;
                self.stats.connections += 1;
            }
        }
    }

    fn close(&mut self) {
        if let Some(c) = self.conn.take() {
            let _ = c.tcp.shutdown(std::net::Shutdown::Both);
        }
        self.connected = false;
    }

    fn send(&mut self, mut bytes: Vec<u8>) {
        if self.malformed {
            self.malformed = false;
            bytes[wire::HEADER_BYTES] = 0xEE;
        }
        let ok = self.conn.as_mut().is_some_and(|c| write_fully(&mut c.tcp, &bytes));
        if !ok {
            self.close();
        }
    }

    fn serve_tcp(&mut self) {
        let Some(c) = self.conn.as_mut() else { return };
        let mut buf = [0u8; 4096];
        let mut gone = false;
        loop {
            match c.tcp.read(&mut buf) {
                Ok(0) => {
                    gone = true;
                    break;
                }
                Ok(n) => c.inbox.extend_from_slice(&buf[..n]),
                Err(e) if e.kind() == ErrorKind::WouldBlock => break,
                Err(e) if e.kind() == ErrorKind::Interrupted => continue,
                Err(_) => {
                    gone = true;
                    break;
                }
            }
        }
        self.handle_inbox();
        if gone {
            self.close();
        }
    }

    /// Handles every whole request in the connection's inbox, in order (its TCP path after the
    /// read).
    fn handle_inbox(&mut self) {
        while let Some(c) = self.conn.as_mut() {
            let (h, msg) = match requests::next_request(&mut c.inbox) {
                requests::Framed::Incomplete => break,
                requests::Framed::Bad => {
                    self.stats.protocol_errors += 1;
                    self.close();
                    return;
                }
                requests::Framed::Request(h, msg) => (h, msg),
            };
            let peer = c.peer;
            if self.ignore_requests {
                continue;
            }
            let mut robot = requests::Robot {
                arm: &mut self.arm,
                motion: &mut self.motion,
                settings: &mut self.settings,
                protocol: self.protocol,
                connected: &mut self.connected,
            };
            let is_connect = wire::CommandKind::from_wire(h.command, self.protocol) == Some(wire::CommandKind::Connect);
            let was_moving = robot.motion.is_some();
            let handled = requests::handle(&mut robot, &h, &msg);
            if self.motion.is_some() && !was_moving {
                self.stats.motions_started += 1;
                self.commanded = false;
                self.reflex_reason = [false; wire::ERROR_COUNT];
                self.lost_in_a_row = 0;
                self.success = [true; 100];
                self.pending = None;
            }
            // the UDP port of a Connect the robot took (a second, short Connect on a connection
            // already connected is answered by `handle` and carries no port to read)
            if is_connect && self.connected {
                if let Some(&[lo, hi]) = msg.get(14..16) {
                    if let Some(c) = self.conn.as_mut() {
                        c.client_udp = Some(SocketAddr::new(peer, u16::from_le_bytes([lo, hi])));
                    }
                }
            }
            if let Some(bytes) = handled.reply {
                self.send(bytes);
            }
            match handled.effect {
                Effect::None => {}
                Effect::Close => {
                    if is_connect {
                        self.stats.version_refusals += 1;
                    } else {
                        self.stats.protocol_errors += 1;
                    }
                    self.close();
                }
                Effect::Preempted(m) => {
                    self.stats.motions_preempted += 1;
                    self.send(requests::move_response(self.protocol, m.move_id, wire::MoveStatus::Preempted));
                }
            }
        }
    }

    /// Waits (until shortly before the next cycle) for the command answering the state just
    /// sent, to time the round trip; what arrives later is taken, or lost, at the next cycle.
    fn await_command(&mut self, sent_ns: u64, next_deadline_ns: u64) {
        use std::os::fd::AsRawFd;
        const MARGIN_NS: u64 = 50_000;
        while self.pending.is_none() {
            let now = crate::clock::monotonic_ns();
            if now + MARGIN_NS >= next_deadline_ns {
                return;
            }
            let left = next_deadline_ns - MARGIN_NS - now;
            let timeout = libc::timespec { tv_sec: 0, tv_nsec: left as libc::c_long };
            let mut fd = libc::pollfd { fd: self.udp.as_raw_fd(), events: libc::POLLIN, revents: 0 };
            // SAFETY: one valid pollfd, a valid timeout, no signal mask.
            let ready = unsafe { libc::ppoll(&mut fd, 1, &timeout, core::ptr::null()) };
            if ready < 0 {
                return;
            }
            self.receive_udp();
            if self.pending.is_some() {
                let us = (crate::clock::monotonic_ns() - sent_ns) / 1000;
                self.round_trip_us[(us as usize).min(ROUND_TRIP_BUCKETS - 1)] += 1;
            }
        }
    }

    fn receive_udp(&mut self) {
        let mut buf = [0u8; wire::MAX_COMMAND_BYTES + 1];
        loop {
            match self.udp.recv_from(&mut buf) {
                Ok((n, _)) => match RobotCommand::parse(&buf[..n], self.protocol) {
                    Some(c) if c.message_id == self.last_sent && !self.silent => self.pending = Some(c),
                    Some(_) => {} // late, or sent into the silence: lost
                    None => self.stats.bad_datagrams += 1,
                },
                Err(e) if e.kind() == ErrorKind::Interrupted => continue,
                Err(_) => break,
            }
        }
    }

    fn step(&mut self) {
        let Some(motion) = self.motion else {
            self.pending = None;
            self.arm.step(Some(&Command::Idle));
            return;
        };
        let mut command = self.pending.take();
        if command.is_some() && self.drop_commands > 0 {
            self.drop_commands -= 1;
            command = None;
        }
        let slot = (self.arm.state().time_ns / 1_000_000 % 100) as usize;
        self.success[slot] = command.is_some();
        match &command {
            Some(c) => {
                self.stats.commands_used += 1;
                self.commanded = true;
                self.lost_in_a_row = 0;
                let world = match motion.generator {
                    Generator::JointPosition => Command::JointPositions(c.q_c),
                    Generator::CartesianPose => match array_to_pose(&c.o_t_ee_c) {
                        Some(p) => Command::CartesianPose(p),
                        None => Command::JointPositions([f64::NAN; 7]),
                    },
                };
                self.arm.step(Some(&world));
            }
            None => {
                self.stats.commands_lost += 1;
                if self.commanded && self.lost_log.len() < LOST_LOG {
                    self.lost_log.push(self.arm.state().time_ns / 1_000_000 + 1);
                }
                self.lost_in_a_row += 1;
                self.stats.max_lost_in_a_row = self.stats.max_lost_in_a_row.max(self.lost_in_a_row);
                self.arm.step(None);
            }
        }
        if self.arm.state().reflex.is_none() && self.collided() {
            self.arm.inject_reflex(Reflex::JointReflex);
        }
        if let Some(r) = self.arm.state().reflex {
            self.reflex_reason[wire::error_index(r)] = true;
            self.stats.motions_aborted += 1;
            self.stats.last_reflex = Some(r);
            self.motion = None;
            self.send(requests::move_response(self.protocol, motion.move_id, wire::MoveStatus::ReflexAborted));
        } else if command.is_some_and(|c| c.motion_finished) {
            self.motion = None;
            self.stats.motions_finished += 1;
            self.send(requests::move_response(self.protocol, motion.move_id, wire::MoveStatus::Success));
        }
    }

    /// External torque as the arm's estimator would see it. The simulated world has no contacts
    /// and its measured torque is exactly its model's (gravity and inertia), so only a push
    /// injected with [`LinkFault::Push`] shows.
    fn external_torque(&self) -> [f64; 7] {
        if self.push.1 > 0 {
            self.push.0
        } else {
            [0.0; 7]
        }
    }

    fn collided(&self) -> bool {
        let ext = self.external_torque();
        ext.iter().zip(&self.settings.upper_torque_nm).any(|(t, up)| t.abs() > *up)
    }

    fn send_state(&mut self) {
        let s = *self.arm.state();
        let message_id = s.time_ns / 1_000_000;
        let Some(to) = self.conn.as_ref().filter(|_| self.connected).and_then(|c| c.client_udp) else { return };
        if self.silent {
            return;
        }
        if self.drop_states > 0 {
            self.drop_states -= 1;
            self.last_sent = message_id;
            return;
        }
        let (q_c, dq_c, ddq_c) = self.arm.commanded();
        let ext = self.external_torque();
        let mut errors = [false; wire::ERROR_COUNT];
        if let Some(r) = s.reflex {
            errors[wire::error_index(r)] = true;
        }
        let in_motion = self.motion.is_some();
        let state = WireState {
            message_id,
            o_t_ee: pose_to_array(&s.o_t_ee),
            o_t_ee_d: pose_to_array(&forward(&q_c)),
            o_t_ee_c: pose_to_array(&self.arm.commanded_pose().unwrap_or_else(|| forward(&q_c))),
            o_dp_ee_c: match self.motion.map(|m| m.generator) {
                Some(Generator::CartesianPose) => {
                    let (v, a) = self.arm.commanded_cartesian();
                    [v, a]
                }
                _ => [[0.0; 6]; 2],
            },
            tau_j: s.tau_j_nm,
            q: s.q_rad,
            q_d: s.q_d_rad,
            dq: s.dq_rad_s,
            dq_d: if in_motion { dq_c } else { [0.0; 7] },
            ddq_d: if in_motion { ddq_c } else { [0.0; 7] },
            tau_ext: ext,
            joint_contact: core::array::from_fn(|j| ext[j].abs() > self.settings.lower_torque_nm[j]),
            joint_collision: core::array::from_fn(|j| ext[j].abs() > self.settings.upper_torque_nm[j]),
            generator_mode: match self.motion.map(|m| m.generator) {
                None => wire::generator_mode::IDLE,
                Some(Generator::JointPosition) => wire::generator_mode::JOINT_POSITION,
                Some(Generator::CartesianPose) => wire::generator_mode::CARTESIAN_POSITION,
            },
            controller_mode: self.motion.map_or(wire::controller_mode::JOINT_IMPEDANCE, |m| m.controller),
            errors,
            reflex_reason: self.reflex_reason,
            robot_mode: match (s.reflex, in_motion) {
                (Some(_), _) => wire::robot_mode::REFLEX,
                (None, true) => wire::robot_mode::MOVE,
                (None, false) => wire::robot_mode::IDLE,
            },
            control_command_success_rate: if in_motion {
                self.success.iter().filter(|b| **b).count() as f64 / 100.0
            } else {
                0.0
            },
        };
        let n = state.encode(self.protocol, &mut self.out);
        if self.udp.send_to(&self.out[..n], to).is_ok() {
            self.stats.states_sent += 1;
        }
        self.last_sent = message_id;
    }
}

/// The server's own handling of `bytes` arriving on a client's TCP connection, as its cycle
/// does it (framing, every request against the simulated arm, the replies written to a real
/// loopback connection): the fuzz target's and the regression tests' way into the TCP path.
/// Returns what the server counted.
#[doc(hidden)]
pub fn serve_request_bytes(bytes: &[u8]) -> std::io::Result<ServerStats> {
    let listener = TcpListener::bind((IpAddr::from([127, 0, 0, 1]), 0))?;
    let udp = UdpSocket::bind((IpAddr::from([127, 0, 0, 1]), 0))?;
    udp.set_nonblocking(true)?;
    let client = TcpStream::connect(listener.local_addr()?)?;
    client.set_nonblocking(true)?;
    let (tcp, peer) = listener.accept()?;
    tcp.set_nonblocking(true)?;
    let (_faults, fault_rx) = mpsc::channel();
    let mut robot = Robot::new(FciServerConfig::default(), listener, udp, fault_rx);
    robot.conn = Some(Connection { tcp, peer: peer.ip(), client_udp: None, inbox: bytes.to_vec() });
    robot.handle_inbox();
    drop(client);
    Ok(robot.stats)
}

fn write_fully(tcp: &mut TcpStream, mut bytes: &[u8]) -> bool {
    let mut spins = 0;
    while !bytes.is_empty() {
        match tcp.write(bytes) {
            Ok(0) => return false,
            Ok(n) => bytes = &bytes[n..],
            Err(e) if e.kind() == ErrorKind::WouldBlock && spins < 1000 => {
                spins += 1;
                std::thread::yield_now();
            }
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            Err(_) => return false,
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Security review (2026-12-23): a second Connect of 12 to 15 bytes on a connection already
    /// connected read the UDP port past its end and panicked the server's thread.
    #[test]
    fn regression_a_second_short_connect_is_answered_not_a_panic() {
        let connect = |len: u32, version: u16| {
            let mut m = Vec::new();
            m.extend_from_slice(&0u32.to_le_bytes()); // Connect, on every protocol
            m.extend_from_slice(&1u32.to_le_bytes());
            m.extend_from_slice(&len.to_le_bytes());
            m.extend_from_slice(&version.to_le_bytes());
            m.extend_from_slice(&4444u16.to_le_bytes());
            m.truncate(len as usize);
            m
        };
        for short in 12..16u32 {
            let mut bytes = connect(16, wire::VERSION);
            bytes.extend(connect(short, wire::VERSION));
            let stats = serve_request_bytes(&bytes).expect("loopback sockets");
            assert_eq!(stats.version_refusals + stats.protocol_errors, 1, "{short}: the second is refused: {stats:?}");
        }
    }

    #[test]
    fn round_trip_percentiles_come_from_the_histogram() {
        let mut h = [0u64; ROUND_TRIP_BUCKETS];
        h[40] = 990;
        h[120] = 9;
        h[ROUND_TRIP_BUCKETS - 1] = 1;
        let r = RoundTrips::from_histogram(&h);
        assert_eq!(r, RoundTrips { count: 1000, p50: 40, p99: 40, p999: 120, max: 1000 });
        assert_eq!(RoundTrips::from_histogram(&[0; ROUND_TRIP_BUCKETS]), RoundTrips::default());
    }
}
