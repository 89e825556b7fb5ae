//! `twinsync`: the launcher. `twinsync demo` runs the main job, the whole system on the simulated
//! Panda; `twinsync proxy` is the impairment proxy; `twinsync record` writes a session to MCAP and
//! `twinsync recover` mends a recording cut by a kill; `twinsync fci-server` serves the simulated
//! Panda over the arm's own network interface (FCI protocol version 5), for rt-core's franka
//! backend to run against without an arm.

use clap::{Parser, Subcommand};

/// twinsync: keep a robot arm's digital twin in step over a real network.
#[derive(Debug, Parser)]
#[command(name = "twinsync", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

/// What the demo and a teleop session share.
#[derive(Debug, clap::Args)]
struct SessionArgs {
    /// calibrated (the default: a deadband whose threshold follows the twin's reports against
    /// the bound), kc-td3 (the shipped actor), fixed, deadband, deadband-resynced (a heartbeat and
    /// a mirror rebuilt from the receive reports), event-triggered (its shipped actor) or baseline.
    #[arg(long, default_value = "calibrated")]
    policy: String,
    /// The bound on the average error, deg^2, for the calibrated sender (default: the shipped
    /// KC-TD3 actor's, 1/8 of the star's Baseline at 50 ms).
    #[arg(long, conflicts_with = "bound_fraction")]
    bound_deg2: Option<f64>,
    /// The calibrated sender's bound as a fraction of the session's own Baseline error (every
    /// reading sent, none predicted), which the agent measures as the session goes (e.g. 0.125).
    #[arg(long)]
    bound_fraction: Option<f64>,
    /// How the calibrated sender sets its threshold: ratio (a model fitted to the windows it ran)
    /// or bank (what the twin would have shown at every threshold, from senders the agent runs
    /// beside the real one) (default: the agent's, ratio).
    #[arg(long, value_parser = ["ratio", "bank"])]
    calibrator: Option<String>,
    /// The twin's feedback interval, ms (0: a feedback datagram per closed segment, at once).
    #[arg(long, default_value_t = 100.0)]
    feedback_interval_ms: f64,
    /// D_max's margin over the probed one-way delay's 99th percentile, ms (default: 2 for a
    /// sender of plans, 10 for one that decides per reading, whose samples wait for the agent).
    #[arg(long)]
    d_max_margin_ms: Option<f64>,
    /// One-way delay each way of the impairment proxy, ms.
    #[arg(long, default_value_t = 50.0)]
    delay_ms: f64,
    /// Loss device to twin.
    #[arg(long, default_value_t = 0.01)]
    loss: f64,
    /// Seed of the world, the operator and the channel.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Reflexes rt-core recovers from before it ends the session (a stall of 20 ms or more stops
    /// the arm, as the Panda does; the operator's recovery is automatic up to this many times).
    #[arg(long, default_value_t = 5)]
    auto_recover: u32,
    /// Where the session's files go (default out/demo-<time>-<pid>).
    #[arg(long)]
    out_dir: Option<std::path::PathBuf>,
    /// Write the JSON summary here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
    /// Which arm: `panda` (default) or `fr3` (the simulated FR3's limits, or with `--robot` the
    /// FR3 through franka-rs on protocol 10).
    #[arg(long, default_value = "panda", value_parser = parse_robot_model)]
    robot_model: franka_facts::model::RobotModel,
    /// Serve the twin's page (the Panda in three.js, live) here, e.g. 127.0.0.1:8080.
    #[arg(long)]
    http: Option<String>,
    /// Serve the session to the Foxglove app live (its WebSocket protocol) here, e.g. 127.0.0.1:8765.
    #[arg(long)]
    foxglove: Option<String>,
    /// Stream the twin's poses to this viewer too (Unity, repeatable), e.g. 127.0.0.1:47200.
    #[arg(long = "viewer")]
    viewers: Vec<String>,
    /// Split the recording into parts, a new one every this long (e.g. 1h; `twinsync record
    /// --split-every`): the recorder's memory stays bounded however long the session.
    #[arg(long)]
    record_split_every: Option<String>,
}

