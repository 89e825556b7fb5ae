//! `twinsync demo`: the whole system on the simulated Panda, every part its own process, as the
//! design draws it — rt-core (1 kHz, the star operator), the agent (the shipped KC-TD3 actor), the
//! bridge device, the impairment proxy (50 ms each way, 1 % loss), the bridge twin — wired by one
//! session file on a loopback address and iceoryx2 prefix of its own (two demos side by side do
//! not collide), then a summary against what the paper's Baseline (every sample, no prediction)
//! gives on the same motion and channel.

use crate::sibling_binary;
use agent::env::EnvConfig;
use anyhow::{bail, Context};
use codesign::channel::{ChannelConfig, DelayModel, LossModel};
use codesign::twin::TwinConfig;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::mpsc::channel;
use std::time::{Duration, Instant};

/// What the demo is asked to run.
#[derive(Debug, Clone)]
pub struct DemoOptions {
    /// Session length, e.g. "20s".
    pub duration: String,
    /// kc-td3, fixed, deadband, deadband-resynced, event-triggered or baseline.
    pub policy: String,
    /// One-way delay each way, ms.
    pub delay_ms: f64,
    /// Loss device to twin.
    pub loss: f64,
    /// A joint trajectory to replay instead of the star operator.
    pub trajectory: Option<PathBuf>,
    /// Seed of the world, the operator and the channel.
    pub seed: u64,
    /// Reflexes recovered from before the session ends.
    pub auto_recover: u32,
    /// `report` or `predictions`.
    pub feedback: String,
    /// Where the session's files go (default `out/demo-<time>-<pid>`).
    pub out_dir: Option<PathBuf>,
    /// Teleoperation: the operator stream's address and key file, instead of the star.
    pub operator: Option<(String, PathBuf)>,
    /// A session file whose `[envelope]` and `[operator]` sections this session takes (the
    /// workspace and teleop limits, the stream's max-age and owner time-out).
    pub limits: Option<PathBuf>,
    /// The real arm's FCI address (rt-core built with `franka`, or `fr3` for an FR3), instead of
    /// the simulated arm.
    pub robot: Option<String>,
    /// Which arm (the simulated one's limits, or the client to the real one).
    pub robot_model: franka_facts::model::RobotModel,
    /// Serve the twin's page here.
    pub http: Option<String>,
    /// Serve the recorder's channels to Foxglove live here.
    pub foxglove: Option<String>,
    /// More viewers of the twin's pose stream (the recorder is the first).
    pub viewers: Vec<String>,
    /// Split the recording into parts, a new one every this long (`twinsync record --split-every`).
    pub record_split_every: Option<String>,
    /// The bound on the average error, deg^2 (the calibrated sender holds it; the learned
    /// policies were trained for their own).
    pub bound_deg2: Option<f64>,
    /// The calibrated sender's bound as a fraction of the session's Baseline, measured online
    /// (`[agent] bound-fraction`; instead of `bound_deg2`).
    pub bound_fraction: Option<f64>,
    /// The calibrated sender's controller, `ratio` or `bank` (`[agent] calibrator`; None: the
    /// agent's default).
    pub calibrator: Option<String>,
    /// The twin's feedback interval, ms (`[link] feedback-interval-ms`).
    pub feedback_interval_ms: f64,
    /// D_max's margin over the probed one-way delay, ms (`[link] d-max-margin-ms`).
    pub d_max_margin_ms: Option<f64>,
}

