//! `twinsync demo`: the whole system on the simulated Panda, every part its own process, as the
//! design draws it — rt-core (1 kHz, the star operator), the agent (the shipped KC-TD3 actor), the
//! bridge device, the impairment proxy (50 ms each way, 1 % loss), the bridge twin — wired by one
//! session file on a loopback address and iceoryx2 prefix of its own (two demos side by side do
//! not collide), then a summary against what the paper's Baseline (every sample, no prediction)
//! gives on the same motion and channel.

use crate::sibling_binary;
use agent::codesign::channel::{ChannelConfig, DelayModel, LossModel};
use agent::codesign::twin::TwinConfig;
use agent::env::EnvConfig;
use anyhow::{bail, Context};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::time::{Duration, Instant};

/// What the demo is asked to run.
#[derive(Debug, Clone)]
pub struct DemoOptions {
    /// Session length, e.g. "20s".
    pub duration: String,
    /// kc-td3, fixed, deadband or baseline.
    pub policy: String,
    /// One-way delay each way, ms.
    pub delay_ms: f64,
    /// Loss device to twin.
    pub loss: f64,
    /// A joint trajectory to replay instead of the star operator.
    pub trajectory: Option<PathBuf>,
    /// Seed of the world, the operator and the channel.
    pub seed: u64,
    /// `report` or `predictions`.
    pub feedback: String,
    /// Where the session's files go (default `out/demo-<time>-<pid>`).
    pub out_dir: Option<PathBuf>,
}

/// The demo's summary (`--json`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct DemoSummary {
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
    /// Whether the average error is within it.
    pub constraint_met: Option<bool>,
    /// Frames rt-core published.
    pub frames_published: u64,
    /// Samples the bridge device sent.
    pub packets_sent: u64,
    /// Samples the twin did not get (lost, stale or never heard of).
    pub packets_lost: u64,
    /// Feedback received by the device, bytes per second.
    pub feedback_bytes_per_s: f64,
    /// D_max the probe set, ms.
    pub d_max_ms: f64,
    /// N_min.
    pub n_min: u64,
    /// Times the agent fell back.
    pub fallbacks: u64,
    /// The recording of every frame (CSV).
    pub recording: PathBuf,
    /// The session's folder (its file, the key, every part's JSON summary).
    pub dir: PathBuf,
}

struct Part {
    name: &'static str,
    child: Child,
}

impl Drop for Part {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            let _ = self.child.kill();
        }
        let _ = self.child.wait();
    }
}