/// What a demo and a teleop session differ in.
struct Launch {
    duration: String,
    trajectory: Option<std::path::PathBuf>,
    feedback: String,
    operator: Option<(String, std::path::PathBuf)>,
    limits: Option<std::path::PathBuf>,
    robot: Option<String>,
}

impl SessionArgs {
    /// The launcher's options: these flags and what the command adds.
    fn options(&self, l: Launch) -> tools::demo::DemoOptions {
        tools::demo::DemoOptions {
            duration: l.duration,
            policy: self.policy.clone(),
            delay_ms: self.delay_ms,
            loss: self.loss,
            trajectory: l.trajectory,
            seed: self.seed,
            auto_recover: self.auto_recover,
            feedback: l.feedback,
            out_dir: self.out_dir.clone(),
            operator: l.operator,
            limits: l.limits,
            robot: l.robot,
            robot_model: self.robot_model,
            http: self.http.clone(),
            foxglove: self.foxglove.clone(),
            viewers: self.viewers.clone(),
            record_split_every: self.record_split_every.clone(),
            bound_deg2: self.bound_deg2,
            bound_fraction: self.bound_fraction,
            calibrator: self.calibrator.clone(),
            feedback_interval_ms: self.feedback_interval_ms,
            d_max_margin_ms: self.d_max_margin_ms,
        }
    }

    /// Checks the flags, installs the Ctrl-C handler and runs the system.
    fn run(self, l: Launch) -> anyhow::Result<tools::demo::DemoSummary> {
        anyhow::ensure!(self.delay_ms.is_finite() && self.delay_ms >= 0.0, "--delay-ms must be a non-negative number");
        anyhow::ensure!((0.0..1.0).contains(&self.loss), "--loss must be within [0, 1)");
        let o = self.options(l);
        rt_core::config::parse_duration(&o.duration).map_err(anyhow::Error::msg)?;
        if let Some(d) = &o.record_split_every {
            rt_core::config::parse_duration(d).map_err(|e| anyhow::anyhow!("--record-split-every: {e}"))?;
        }
        let stop = rt_core::signals::stop_on_signals();
        let s = tools::demo::run(&o, &stop)?;
        println!("{s}");
        if let Some(op) = &s.operator {
            println!(
                "  operator stream: {} poses taken ({} commands, {} holds), {} dropped ({} stale), {} refused (not the owner), stopped {} times",
                op.accepted,
                op.commands,
                op.holds,
                op.drops.values().sum::<u64>(),
                op.stale,
                op.refused_not_owner,
                op.stops
            );
        }
        if let Some(p) = &self.json {
            std::fs::write(p, serde_json::to_string_pretty(&s)?)?;
        }
        Ok(s)
    }
}

/// `twinsync operator`.
#[derive(Debug, clap::Args)]
struct OperatorArgs {
    /// The teleop endpoint.
    #[arg(long, default_value = "127.0.0.1:47300")]
    to: String,
    /// The pre-shared key file (mode 600).
    #[arg(long)]
    key: std::path::PathBuf,
    /// A recorded end-effector path instead of the star.
    #[arg(long)]
    path: Option<std::path::PathBuf>,
    /// Seed of the star.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Poses per second.
    #[arg(long, default_value_t = 120.0)]
    rate_hz: f64,
    /// How long, e.g. 20s.
    #[arg(long, default_value = "20s")]
    duration: String,
    /// When the enable (dead-man) switch is held, seconds from the first pose: `0-1.5,2-`
    /// (default: throughout). Poses outside the windows are sent with it released.
    #[arg(long)]
    enable_windows: Option<String>,
    /// Write the JSON summary here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
}

/// `twinsync profile`.
#[derive(Debug, clap::Args)]
struct ProfileArgs {
    /// The recording (MCAP); with `--live`, where the live session's streams are kept.
    recording: std::path::PathBuf,
    /// Profile a running session instead: record its streams (the session file's `[ipc]`
    /// prefix) for `--duration`, then report.
    #[arg(long)]
    live: bool,
    /// The running session's file (with `--live`).
    #[arg(long)]
    config: Option<std::path::PathBuf>,
    /// How long to watch a live session, e.g. 10s.
    #[arg(long, default_value = "10s")]
    duration: String,
    /// With `--live`: also listen for the twin's pose stream here (the display-lag stage).
    #[arg(long)]
    viewer: Option<String>,
    /// Where the report goes (default: `profile/` beside the recording).
    #[arg(long, short)]
    out: Option<std::path::PathBuf>,
    /// A TrueType font for the plots.
    #[arg(long, default_value = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")]
    font: std::path::PathBuf,
    /// Write the JSON report here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
}