/// The demo's summary (`--json`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct DemoSummary {
    /// The arm (rt-core's word for it: `panda`, `fr3`).
    pub robot_model: String,
    /// The policy.
    pub policy: String,
    /// Mean n/W over the agent's segments.
    pub load: f64,
    /// Readings sent per slot.
    pub packets_per_slot: f64,
    /// The live average error, deg^2.
    pub avg_error_deg2: f64,
    /// The Baseline's on the same frames and channel, deg^2.
    pub baseline_avg_error_deg2: f64,
    /// The bound, deg^2.
    pub bound_deg2: Option<f64>,
    /// The impairment proxy's one-way delay each way, ms (the Baseline's channel).
    pub delay_ms: f64,
    /// Its loss, device to twin.
    pub loss: f64,
    /// How rt-core's session ended ("finished", "reflex", …) and the reflex that ended it.
    pub rt_end: Option<String>,
    /// The reflex that ended it, if one did.
    pub rt_reflex: Option<String>,
    /// rt-core's loop on `CLOCK_MONOTONIC` (started, ended), ns: a witness of the host's stalls
    /// beside the demo says what it saw over it.
    pub rt_loop_mono_ns: Option<(u64, u64)>,
    /// Whether the average error is within it.
    pub constraint_met: Option<bool>,
    /// Stalls of rt-core the agent saw in the frames (5 states lost or more in one gap), and
    /// the states lost in them: the host, not the product.
    pub machine_stalls: (u64, u64),
    /// Segments (the deadband's windows) counted, and those the machine disturbed (a stall or
    /// a reflex in them or up to 200 slots before).
    pub segments_disturbed: (u64, u64),
    /// The average error over the segments the machine did not disturb, deg^2.
    pub undisturbed_avg_error_deg2: f64,
    /// Those segments whose error is known.
    pub undisturbed_errors_known: u64,
    /// Whether that average is within the bound.
    pub undisturbed_constraint_met: Option<bool>,
    /// Frames rt-core published.
    pub frames_published: u64,
    /// Samples the bridge device sent.
    pub packets_sent: u64,
    /// Samples the twin did not get (lost, stale or never heard of).
    pub packets_lost: u64,
    /// How long a reading sent was held on the device's host before it was sent (frame stamp
    /// to send: the agent's decision for a sender that decides per reading), µs: median, 99th
    /// percentile, longest.
    pub sample_hold_us: (f64, f64, f64),
    /// The calibrated sender's bound as a fraction of the Baseline (None: absolute).
    pub bound_fraction: Option<f64>,
    /// The calibrated sender's controller (`ratio` or `bank`).
    pub calibrator: Option<String>,
    /// The agent's CPU time over the session, user and system, s.
    pub agent_cpu_s: f64,
    /// The Baseline's error the agent measured online, deg² (the bound is the fraction of it).
    pub baseline_online_deg2: Option<f64>,
    /// Feedback received by the device, bytes per second.
    pub feedback_bytes_per_s: f64,
    /// The calibrated sender run offline on the frames rt-core recorded, over the same channel
    /// (the evaluation's walk): its load and average window error, deg^2.
    pub offline: Option<(f64, f64)>,
    /// The same walk over [`OFFLINE_SEEDS`] channel seeds (the demo's and the ones after it):
    /// where a live run of a closed loop should fall, since which readings the dice take and a
    /// report a slot early or late part the thresholds' paths.
    pub offline_seeds: Option<OfflineSpread>,
    /// The calibrated sender's thresholds live: smallest, mean, largest, deg.
    pub thresholds_deg: Option<(f64, f64, f64)>,
    /// What the link cost both ways, IP and UDP headers included, bytes a second.
    pub wire_bytes_per_s: f64,
    /// Of which the samples'.
    pub sample_wire_bytes_per_s: f64,
    /// Datagrams a second both ways, by kind (sample, feedback, heartbeat, handshake, request,
    /// close) and in `total`.
    pub datagrams_per_s: std::collections::BTreeMap<String, f64>,
    /// Bytes a second both ways, by kind.
    pub wire_bytes_per_s_by_kind: std::collections::BTreeMap<String, f64>,
    /// D_max the probe set, ms.
    pub d_max_ms: f64,
    /// N_min.
    pub n_min: u64,
    /// Times the agent fell back.
    pub fallbacks: u64,
    /// Segments the bridge device ran on its default plan (n = W) because no plan of the
    /// agent's came in time: each is closed and reported like a planned one, without a plan.
    pub default_segments: u64,
    /// The recording of every stream (MCAP; its first part when it was split).
    pub recording: PathBuf,
    /// The files of the recording (more than one when it was split).
    pub recording_parts: u64,
    /// Messages in the recording, per topic.
    pub recorded_messages: std::collections::BTreeMap<String, u64>,
    /// Frames in the recording.
    pub frames_recorded: u64,
    /// Frames the recorder did not see.
    pub frames_missed_by_recorder: u64,
    /// Whether the recording was finished (summary and index written).
    pub recording_finished: bool,
    /// rt-core's own recording of every frame (CSV; the Baseline is computed on it).
    pub frames_csv: PathBuf,
    /// Every line of every part.
    pub parts_log: PathBuf,
    /// The teleop input (teleop sessions).
    pub operator: Option<crate::teleop::InputSummary>,
    /// The session's folder (its file, the key, every part's JSON summary).
    pub dir: PathBuf,
}

pub mod parts;
pub mod session_file;
pub mod status;

use parts::{Part, Parts};
use status::StatusLine;

fn need(name: &str) -> anyhow::Result<PathBuf> {
    sibling_binary(name).with_context(|| {
        format!("{name} is not built beside twinsync: cargo build --release --no-default-features -p rt-core -p agent -p bridge -p tools")
    })
}

fn json(path: &Path) -> serde_json::Value {
    std::fs::read_to_string(path).ok().and_then(|t| serde_json::from_str(&t).ok()).unwrap_or(serde_json::Value::Null)
}

