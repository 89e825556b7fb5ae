//! `twinsync operator`: an end-effector path (the synthetic star, or a recorded one) sent as the
//! operator pose stream — the handshake first, then one pose per capture period, the enable
//! switch held in the windows asked for; the receiver's clock probes answered as they come.

use anyhow::Context;
use bridge::operator::{OperatorPose, Ownership, Sender, SenderEvent};
use franka_facts::kinematics::Pose;
use std::net::UdpSocket;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::time::{Duration, Instant};

/// The handshake must finish within this long, or the operator gives up.
const HANDSHAKE_GIVE_UP: Duration = Duration::from_secs(5);

/// What `twinsync operator` sends.
#[derive(Debug, Clone)]
pub struct OperatorOptions {
    /// The teleop endpoint.
    pub to: String,
    /// The pre-shared key file.
    pub key: PathBuf,
    /// A recorded end-effector path (CSV, as `rt-core --source ee-path` reads); `None`: the star.
    pub path: Option<PathBuf>,
    /// Seed of the star.
    pub seed: u64,
    /// Poses per second.
    pub rate_hz: f64,
    /// How long.
    pub duration: Duration,
    /// When the enable switch is held, from the first pose (`None`: always).
    pub enable_windows: Option<Vec<(Duration, Duration)>>,
}

/// What was sent.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct OperatorSummary {
    /// Poses sent.
    pub sent: u64,
    /// Of those, with the enable switch held.
    pub sent_enabled: u64,
    /// Send errors.
    pub send_errors: u64,
    /// The stream id (the last, if the receiver made it handshake again).
    pub stream_id: String,
    /// Handshakes begun.
    pub handshakes: u64,
    /// Poses not sent because no stream was kept at the time (a handshake under way).
    pub skipped_handshaking: u64,
    /// What the receiver last said of this stream's standing.
    pub ownership: Option<Ownership>,
    /// Times the receiver said another stream owns the arm.
    pub told_refused: u64,
}

/// Parses `--enable-windows`: `START-END` pairs in seconds, comma-separated (`0-1.5,2-3`; an
/// empty END holds to the end: `2-`).
pub fn parse_enable_windows(text: &str) -> anyhow::Result<Vec<(Duration, Duration)>> {
    text.split(',')
        .map(|w| {
            let (a, b) =
                w.split_once('-').with_context(|| format!("enable window `{w}`: want START-END in seconds"))?;
            let secs = |s: &str, default: f64| -> anyhow::Result<Duration> {
                let v = if s.trim().is_empty() { default } else { s.trim().parse::<f64>()? };
                anyhow::ensure!(v.is_finite() && v >= 0.0, "enable window `{w}`: seconds must be non-negative");
                Ok(Duration::from_secs_f64(v.min(1e9)))
            };
            let (a, b) = (secs(a, 0.0)?, secs(b, 1e9)?);
            anyhow::ensure!(a < b, "enable window `{w}`: it must end after it starts");
            Ok((a, b))
        })
        .collect()
}

fn path_poses(o: &OperatorOptions) -> anyhow::Result<Vec<(u64, Pose)>> {
    match &o.path {
        None => {
            let cfg = motion::operator::StarConfig {
                duration_s: o.duration.as_secs_f64(),
                capture_rate_hz: o.rate_hz,
                ..Default::default()
            };
            Ok(motion::operator::star_capture(o.seed, &cfg))
        }
        Some(p) => {
            let r =
                motion::replay::load_ee_path_replay(p, &motion::replay::EePathOptions { group: None, time_scale: 1.0 })
                    .map_err(|e| anyhow::anyhow!("{e}"))?;
            let every = (1e9 / o.rate_hz) as u64;
            let mut next = 0u64;
            let mut out = Vec::new();
            for t in &r.stream.targets {
                if let motion::targets::Target::Cartesian(pose) = t.target {
                    if t.t_ns >= next && t.t_ns <= o.duration.as_nanos() as u64 {
                        out.push((t.t_ns, pose));
                        next = t.t_ns + every;
                    }
                }
            }
            Ok(out)
        }
    }
}

