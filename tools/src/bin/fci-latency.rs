//! `fci-latency`: how long the arm's client paths take to answer the robot, against a bare UDP
//! client of the same protocol on the same machine in the same run: libfranka-rs on the
//! simulated Panda (protocol 5) and franka-rs on the simulated FR3 (protocol 10).
//!
//! The simulated arm's FCI server times every cycle of a motion from sending the state to the
//! command that answers it. Rounds alternate, per protocol: a minimal client that answers each
//! state at once (std sockets, no client library, no tick: the floor of this machine's loopback
//! and scheduler), then the backend (FrankaBackend, Fr3Backend) running the control tick on the
//! star operator. Every client runs SCHED_FIFO at the same priority where permitted. Printed and
//! written as JSON: percentiles per round and each library's ratio to its bare client.

use anyhow::{bail, Context};
use clap::Parser;
use franka_facts::fci_wire::{self as wire, CommandKind, Protocol, RobotCommand};
use franka_facts::model::RobotModel;
use motion::operator::{star_session, StarConfig};
use rt_core::backend::RobotBackend;
use rt_core::franka::{FrankaBackend, FrankaConfig};
use rt_core::ports::{NullSink, StreamTargets};
use rt_core::rt::RtSettings;
use rt_core::stats::TickShared;
use rt_core::tick::{ControlTick, FrameClock, TickConfig};
use sim_backend::fci::server::{FciServer, FciServerConfig, RoundTrips, ServerStats};
use std::io::{Read, Write};
use std::net::{IpAddr, TcpStream, UdpSocket};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Times the robot's state-to-command round trip through libfranka-rs and franka-rs, each against
/// a bare client of its protocol.
#[derive(Debug, Parser)]
struct Args {
    /// Seconds per round.
    #[arg(long, default_value_t = 20)]
    seconds: u64,
    /// Rounds of each client, alternated.
    #[arg(long, default_value_t = 3)]
    rounds: u32,
    /// SCHED_FIFO priority of the clients (the server runs 5 above).
    #[arg(long, default_value_t = 80)]
    priority: u8,
    /// Loopback address of the simulated robot.
    #[arg(long, default_value = "127.0.0.2")]
    address: IpAddr,
    /// Write the results here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
    /// Hold a CPU wake-up latency of 0 us (idle CPUs poll), as rt-core does; `false` lets idle
    /// CPUs sleep (the reference of tools/bench/idle-poll-ab.sh).
    #[arg(long, default_value_t = true, action = clap::ArgAction::Set)]
    idle_poll: bool,
}

fn request(kind: CommandKind, p: Protocol, id: u32, body: &[u8]) -> Vec<u8> {
    let mut m = Vec::new();
    for v in [kind.wire(p).unwrap_or(u32::MAX), id, (wire::HEADER_BYTES + body.len()) as u32] {
        m.extend_from_slice(&v.to_le_bytes());
    }
    m.extend_from_slice(body);
    m
}

/// The minimal FCI client of protocol `p`: connect, start a joint-position motion, answer every
/// state with its own desired pose.
fn bare_client(address: IpAddr, seconds: u64, p: Protocol) -> anyhow::Result<()> {
    let udp = UdpSocket::bind(("0.0.0.0", 0))?; // as libfranka: the robot answers the TCP peer address
    udp.set_read_timeout(Some(Duration::from_secs(1)))?;
    let port = udp.local_addr()?.port();
    let mut tcp = TcpStream::connect((address, wire::COMMAND_PORT))?;
    tcp.set_nodelay(true)?;
    let body = [p.version().to_le_bytes(), port.to_le_bytes()].concat();
    tcp.write_all(&request(CommandKind::Connect, p, 0, &body))?;
    let mut response = [0u8; 15];
    tcp.read_exact(&mut response)?;
    if response[12] != wire::connect_status::SUCCESS {
        bail!("the server refused the connection");
    }
    let mut buf = [0u8; wire::MAX_STATE_BYTES];
    let (n, server) = udp.recv_from(&mut buf)?;
    wire::peek_state(&buf[..n]).context("not a state")?;
    let move_body = vec![0u8; CommandKind::Move.request_bytes(p) - wire::HEADER_BYTES];
    tcp.write_all(&request(CommandKind::Move, p, 1, &move_body))?;
    let mut response = [0u8; 13];
    tcp.read_exact(&mut response)?;
    if Some(response[12]) != wire::MoveStatus::MotionStarted.wire(p) {
        bail!("the server refused the motion: status {}", response[12]);
    }
    let end = Instant::now() + Duration::from_secs(seconds);
    let mut finished = false;
    loop {
        let (n, _) = udp.recv_from(&mut buf)?;
        let Some((_, message_id, q_d)) = wire::peek_state(&buf[..n]) else { continue };
        let done = Instant::now() >= end;
        let c = RobotCommand { message_id, q_c: q_d, dq_c: [0.0; 7], o_t_ee_c: [0.0; 16], motion_finished: done };
        let mut out = [0u8; wire::MAX_COMMAND_BYTES];
        let len = c.encode(p, &mut out);
        udp.send_to(&out[..len], server)?;
        if finished {
            break;
        }
        finished = done;
    }
    tcp.read_exact(&mut response)?; // the Move's final response
    Ok(())
}