/// Runs the demo; `stop` (Ctrl-C) ends the arm's session early and still summarises it. Every
/// line of every part goes to the session's `parts.log` and into the recording; the terminal
/// shows the status line and the notable lines.
pub fn run(o: &DemoOptions, stop: &AtomicBool) -> anyhow::Result<DemoSummary> {
    let (rt_core, agent_bin, bridge_bin) = (need("rt-core")?, need("agent")?, need("bridge")?);
    let me = std::env::current_exe().context("the demo's own binary")?;
    let pid = std::process::id();
    let dir = out_dir(o, pid)?;
    let key = dir.join("twinsync.key");
    if !key.exists() {
        bridge::keyfile::generate(&key)?;
    }
    // the envelope and the operator's limits: the user's, checked before anything starts
    let (limits, limits_text) = match &o.limits {
        None => (rt_core::config::FileConfig::default(), String::new()),
        Some(p) => limit_sections(p)?,
    };
    let file = dir.join("session.toml");
    let o = &with_bound(o)?;
    let text = session_file::text(o, &session_file::Wiring::new(pid, &key), &limits_text);
    std::fs::write(&file, text)?;
    rt_core::config::FileConfig::load(&file)?;
    let cfg = file.display().to_string();
    let j = |n: &str| dir.join(n).display().to_string();
    let log_path = dir.join("parts.log");
    let log = std::io::BufWriter::new(
        std::fs::File::create(&log_path).with_context(|| format!("cannot create {}", log_path.display()))?,
    );
    let status = std::rc::Rc::new(std::cell::RefCell::new(StatusLine::new()));
    let (tx, rx) = channel();
    let mut parts = Parts { parts: Vec::new(), rx, sink: line_router(status.clone(), log) };
    let recording = dir.join("recording.mcap").display().to_string();
    parts.parts.push(Part::spawn(
        "recorder",
        &me,
        &recorder_args(o, &cfg, &recording, &j("recording.json")),
        &tx,
        true,
    )?);
    parts.wait_line("recorder", "recording to")?;
    let twin_args = ["twin", "--config", &cfg, "--json", &j("twin.json")].map(String::from);
    parts.parts.push(Part::spawn("twin", &bridge_bin, &twin_args, &tx, false)?);
    parts.wait_line("twin", "listening on")?;
    let proxy_args = ["proxy", "--config", &cfg, "--json", &j("proxy.json")].map(String::from);
    parts.parts.push(Part::spawn("proxy", &me, &proxy_args, &tx, false)?);
    parts.wait_line("proxy", "listening on")?;
    let dev_args =
        ["device", "--config", &cfg, "--json", &j("device.json"), "--idle-exit-ms", "2000"].map(String::from);
    parts.parts.push(Part::spawn("device", &bridge_bin, &dev_args, &tx, false)?);
    parts.wait_line("device", "is up")?;
    let agent_args = ["run", "--config", &cfg, "--json", &j("agent.json")].map(String::from);
    parts.parts.push(Part::spawn("agent", &agent_bin, &agent_args, &tx, false)?);
    parts.wait_line("agent", "running")?;
    let input_stop = std::sync::Arc::new(AtomicBool::new(false));
    let input = match &o.operator {
        Some((listen, key)) => Some(crate::teleop::spawn_input(
            listen.clone(),
            key.clone(),
            crate::teleop::receiver_settings(&limits.operator)?,
            format!("twinsync-demo-{pid}"),
            input_stop.clone(),
            tx.clone(),
        )?),
        None => None,
    };
    let rt_args = ["--config", &cfg, "--json", &j("rt.json"), "--record", &j("frames.csv")].map(String::from);
    parts.parts.push(Part::spawn("rt-core", &rt_core, &rt_args, &tx, false)?);
    status.borrow_mut().start();
    follow_the_arm(&mut parts, &status, stop, &dir)?;
    input_stop.store(true, Relaxed);
    let operator = input.and_then(|h| h.join().ok());
    wind_down(&mut parts, &status);
    drop(parts);
    summarise(o, &dir).map(|s| DemoSummary { operator, ..s })
}

/// The session's folder (`--out-dir`, or `out/demo-<time>-<pid>`), made.
fn out_dir(o: &DemoOptions, pid: u32) -> anyhow::Result<PathBuf> {
    let dir = match &o.out_dir {
        Some(d) => d.clone(),
        None => {
            let t = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs());
            PathBuf::from(format!("out/demo-{t}-{pid}"))
        }
    };
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    Ok(dir.canonicalize().unwrap_or(dir))
}

