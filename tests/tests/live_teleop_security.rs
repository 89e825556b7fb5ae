//! The teleop stream under attack and misuse, on the whole system (`twinsync teleop` on the
//! simulated Panda, `twinsync operator` over real UDP), as the security review of 2026-12-23 found
//! it open: a capture replayed to a restarted receiver, a relay that holds the stream and
//! releases it late, two operators with the key, the enable switch released mid-motion, and a
//! path that leaves the workspace. Each judges the arm by its recorded frames.

use std::net::{Ipv4Addr, SocketAddr, UdpSocket};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use system_tests::live::{bin, key, loopback, read_json, recorded_frames, scratch};
use system_tests::ChildLines;

/// The operator datagram's kind byte (bridge::operator's clear header) of a pose.
const KIND_POSE: u8 = bridge::operator::Kind::Pose as u8;

/// One `twinsync teleop` session.
struct Teleop {
    lines: ChildLines,
    out: PathBuf,
    summary: PathBuf,
}

impl Teleop {
    fn spawn(dir: &Path, name: &str, listen: SocketAddr, key: &Path, duration: &str, extra: &[&str]) -> Self {
        let out = dir.join(name);
        let summary = dir.join(format!("{name}.json"));
        let mut args = vec![
            "teleop".to_string(),
            "--listen".into(),
            listen.to_string(),
            "--key".into(),
            key.display().to_string(),
            "--duration".into(),
            duration.into(),
            "--out-dir".into(),
            out.display().to_string(),
            "--json".into(),
            summary.display().to_string(),
        ];
        args.extend(extra.iter().map(|s| s.to_string()));
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let lines = ChildLines::spawn(bin("twinsync").to_str().unwrap_or_default(), &argv);
        lines.wait_for("the teleop input", |l| l.contains("listening for the operator stream"));
        Self { lines, out, summary }
    }

    /// Waits for the session's end: (its summary, rt-core's, the arm's frames).
    fn finish(mut self) -> (serde_json::Value, serde_json::Value, Frames) {
        self.lines.wait_for("the summary", |l| l.contains("operator stream:"));
        let _ = self.lines.child.wait();
        (read_json(&self.summary), read_json(&self.out.join("rt.json")), recorded_frames(&self.out))
    }
}

fn operator_cmd(dir: &Path, to: SocketAddr, key: &Path, json: &str, extra: &[&str]) -> std::process::Command {
    let mut c = std::process::Command::new(bin("twinsync"));
    c.args(["operator", "--to", &to.to_string(), "--key", &key.display().to_string()])
        .args(["--json", &dir.join(json).display().to_string()])
        .args(extra);
    c
}

/// Runs `twinsync operator` to its end; its summary.
fn operator(dir: &Path, to: SocketAddr, key: &Path, json: &str, extra: &[&str]) -> serde_json::Value {
    let out = operator_cmd(dir, to, key, json, extra).output().expect("the operator runs");
    assert!(out.status.success(), "operator failed: {}", String::from_utf8_lossy(&out.stderr));
    read_json(&dir.join(json))
}

/// How far the arm got from its first recorded joint angles, rad (the largest over joints and
/// frames).
fn travel(frames: &[(u64, [f64; 7], bool)]) -> f64 {
    let first = frames.first().map(|f| f.1).expect("frames");
    frames.iter().map(|f| (0..7).map(|j| (f.1[j] - first[j]).abs()).fold(0.0, f64::max)).fold(0.0, f64::max)
}

fn u(v: &serde_json::Value) -> u64 {
    v.as_u64().unwrap_or_else(|| panic!("not a count: {v}"))
}

fn drops_total(s: &serde_json::Value) -> u64 {
    s["operator"]["drops"].as_object().map_or(0, |m| m.values().filter_map(|v| v.as_u64()).sum())
}