fn spawn(
    name: &'static str,
    bin: &Path,
    args: &[String],
    lines: &Sender<(&'static str, String)>,
) -> anyhow::Result<Part> {
    use std::os::unix::process::CommandExt;
    let mut child = Command::new(bin)
        .args(args)
        // a group of its own: a Ctrl-C reaches the demo, which ends the parts in order
        .process_group(0)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .with_context(|| format!("cannot start {}", bin.display()))?;
    for pipe in [
        child.stdout.take().map(|o| Box::new(o) as Box<dyn std::io::Read + Send>),
        child.stderr.take().map(|e| Box::new(e) as Box<dyn std::io::Read + Send>),
    ]
    .into_iter()
    .flatten()
    {
        let tx = lines.clone();
        std::thread::spawn(move || {
            for l in BufReader::new(pipe).lines().map_while(Result::ok) {
                if tx.send((name, l)).is_err() {
                    break;
                }
            }
        });
    }
    Ok(Part { name, child })
}

/// Waits for a line of `who` containing `what`, echoing every line; fails when a part exits.
fn wait_line(
    rx: &Receiver<(&'static str, String)>,
    parts: &mut [Part],
    who: &str,
    what: &str,
    log: &mut dyn Write,
) -> anyhow::Result<()> {
    let end = Instant::now() + Duration::from_secs(30);
    while Instant::now() < end {
        if let Ok((name, l)) = rx.recv_timeout(Duration::from_millis(50)) {
            let _ = writeln!(log, "{name}: {l}");
            if name == who && l.contains(what) {
                return Ok(());
            }
        }
        check_alive(parts)?;
    }
    bail!("{who} did not say `{what}` within 30 s")
}

fn check_alive(parts: &mut [Part]) -> anyhow::Result<()> {
    for p in parts.iter_mut() {
        if let Ok(Some(status)) = p.child.try_wait() {
            bail!("{} exited early ({status}); its messages are above", p.name);
        }
    }
    Ok(())
}

fn need(name: &str) -> anyhow::Result<PathBuf> {
    sibling_binary(name).with_context(|| {
        format!("{name} is not built beside twinsync: cargo build --release -p rt-core -p agent -p bridge -p tools")
    })
}

fn json(path: &Path) -> serde_json::Value {
    std::fs::read_to_string(path).ok().and_then(|t| serde_json::from_str(&t).ok()).unwrap_or(serde_json::Value::Null)
}

fn sigint(p: &Part) {
    // SAFETY: kill(2) on our own child's pid.
    unsafe { libc::kill(p.child.id() as libc::pid_t, libc::SIGINT) };
}

fn wait_exit(p: &mut Part, limit: Duration) -> bool {
    let end = Instant::now() + limit;
    while Instant::now() < end {
        if let Ok(Some(_)) = p.child.try_wait() {
            return true;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    false
}

/// Runs the demo; `stop` (Ctrl-C) ends the arm's session early and still summarises it. Lines of
/// every part go to `log`.
pub fn run(o: &DemoOptions, stop: &AtomicBool, log: &mut dyn Write) -> anyhow::Result<DemoSummary> {
    let (rt_core, agent_bin, bridge_bin) = (need("rt-core")?, need("agent")?, need("bridge")?);
    let me = std::env::current_exe().context("the demo's own binary")?;
    let pid = std::process::id();
    let dir = match &o.out_dir {
        Some(d) => d.clone(),
        None => {
            let t = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs());
            PathBuf::from(format!("out/demo-{t}-{pid}"))
        }
    };
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let dir = dir.canonicalize().unwrap_or(dir);
    let key = dir.join("twinsync.key");
    if !key.exists() {
        bridge::keyfile::generate(&key)?;
    }
    let ip = std::net::Ipv4Addr::new(127, 77, (1 + pid % 250) as u8, (1 + (pid / 250) % 250) as u8);
    let model = Path::new("models/kc-td3-actor-star-bound-1_8.onnx")
        .canonicalize()
        .unwrap_or_else(|_| Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/kc-td3-actor-star-bound-1_8.onnx"));
    let source = match &o.trajectory {
        Some(t) => format!("source = \"replay\"\ntrajectory = \"{}\"", t.canonicalize().unwrap_or(t.clone()).display()),
        None => "source = \"star\"".to_string(),
    };
    let file = dir.join("session.toml");
    std::fs::write(
        &file,
        format!(
            r#"# twinsync demo session (written by `twinsync demo`)
[session]
duration = "{duration}"
seed = {seed}
{source}
[control]
auto-recover = 5
[ipc]
service-prefix = "twinsync-demo-{pid}"
[link]
twin-address = "{ip}:47101"
key-file = "{key}"
feedback = "{feedback}"
[twin]
listen = "{ip}:47100"
viewers = ["{ip}:47200"]
[proxy]
listen = "{ip}:47101"
twin = "{ip}:47100"
seed = {seed}
forward = {{ delay-ms = {delay}, loss = {loss} }}
backward = {{ delay-ms = {delay} }}
[agent]
policy = "{policy}"
model = "{model}"
"#,
            duration = o.duration,
            seed = o.seed,
            key = key.display(),
            feedback = o.feedback,
            delay = o.delay_ms,
            loss = o.loss,
            policy = o.policy,
            model = model.display(),
        ),
    )?;
    let cfg = file.display().to_string();
    let j = |n: &str| dir.join(n).display().to_string();
    let (tx, rx) = channel();
    let mut parts = Vec::new();
    parts.push(spawn(
        "twin",
        &bridge_bin,
        &["twin".into(), "--config".into(), cfg.clone(), "--json".into(), j("twin.json")],
        &tx,
    )?);
    wait_line(&rx, &mut parts, "twin", "listening on", log)?;
    parts.push(spawn(
        "proxy",
        &me,
        &["proxy".into(), "--config".into(), cfg.clone(), "--json".into(), j("proxy.json")],
        &tx,
    )?);
    wait_line(&rx, &mut parts, "proxy", "listening on", log)?;
    let dev_args =
        ["device", "--config", &cfg, "--json", &j("device.json"), "--idle-exit-ms", "2000"].map(String::from);
    parts.push(spawn("device", &bridge_bin, &dev_args, &tx)?);
    wait_line(&rx, &mut parts, "device", "is up", log)?;
    let agent_args = ["run", "--config", &cfg, "--json", &j("agent.json")].map(String::from);
    parts.push(spawn("agent", &agent_bin, &agent_args, &tx)?);
    wait_line(&rx, &mut parts, "agent", "running", log)?;
    let rt_args = ["--config", &cfg, "--json", &j("rt.json"), "--record", &j("frames.csv")].map(String::from);
    let mut rt = spawn("rt-core", &rt_core, &rt_args, &tx)?;
    // the arm's session: echo every part, pass a Ctrl-C on to rt-core
    let mut forwarded = false;
    loop {
        while let Ok((name, l)) = rx.try_recv() {
            let _ = writeln!(log, "{name}: {l}");
        }
        if stop.load(Relaxed) && !forwarded {
            forwarded = true;
            let _ = writeln!(log, "demo: stopping the arm's session (Ctrl-C)");
            sigint(&rt);
        }
        if let Ok(Some(status)) = rt.child.try_wait() {
            if !status.success() && json(&dir.join("rt.json")).is_null() {
                bail!("rt-core failed ({status}); its messages are above");
            }
            break;
        }
        if !stop.load(Relaxed) {
            check_alive(&mut parts)?;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    // the agent and the device exit once the frames stop; then the twin and the proxy
    for name in ["agent", "device"] {
        if let Some(p) = parts.iter_mut().find(|p| p.name == name) {
            if !wait_exit(p, Duration::from_secs(10)) {
                sigint(p);
                wait_exit(p, Duration::from_secs(5));
            }
        }
    }
    for p in parts.iter_mut().filter(|p| p.name == "twin" || p.name == "proxy") {
        sigint(p);
        wait_exit(p, Duration::from_secs(5));
    }
    while let Ok((name, l)) = rx.recv_timeout(Duration::from_millis(100)) {
        let _ = writeln!(log, "{name}: {l}");
    }
    drop(parts);
    summarise(o, &dir)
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
    let recording = dir.join("frames.csv");
    let baseline = baseline_error(&recording, o, dev["d_max_us"].as_u64().unwrap_or(50_000))?;
    let accepted: u64 = twin["sessions"]
        .as_array()
        .map_or(0, |v| v.iter().filter_map(|s| s["counters"]["samples_accepted"].as_u64()).sum());
    let sent = dev["link"]["samples_sent"].as_u64().unwrap_or(0);
    Ok(DemoSummary {
        policy: o.policy.clone(),
        load: ag["load"].as_f64().unwrap_or(f64::NAN),
        packets_per_slot: ag["packets_per_slot"].as_f64().unwrap_or(f64::NAN),
        avg_error_deg2: ag["avg_error_deg2"].as_f64().unwrap_or(f64::NAN),
        baseline_avg_error_deg2: baseline,
        bound_deg2: ag["bound_deg2"].as_f64(),
        constraint_met: ag["constraint_met"].as_bool(),
        frames_published: rt["frames_published"].as_u64().unwrap_or(0),
        packets_sent: sent,
        packets_lost: sent.saturating_sub(accepted),
        feedback_bytes_per_s: dev["feedback_bytes_per_s"].as_f64().unwrap_or(0.0),
        d_max_ms: dev["d_max_us"].as_u64().unwrap_or(0) as f64 / 1e3,
        n_min: dev["n_min"].as_u64().unwrap_or(0),
        fallbacks: ag["fallbacks"].as_u64().unwrap_or(0),
        recording,
        dir: dir.to_path_buf(),
    })
}

/// The Baseline on the recorded frames and the same channel: every sample, no prediction.
fn baseline_error(recording: &Path, o: &DemoOptions, d_max_us: u64) -> anyhow::Result<f64> {
    let t = agent::trajectory::from_csv(recording, None, 1.0, o.seed)
        .map_err(|e| anyhow::anyhow!("cannot read the recording {}: {e}", recording.display()))?;
    let channel = ChannelConfig {
        forward: DelayModel::Constant { ms: o.delay_ms },
        feedback: DelayModel::Constant { ms: o.delay_ms },
        d_max_slots: (d_max_us / 1000) as u32,
        loss: if o.loss > 0.0 { LossModel::Bernoulli { p: o.loss } } else { LossModel::None },
        feedback_loss: LossModel::None,
    };
    let cfg = EnvConfig::new(channel, TwinConfig::default(), o.seed);
    Ok(agent::baselines::baseline(&t.q, &cfg, 50).avg_error_deg2)
}

impl core::fmt::Display for DemoSummary {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let s = self;
        writeln!(
            f,
            "twinsync demo: {} over the impaired link (D_max {:.0} ms, N_min {})",
            s.policy, s.d_max_ms, s.n_min
        )?;
        writeln!(f, "  {:<34} {:>9} {:>14}", "", "load", "error (deg^2)")?;
        writeln!(f, "  {:<34} {:>8.2}% {:>14.4e}", "every sample, no prediction", 100.0, s.baseline_avg_error_deg2)?;
        writeln!(f, "  {:<34} {:>8.2}% {:>14.4e}", format!("{} (live)", s.policy), 100.0 * s.load, s.avg_error_deg2)?;
        if let (Some(b), Some(m)) = (s.bound_deg2, s.constraint_met) {
            writeln!(f, "  bound {b:.4e} deg^2: {}", if m { "met" } else { "NOT met" })?;
        }
        writeln!(
            f,
            "  {} frames; {} samples sent, {} lost; feedback {:.0} B/s; {} fallbacks",
            s.frames_published, s.packets_sent, s.packets_lost, s.feedback_bytes_per_s, s.fallbacks
        )?;
        writeln!(f, "  recording {}", s.recording.display())?;
        write!(f, "  session files {}", s.dir.display())
    }
}