/// The recorder's arguments: the whole session to `recording`, the parts' log lines on its
/// stdin, its status four times a second.
fn recorder_args(o: &DemoOptions, cfg: &str, recording: &str, json: &str) -> Vec<String> {
    let mut args = [
        "record",
        "--config",
        cfg,
        "--out",
        recording,
        "--log-stdin",
        "--status-ms",
        "250",
        "--json",
        json,
        // the demo owns its folder: a re-run into the same --out-dir replaces its recording
        "--overwrite",
    ]
    .map(String::from)
    .to_vec();
    if let Some(f) = &o.foxglove {
        args.extend(["--foxglove".to_string(), f.clone()]);
    }
    if let Some(d) = &o.record_split_every {
        args.extend(["--split-every".to_string(), d.clone()]);
    }
    args
}

/// Where each part's line goes: the recorder's status and the agent's bound to the status line,
/// an operator's alarm raised on it, every line to `parts.log` and to the recorder (its log
/// channel), the notable ones printed.
fn line_router(status: std::rc::Rc<std::cell::RefCell<StatusLine>>, mut log: impl Write + 'static) -> parts::Sink {
    Box::new(move |parts: &mut [Part], name: &str, line: &str| {
        if name == "recorder" {
            if let Some(j) = line.strip_prefix("status ") {
                if let Ok(live) = serde_json::from_str(j) {
                    status.borrow_mut().update(live);
                }
                return;
            }
        }
        if name == "operator" {
            if let Some(a) = line.strip_prefix("ALARM: ") {
                status.borrow_mut().raise(&format!("ALARM: {}", a.split(':').next().unwrap_or(a)));
            }
        }
        if name == "agent" {
            if let Some(b) = line.split("(bound ").nth(1).and_then(|r| r.split(' ').next()) {
                status.borrow_mut().bound_deg2 = b.parse().ok();
            }
        }
        // parts.log is the convenience copy: a failed write there (a full disk) loses no line,
        // since the recording's log channel gets the same lines just below
        let _ = writeln!(log, "{name}: {line}");
        if let Some(r) = parts.iter_mut().find(|p| p.name == "recorder") {
            if let Some(stdin) = r.stdin.as_mut() {
                // fails only when the recorder has gone, which check_alive reports as the
                // demo's failure with the recorder's own last words
                let _ = writeln!(stdin, "{name}: {line}");
            }
        }
        if status::notable(line) {
            // the parts name themselves already ("agent: ..."), most of them
            let own = line
                .strip_prefix(name)
                .or_else(|| line.strip_prefix("bridge ").and_then(|r| r.strip_prefix(name)))
                .and_then(|r| r.strip_prefix(": "))
                .unwrap_or(line);
            status.borrow().println(&format!("{name}: {own}"));
        }
    })
}

/// Follows the arm's session to its end, passing a Ctrl-C on to rt-core. A part that dies
/// first fails the demo, after rt-core and the recorder have kept what they recorded.
fn follow_the_arm(
    parts: &mut Parts,
    status: &std::cell::RefCell<StatusLine>,
    stop: &AtomicBool,
    dir: &Path,
) -> anyhow::Result<()> {
    let mut forwarded = false;
    loop {
        parts.pump(Duration::from_millis(50));
        if stop.load(Relaxed) && !forwarded {
            forwarded = true;
            status.borrow().println("demo: stopping the arm's session (Ctrl-C)");
            if let Some(rt) = parts.get("rt-core") {
                rt.interrupt();
            }
        }
        let Some(rt) = parts.get("rt-core") else { return Ok(()) };
        if let Ok(Some(st)) = rt.child.try_wait() {
            if !st.success() && json(&dir.join("rt.json")).is_null() {
                let words = rt.last_words();
                status.borrow().finish();
                bail!("rt-core failed ({st}){words}");
            }
            return Ok(());
        }
        if !stop.load(Relaxed) {
            if let Err(e) = parts.check_alive(&["rt-core"]) {
                status.borrow().finish();
                // keep what was recorded: rt-core ends its session and writes its frames, the
                // recorder its summary and index, before the rest is stopped
                for (name, limit) in [("rt-core", 120), ("recorder", 20)] {
                    if let Some(p) = parts.get(name) {
                        p.stdin = None;
                        p.stop(Duration::from_secs(limit));
                    }
                }
                return Err(e);
            }
        }
    }
}