/// A UDP relay on the path between the operator and the receiver (an on-path host): it keeps a
/// copy of every datagram the operator sends, with its time, and can hold the poses back.
/// Datagrams captured on the path, each with when it came.
type Capture = Vec<(Duration, Vec<u8>)>;

/// rt-core's recorded frames: (slot, joints, whether a real reading).
type Frames = Vec<(u64, [f64; 7], bool)>;

struct Relay {
    addr: SocketAddr,
    stop: Arc<AtomicBool>,
    captured: Arc<Mutex<Capture>>,
    join: std::thread::JoinHandle<()>,
}

impl Relay {
    fn start(ip: Ipv4Addr, to: SocketAddr, hold_poses: Option<Duration>) -> Self {
        let sock = UdpSocket::bind((ip, 0)).expect("the relay's socket");
        sock.set_read_timeout(Some(Duration::from_millis(1))).expect("time-out");
        let addr = sock.local_addr().expect("addr");
        let (stop, captured) = (Arc::new(AtomicBool::new(false)), Arc::new(Mutex::new(Vec::new())));
        let (stop2, cap2) = (stop.clone(), captured.clone());
        let join = std::thread::spawn(move || {
            let (t0, mut client, mut held) = (Instant::now(), None, std::collections::VecDeque::new());
            let mut buf = [0u8; 2048];
            // on until told, and until everything held went on
            while !stop2.load(Relaxed) || !held.is_empty() {
                if let Ok((n, from)) = sock.recv_from(&mut buf) {
                    let d = buf[..n].to_vec();
                    if from == to {
                        if let Some(c) = client {
                            let _ = sock.send_to(&d, c);
                        }
                    } else {
                        client = Some(from);
                        cap2.lock().expect("capture").push((t0.elapsed(), d.clone()));
                        match hold_poses {
                            Some(h) if d.get(5) == Some(&KIND_POSE) => held.push_back((Instant::now() + h, d)),
                            _ => {
                                let _ = sock.send_to(&d, to);
                            }
                        }
                    }
                }
                while held.front().is_some_and(|(due, _)| *due <= Instant::now()) {
                    if let Some((_, d)) = held.pop_front() {
                        let _ = sock.send_to(&d, to);
                    }
                }
            }
        });
        Self { addr, stop, captured, join }
    }

    /// Stops the relay (after what it holds went on): its address and what it captured.
    fn finish(self) -> (SocketAddr, Capture) {
        self.stop.store(true, Relaxed);
        let _ = self.join.join();
        let c = std::mem::take(&mut *self.captured.lock().expect("capture"));
        (self.addr, c)
    }
}