#[derive(Debug, Subcommand)]
enum Cmd {
    /// The whole system on the simulated Panda: rt-core, the agent, the bridge device, the
    /// impairment proxy and the bridge twin as processes; then a summary against the Baseline.
    Demo {
        /// Length, e.g. 20s.
        #[arg(long, default_value = "20s")]
        duration: String,
        /// Replay this joint trajectory (CSV `t_s,q1..q7`) instead of the star operator.
        #[arg(long)]
        trajectory: Option<std::path::PathBuf>,
        /// Feedback: report (default) or predictions (the paper's).
        #[arg(long, default_value = "report")]
        feedback: String,
        #[command(flatten)]
        session: SessionArgs,
    },
    /// The whole system of the demo driven by a person: the operator pose stream (UDP,
    /// authenticated; `twinsync operator` sends one) becomes rt-core's targets, on the simulated
    /// Panda (rehearsal) or on the arm (`--robot`).
    Teleop {
        /// Listen for the operator stream here.
        #[arg(long, default_value = "127.0.0.1:47300")]
        listen: String,
        /// The pre-shared key file (mode 600) the operator's stream is sealed with.
        #[arg(long)]
        key: std::path::PathBuf,
        /// The arm's FCI address (rt-core built with the franka feature); default: the simulated Panda.
        #[arg(long)]
        robot: Option<String>,
        /// Length, e.g. 60s.
        #[arg(long, default_value = "60s")]
        duration: String,
        /// A session file with the teleop limits: `[envelope]` (the workspace, the jump limit,
        /// the speed caps) and `[operator]` (max-age-ms, owner-timeout-ms); defaults otherwise.
        #[arg(long)]
        config: Option<std::path::PathBuf>,
        #[command(flatten)]
        session: SessionArgs,
    },
    /// Send an end-effector path as the operator pose stream: the synthetic star, or a recorded
    /// path (CSV, as `rt-core --source ee-path` reads).
    Operator(OperatorArgs),
    /// The impairment proxy between bridge device and twin (delay, loss, reordering, duplication,
    /// rate limit; every packet's fate seeded as the offline environment draws it). SIGUSR1 cuts
    /// the link both ways (a partition) until SIGUSR2.
    Proxy {
        /// The session file (its `[proxy]`).
        #[arg(long)]
        config: Option<std::path::PathBuf>,
        /// Listen here (the device's twin-address).
        #[arg(long)]
        listen: Option<String>,
        /// The twin endpoint.
        #[arg(long)]
        twin: Option<String>,
        /// Seed of the packets' fates.
        #[arg(long)]
        seed: Option<u64>,
        /// One-way delay both ways, ms.
        #[arg(long)]
        delay_ms: Option<f64>,
        /// Loss device to twin (Bernoulli).
        #[arg(long)]
        loss: Option<f64>,
        /// Stop after this long, e.g. 60s.
        #[arg(long)]
        duration: Option<String>,
        /// Write the JSON summary here.
        #[arg(long)]
        json: Option<std::path::PathBuf>,
    },
    /// Record a session's streams to MCAP (frames, the arm's and the twin's link frames, plans,
    /// feedback, link statistics, the loop's health, log lines on stdin) until Ctrl-C.
    Record {
        /// The session file (its `[ipc]` prefix and the first of `[twin] viewers`).
        #[arg(long)]
        config: Option<std::path::PathBuf>,
        #[command(flatten)]
        args: RecordArgs,
        /// Write the JSON summary here.
        #[arg(long)]
        json: Option<std::path::PathBuf>,
    },
    /// Turn a recording whose recorder was killed into a valid indexed MCAP file.
    Recover {
        /// The cut recording.
        input: std::path::PathBuf,
        /// The file to write (default: INPUT with `.recovered.mcap`).
        #[arg(long, short)]
        out: Option<std::path::PathBuf>,
        /// Write the JSON summary here.
        #[arg(long)]
        json: Option<std::path::PathBuf>,
    },
    /// The latency of each stage of a recorded session: HDR histograms, CCDF and histogram plots
    /// (PNG and SVG), a Markdown summary.
    Profile(ProfileArgs),
    /// Serve the simulated arm as an FCI robot (TCP 1337, UDP state stream at 1 kHz) until
    /// Ctrl-C or `--duration`: a Panda speaking protocol 5 or an FR3 speaking 10.
    FciServer {
        /// Address to serve on (libfranka-rs's port is fixed: one robot per address).
        #[arg(long, default_value = "127.0.0.2")]
        address: std::net::IpAddr,
        /// Which arm: `panda` (protocol 5, Panda system 4.2.1 and later) or `fr3` (protocol 10,
        /// FR3 system 5.9 and later), with its joint limits.
        #[arg(long, default_value = "panda", value_parser = parse_robot_model)]
        robot_model: franka_facts::model::RobotModel,
        /// Seed of the simulated arm's sensor noise.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// SCHED_FIFO priority of the robot's cycle (0: normal scheduler).
        #[arg(long, default_value_t = 85)]
        priority: u8,
        /// Stop after this long, e.g. 60s (default: until Ctrl-C).
        #[arg(long)]
        duration: Option<String>,
    },
}