/// Ends the parts in order once the arm's session has: the agent and the device exit once the
/// frames stop; then the twin, the proxy, and last the recorder (its summary and index).
fn wind_down(parts: &mut Parts, status: &std::cell::RefCell<StatusLine>) {
    for name in ["agent", "device"] {
        let end = Instant::now() + Duration::from_secs(10);
        while parts.get(name).is_some_and(|p| matches!(p.child.try_wait(), Ok(None))) && Instant::now() < end {
            parts.pump(Duration::from_millis(20));
        }
        if let Some(p) = parts.get(name) {
            p.stop(Duration::from_secs(5));
        }
    }
    for name in ["twin", "proxy"] {
        if let Some(p) = parts.get(name) {
            p.stop(Duration::from_secs(5));
        }
    }
    parts.pump(Duration::from_millis(200));
    status.borrow().finish();
    if let Some(r) = parts.get("recorder") {
        // its log lines end here; it writes the summary and index on SIGINT
        r.stdin = None;
        r.stop(Duration::from_secs(20));
    }
    parts.pump(Duration::from_millis(100));
}

/// The `[envelope]` and `[operator]` sections of the session file at `path` (any other section
/// is refused: the demo writes the rest), validated, and their text for the session's file.
fn limit_sections(path: &Path) -> anyhow::Result<(rt_core::config::FileConfig, String)> {
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let c = rt_core::config::FileConfig::parse(&text, path)?;
    let table: toml::Table = text.parse().with_context(|| format!("{} is not TOML", path.display()))?;
    if let Some(other) = table.keys().find(|k| !["envelope", "operator"].contains(&k.as_str())) {
        bail!(
            "{}: only [envelope] and [operator] are taken from it (the session writes the rest), not [{other}]",
            path.display()
        );
    }
    rt_core::config::Settings::from_file_config(&rt_core::config::FileConfig {
        envelope: c.envelope.clone(),
        ..Default::default()
    })?;
    crate::teleop::receiver_settings(&c.operator)?;
    Ok((c, format!("# from {}\n{text}\n", path.display())))
}

fn summarise(o: &DemoOptions, dir: &Path) -> anyhow::Result<DemoSummary> {
    let (ag, dev, rt, twin) = (
        json(&dir.join("agent.json")),
        json(&dir.join("device.json")),
        json(&dir.join("rt.json")),
        json(&dir.join("twin.json")),
    );
    if ag.is_null() || dev.is_null() {
        bail!("the agent or the bridge device wrote no summary; their messages are above");
    }
    let rec = json(&dir.join("recording.json"));
    let recorded_messages: std::collections::BTreeMap<String, u64> =
        serde_json::from_value(rec["messages"].clone()).unwrap_or_default();
    let frames_csv = dir.join("frames.csv");
    let d_max_us = dev["d_max_us"].as_u64().unwrap_or(50_000);
    let baseline = baseline_error(&frames_csv, o, d_max_us)?;
    let walks = match (o.policy.as_str(), ag["bound_deg2"].as_f64()) {
        ("calibrated", Some(bound)) => calibrated_offline(&frames_csv, o, d_max_us, bound)?,
        _ => Vec::new(),
    };
    let offline = walks.first().copied();
    let offline_seeds = OfflineSpread::of(&walks, ag["load"].as_f64().unwrap_or(0.0));
    let accepted: u64 = twin["sessions"]
        .as_array()
        .map_or(0, |v| v.iter().filter_map(|s| s["counters"]["samples_accepted"].as_u64()).sum());
    let sent = dev["link"]["samples_sent"].as_u64().unwrap_or(0);
    Ok(DemoSummary {
        // rt-core's own word for the arm it ran (its summary always has it)
        robot_model: rt["robot_model"].as_str().unwrap_or("not said by rt-core").to_string(),
        policy: o.policy.clone(),
        load: ag["load"].as_f64().unwrap_or(f64::NAN),
        packets_per_slot: ag["packets_per_slot"].as_f64().unwrap_or(f64::NAN),
        avg_error_deg2: ag["avg_error_deg2"].as_f64().unwrap_or(f64::NAN),
        baseline_avg_error_deg2: baseline,
        bound_deg2: ag["bound_deg2"].as_f64(),
        delay_ms: o.delay_ms,
        loss: o.loss,
        rt_end: rt["end"].as_str().map(str::to_string),
        rt_reflex: rt["reflex"].as_str().map(str::to_string),
        rt_loop_mono_ns: rt["loop_mono_ns"][0].as_u64().zip(rt["loop_mono_ns"][1].as_u64()),
        constraint_met: ag["constraint_met"].as_bool(),
        machine_stalls: (ag["machine_stalls"][0].as_u64().unwrap_or(0), ag["machine_stalls"][1].as_u64().unwrap_or(0)),
        segments_disturbed: (ag["errors_counted"].as_u64().unwrap_or(0), ag["errors_disturbed"].as_u64().unwrap_or(0)),
        undisturbed_avg_error_deg2: ag["undisturbed_avg_error_deg2"].as_f64().unwrap_or(f64::NAN),
        undisturbed_errors_known: ag["undisturbed_errors_known"].as_u64().unwrap_or(0),
        undisturbed_constraint_met: ag["undisturbed_constraint_met"].as_bool(),
        frames_published: rt["frames_published"].as_u64().unwrap_or(0),
        packets_sent: sent,
        packets_lost: sent.saturating_sub(accepted),
        feedback_bytes_per_s: dev["feedback_bytes_per_s"].as_f64().unwrap_or(0.0),
        sample_hold_us: (
            dev["sample_hold_us"]["p50"].as_f64().unwrap_or(f64::NAN),
            dev["sample_hold_us"]["p99"].as_f64().unwrap_or(f64::NAN),
            dev["sample_hold_us"]["max"].as_f64().unwrap_or(f64::NAN),
        ),
        bound_fraction: ag["bound_fraction"].as_f64(),
        calibrator: ag["calibrator"][0].as_str().map(str::to_string),
        agent_cpu_s: ag["cpu_s"].as_f64().unwrap_or(f64::NAN),
        baseline_online_deg2: ag["baseline_online_deg2"].as_f64(),
        offline,
        offline_seeds,
        thresholds_deg: ag["calibrated_thresholds_deg"]
            .as_array()
            .and_then(|v| Some((v.first()?.as_f64()?, v.get(1)?.as_f64()?, v.get(2)?.as_f64()?))),
        wire_bytes_per_s: dev["wire"]["wire_bytes_per_s"].as_f64().unwrap_or(f64::NAN),
        sample_wire_bytes_per_s: dev["wire"]["sample_wire_bytes_per_s"].as_f64().unwrap_or(f64::NAN),
        datagrams_per_s: rates(&dev["wire"]["datagrams_per_s"]),
        wire_bytes_per_s_by_kind: rates(&dev["wire"]["wire_bytes_per_s_by_kind"]),
        d_max_ms: dev["d_max_us"].as_u64().unwrap_or(0) as f64 / 1e3,
        n_min: dev["n_min"].as_u64().unwrap_or(0),
        fallbacks: ag["fallbacks"].as_u64().unwrap_or(0),
        default_segments: dev["default_segments"].as_u64().unwrap_or(0),
        recording: rec["path"].as_str().map_or_else(|| dir.join("recording.mcap"), PathBuf::from),
        recording_parts: rec["parts"].as_array().map_or(1, |p| p.len() as u64),
        frames_recorded: recorded_messages.get(crate::record::topics::Topic::ArmJoints.name()).copied().unwrap_or(0),
        recorded_messages,
        frames_missed_by_recorder: rec["frames_missed"].as_u64().unwrap_or(0),
        recording_finished: rec["finished"].as_bool().unwrap_or(false),
        frames_csv,
        parts_log: dir.join("parts.log"),
        operator: None,
        dir: dir.to_path_buf(),
    })
}

