//! A whole live session for the tests: the twin endpoint, the impairment proxy, the bridge
//! device, the agent and rt-core as separate processes (the workspace's own binaries), wired by
//! one session file on loopback addresses of their own, and the reference viewer receiver.

use crate::ChildLines;
use std::io::Write;
use std::net::{SocketAddr, UdpSocket};
use std::os::unix::fs::OpenOptionsExt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// A binary of the workspace, built beside the test (`target/<profile>/NAME`).
pub fn bin(name: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap_or_default();
    let dir = exe.parent().and_then(Path::parent).map(Path::to_path_buf).unwrap_or_default();
    let p = dir.join(name);
    assert!(p.is_file(), "{} is not built (cargo build --workspace --bins)", p.display());
    p
}

/// The workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A loopback address of this test alone (127.x.y.z from the test name and the process id).
pub fn loopback(test: &str) -> std::net::Ipv4Addr {
    let h = test.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3));
    let pid = u64::from(std::process::id());
    std::net::Ipv4Addr::new(127, 20 + (h % 200) as u8, 1 + (pid % 250) as u8, 1 + ((pid / 250 + h / 200) % 250) as u8)
}

/// A scratch folder for one test: removed when the test passes, kept (and its path printed) when it
/// fails, so a failed run can be read and a green one leaves nothing behind. A system test writes
/// its processes' logs and recordings here (tens of MB); kept after every run, they filled the disk.
#[derive(Debug)]
pub struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::thread::panicking() {
            eprintln!("test failed: its processes' logs are kept in {}", self.0.display());
        } else if let Err(e) = std::fs::remove_dir_all(&self.0) {
            eprintln!("cannot remove {}: {e}", self.0.display());
        }
    }
}

