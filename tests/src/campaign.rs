//! The fault campaign's session: every process of a live session (twin, impairment proxy, bridge
//! device, agent, rt-core) and the recorder writing its MCAP file, with the readings each fault
//! test makes afterwards — the frames a recording holds, the poses the twin showed, the tick's
//! late wake-ups inside and outside a window — and the lines each part printed, so that a test
//! can ask whether an operator was told what happened.

use crate::live::{bin, read_json, root, scratch, session_file, Addresses, Scratch, Session};
use crate::ChildLines;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// The robot's clock now, ms (slots are robot milliseconds: `CLOCK_MONOTONIC` on this host).
pub fn slot_now() -> u64 {
    franka_facts::clock::monotonic_ns() / 1_000_000
}

/// Sends `sig` to a child.
pub fn signal(c: &ChildLines, sig: libc::c_int) {
    // SAFETY: kill(2) on our own child's pid.
    unsafe { libc::kill(c.child.id() as libc::pid_t, sig) };
}

/// Every line a child printed, kept as it comes (a [`ChildLines`] hands each line out once).
#[derive(Debug, Clone, Default)]
pub struct Said(Arc<Mutex<Vec<String>>>);

impl Said {
    /// Keeps every line of `c` from now on (until it exits).
    pub fn keep(c: &mut ChildLines, name: &'static str) -> Self {
        let s = Said::default();
        c.keep_lines(name, s.0.clone());
        s
    }

    /// The lines so far.
    pub fn lines(&self) -> Vec<String> {
        self.0.lock().unwrap_or_else(std::sync::PoisonError::into_inner).clone()
    }