/// The backend of `model` running the control tick on the star operator for `seconds`.
fn library_client(address: IpAddr, seconds: u64, model: RobotModel) -> anyhow::Result<()> {
    let stream = star_session(1, &StarConfig { duration_s: seconds as f64, ..StarConfig::default() })?;
    let cfg = TickConfig {
        duration_ns: seconds * 1_000_000_000,
        clock: FrameClock::Monotonic,
        model,
        ..TickConfig::default()
    };
    let mut tick = ControlTick::new(
        cfg,
        NullSink,
        StreamTargets::new(stream.cursor()),
        TickShared::new(),
        Arc::new(AtomicBool::new(false)),
    );
    let backend_cfg = FrankaConfig { model, ..FrankaConfig::new(address) };
    match model {
        RobotModel::Panda => {
            let mut backend = FrankaBackend::connect(backend_cfg)?;
            backend.run(&mut tick).map_err(|e| anyhow::anyhow!("{e}"))?;
        }
        RobotModel::Fr3 => {
            let mut backend = rt_core::fr3::Fr3Backend::connect(backend_cfg)?;
            backend.run(&mut tick).map_err(|e| anyhow::anyhow!("{e}"))?;
        }
    }
    Ok(())
}

/// One round on the simulated `model`: its bare client, or its library's.
fn round(a: &Args, model: RobotModel, library: bool) -> anyhow::Result<ServerStats> {
    let server = FciServer::start(FciServerConfig {
        address: a.address,
        fifo_priority: Some(a.priority.saturating_add(5).min(99)),
        world: sim_backend::world::SimConfig { model, ..Default::default() },
        ..FciServerConfig::default()
    })
    .with_context(|| format!("cannot serve on {}", a.address))?;
    if library {
        library_client(a.address, a.seconds, model)?;
    } else {
        bare_client(a.address, a.seconds, model.protocol())?;
    }
    Ok(server.stop())
}

/// The client's name in the output.
fn client_name(model: RobotModel, library: bool) -> &'static str {
    match (model, library) {
        (RobotModel::Panda, false) => "bare-udp",
        (RobotModel::Panda, true) => "libfranka-rs",
        (RobotModel::Fr3, false) => "bare-udp-v10",
        (RobotModel::Fr3, true) => "franka-rs",
    }
}

fn line(name: &str, r: &RoundTrips, s: &ServerStats) -> String {
    format!(
        "{name:<12} p50 {:>4} us  p99 {:>4}  p99.9 {:>4}  max {:>4}  ({} round trips, {} commands lost)",
        r.p50, r.p99, r.p999, r.max, r.count, s.commands_lost
    )
}

fn main() -> anyhow::Result<()> {
    let a = Args::parse();
    let rt = rt_core::rt::apply(&RtSettings {
        priority: Some(a.priority),
        cpu: None,
        lock_memory: true,
        prefault_stack_kib: 256,
        require: false,
        idle_poll: a.idle_poll,
    })?;
    for w in &rt.warnings {
        eprintln!("fci-latency: warning: {w}");
    }
    let mut rows = Vec::new();
    for k in 0..a.rounds {
        for model in RobotModel::ALL {
            for library in [false, true] {
                let before = tools::steal::steal_ms();
                let s = round(&a, model, library)?;
                let steal = tools::steal::steal_during(&before, &tools::steal::steal_ms());
                let name = client_name(model, library);
                println!("round {}: {}; steal {steal:?} ms per CPU", k + 1, line(name, &s.round_trip_us, &s));
                rows.push((model, library, s, steal));
            }
        }
    }
    let pick = |m: RobotModel, lib: bool| {
        rows.iter().filter(move |(rm, l, _, _)| *rm == m && *l == lib).map(|(_, _, s, _)| s.round_trip_us)
    };
    let median = |m: RobotModel, lib: bool, f: fn(&RoundTrips) -> u32| {
        let mut v: Vec<u32> = pick(m, lib).map(|r| f(&r)).collect();
        v.sort_unstable();
        v[v.len() / 2]
    };
    let ratio = |m: RobotModel, f: fn(&RoundTrips) -> u32| {
        f64::from(median(m, true, f)) / f64::from(median(m, false, f).max(1))
    };
    let (r50, r99) = (ratio(RobotModel::Panda, |r| r.p50), ratio(RobotModel::Panda, |r| r.p99));
    let (f50, f99) = (ratio(RobotModel::Fr3, |r| r.p50), ratio(RobotModel::Fr3, |r| r.p99));
    println!("libfranka-rs / bare UDP on protocol 5 (median over rounds): p50 {r50:.2}x, p99 {r99:.2}x");
    println!("franka-rs / bare UDP on protocol 10 (median over rounds): p50 {f50:.2}x, p99 {f99:.2}x");
    if let Some(path) = &a.json {
        let round_json = |(m, lib, s, steal): &(RobotModel, bool, ServerStats, Vec<f64>)| {
            let r = s.round_trip_us;
            serde_json::json!({
                "client": client_name(*m, *lib), "protocol": m.protocol().version(), "robot_model": m.name(),
                "round_trips": r.count, "p50_us": r.p50, "p99_us": r.p99, "p999_us": r.p999, "max_us": r.max,
                "commands_lost": s.commands_lost, "max_lost_in_a_row": s.max_lost_in_a_row,
                "steal_ms_per_cpu": steal,
            })
        };
        let v = serde_json::json!({
            "seconds_per_round": a.seconds,
            "rounds": rows.iter().map(round_json).collect::<Vec<_>>(),
            "ratio_p50": r50,
            "ratio_p99": r99,
            "fr3_ratio_p50": f50,
            "fr3_ratio_p99": f99,
            "fifo": rt.fifo_priority,
            "idle_poll": rt.idle_poll,
        });
        std::fs::write(path, serde_json::to_string_pretty(&v)?)?;
    }
    Ok(())
}