/// A fresh scratch folder for one test (see [`Scratch`]).
pub fn scratch(test: &str) -> Scratch {
    let d = std::env::temp_dir().join(format!("twinsync-live-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("cannot create {}: {e}", d.display()));
    Scratch(d)
}

/// Writes a fresh key (mode 600) to `dir/key`.
pub fn key(dir: &Path) -> PathBuf {
    let p = dir.join("key");
    let mut f = std::fs::OpenOptions::new().write(true).create_new(true).mode(0o600).open(&p).expect("key file");
    let bytes: Vec<u8> = (0..32).map(|i| (i as u8).wrapping_mul(37).wrapping_add(std::process::id() as u8)).collect();
    let hex: String = bytes.iter().map(|b| format!("{b:02x}")).collect();
    writeln!(f, "{hex}").expect("write key");
    p
}

/// The addresses of one session.
#[derive(Debug, Clone)]
pub struct Addresses {
    /// The twin endpoint.
    pub twin: SocketAddr,
    /// The proxy (where the device sends).
    pub proxy: SocketAddr,
    /// The reference viewer.
    pub viewer: SocketAddr,
}

impl Addresses {
    /// Addresses on this test's loopback address.
    pub fn new(test: &str) -> Self {
        let ip = loopback(test);
        Self {
            twin: SocketAddr::from((ip, 47100)),
            proxy: SocketAddr::from((ip, 47101)),
            viewer: SocketAddr::from((ip, 47102)),
        }
    }
}

/// `[link]` settings of the agreement tests: D_max covers this VM's scheduling spikes too (a
/// sample held up in the proxy or the twin by a stall would be stale, a loss the offline channel
/// does not have), and the twin counts as silent only after 300 ms (a stall is not a fault there;
/// the fault tests keep the default, 75 ms).
pub const CALM_LINK: &str = "d-max-margin-ms = 10\ntwin-silence-ms = 300";

/// The session file of a live test: `link` goes into `[link]`, `extra` is appended (the
/// `[agent]` section and any more).
/// rt-core runs at SCHED_FIFO 80 as in production (as root; it falls back to the normal
/// scheduler and says so otherwise): under the normal scheduler this VM's stalls lose states,
/// and the arm's path then jumps between consecutive slots. A stall long enough to stop the arm
/// (communication_constraints_violation) is recovered from, up to five times, as on the bench.
#[allow(clippy::too_many_arguments)]
pub fn session_file(
    dir: &Path,
    test: &str,
    a: &Addresses,
    duration: &str,
    seed: u64,
    channel: &str,
    link: &str,
    extra: &str,
) -> PathBuf {
    let key = key(dir);
    let text = format!(
        r#"[session]
duration = "{duration}"
seed = {seed}
source = "star"
[rt]
priority = 80
lock-memory = false
[control]
auto-recover = 5
[ipc]
service-prefix = "{prefix}"
[link]
twin-address = "{proxy}"
key-file = "{key}"
{link}
[twin]
listen = "{twin}"
viewers = ["{viewer}"]
[proxy]
listen = "{proxy}"
twin = "{twin}"
seed = {seed}
{channel}
{extra}
"#,
        prefix = crate::prefix(test),
        proxy = a.proxy,
        twin = a.twin,
        viewer = a.viewer,
        key = key.display(),
    );
    let p = dir.join("session.toml");
    std::fs::write(&p, text).expect("session file");
    p
}

/// Poses received by the reference viewer, with the raw bytes' decoded value.
#[derive(Debug, Default)]
pub struct Viewer {
    /// Every pose.
    pub poses: Arc<Mutex<Vec<bridge::viewer::Pose>>>,
    /// Datagrams that were not poses.
    pub junk: Arc<Mutex<u64>>,
}

impl Viewer {
    /// Listens on `addr` in a thread until the process ends.
    pub fn listen(addr: SocketAddr) -> Self {
        let sock = UdpSocket::bind(addr).unwrap_or_else(|e| panic!("viewer cannot bind {addr}: {e}"));
        let v = Viewer::default();
        let (poses, junk) = (v.poses.clone(), v.junk.clone());
        std::thread::spawn(move || {
            let mut buf = [0u8; 2048];
            while let Ok(n) = sock.recv(&mut buf) {
                match bridge::viewer::Pose::decode(&buf[..n]) {
                    Some(p) => poses.lock().unwrap_or_else(std::sync::PoisonError::into_inner).push(p),
                    None => *junk.lock().unwrap_or_else(std::sync::PoisonError::into_inner) += 1,
                }
            }
        });
        v
    }

    /// The poses so far.
    pub fn poses(&self) -> Vec<bridge::viewer::Pose> {
        self.poses.lock().unwrap_or_else(std::sync::PoisonError::into_inner).clone()
    }
}

/// The long-running processes of a session.
#[derive(Debug)]
pub struct Session {
    /// The session file.
    pub file: PathBuf,
    /// Scratch folder (JSON summaries land here).
    pub dir: PathBuf,
    /// The twin endpoint.
    pub twin: Option<ChildLines>,
    /// The proxy.
    pub proxy: Option<ChildLines>,
    /// The bridge device.
    pub device: Option<ChildLines>,
    /// The agent.
    pub agent: Option<ChildLines>,
}

fn cfg(file: &Path) -> String {
    file.display().to_string()
}

impl Session {
    /// Starts the twin and the proxy, then the device, and waits for the device's session.
    pub fn start(file: &Path, dir: &Path) -> Self {
        let f = cfg(file);
        let j = |n: &str| dir.join(n).display().to_string();
        let twin = ChildLines::spawn(
            bin("bridge").to_str().unwrap_or_default(),
            &["twin", "--config", &f, "--json", &j("twin.json")],
        );
        twin.wait_for("twin listening", |l| l.contains("listening on"));
        let proxy = ChildLines::spawn(
            bin("twinsync").to_str().unwrap_or_default(),
            &["proxy", "--config", &f, "--json", &j("proxy.json")],
        );
        proxy.wait_for("proxy listening", |l| l.contains("listening on"));
        let device = Self::spawn_device(file, dir, "device.json");
        let from = device.wait_for("device address", |l| l.contains("sending from"));
        let up = device.wait_for("session up", |l| l.contains("is up"));
        let s = Self {
            file: file.to_path_buf(),
            dir: dir.to_path_buf(),
            twin: Some(twin),
            proxy: Some(proxy),
            device: Some(device),
            agent: None,
        };
        s.record_device(&from, &up);
        s
    }

    fn record_device(&self, from: &str, up: &str) {
        let addr = from.split_whitespace().find(|w| w.parse::<SocketAddr>().is_ok()).unwrap_or_default();
        let session = up.split_whitespace().nth(3).unwrap_or_default();
        let _ = std::fs::write(self.dir.join("device-address"), addr);
        let _ = std::fs::write(self.dir.join("session-id"), session);
    }

    /// The device's local address and the session id of its first session.
    pub fn device_identity(&self) -> (SocketAddr, u64) {
        let a = std::fs::read_to_string(self.dir.join("device-address")).unwrap_or_default();
        let s = std::fs::read_to_string(self.dir.join("session-id")).unwrap_or_default();
        (a.trim().parse().expect("the device's address"), u64::from_str_radix(s.trim(), 16).expect("a session id"))
    }

    /// A bridge device process.
    pub fn spawn_device(file: &Path, dir: &Path, json: &str) -> ChildLines {
        let j = dir.join(json).display().to_string();
        ChildLines::spawn(
            bin("bridge").to_str().unwrap_or_default(),
            &["device", "--config", &cfg(file), "--json", &j, "--idle-exit-ms", "1500"],
        )
    }

    /// An agent process writing `json` (and the display log beside it).
    pub fn spawn_agent(&self, json: &str) -> ChildLines {
        let j = self.dir.join(json).display().to_string();
        let d = self.dir.join(format!("{json}.display")).display().to_string();
        let a = ChildLines::spawn(
            bin("agent").to_str().unwrap_or_default(),
            &["run", "--config", &cfg(&self.file), "--json", &j, "--display-log", &d],
        );
        a.wait_for("agent running", |l| l.contains("running"));
        a
    }

    /// Runs rt-core to its end (the session's duration, real time) from the workspace root.
    pub fn run_rt_core(&self) -> serde_json::Value {
        self.try_run_rt_core().unwrap_or_else(|(_, said)| panic!("rt-core failed: {said}"))
    }

    /// Runs rt-core to its end: its summary, or, when it failed, its summary (null if it wrote
    /// none) and what it printed.
    pub fn try_run_rt_core(&self) -> Result<serde_json::Value, RtFailure> {
        let j = self.dir.join("rt.json");
        let _ = std::fs::remove_file(&j);
        let rec = self.dir.join("frames.csv");
        let out = std::process::Command::new(bin("rt-core"))
            .args(["--config", &cfg(&self.file), "--json", &j.display().to_string(), "-q"])
            .args(["--record", &rec.display().to_string()])
            .current_dir(root())
            .output()
            .expect("rt-core runs");
        let summary = if j.is_file() { read_json(&j) } else { serde_json::Value::Null };
        if out.status.success() {
            return Ok(summary);
        }
        Err((summary, format!("{}{}", String::from_utf8_lossy(&out.stderr), String::from_utf8_lossy(&out.stdout))))
    }

    /// Every part of the session in `file` with an agent, to the session's end: rt-core's
    /// summary or its failure ([`Session::try_run_rt_core`]), the others left to end on their
    /// own (the agent and the device) or stopped (the twin and the proxy).
    pub fn run_with_agent(file: &Path, dir: &Path) -> Result<serde_json::Value, RtFailure> {
        let mut s = Self::start(file, dir);
        let mut agent = s.spawn_agent("agent.json");
        let rt = s.try_run_rt_core();
        Self::wait_exit(&mut agent);
        if let Some(d) = s.device.as_mut() {
            Self::wait_exit(d);
        }
        s.stop();
        rt
    }

    /// Waits for a child to exit on its own (after the frames stop), up to a minute.
    pub fn wait_exit(child: &mut ChildLines) {
        let end = Instant::now() + Duration::from_secs(60);
        while Instant::now() < end {
            if let Ok(Some(_)) = child.child.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        panic!("a child did not exit within a minute");
    }

    /// Ends the twin and the proxy with SIGINT, so they write their summaries.
    pub fn stop(&mut self) {
        for c in [self.twin.as_mut(), self.proxy.as_mut()].into_iter().flatten() {
            // SAFETY: kill(2) on our own child's pid.
            unsafe { libc::kill(c.child.id() as libc::pid_t, libc::SIGINT) };
        }
        for c in [self.twin.as_mut(), self.proxy.as_mut()].into_iter().flatten() {
            Self::wait_exit(c);
        }
    }
}

/// The joint angles of rt-core's recording (`--record`) by slot (robot time in ms, its
/// `stamp_ns` column), with the slots whose state the robot lost filled by a straight line (the
/// arm moved through them) and marked: (slot, q, recorded).
pub fn recorded_frames(dir: &Path) -> Vec<(u64, [f64; 7], bool)> {
    let raw = recorded_rows(dir);
    let mut out: Vec<(u64, [f64; 7], bool)> = Vec::with_capacity(raw.len());
    for (slot, q) in raw {
        if let Some(&(prev, pq, _)) = out.last() {
            if slot <= prev {
                continue;
            }
            for s in prev + 1..slot {
                let t = (s - prev) as f64 / (slot - prev) as f64;
                out.push((s, core::array::from_fn(|j| pq[j] + (q[j] - pq[j]) * t), false));
            }
        }
        out.push((slot, q, true));
    }
    out
}

/// Slots where the machine disturbed the arm, as the agent marks them
/// ([`agent::live::stalls`]: a stall that lost 5 states or more, or a reflex, and the 200 slots
/// after each). The twin then tracks a jump or a sudden stop, which its predictor follows very
/// differently on any other set of samples, so comparisons leave out the segments that see one.
/// (A state or two lost is a straight line through the gap: kept.)
pub fn disturbed_slots(dir: &Path) -> std::collections::BTreeSet<u64> {
    use rt_core::frames::status::REFLEX;
    let text = std::fs::read_to_string(dir.join("frames.csv")).expect("the recording");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name}"));
    let (stamp, status) = (col("stamp_ns"), col("status"));
    let mut stalls = agent::live::stalls::Stalls::default();
    let (mut prev, mut out) = (None, std::collections::BTreeSet::new());
    // a frame's stall reaches back only to the frame before it: every slot up to it is final
    let mut asked = None;
    let mut ask = |stalls: &mut agent::live::stalls::Stalls, upto: u64, asked: &mut Option<u64>| {
        for s in asked.map_or(upto, |a: u64| a + 1)..=upto {
            if stalls.disturbs(s) {
                out.insert(s);
            }
        }
        *asked = Some(upto);
    };
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        let slot = f[stamp].parse::<u64>().unwrap_or(0) / 1_000_000;
        if prev.is_some_and(|p| slot <= p) {
            continue;
        }
        stalls.on_frame(prev, slot, f[status].parse::<u32>().unwrap_or(0) & REFLEX != 0);
        ask(&mut stalls, slot, &mut asked);
        prev = Some(slot);
    }
    if let Some(last) = prev {
        ask(&mut stalls, last + agent::live::stalls::REACH_SLOTS, &mut asked);
    }
    out
}

fn recorded_rows(dir: &Path) -> Vec<(u64, [f64; 7])> {
    let text = std::fs::read_to_string(dir.join("frames.csv")).expect("the recording");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name}"));
    let q: Vec<usize> = (1..=7).map(|j| col(&format!("q{j}"))).collect();
    let stamp = col("stamp_ns");
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let v = |i: usize| f[i].parse::<f64>().unwrap_or(f64::NAN);
            (f[stamp].parse::<u64>().unwrap_or(0) / 1_000_000, core::array::from_fn(|j| v(q[j])))
        })
        .collect()
}