/// A map of rates by name from the device's summary (empty when it has none).
fn rates(v: &serde_json::Value) -> std::collections::BTreeMap<String, f64> {
    v.as_object()
        .map_or_else(Default::default, |m| m.iter().filter_map(|(k, v)| Some((k.clone(), v.as_f64()?))).collect())
}

/// The Baseline on the recorded frames and the same channel: every sample, no prediction.
fn baseline_error(recording: &Path, o: &DemoOptions, d_max_us: u64) -> anyhow::Result<f64> {
    let t = agent::trajectory::from_csv(recording, None, 1.0, o.seed)
        .map_err(|e| anyhow::anyhow!("cannot read the recording {}: {e}", recording.display()))?;
    Ok(agent::baselines::baseline(&t.q, &demo_env(o, d_max_us), 50).avg_error_deg2)
}

/// The options with the calibrated sender's bound: the one given, or the shipped KC-TD3 actor's
/// (so the two are run against the same bound).
fn with_bound(o: &DemoOptions) -> anyhow::Result<DemoOptions> {
    let mut o = o.clone();
    if o.policy == "calibrated" && o.bound_deg2.is_none() && o.bound_fraction.is_none() {
        let path = session_file::shipped_model("kc-td3");
        let actor = agent::policy::onnx_actor::OnnxActor::load(&path)
            .map_err(|e| anyhow::anyhow!("the shipped actor {} (its bound): {e}", path.display()))?;
        o.bound_deg2 = Some(actor.bound_deg2());
    }
    Ok(o)
}

/// Channel seeds the calibrated sender's offline walk is run on (the demo's first).
pub const OFFLINE_SEEDS: u64 = 8;

/// The offline walk over several channel seeds: means and sample standard deviations, and
/// whether the live load falls where they do (within 2 % of the mean, or three standard
/// deviations where those are wider: the system tests' rule for a policy in a closed loop).
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct OfflineSpread {
    /// Seeds walked.
    pub seeds: u64,
    /// Load: mean and standard deviation.
    pub load: (f64, f64),
    /// Average window error, deg²: mean and standard deviation.
    pub error_deg2: (f64, f64),
    /// The live load within 2 % of the mean load, or three standard deviations.
    pub live_load_within: bool,
}