/// Reads and answers whatever the receiver sent.
fn drain(sock: &UdpSocket, tx: &mut Sender, sum: &mut OperatorSummary, buf: &mut [u8]) {
    while let Ok(n) = sock.recv(buf) {
        // an error is a datagram not ours, or not genuine: nothing to answer
        if let Ok((reply, event)) = tx.handle(&buf[..n], franka_facts::clock::monotonic_ns()) {
            if let Some(r) = reply {
                if sock.send(&r).is_err() {
                    sum.send_errors += 1;
                }
            }
            match event {
                Some(SenderEvent::Ownership(o)) => {
                    sum.ownership = Some(o);
                    if o == Ownership::Refused {
                        sum.told_refused += 1;
                        println!("twinsync operator: the receiver says another stream owns the arm");
                    }
                }
                Some(SenderEvent::Restarted) => {
                    println!("twinsync operator: the receiver restarted: handshaking again")
                }
                Some(SenderEvent::Accepted { offset_ns, rtt_ns, .. }) => println!(
                    "twinsync operator: stream {:016x} kept (clock offset {:+.3} ms, round trip {:.3} ms)",
                    tx.stream_id(),
                    offset_ns as f64 / 1e6,
                    rtt_ns as f64 / 1e6
                ),
                None => {}
            }
        }
    }
}

/// Sends the path as the operator stream, paced in real time, until it ends or `stop`.
pub fn send(o: &OperatorOptions, stop: &AtomicBool) -> anyhow::Result<OperatorSummary> {
    anyhow::ensure!(o.rate_hz.is_finite() && (1.0..=1000.0).contains(&o.rate_hz), "--rate-hz must be within 1..=1000");
    let psk = bridge::keyfile::load(&o.key)?;
    let poses = path_poses(o)?;
    let to: std::net::SocketAddr = o.to.parse().with_context(|| format!("--to {}: not an address", o.to))?;
    let local = if to.is_ipv4() { "0.0.0.0:0" } else { "[::]:0" };
    let sock = UdpSocket::bind(local).context("cannot open a UDP socket")?;
    sock.connect(to).with_context(|| format!("cannot send to {to}"))?;
    sock.set_nonblocking(true).context("cannot make the socket non-blocking")?;
    let mut tx = Sender::new(psk, franka_facts::clock::monotonic_ns())?;
    let mut sum = OperatorSummary::default();
    let mut buf = [0u8; 512];
    let began = Instant::now();
    while !tx.is_streaming() {
        anyhow::ensure!(
            began.elapsed() < HANDSHAKE_GIVE_UP && !stop.load(Relaxed),
            "no answer from the teleop receiver at {to} within {} s (is it running, with this key?)",
            HANDSHAKE_GIVE_UP.as_secs()
        );
        if let Some(d) = tx.poll(franka_facts::clock::monotonic_ns())? {
            if sock.send(&d).is_err() {
                sum.send_errors += 1;
            }
        }
        drain(&sock, &mut tx, &mut sum, &mut buf);
        std::thread::sleep(Duration::from_millis(1));
    }
    let start = Instant::now();
    for (t_ns, pose) in poses {
        if stop.load(Relaxed) {
            break;
        }
        let due = Duration::from_nanos(t_ns);
        // wait for the pose's time, answering the receiver meanwhile
        while let Some(wait) = due.checked_sub(start.elapsed()) {
            drain(&sock, &mut tx, &mut sum, &mut buf);
            if let Some(d) = tx.poll(franka_facts::clock::monotonic_ns())? {
                if sock.send(&d).is_err() {
                    sum.send_errors += 1;
                }
            }
            std::thread::sleep(wait.min(Duration::from_millis(1)));
        }
        let enabled = o.enable_windows.as_ref().is_none_or(|w| w.iter().any(|(a, b)| (*a..*b).contains(&due)));
        let q = pose.rotation.coords;
        let p = OperatorPose {
            sent_ns: franka_facts::clock::monotonic_ns(),
            position: [pose.translation.x, pose.translation.y, pose.translation.z],
            orientation: [q.x, q.y, q.z, q.w],
            enabled,
        };
        match tx.seal_pose(&p)? {
            None => sum.skipped_handshaking += 1,
            Some(d) => match sock.send(&d) {
                Ok(_) => {
                    sum.sent += 1;
                    sum.sent_enabled += u64::from(enabled);
                }
                Err(_) => sum.send_errors += 1,
            },
        }
    }
    sum.stream_id = format!("{:016x}", tx.stream_id());
    sum.handshakes = tx.handshakes;
    Ok(sum)
}