#[test]
fn a_captured_operator_stream_replayed_to_a_restarted_receiver_is_dropped_and_counted_and_moves_nothing() {
    let test = "teleop-replay";
    let (dir, ip) = (scratch(test), loopback(test));
    let key = key(&dir);
    let listen = SocketAddr::from((ip, 47310));
    let first = Teleop::spawn(&dir, "first", listen, &key, "6s", &[]);
    let relay = Relay::start(ip, listen, None);
    let op = operator(&dir, relay.addr, &key, "operator.json", &["--duration", "2s"]);
    let (from, captured) = relay.finish();
    let (s1, _, frames1) = first.finish();
    assert!(u(&s1["operator"]["commands"]) >= 200, "the captured stream drove the arm: {s1}");
    assert!(travel(&frames1) > 0.05, "and the arm moved");
    let poses = captured.iter().filter(|(_, d)| d.get(5) == Some(&KIND_POSE)).count() as u64;
    assert_eq!(poses, u(&op["sent"]), "the capture holds every pose");

    // the receiver restarts; the capture is replayed from the operator's own address, at its pace
    let second = Teleop::spawn(&dir, "second", listen, &key, "6s", &[]);
    let evil = UdpSocket::bind(from).expect("the operator's address, free again");
    evil.set_nonblocking(true).expect("non-blocking");
    let (t0, mut bytes_in, mut bytes_out, mut buf) = (Instant::now(), 0usize, 0usize, [0u8; 2048]);
    for (at, d) in &captured {
        if let Some(wait) = at.checked_sub(t0.elapsed()) {
            std::thread::sleep(wait);
        }
        bytes_in += evil.send_to(d, listen).expect("send");
        while let Ok(n) = evil.recv(&mut buf) {
            bytes_out += n;
        }
    }
    std::thread::sleep(Duration::from_millis(200));
    while let Ok(n) = evil.recv(&mut buf) {
        bytes_out += n;
    }
    let (s, rt, frames) = second.finish();
    let o = &s["operator"];
    assert_eq!((u(&o["accepted"]), u(&o["commands"]), u(&o["holds"])), (0, 0, 0), "no replayed pose taken: {s}");
    assert_eq!(u(&o["streams_opened"]), 0, "no stream opened from a replayed handshake: {s}");
    // every datagram accounted for: a replayed Hello costs a stateless challenge, the rest a drop
    assert_eq!(drops_total(&s) + u(&o["challenges"]), captured.len() as u64, "every replayed datagram counted: {s}");
    assert!(bytes_out <= bytes_in, "the receiver answered {bytes_out} bytes to {bytes_in} replayed");
    assert_eq!(u(&rt["targets_received"]), 0, "rt-core was handed nothing: {rt}");
    let moved = travel(&frames);
    assert!(moved < 1e-3, "the arm did not move (its joints within {moved:.2e} rad of where they began)");
}

#[test]
fn a_stream_held_by_a_relay_and_released_two_seconds_late_is_refused_as_stale_and_the_arm_holds() {
    let test = "teleop-delay";
    let (dir, ip) = (scratch(test), loopback(test));
    let key = key(&dir);
    let listen = SocketAddr::from((ip, 47311));
    let teleop = Teleop::spawn(&dir, "session", listen, &key, "8s", &[]);
    let relay = Relay::start(ip, listen, Some(Duration::from_secs(2)));
    let op = operator(&dir, relay.addr, &key, "operator.json", &["--duration", "2s"]);
    let (_, captured) = relay.finish();
    let (s, rt, frames) = teleop.finish();
    let held = captured.iter().filter(|(_, d)| d.get(5) == Some(&KIND_POSE)).count() as u64;
    assert_eq!(held, u(&op["sent"]));
    let o = &s["operator"];
    assert_eq!(u(&o["streams_opened"]), 1, "the handshake went through the relay at once: {s}");
    assert_eq!(u(&o["stale"]), held, "every held pose refused as stale: {s}");
    assert_eq!((u(&o["accepted"]), u(&o["commands"])), (0, 0), "{s}");
    assert_eq!(u(&rt["targets_received"]), 0, "{rt}");
    let moved = travel(&frames);
    assert!(moved < 1e-3, "the arm held (its joints within {moved:.2e} rad of where they began)");
}