    /// The first line containing every one of `words`, waiting up to `within`.
    pub fn find(&self, words: &[&str], within: Duration) -> Option<String> {
        let end = std::time::Instant::now() + within;
        loop {
            if let Some(l) = self.lines().into_iter().find(|l| words.iter().all(|w| l.contains(w))) {
                return Some(l);
            }
            if std::time::Instant::now() >= end {
                return None;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// As [`Said::find`], failing the test with the lines said when none has the words.
    pub fn expect(&self, words: &[&str], within: Duration) -> String {
        self.find(words, within).unwrap_or_else(|| panic!("no line with {words:?}; said:\n{}", self.lines().join("\n")))
    }
}

/// One live session with its recorder, started by [`Campaign::start`].
#[derive(Debug)]
pub struct Campaign {
    /// The processes.
    pub s: Session,
    /// The session's scratch folder.
    pub dir: Scratch,
    /// The session file.
    pub file: PathBuf,
    /// The recorder (None while it is down).
    pub recorder: Option<ChildLines>,
    /// What the recorder, the device, the twin and the proxy said.
    pub recorder_said: Said,
    /// The device's lines.
    pub device_said: Said,
    /// The twin's lines.
    pub twin_said: Said,
    /// The proxy's lines.
    pub proxy_said: Said,
    /// The agent.
    pub agent: Option<ChildLines>,
    /// rt-core, running.
    pub rt: Option<std::process::Child>,
}

/// The fixed plan the campaign's agent sends (W = 50, n = 5): the faults are the link's, the
/// recorder's and the processes', so the policy is the plainest one that plans live.
pub const AGENT: &str = "[agent]\npolicy = \"fixed\"\nw = 50\nn = 5\n";

impl Campaign {
    /// Starts the twin, proxy and device, the recorder (into `recording.mcap`, or `out`), the
    /// agent and rt-core for `duration` (the star, seed 1).
    pub fn start(test: &str, duration: &str, channel: &str, link: &str, out: Option<&Path>) -> Self {
        // the witness of the host's stalls runs before the session does
        crate::witness::global();
        let dir = scratch(test);
        let a = Addresses::new(test);
        let file = session_file(&dir, test, &a, duration, 1, channel, link, AGENT);
        let mut s = Session::start(&file, &dir);
        let device_said = Said::keep(s.device.as_mut().expect("device"), "device");
        let twin_said = Said::keep(s.twin.as_mut().expect("twin"), "twin");
        let proxy_said = Said::keep(s.proxy.as_mut().expect("proxy"), "proxy");
        let mut c = Self {
            s,
            recorder: None,
            recorder_said: Said::default(),
            device_said,
            twin_said,
            proxy_said,
            agent: None,
            rt: None,
            file,
            dir,
        };
        let out = out.map_or_else(|| c.dir.join("recording.mcap"), Path::to_path_buf);
        c.start_recorder(&out, "recording.json");
        c.agent = Some(c.s.spawn_agent("agent.json"));
        c.rt = Some(
            std::process::Command::new(bin("rt-core"))
                .args(["--config", &c.file.display().to_string(), "-q"])
                .args(["--json", &c.dir.join("rt.json").display().to_string()])
                .args(["--record", &c.dir.join("frames.csv").display().to_string()])
                .current_dir(root())
                .stdout(std::process::Stdio::null())
                .spawn()
                .expect("rt-core starts"),
        );
        c
    }

    /// Starts a recorder writing `out` with its summary in `json`; waits until it records.
    pub fn start_recorder(&mut self, out: &Path, json: &str) {
        let mut r = self.spawn_recorder(out, json);
        let said = Said::keep(&mut r, "recorder");
        said.expect(&["recording to"], crate::DEADLINE);
        self.recorder_said = said;
        self.recorder = Some(r);
    }

    /// A recorder process (not waited for).
    pub fn spawn_recorder(&self, out: &Path, json: &str) -> ChildLines {
        ChildLines::spawn(
            bin("twinsync").to_str().unwrap_or_default(),
            &[
                "record",
                "--config",
                &self.file.display().to_string(),
                "--out",
                &out.display().to_string(),
                "--json",
                &self.dir.join(json).display().to_string(),
            ],
        )
    }

    /// Waits for rt-core's end (its duration): its summary, or, when it failed, its summary
    /// (null if it wrote none) and how it ended. A campaign test runs its session through
    /// [`crate::live::unless_cut_by_the_host`], so a session the host's stalls cut short (the arm
    /// stopped for lost commands, the witness's stall just before) is run again, and said not
    /// judged if every run was cut so; any other failure of rt-core fails the test.
    pub fn try_wait_rt_core(&mut self) -> Result<serde_json::Value, crate::live::RtFailure> {
        let mut rt = self.rt.take().expect("rt-core is running");
        let status = rt.wait().expect("rt-core ends");
        let path = self.dir.join("rt.json");
        if status.success() {
            return Ok(read_json(&path));
        }
        let summary = std::fs::read_to_string(&path)
            .ok()
            .and_then(|t| serde_json::from_str(&t).ok())
            .unwrap_or(serde_json::Value::Null);
        let said = format!("rt-core ended {status}: {summary}");
        Err((summary, said))
    }

    /// After rt-core: the agent and device exit on their own, the twin and proxy are stopped, the
    /// recorder is stopped with SIGINT (it writes its summary and index).
    pub fn finish(&mut self) {
        if let Some(mut a) = self.agent.take() {
            Session::wait_exit(&mut a);
        }
        if let Some(d) = self.s.device.as_mut() {
            Session::wait_exit(d);
        }
        self.s.stop();
        if let Some(mut r) = self.recorder.take() {
            signal(&r, libc::SIGINT);
            Session::wait_exit(&mut r);
        }
    }
}

/// (seq, stamp_ns) of every frame in a recording, in file order (a cut file is read up to where
/// it is readable).
pub fn recorded_frames(path: &Path) -> Vec<(u64, u64)> {
    topic_values(path, "/arm/frame_timing")
        .iter()
        .map(|v| (v["seq"].as_u64().unwrap_or(u64::MAX), v["stamp_ns"].as_u64().unwrap_or(0)))
        .collect()
}

/// The slots of the twin's poses in a recording.
pub fn recorded_pose_slots(path: &Path) -> Vec<u64> {
    topic_values(path, "/twin/pose").iter().filter_map(|v| v["slot"].as_u64()).collect()
}

fn topic_values(path: &Path, topic: &str) -> Vec<serde_json::Value> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let Ok(stream) = mcap::MessageStream::new(&bytes) else { return Vec::new() };
    stream
        .map_while(Result::ok)
        .filter(|m| m.channel.topic == topic)
        .filter_map(|m| serde_json::from_slice(&m.data).ok())
        .collect()
}

/// Late wake-ups of the tick (frames with `LATE` in rt-core's own recording) per second, inside
/// the slots `from..to` and outside them.
pub fn late_per_s(dir: &Path, from: u64, to: u64) -> (f64, f64) {
    use rt_core::frames::status::LATE;
    let text = std::fs::read_to_string(dir.join("frames.csv")).expect("rt-core's recording");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name}"));
    let (stamp, status) = (col("stamp_ns"), col("status"));
    let (mut inside, mut outside, mut n_in, mut n_out) = (0u64, 0u64, 0u64, 0u64);
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        let slot = f[stamp].parse::<u64>().unwrap_or(0) / 1_000_000;
        let late = f[status].parse::<u32>().unwrap_or(0) & LATE != 0;
        if (from..to).contains(&slot) {
            n_in += 1;
            inside += u64::from(late);
        } else {
            n_out += 1;
            outside += u64::from(late);
        }
    }
    (inside as f64 * 1000.0 / n_in.max(1) as f64, outside as f64 * 1000.0 / n_out.max(1) as f64)
}