impl OfflineSpread {
    fn of(walks: &[(f64, f64)], live_load: f64) -> Option<Self> {
        if walks.len() < 2 {
            return None;
        }
        let stats = |f: fn(&(f64, f64)) -> f64| {
            let n = walks.len() as f64;
            let m = walks.iter().map(f).sum::<f64>() / n;
            (m, (walks.iter().map(|w| (f(w) - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt())
        };
        let (load, error_deg2) = (stats(|w| w.0), stats(|w| w.1));
        let live_load_within = (live_load - load.0).abs() <= (0.02 * load.0).max(3.0 * load.1);
        Some(Self { seeds: walks.len() as u64, load, error_deg2, live_load_within })
    }
}

/// The calibrated sender offline on the recorded frames and the same channel, its windows the
/// live agent's (50 slots), with the live agent's controller, told the bound as the agent was (a
/// fraction of the Baseline it measures, or `bound` in deg²): (load, average window error deg^2)
/// for each of [`OFFLINE_SEEDS`] channel seeds, the demo's first (two walks at a time).
fn calibrated_offline(recording: &Path, o: &DemoOptions, d_max_us: u64, bound: f64) -> anyhow::Result<Vec<(f64, f64)>> {
    use agent::policy::calibrate_bound::BoundSpec;
    let t = agent::trajectory::from_csv(recording, None, 1.0, o.seed)
        .map_err(|e| anyhow::anyhow!("cannot read the recording {}: {e}", recording.display()))?;
    let spec = o.bound_fraction.map_or(BoundSpec::Deg2(bound), BoundSpec::BaselineFraction);
    let bank = o.calibrator.as_deref().unwrap_or(agent::live::DEFAULT_CALIBRATOR.name()) == "bank";
    let walk = |seed: u64| {
        let env = EnvConfig { seed, ..demo_env(o, d_max_us) };
        let guard = agent::baselines::calibrated_guard(&env);
        let predictor = codesign::predict::KalmanCa::default();
        let out = if bank {
            let cfg = agent::policy::calibrate_bank::BankConfig::default();
            agent::baselines::calibrated_bank(&t.q, &env, &predictor, spec, cfg, guard, 50)
        } else {
            let cal = agent::policy::calibrate::CalibrationConfig::default();
            agent::baselines::calibrated(&t.q, &env, &predictor, spec, cal, guard, 50)
        };
        (out.load, out.avg_error_deg2)
    };
    let walk = &walk;
    let seeds: Vec<u64> = (0..OFFLINE_SEEDS).map(|i| o.seed.wrapping_add(i)).collect();
    let mut out = Vec::with_capacity(seeds.len());
    for pair in seeds.chunks(2) {
        std::thread::scope(|s| {
            let handles: Vec<_> = pair.iter().map(|&seed| s.spawn(move || walk(seed))).collect();
            out.extend(handles.into_iter().filter_map(|h| h.join().ok()));
        });
    }
    Ok(out)
}

/// The demo's channel offline: its delay each way, its loss, the probed D_max.
fn demo_env(o: &DemoOptions, d_max_us: u64) -> EnvConfig {
    let channel = ChannelConfig {
        forward: DelayModel::Constant { ms: o.delay_ms },
        feedback: DelayModel::Constant { ms: o.delay_ms },
        d_max_slots: (d_max_us / 1000) as u32,
        loss: if o.loss > 0.0 { LossModel::Bernoulli { p: o.loss } } else { LossModel::None },
        feedback_loss: LossModel::None,
    };
    EnvConfig::new(channel, TwinConfig::default(), o.seed)
}

impl core::fmt::Display for DemoSummary {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let s = self;
        writeln!(
            f,
            "twinsync demo: {} over the impaired link (D_max {:.0} ms, N_min {}), the {}",
            s.policy,
            s.d_max_ms,
            s.n_min,
            franka_facts::model::RobotModel::from_name(&s.robot_model)
                .map_or(s.robot_model.as_str(), |m| m.display_name())
        )?;
        writeln!(f, "  {:<34} {:>9} {:>14}", "", "load", "error (deg^2)")?;
        writeln!(f, "  {:<34} {:>8.2}% {:>14.4e}", "every sample, no prediction", 100.0, s.baseline_avg_error_deg2)?;
        writeln!(f, "  {:<34} {:>8.2}% {:>14.4e}", format!("{} (live)", s.policy), 100.0 * s.load, s.avg_error_deg2)?;
        if let Some((load, error)) = s.offline {
            writeln!(
                f,
                "  {:<34} {:>8.2}% {:>14.4e}",
                format!("{} (offline, same frames)", s.policy),
                100.0 * load,
                error
            )?;
        }
        if let Some(o) = s.offline_seeds {
            writeln!(
                f,
                "  offline over {} channel seeds: load {:.2} ± {:.2} %, error {:.4e} ± {:.1e}; live load {}",
                o.seeds,
                100.0 * o.load.0,
                100.0 * o.load.1,
                o.error_deg2.0,
                o.error_deg2.1,
                if o.live_load_within { "within them" } else { "NOT within them" }
            )?;
        }
        if let (Some(b), Some(m)) = (s.bound_deg2, s.constraint_met) {
            let of = match (s.bound_fraction, s.baseline_online_deg2) {
                (Some(f), Some(base)) => format!(" ({f} of the Baseline the agent measured online, {base:.4e})"),
                _ => String::new(),
            };
            writeln!(f, "  bound {b:.4e} deg^2{of}: {}", if m { "met" } else { "NOT met" })?;
        }
        if let Some((lo, mean, hi)) = s.thresholds_deg {
            let by = s.calibrator.as_deref().map_or(String::new(), |c| format!(" (the {c} controller)"));
            writeln!(f, "  its threshold went from {lo:.3} to {hi:.3} deg, {mean:.3} on average{by}")?;
        }
        let ((counted, disturbed), (stalls, lost)) = (s.segments_disturbed, s.machine_stalls);
        if stalls > 0 || disturbed > 0 {
            writeln!(
                f,
                "  the machine stalled rt-core {stalls} times ({lost} states lost): {disturbed} of {counted} segments \
                 disturbed; the other {} average {:.4e} deg^2{}",
                s.undisturbed_errors_known,
                s.undisturbed_avg_error_deg2,
                s.undisturbed_constraint_met.map_or("", |m| if m { ", bound met" } else { ", bound NOT met" })
            )?;
        }
        writeln!(
            f,
            "  {} frames; {} samples sent, {} lost; feedback {:.0} B/s; {} fallbacks; {} segments on the device's \
             default plan",
            s.frames_published, s.packets_sent, s.packets_lost, s.feedback_bytes_per_s, s.fallbacks, s.default_segments
        )?;
        let kinds: Vec<String> = s
            .datagrams_per_s
            .iter()
            .filter(|(k, v)| k.as_str() != "total" && **v > 0.0)
            .map(|(k, v)| format!("{k} {v:.1}"))
            .collect();
        writeln!(
            f,
            "  the link both ways: {:.0} B/s on the wire ({:.0} B/s of it samples, {:.2}x), {:.1} datagrams/s ({})",
            s.wire_bytes_per_s,
            s.sample_wire_bytes_per_s,
            s.wire_bytes_per_s / s.sample_wire_bytes_per_s.max(1.0),
            s.datagrams_per_s.get("total").copied().unwrap_or(0.0),
            kinds.join(", ")
        )?;
        writeln!(
            f,
            "  recording {}{} ({} messages, {} frames{})",
            s.recording.display(),
            if s.recording_parts > 1 { format!(" and {} more parts", s.recording_parts - 1) } else { String::new() },
            s.recorded_messages.values().sum::<u64>(),
            s.frames_recorded,
            if s.recording_finished { "" } else { "; NOT finished: twinsync recover mends it" }
        )?;
        write!(f, "  session files {}", s.dir.display())
    }
}

#[cfg(test)]
mod tests {
    use super::OfflineSpread;

    /// A live load is judged against the walks' spread: 2 % of their mean where they agree, three
    /// standard deviations where they spread wider; fewer than two walks give no spread.
    #[test]
    fn a_live_load_falls_within_the_offline_walks_by_two_percent_or_three_deviations() {
        let same = [(0.010, 0.05), (0.010, 0.05), (0.010, 0.05)];
        assert!(OfflineSpread::of(&same, 0.01019).expect("a spread").live_load_within);
        assert!(!OfflineSpread::of(&same, 0.0103).expect("a spread").live_load_within);
        let wide = [(0.008, 0.05), (0.010, 0.05), (0.012, 0.05)]; // standard deviation 0.002
        let s = OfflineSpread::of(&wide, 0.0159).expect("a spread");
        assert!((s.load.0 - 0.010).abs() < 1e-12 && (s.load.1 - 0.002).abs() < 1e-12, "{s:?}");
        assert!(s.live_load_within && !OfflineSpread::of(&wide, 0.0161).expect("a spread").live_load_within);
        assert!(OfflineSpread::of(&same[..1], 0.01).is_none());
    }
}