/// Reads a JSON file, waiting up to 10 s for it to appear.
pub fn read_json(p: &Path) -> serde_json::Value {
    let end = Instant::now() + Duration::from_secs(10);
    loop {
        if let Ok(t) = std::fs::read_to_string(p) {
            if let Ok(v) = serde_json::from_str(&t) {
                return v;
            }
        }
        assert!(Instant::now() < end, "{} never appeared", p.display());
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// One segment's (first slot, load n/W, error; NaN unknown).
pub type SegmentOutcome = (u64, f64, f64);

/// The live agent's segments from its summary.
pub fn live_segments(agent: &serde_json::Value) -> Vec<SegmentOutcome> {
    agent["segments"]
        .as_array()
        .expect("segments")
        .iter()
        .map(|s| {
            let (w, n) = (s["w"].as_f64().unwrap_or(1.0), s["n"].as_f64().unwrap_or(0.0));
            (s["first_slot"].as_u64().unwrap_or(0), n / w, s["error_deg2"].as_f64().unwrap_or(f64::NAN))
        })
        .collect()
}

/// Mean load over every segment, mean error over the known segments the machine did not disturb
/// (`w` slots each at most: a segment is disturbed when any of its slots is).
pub fn means(disturbed: &std::collections::BTreeSet<u64>, segs: &[SegmentOutcome], w: u64) -> (f64, f64, usize) {
    let load = segs.iter().map(|s| s.1).sum::<f64>() / segs.len().max(1) as f64;
    let clean: Vec<f64> = segs
        .iter()
        .filter(|s| s.2.is_finite() && disturbed.range(s.0..s.0 + w).next().is_none())
        .map(|s| s.2)
        .collect();
    (load, clean.iter().sum::<f64>() / clean.len().max(1) as f64, segs.len() - clean.len())
}

/// Whether the independent witness ([`crate::witness`], a process of its own) saw the host stall
/// rt-core in the [`crate::witness::BEFORE_END_NS`] before its loop ended: one stall of at least
/// [`crate::witness::LONGEST_FOR_A_REFLEX_NS`], as one that takes 20 commands in a row is. Says what it saw either way. rt-core's own count of its late wake-ups is no
/// witness: the component judged does not testify for itself.
pub fn host_stalled_at_end(rt: &serde_json::Value) -> (bool, String) {
    let Some((_, end)) = crate::witness::loop_window(rt) else {
        return (false, "rt-core wrote no loop window: nothing to judge the host by".into());
    };
    let seen = crate::witness::global().seen(end.saturating_sub(crate::witness::BEFORE_END_NS), end);
    let words = format!("in the {} ms before rt-core's loop ended, {seen}", crate::witness::BEFORE_END_NS / 1_000_000);
    (seen.longest_ns >= crate::witness::LONGEST_FOR_A_REFLEX_NS, words)
}

/// Whether the witness's missed deadlines over rt-core's whole loop account for `losses` cycles
/// it lost (states, disturbed slots): at least one missed deadline per two losses, the FCI rig's
/// rule ([`crate::fci`]). Says what it saw either way.
pub fn host_stalled_over_loop(rt: &serde_json::Value, losses: u64) -> (bool, String) {
    let Some((from, to)) = crate::witness::loop_window(rt) else {
        return (false, "rt-core wrote no loop window: nothing to judge the host by".into());
    };
    let seen = crate::witness::global().seen(from, to);
    (2 * seen.missed >= losses.max(1), format!("{losses} cycles lost over rt-core's loop; {seen}"))
}

/// Whether rt-core ended because the arm stopped for lost commands
/// (`communication_constraints_violation`: 20 in a row, as the Panda does, after the session
/// file's five recoveries) and the witness saw the host stall just before
/// ([`host_stalled_at_end`]): the session is too short to judge, and not the product's doing.
pub fn stopped_by_the_host(rt: &serde_json::Value) -> (bool, String) {
    let (host, seen) = host_stalled_at_end(rt);
    (rt["end"] == "reflex" && rt["reflex"] == "communication_constraints_violation" && host, seen)
}

/// What a failed rt-core left: its summary (null if it wrote none) and what it printed.
pub type RtFailure = (serde_json::Value, String);

/// Runs a live session (`once`) until one is not cut short by the host: run
/// again (at most [`crate::RUNS`] times, said) when the arm stopped for lost commands and the
/// witness saw the host stall just before ([`stopped_by_the_host`]), `None` (said not judged, so
/// that CI runs the test again later and fails it if it is still not judged) when every run was
/// cut so; any other failure of rt-core fails the test.
pub fn unless_cut_by_the_host<T>(what: &str, mut once: impl FnMut() -> Result<T, RtFailure>) -> Option<T> {
    crate::witness::global();
    for attempt in 1..=crate::RUNS {
        let (rt, said) = match once() {
            Ok(t) => return Some(t),
            Err(e) => e,
        };
        let (host, seen) = stopped_by_the_host(&rt);
        assert!(
            rt["end"] == "reflex" && rt["reflex"] == "communication_constraints_violation",
            "rt-core failed: {said}"
        );
        let cut = format!(
            "{what}: the arm stopped run {attempt} for lost commands after {} ticks ({} states lost); {seen}",
            rt["ticks"], rt["states_lost"]
        );
        if !crate::run_again(&cut, host, attempt) {
            break;
        }
    }
    None
}

/// Segments (windows) a comparison rests on at the least when more than a fifth were left out.
pub const MIN_JUDGED: usize = 50;

/// A comparison left out `left_out` of `total` segments (windows) to the machine's disturbances
/// (rt-core's lost states and reflexes): at most a fifth may be. More is the machine's, and the
/// comparison stands on what is left, only when the witness's missed deadlines over the loop
/// account for the states lost ([`host_stalled_over_loop`]) and at least [`MIN_JUDGED`] are
/// left; that is said ([`crate::not_judged`]: CI runs the test again later, and fails it when the
/// rerun leaves out as many). Otherwise it fails.
pub fn assert_enough_judged(what: &str, left_out: usize, total: usize, rt: &serde_json::Value) {
    if left_out * 5 < total {
        return;
    }
    let (host, seen) = host_stalled_over_loop(rt, rt["states_lost"].as_u64().unwrap_or(u64::MAX));
    assert!(host, "{what}: {left_out} of {total} left out, and not the host's doing: {seen}");
    assert!(total - left_out >= MIN_JUDGED, "{what}: {left_out} of {total} left out, too few left: {seen}");
    crate::not_judged(&format!(
        "{what}: judged on {} of {total}, {left_out} left out to the host's stalls ({seen})",
        total - left_out
    ));
}