/// The proxy's partition: SIGUSR1 cuts the link, SIGUSR2 restores it.
static PARTITION: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

extern "C" fn on_partition(sig: libc::c_int) {
    PARTITION.store(sig == libc::SIGUSR1, std::sync::atomic::Ordering::Relaxed);
}

/// `panda` or `fr3`.
fn parse_robot_model(s: &str) -> Result<franka_facts::model::RobotModel, String> {
    franka_facts::model::RobotModel::from_name(s).ok_or_else(|| format!("`{s}` is not a robot model: panda or fr3"))
}

fn fci_server(
    address: std::net::IpAddr,
    model: franka_facts::model::RobotModel,
    seed: u64,
    priority: u8,
    duration: Option<String>,
) -> anyhow::Result<()> {
    use sim_backend::fci::server::{FciServer, FciServerConfig};
    let limit = duration.map(|d| rt_core::config::parse_duration(&d).map_err(anyhow::Error::msg)).transpose()?;
    // the simulated robot wakes every millisecond as rt-core does: its idle CPUs poll too
    if priority > 0 {
        if let Err(e) = rt_core::rt::hold_idle_poll() {
            eprintln!(
                "fci-server: warning: the CPU wake-up latency request failed ({e}): idle CPUs may sleep, and wake late"
            );
        }
    }
    let server = FciServer::start(FciServerConfig {
        address,
        world: sim_backend::world::SimConfig { seed, model, ..Default::default() },
        fifo_priority: (priority > 0).then_some(priority),
        ..FciServerConfig::default()
    })
    .map_err(|e| anyhow::anyhow!("cannot serve on {address}:1337: {e}"))?;
    let stop = rt_core::signals::stop_on_signals();
    println!(
        "twinsync fci-server: a simulated {} speaking FCI v{} on {}{}",
        model.display_name(),
        model.protocol().version(),
        server.address(),
        if model == franka_facts::model::RobotModel::Panda {
            format!(" (rt-core --backend franka --robot {address})")
        } else {
            String::new()
        }
    );
    let start = std::time::Instant::now();
    while !stop.load(std::sync::atomic::Ordering::Relaxed) && limit.is_none_or(|l| start.elapsed() < l) {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let s = server.stop();
    println!(
        "{} cycles, {} connections ({} refused for their version), {} motions ({} finished, {} stopped by a reflex{}), \
         {} commands used, {} lost (at most {} in a row); round trip p50 {} us, p99 {} us",
        s.cycles,
        s.connections,
        s.version_refusals,
        s.motions_started,
        s.motions_finished,
        s.motions_aborted,
        s.last_reflex.map(|r| format!(", last {r}")).unwrap_or_default(),
        s.commands_used,
        s.commands_lost,
        s.max_lost_in_a_row,
        s.round_trip_us.p50,
        s.round_trip_us.p99,
    );
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn proxy(
    config: Option<std::path::PathBuf>,
    listen: Option<String>,
    twin: Option<String>,
    seed: Option<u64>,
    delay_ms: Option<f64>,
    loss: Option<f64>,
    duration: Option<String>,
    json: Option<std::path::PathBuf>,
) -> anyhow::Result<()> {
    let mut c = match &config {
        Some(p) => rt_core::config::FileConfig::load(p)?,
        None => rt_core::config::FileConfig::default(),
    };
    let p = &mut c.proxy;
    if listen.is_some() {
        p.listen = listen;
    }
    if twin.is_some() {
        p.twin = twin;
    }
    if seed.is_some() {
        p.seed = seed;
    }
    if let Some(d) = delay_ms {
        p.forward.delay_ms = Some(d);
        p.backward.delay_ms = Some(d);
    }
    if loss.is_some() {
        p.forward.loss = loss;
    }
    if duration.is_some() {
        p.duration = duration;
    }
    let s = tools::impair::ProxySettings::from_file_config(&c)?;
    let stop = rt_core::signals::stop_on_signals();
    // SAFETY: the handler only stores to an atomic, which is async-signal-safe.
    unsafe {
        libc::signal(libc::SIGUSR1, on_partition as *const () as libc::sighandler_t);
        libc::signal(libc::SIGUSR2, on_partition as *const () as libc::sighandler_t);
    }
    let line = |l: &str| {
        use std::io::Write;
        let mut o = std::io::stdout().lock();
        let _ = writeln!(o, "twinsync proxy: {l}");
        let _ = o.flush();
    };
    let sum = tools::impair::run(
        &s,
        &stop,
        &PARTITION,
        &mut |a| {
            line(&format!(
                "listening on {a}, relaying to {} (seed {}); SIGUSR1 cuts the link, SIGUSR2 restores it",
                s.twin, s.seed
            ))
        },
        &mut |l| line(&l),
    )?;
    println!(
        "twinsync proxy: forward {} in, {} lost, {} delivered; backward {} in, {} lost, {} delivered",
        sum.forward.received,
        sum.forward.lost,
        sum.forward.delivered,
        sum.backward.received,
        sum.backward.lost,
        sum.backward.delivered
    );
    if let Some(p) = json {
        std::fs::write(p, serde_json::to_string_pretty(&sum)?)?;
    }
    Ok(())
}

/// `twinsync record`'s flags (besides the session file and the summary).
#[derive(Debug, clap::Args)]
struct RecordArgs {
    /// The iceoryx2 service prefix (over the file's).
    #[arg(long)]
    service_prefix: Option<String>,
    /// Listen for the twin's pose stream here (over the file's first viewer).
    #[arg(long)]
    viewer: Option<String>,
    /// The MCAP file to write.
    #[arg(long, short)]
    out: std::path::PathBuf,
    /// Take log lines (`name: message`) on stdin.
    #[arg(long)]
    log_stdin: bool,
    /// Print a `status {json}` line every this many ms.
    #[arg(long)]
    status_ms: Option<u64>,
    /// zstd level (1 fastest .. 19).
    #[arg(long, default_value_t = 3)]
    zstd_level: u32,
    /// Also serve every message to the Foxglove app live (its WebSocket protocol) on host:port
    /// (a loopback address unless --foxglove-remote).
    #[arg(long)]
    foxglove: Option<String>,
    /// Serve Foxglove live on an address other hosts can reach (it is not authenticated: anyone
    /// who can reach it reads the session).
    #[arg(long)]
    foxglove_remote: bool,
    /// Replace OUT if it exists (by default an existing recording is never overwritten); with
    /// a split recording, the parts of an earlier one of that name are removed first.
    #[arg(long)]
    overwrite: bool,
    /// Split the recording into parts OUT_STEM-000.mcap, -001, …, a new one every this long
    /// (e.g. 10m, 1h): each a whole indexed file, so memory stays bounded in long sessions.
    #[arg(long)]
    split_every: Option<String>,
    /// Split the recording into parts, a new one once a part reaches this many MiB.
    #[arg(long)]
    split_mib: Option<u64>,
}

fn record(config: Option<std::path::PathBuf>, a: RecordArgs, json: Option<std::path::PathBuf>) -> anyhow::Result<()> {
    let c = match &config {
        Some(p) => rt_core::config::FileConfig::load(p)?,
        None => rt_core::config::FileConfig::default(),
    };
    anyhow::ensure!((1..=19).contains(&a.zstd_level), "--zstd-level must be within 1..=19");
    let s = tools::record::RecordSettings {
        service_prefix: a.service_prefix.or(c.ipc.service_prefix.clone()).unwrap_or_else(|| "twinsync".into()),
        out: a.out,
        viewer: a.viewer.or_else(|| c.twin.viewers.as_ref().and_then(|v| v.first().cloned())),
        log_stdin: a.log_stdin,
        status_every: a.status_ms.map(std::time::Duration::from_millis),
        zstd_level: a.zstd_level,
        foxglove: a.foxglove,
        foxglove_remote: a.foxglove_remote,
        overwrite: a.overwrite,
        split: tools::record::Split {
            every: a
                .split_every
                .map(|d| rt_core::config::parse_duration(&d).map_err(anyhow::Error::msg))
                .transpose()?,
            bytes: match a.split_mib {
                Some(0) => anyhow::bail!("--split-mib must be at least 1"),
                m => m.map(|m| m.saturating_mul(1 << 20)),
            },
        },
    };
    let stop = rt_core::signals::stop_on_signals();
    let sum = tools::record::run(&s, &stop)?;
    let files = match sum.parts.as_slice() {
        [_, .., last] => format!("{} … {} ({} parts", sum.path.display(), last.path.display(), sum.parts.len()),
        _ => format!("{} (", sum.path.display()),
    };
    println!(
        "recorded {} messages ({} frames, {} missed) to {files}{}{} bytes)",
        sum.total_messages,
        sum.messages.get(tools::record::topics::Topic::ArmJoints.name()).copied().unwrap_or(0),
        sum.frames_missed,
        if sum.parts.len() > 1 { ", " } else { "" },
        sum.bytes
    );
    if let Some(p) = json {
        std::fs::write(p, serde_json::to_string_pretty(&sum)?)?;
    }
    if let Some(e) = &sum.write_error {
        anyhow::bail!(
            "the recording is incomplete: {e}; {} frames after frame {} were counted, not recorded",
            sum.frames_unrecorded,
            sum.last_frame_seq.map_or("none".to_string(), |s| s.to_string())
        );
    }
    Ok(())
}

fn recover(
    input: std::path::PathBuf,
    out: Option<std::path::PathBuf>,
    json: Option<std::path::PathBuf>,
) -> anyhow::Result<()> {
    let out = out.unwrap_or_else(|| input.with_extension("recovered.mcap"));
    let r = tools::record::recover::recover(&input, &out)?;
    let span = r.log_time_ns.map_or(0.0, |(a, b)| (b - a) as f64 / 1e9);
    println!(
        "recovered {} messages over {span:.3} s from {} into {}{}",
        r.total_messages,
        r.input.display(),
        r.output.display(),
        match (&r.stopped_at, r.input_was_finished) {
            (_, true) => " (it was a finished recording)".to_string(),
            (Some(why), false) => format!(" (the rest was cut: {why})"),
            (None, false) => String::new(),
        }
    );
    if let Some(p) = json {
        std::fs::write(p, serde_json::to_string_pretty(&r)?)?;
    }
    Ok(())
}

/// `twinsync operator`: the operator's pose stream to a teleop session.
fn operator(a: OperatorArgs) -> anyhow::Result<()> {
    let OperatorArgs { to, key, path, seed, rate_hz, duration, enable_windows, json } = a;
    let duration = rt_core::config::parse_duration(&duration).map_err(anyhow::Error::msg)?;
    let enable_windows = enable_windows.as_deref().map(tools::teleop::operator::parse_enable_windows).transpose()?;
    let stop = rt_core::signals::stop_on_signals();
    let o = tools::teleop::OperatorOptions { to, key, path, seed, rate_hz, duration, enable_windows };
    println!("twinsync operator: sending to {} at {} Hz", o.to, o.rate_hz);
    let s = tools::teleop::send(&o, &stop)?;
    println!(
        "twinsync operator: {} poses sent on stream {} ({} with the enable switch held, {} send errors, {} handshakes)",
        s.sent, s.stream_id, s.sent_enabled, s.send_errors, s.handshakes
    );
    if let Some(p) = json {
        std::fs::write(p, serde_json::to_string_pretty(&s)?)?;
    }
    Ok(())
}

/// `twinsync profile`: a recording's latency report (with `--live`, of a session recorded now).
fn profile(a: ProfileArgs) -> anyhow::Result<()> {
    let ProfileArgs { recording, live, config, duration, viewer, out, font, json } = a;
    let out = out.unwrap_or_else(|| recording.parent().unwrap_or(std::path::Path::new(".")).join("profile"));
    if live {
        let c = match &config {
            Some(p) => rt_core::config::FileConfig::load(p)?,
            None => rt_core::config::FileConfig::default(),
        };
        let d = rt_core::config::parse_duration(&duration).map_err(anyhow::Error::msg)?;
        let s = tools::record::RecordSettings {
            service_prefix: c.ipc.service_prefix.clone().unwrap_or_else(|| "twinsync".into()),
            out: recording.clone(),
            viewer,
            log_stdin: false,
            status_every: None,
            zstd_level: 3,
            foxglove: None,
            foxglove_remote: false,
            overwrite: false,
            split: tools::record::Split::default(),
        };
        let stop = rt_core::signals::stop_on_signals();
        let timer = std::thread::spawn({
            let stop = stop.clone();
            move || {
                let end = std::time::Instant::now() + d;
                while std::time::Instant::now() < end && !stop.load(std::sync::atomic::Ordering::Relaxed) {
                    std::thread::sleep(std::time::Duration::from_millis(20));
                }
                stop.store(true, std::sync::atomic::Ordering::Relaxed);
            }
        });
        let r = tools::record::run(&s, &stop)?;
        let _ = timer.join();
        println!("watched {} for {duration}: {} messages", s.service_prefix, r.total_messages);
    }
    let p = tools::profile::profile(&recording, &out, &font)?;
    print!("{}", tools::profile::markdown(&p));
    println!("report in {}", out.display());
    if let Some(j) = json {
        std::fs::write(j, serde_json::to_string_pretty(&p)?)?;
    }
    Ok(())
}

fn main() -> anyhow::Result<()> {
    match Cli::parse().command {
        Cmd::Demo { duration, trajectory, feedback, session } => {
            println!(
                "twinsync demo: the simulated {}, {duration} of the {}, {} ms each way and {:.0} % loss, the {} policy",
                session.robot_model.display_name(),
                if trajectory.is_some() { "recorded trajectory" } else { "star operator" },
                session.delay_ms,
                100.0 * session.loss,
                session.policy
            );
            let l = Launch { duration, trajectory, feedback, operator: None, limits: None, robot: None };
            session.run(l).map(|_| ())
        }
        Cmd::Teleop { listen, key, robot, duration, config, session } => {
            // the key is checked before anything starts
            bridge::keyfile::load(&key)?;
            println!(
                "twinsync teleop: {} driven by the operator stream on {listen}, {duration}, {} ms each way and {:.0} % loss",
                robot.as_deref().map_or("the simulated Panda".to_string(), |r| format!("the arm at {r}")),
                session.delay_ms,
                100.0 * session.loss
            );
            let operator = Some((listen, key));
            let l = Launch { duration, trajectory: None, feedback: "report".into(), operator, limits: config, robot };
            session.run(l).map(|_| ())
        }
        Cmd::Operator(a) => operator(a),
        Cmd::Proxy { config, listen, twin, seed, delay_ms, loss, duration, json } => {
            proxy(config, listen, twin, seed, delay_ms, loss, duration, json)
        }
        Cmd::Record { config, json, args } => record(config, args, json),
        Cmd::Recover { input, out, json } => recover(input, out, json),
        Cmd::Profile(a) => profile(a),
        Cmd::FciServer { address, robot_model, seed, priority, duration } => {
            fci_server(address, robot_model, seed, priority, duration)
        }
    }
}