#[test]
fn of_two_operators_with_the_key_only_the_owner_commands_the_other_is_alarmed_until_the_owner_times_out() {
    let test = "teleop-owner";
    let (dir, ip) = (scratch(test), loopback(test));
    let key = key(&dir);
    let listen = SocketAddr::from((ip, 47312));
    let teleop = Teleop::spawn(&dir, "session", listen, &key, "12s", &[]);
    let mut a = operator_cmd(&dir, listen, &key, "a.json", &["--duration", "3s"]).spawn().expect("operator a");
    teleop.lines.wait_for("a stream owning the arm", |l| l.contains("owns the arm: the arm follows"));
    // b holds its switch from the start (refused: a owns the arm), lets go at 2 s and presses
    // again at 4 s, when a has been silent past the owner time-out (500 ms)
    let b =
        operator_cmd(&dir, listen, &key, "b.json", &["--duration", "6s", "--enable-windows", "0-2,4-", "--seed", "2"])
            .output()
            .expect("operator b");
    assert!(b.status.success(), "operator b failed: {}", String::from_utf8_lossy(&b.stderr));
    assert!(a.wait().expect("operator a").success());
    let (a, b) = (read_json(&dir.join("a.json")), read_json(&dir.join("b.json")));
    let alarm = teleop.lines.wait_for("the alarm", |l| l.contains("ALARM: operator stream"));
    let b_id = b["stream_id"].as_str().expect("b's id");
    assert!(alarm.contains(b_id) && alarm.contains(a["stream_id"].as_str().expect("a's id")), "{alarm}");
    let took = teleop.lines.wait_for("the takeover", |l| l.contains("silent past the owner time-out"));
    assert!(took.contains(b_id), "{took}");
    let (s, rt, _) = teleop.finish();
    let o = &s["operator"];
    assert_eq!(u(&o["ownership_changes"]), 2, "a, then b: {s}");
    assert_eq!(u(&o["streams_opened"]), 2);
    // b's first 2 s at 120 Hz, less its handshake: refused, each one
    let refused = u(&o["refused_not_owner"]);
    assert!((150..=2 * 121).contains(&refused), "{refused} of b's poses refused: {s}");
    assert!(u(&o["commands"]) + refused <= u(&a["sent_enabled"]) + u(&b["sent_enabled"]), "{s}");
    assert!(u(&o["commands"]) > u(&a["sent_enabled"]), "b commanded once it owned the arm: {s}");
    assert_eq!(b["ownership"], "owner", "b was told it owns the arm: {b}");
    assert!(u(&b["told_refused"]) >= 1, "and told it was refused before: {b}");
    assert_eq!(u(&rt["targets_rejected"]), 0);
    let log = std::fs::read_to_string(dir.join("session").join("parts.log")).expect("the session's log");
    assert!(log.contains(&format!("operator: ALARM: operator stream {b_id} refused")), "the alarm is in the log");
}