/// rt-core kept its 1 kHz tick through the fault in `window` (slots `from..to`): it finished,
/// every tick published a frame, and the tick woke late inside the window no more often than this
/// machine's own stalls make it elsewhere in the session (3× their rate and 2 a second of slack: a
/// tick that waited on a faulty peer would be late every period of the fault). When it woke late
/// more often, the independent witness ([`crate::witness`], a process of its own) must have missed
/// at least one deadline per two of the excess late wake-ups *inside the fault's window*, and the
/// rate is said not judged (so CI runs the test again later). For a fault that lasts the whole
/// session (`None`), late wake-ups are held to 1 % of the ticks instead, the excess judged by the
/// witness over the loop's life; at most 1 % may be behind the tick's own work (rt-core's split).
pub fn assert_tick_kept(rt: &serde_json::Value, dir: &Path, window: Option<(u64, u64)>) {
    assert_eq!(rt["end"], "finished", "{rt}");
    assert_eq!(rt["frames_published"], rt["ticks"], "{rt}");
    assert_eq!(rt["publish_failures"], 0, "{rt}");
    let Some((from, to)) = window else {
        let (late, ticks) = (rt["late_wakeups"].as_u64().unwrap_or(u64::MAX), rt["ticks"].as_u64().unwrap_or(0));
        let own = rt["late_wakeups_overdue"].as_u64().unwrap_or(u64::MAX);
        eprintln!(
            "late wake-ups: {late} in {ticks} ticks, {own} behind the tick's own work; overruns {}",
            rt["overruns"]
        );
        // a tick slowed or blocked by the fault runs past its deadline: its own late wake-ups
        assert!(
            own.saturating_mul(100) <= ticks,
            "{own} of the tick's wake-ups in {ticks} ticks were late by its own work"
        );
        if late * 100 > ticks {
            // more, woken late from deadlines not yet passed, are the host's only if the witness
            // missed deadlines over the loop for them
            let (host, seen) = crate::live::host_stalled_over_loop(rt, late - ticks / 100);
            assert!(host, "{late} late wake-ups in {ticks} ticks, {own} the tick's own; {seen}");
            crate::not_judged(&format!(
                "the tick's late wake-ups against 1 % of {ticks} ticks: {late}, of which {own} behind its own work (held \
                 to 1 %); {seen}"
            ));
        }
        return;
    };
    let (inside, outside) = late_per_s(dir, from, to);
    let (late, own) =
        (rt["late_wakeups"].as_u64().unwrap_or(0), rt["late_wakeups_overdue"].as_u64().unwrap_or(u64::MAX));
    eprintln!(
        "late wake-ups: {inside:.2}/s during the fault, {outside:.2}/s outside it; {late} in the session, {own} behind \
         the tick's own work; overruns {}",
        rt["overruns"]
    );
    if inside <= 3.0 * outside + 2.0 {
        return;
    }
    // More during the fault than the machine's stalls make elsewhere: a tick that waited on the
    // faulty peer ran past its deadlines itself; the excess is the host's only if the witness,
    // another process, missed deadlines inside the same window for it (a new process starting
    // on a 2-core machine takes CPU from the tick's vCPU without the tick waiting on it, and
    // from the witness's thread there too).
    let excess = ((inside - (3.0 * outside + 2.0)) * (to - from) as f64 / 1000.0).ceil() as u64;
    let seen = crate::witness::global().seen(from * 1_000_000, to * 1_000_000);
    assert!(
        2 * seen.missed >= excess,
        "the tick woke late {inside:.2}/s during the fault, {outside:.2}/s outside it ({excess} late wake-ups too \
         many in the window), and {own} of its {late} late wake-ups were behind its own work; in the fault's window \
         {seen}"
    );
    crate::not_judged(&format!(
        "the tick's late wake-ups during the fault against 3x the rest of the session + 2/s: {inside:.2}/s against \
         {outside:.2}/s ({excess} too many); in the fault's window {seen}"
    ));
}

/// Prints one `campaign {json}` line of a fault's figures (`tools/bench/fault-campaign.sh`
/// collects them into `docs/data/fault-campaign.json`).
pub fn report(fault: &str, rt: &serde_json::Value, window: Option<(u64, u64)>, dir: &Path, more: serde_json::Value) {
    let (inside, outside) = window.map_or((f64::NAN, f64::NAN), |(a, b)| late_per_s(dir, a, b));
    let mut v = serde_json::json!({
        "fault": fault,
        "ticks": rt["ticks"], "frames_published": rt["frames_published"], "overruns": rt["overruns"],
        "late_per_s_during": (inside.is_finite()).then_some(inside),
        "late_per_s_outside": (outside.is_finite()).then_some(outside),
    });
    if let (Some(o), Some(m)) = (v.as_object_mut(), more.as_object()) {
        o.extend(m.clone());
    }
    eprintln!("campaign {v}");
}

/// Every frame rt-core published is in the recording, once, in order.
pub fn assert_recording_complete(path: &Path, published: u64) {
    let frames = recorded_frames(path);
    assert_eq!(frames.len() as u64, published, "frames recorded against published");
    for (i, (seq, _)) in frames.iter().enumerate() {
        assert_eq!(*seq, i as u64, "frame {i} of the recording has seq {seq}");
    }
}
