//! Teleoperation: `twinsync operator` sends an end-effector path (the synthetic star, or a
//! recorded one) as the operator pose stream (`bridge::operator`); `twinsync teleop` is the whole
//! system of the demo with that stream, not the star, as rt-core's targets. The stream is taken
//! here, outside the real-time core, and handed on as `TeleopTarget`s over iceoryx2; when it
//! stops, rt-core's watchdog holds the arm and the status line says so.

use anyhow::Context;
use bridge::operator::{OperatorPose, Receiver, Sender};
use rt_core::frames::TeleopTarget;
use sim_backend::kinematics::{pose_to_array, Pose};
use std::net::UdpSocket;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::mpsc;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// A stream with nothing for this long is called stopped (rt-core's watchdog holds the arm
/// after its own `max-target-age-ms`).
pub const STOPPED_AFTER: Duration = Duration::from_millis(100);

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
}

/// What was sent.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct OperatorSummary {
    /// Poses sent.
    pub sent: u64,
    /// Send errors.
    pub send_errors: u64,
    /// The stream id.
    pub stream_id: String,
}

fn path_poses(o: &OperatorOptions) -> anyhow::Result<Vec<(u64, Pose)>> {
    match &o.path {
        None => {
            let cfg = sim_backend::operator::StarConfig {
                duration_s: o.duration.as_secs_f64(),
                capture_rate_hz: o.rate_hz,
                ..Default::default()
            };
            Ok(sim_backend::operator::star_capture(o.seed, &cfg))
        }
        Some(p) => {
            let r = sim_backend::replay::load_ee_path_replay(
                p,
                &sim_backend::replay::EePathOptions { group: None, time_scale: 1.0 },
            )
            .map_err(|e| anyhow::anyhow!("{e}"))?;
            let every = (1e9 / o.rate_hz) as u64;
            let mut next = 0u64;
            let mut out = Vec::new();
            for t in &r.stream.targets {
                if let sim_backend::targets::Target::Cartesian(pose) = t.target {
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

/// Sends the path as the operator stream, paced in real time, until it ends or `stop`.
pub fn send(o: &OperatorOptions, stop: &AtomicBool) -> anyhow::Result<OperatorSummary> {
    anyhow::ensure!(o.rate_hz.is_finite() && (1.0..=1000.0).contains(&o.rate_hz), "--rate-hz must be within 1..=1000");
    let psk = bridge::keyfile::load(&o.key)?;
    let poses = path_poses(o)?;
    let sock = UdpSocket::bind("127.0.0.1:0").context("cannot open a UDP socket")?;
    sock.connect(&o.to).with_context(|| format!("cannot send to {}", o.to))?;
    let mut tx = Sender::new(&psk);
    let mut sum = OperatorSummary { stream_id: format!("{:016x}", tx.id()), ..Default::default() };
    let start = Instant::now();
    for (t_ns, pose) in poses {
        if stop.load(Relaxed) {
            break;
        }
        let due = Duration::from_nanos(t_ns);
        if let Some(wait) = due.checked_sub(start.elapsed()) {
            std::thread::sleep(wait);
        }
        let q = pose.rotation.coords;
        let p = OperatorPose {
            sent_ns: sim_backend::clock::monotonic_ns(),
            position: [pose.translation.x, pose.translation.y, pose.translation.z],
            orientation: [q.x, q.y, q.z, q.w],
            enabled: true,
        };
        match sock.send(&tx.seal(&p)) {
            Ok(_) => sum.sent += 1,
            Err(_) => sum.send_errors += 1,
        }
    }
    Ok(sum)
}

/// The teleop input as it ran.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct InputSummary {
    /// Where it listened.
    pub listen: String,
    /// Poses accepted and handed to rt-core.
    pub accepted: u64,
    /// Datagrams dropped, by reason.
    pub drops: std::collections::BTreeMap<String, u64>,
    /// Times the stream stopped (nothing for 100 ms) while rt-core ran.
    pub stops: u64,
    /// Targets iceoryx2 could not take.
    pub publish_failures: u64,
}

/// The teleop input: takes the operator stream on `listen` and publishes each pose as a
/// Cartesian `TeleopTarget` under `service_prefix`, until `stop`. Its lines (stream up, stopped)
/// go to `lines`.
pub fn spawn_input(
    listen: String,
    key: PathBuf,
    service_prefix: String,
    stop: Arc<AtomicBool>,
    lines: mpsc::Sender<(&'static str, String)>,
) -> anyhow::Result<std::thread::JoinHandle<InputSummary>> {
    let psk = bridge::keyfile::load(&key)?;
    let sock = UdpSocket::bind(&listen).with_context(|| format!("cannot listen for the operator on {listen}"))?;
    sock.set_read_timeout(Some(Duration::from_millis(10)))?;
    let say = move |l: String| {
        let _ = lines.send(("operator", l));
    };
    say(format!("listening for the operator stream on {listen}"));
    Ok(std::thread::spawn(move || {
        let mut sum = InputSummary { listen: listen.clone(), ..Default::default() };
        let names = rt_core::ipc::ServiceNames::new(&service_prefix);
        let publisher = rt_core::ipc::create_node("twinsync-teleop")
            .and_then(|node| rt_core::ipc::target_publisher(&node, &names).map(|p| (node, p)));
        let (_node, publisher) = match publisher {
            Ok(p) => p,
            Err(e) => {
                say(format!("error: cannot publish targets: {e}"));
                return sum;
            }
        };
        let mut rx = Receiver::new(psk);
        let mut buf = [0u8; 2048];
        let mut last: Option<Instant> = None;
        let mut live = false;
        let mut seq = 0u64;
        while !stop.load(Relaxed) {
            if let Ok(n) = sock.recv(&mut buf) {
                if let Ok((_, p)) = rx.accept(&buf[..n]) {
                    if !p.enabled {
                        continue;
                    }
                    let [x, y, z, w] = p.orientation;
                    let rot = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
                    let pose =
                        Pose::from_parts(nalgebra::Translation3::new(p.position[0], p.position[1], p.position[2]), rot);
                    seq += 1;
                    let t = TeleopTarget::cartesian(seq, sim_backend::clock::monotonic_ns(), pose_to_array(&pose));
                    if rt_core::ipc::send_copy(&publisher, t).is_err() {
                        sum.publish_failures += 1;
                    }
                    last = Some(Instant::now());
                    if !live {
                        live = true;
                        say("the operator stream is live: the arm follows".into());
                    }
                }
            }
            if live && last.is_some_and(|l| l.elapsed() > STOPPED_AFTER) {
                live = false;
                sum.stops += 1;
                say("the operator stream stopped: the arm holds (rt-core's watchdog)".into());
            }
        }
        sum.accepted = rx.accepted;
        sum.drops = rt_core::link::DROP_REASON_NAMES.iter().zip(rx.drops.0).map(|(n, c)| (n.to_string(), c)).collect();
        sum
    }))
}