#[test]
fn releasing_the_enable_switch_mid_motion_is_a_hold_the_arm_stops_and_stays() {
    use rt_core::frames::status::OPERATOR_HOLD;
    let test = "teleop-release";
    let (dir, ip) = (scratch(test), loopback(test));
    let key = key(&dir);
    let listen = SocketAddr::from((ip, 47313));
    let teleop = Teleop::spawn(&dir, "session", listen, &key, "8s", &[]);
    let op = operator(&dir, listen, &key, "operator.json", &["--duration", "3s", "--enable-windows", "0-1.25"]);
    let (s, rt, _) = teleop.finish();
    let o = &s["operator"];
    let released = u(&op["sent"]) - u(&op["sent_enabled"]);
    assert!(released >= 180, "{released} poses sent with the switch released");
    assert_eq!(u(&o["holds"]), released, "each one a hold target: {s}");
    assert!(u(&rt["operator_holds"]) * 100 >= released * 95, "rt-core took the holds: {rt}");
    // the first frame rt-core marked as holding, and the commanded joint speed around it
    let text = std::fs::read_to_string(dir.join("session").join("frames.csv")).expect("frames");
    let mut rows = text.lines();
    let header: Vec<&str> = rows.next().unwrap_or_default().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap_or_else(|| panic!("no {n}"));
    let (status, q1, qc1) = (col("status"), col("q1"), col("qc1"));
    type Row = (u32, [f64; 7], [f64; 7]);
    let rows: Vec<Row> = rows
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let at = |i: usize| f[i].parse().unwrap_or(f64::NAN);
            (
                f[status].parse().unwrap_or(0),
                core::array::from_fn(|j| at(q1 + j)),
                core::array::from_fn(|j| at(qc1 + j)),
            )
        })
        .collect();
    let h = rows.iter().position(|r| r.0 & OPERATOR_HOLD != 0).expect("a frame holding");
    assert!(h >= 5 && h + 300 < rows.len(), "the hold came mid-session (frame {h} of {})", rows.len());
    let step = |i: usize| (0..7).map(|j| (rows[i].2[j] - rows[i - 1].2[j]).abs()).fold(0.0, f64::max);
    let before = (h - 5..h).map(step).fold(0.0, f64::max);
    assert!(before > 1e-5, "the arm was moving when the switch was released ({before:.2e} rad a cycle)");
    // from the hold's frame on the command never goes faster than it was, and comes to rest
    let peak = before.max(step(h));
    let faster = (h + 1..h + 300).map(step).fold(0.0, f64::max);
    assert!(faster <= peak * 1.001, "the command sped up in the hold ({faster:.2e} against {peak:.2e} rad a cycle)");
    let moving = (h + 100..h + 300).map(step).fold(0.0, f64::max);
    assert!(moving < 1e-7, "at rest 100 ms into the hold ({moving:.2e} rad a cycle)");
    let stop_q = rows[h + 300].1;
    let after = rows[h + 300..]
        .iter()
        .map(|r| (0..7).map(|j| (r.1[j] - stop_q[j]).abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    assert!(after < 1e-3, "and stays ({after:.2e} rad after)");
}

#[test]
fn a_path_through_the_workspace_ceiling_is_clamped_the_arm_stays_inside_and_each_clamp_is_counted() {
    use rt_core::frames::status::ENVELOPE_CLAMPED;
    let test = "teleop-ceiling";
    let (dir, ip) = (scratch(test), loopback(test));
    let key = key(&dir);
    let listen = SocketAddr::from((ip, 47314));
    // the star spans z 0.33..0.57 m: a ceiling at 0.50 m cuts its top
    const CEILING: f64 = 0.50;
    let config = dir.join("limits.toml");
    std::fs::write(&config, format!("[envelope]\nmax-m = [0.85, 0.85, {CEILING}]\n")).expect("config");
    let teleop = Teleop::spawn(&dir, "session", listen, &key, "8s", &["--config", &config.display().to_string()]);
    let op = operator(&dir, listen, &key, "operator.json", &["--duration", "3s"]);
    let (_, rt, frames) = teleop.finish();
    // the star the operator sent (its seed, 1, and rate): the poses above the ceiling
    let star = motion::operator::star_capture(
        1,
        &motion::operator::StarConfig { duration_s: 3.0, capture_rate_hz: 120.0, ..Default::default() },
    );
    assert_eq!(star.len() as u64, u(&op["sent"]), "the operator sent this star");
    let above = star.iter().filter(|(_, p)| p.translation.z > CEILING).count() as u64;
    assert!(above >= 20, "{above} poses of the star above the ceiling");
    let (clamped, taken) = (u(&rt["targets_outside_workspace"]), u(&rt["targets_received"]));
    // the tick takes the newest target each cycle: two poses in one late cycle count once
    assert!(clamped <= above && clamped + (u(&op["sent"]) - taken) >= above, "{clamped} clamped of {above}: {rt}");
    assert_eq!(u(&rt["targets_refused_by_envelope"]), 0, "a star is no jump: {rt}");
    let top = frames.iter().map(|f| franka_facts::kinematics::forward(&f.1).translation.z).fold(f64::MIN, f64::max);
    assert!(top <= CEILING + 1e-3, "the hand stays under the ceiling (highest {top:.4} m)");
    assert!(top >= CEILING - 0.01, "and the path went up to it ({top:.4} m)");
    let text = std::fs::read_to_string(dir.join("session").join("frames.csv")).expect("frames");
    let marked = text.lines().skip(1).filter(|l| {
        l.split(',').nth_back(2).and_then(|s| s.parse::<u32>().ok()).is_some_and(|s| s & ENVELOPE_CLAMPED != 0)
    });
    assert!(marked.count() > 0, "the frames say the envelope acted");
}
