//! `bridge`: the device and twin endpoints of twinsync's UDP bridge, and `keygen` for the
//! pre-shared key. Settings come from the session file (`--config`), flags override it; every
//! endpoint prints one line per event an operator should know and can write a JSON summary.

use anyhow::Context;
use clap::{Parser, Subcommand};
use rt_core::config::FileConfig;
use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;

/// twinsync's UDP bridge between the arm's host and the twin's host.
#[derive(Debug, Parser)]
#[command(name = "bridge", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

/// Flags both endpoints take.
#[derive(Debug, clap::Args)]
struct Common {
    /// The session file (TOML); flags override it.
    #[arg(long)]
    config: Option<PathBuf>,
    /// The pre-shared key file (64 hex digits, mode 600). Never the key itself.
    #[arg(long)]
    key_file: Option<PathBuf>,
    /// Stop after this long, e.g. 30s (default: until Ctrl-C).
    #[arg(long)]
    duration: Option<String>,
    /// Write the JSON summary here.
    #[arg(long)]
    json: Option<PathBuf>,
}

#[derive(Debug, Subcommand)]
enum Cmd {
    /// The device's end: frames and plans in over iceoryx2, samples out to the twin.
    Device {
        #[command(flatten)]
        common: Common,
        /// Where to send (the twin, or the impairment proxy in front of it).
        #[arg(long)]
        twin: Option<String>,
        /// D_max, ms (default: measured by the probe).
        #[arg(long)]
        d_max_ms: Option<f64>,
        /// `report` (default) or `predictions`.
        #[arg(long)]
        feedback: Option<String>,
        /// Prefix of the iceoryx2 service names.
        #[arg(long)]
        service_prefix: Option<String>,
        /// Exit when no frame came for this long after the first, ms.
        #[arg(long)]
        idle_exit_ms: Option<u64>,
    },
    /// The twin's end: many sessions on one socket, rebuild and predict, reports back, poses out.
    Twin {
        #[command(flatten)]
        common: Common,
        /// Address to listen on.
        #[arg(long)]
        listen: Option<String>,
        /// Stream poses to this address (repeatable).
        #[arg(long = "viewer")]
        viewers: Vec<String>,
        /// Predictor: kalman, linear, hold, mlp.
        #[arg(long)]
        predictor: Option<String>,
        /// The ONNX predictor for mlp.
        #[arg(long)]
        model: Option<PathBuf>,
        /// Serve the twin's page on this address, e.g. 127.0.0.1:8080 (loopback is meant).
        #[arg(long)]
        http: Option<String>,
    },
    /// Write a fresh pre-shared key file (mode 600; never overwrites).
    Keygen {
        /// The file to write.
        #[arg(long)]
        out: PathBuf,
    },
}

fn load(common: &Common) -> anyhow::Result<FileConfig> {
    let mut c = match &common.config {
        Some(p) => FileConfig::load(p)?,
        None => FileConfig::default(),
    };
    if let Some(k) = &common.key_file {
        c.link.key_file = Some(k.clone());
    }
    Ok(c)
}

fn say(who: &str, line: &str) {
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "bridge {who}: {line}");
    let _ = out.flush();
}

fn write_json(path: &Option<PathBuf>, value: &impl serde::Serialize) -> anyhow::Result<()> {
    if let Some(p) = path {
        std::fs::write(p, serde_json::to_string_pretty(value)?)
            .with_context(|| format!("cannot write {}", p.display()))?;
    }
    Ok(())
}

/// `bridge device`: the flags over the session file, then the device until its end.
fn device(
    common: Common,
    twin: Option<String>,
    d_max_ms: Option<f64>,
    feedback: Option<String>,
    service_prefix: Option<String>,
    idle_exit_ms: Option<u64>,
    stop: &AtomicBool,
) -> anyhow::Result<()> {
    let mut c = load(&common)?;
    if let Some(t) = twin {
        c.link.twin_address = Some(t);
    }
    if d_max_ms.is_some() {
        c.link.d_max_ms = d_max_ms;
    }
    if feedback.is_some() {
        c.link.feedback = feedback;
    }
    if service_prefix.is_some() {
        c.ipc.service_prefix = service_prefix;
    }
    let duration = bridge::config::duration("duration", common.duration.as_deref())?;
    let mut s = bridge::config::device(&c, duration)?;
    s.idle_exit = idle_exit_ms.map(std::time::Duration::from_millis);
    let psk = bridge::keyfile::load(&bridge::config::key_file(&c)?)?;
    let summary = bridge::device::run(&s, psk, stop, &mut |l| say("device", l))?;
    say(
        "device",
        &format!(
            "done: {} frames, {} samples sent ({} before the link was up), {} of them reported arrived and {} reported lost; {} default segments; feedback {:.0} B/s; on the wire both ways {:.0} B/s in {:.1} datagrams/s, {:.0} B/s of it samples; a reading held {:.0} µs on this host before it was sent (median; 99th percentile {:.0}, longest {:.0})",
            summary.frames_seen,
            summary.link.samples_sent,
            summary.link.samples_unsent,
            summary.samples_arrived,
            summary.samples_reported.saturating_sub(summary.samples_arrived),
            summary.default_segments,
            summary.feedback_bytes_per_s,
            summary.wire.wire_bytes_per_s,
            summary.wire.datagrams_per_s.get("total").copied().unwrap_or(0.0),
            summary.wire.sample_wire_bytes_per_s,
            summary.sample_hold_us.p50,
            summary.sample_hold_us.p99,
            summary.sample_hold_us.max
        ),
    );
    write_json(&common.json, &summary)
}

/// `bridge twin`: the flags over the session file, then the twin endpoint until its end.
fn twin(
    common: Common,
    listen: Option<String>,
    viewers: Vec<String>,
    predictor: Option<String>,
    model: Option<PathBuf>,
    http: Option<String>,
    stop: &AtomicBool,
) -> anyhow::Result<()> {
    let mut c = load(&common)?;
    if http.is_some() {
        c.twin.http = http;
    }
    if listen.is_some() {
        c.twin.listen = listen;
    }
    if !viewers.is_empty() {
        c.twin.viewers = Some(viewers);
    }
    if predictor.is_some() {
        c.twin.predictor = predictor;
    }
    if model.is_some() {
        c.twin.model = model;
    }
    let duration = bridge::config::duration("duration", common.duration.as_deref())?;
    let (s, m) = bridge::config::twin(&c, duration)?;
    let psk = bridge::keyfile::load(&bridge::config::key_file(&c)?)?;
    let summary = bridge::twin::run(&s, psk, || m.predictor(), stop, &mut |l| say("twin", l), &mut |a| {
        say("twin", &format!("listening on {a}"))
    })?;
    say(
        "twin",
        &format!(
            "done: {} datagrams, {} sessions, {} dropped",
            summary.datagrams,
            summary.sessions.len(),
            summary.drops_total.total()
        ),
    );
    write_json(&common.json, &summary)
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bridge: error: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}

fn run() -> anyhow::Result<()> {
    let stop = rt_core::signals::stop_on_signals();
    match Cli::parse().command {
        Cmd::Keygen { out } => {
            bridge::keyfile::generate(&out)?;
            println!("bridge: wrote a new key to {} (mode 600)", out.display());
            Ok(())
        }
        Cmd::Device { common, twin, d_max_ms, feedback, service_prefix, idle_exit_ms } => {
            device(common, twin, d_max_ms, feedback, service_prefix, idle_exit_ms, &stop)
        }
        Cmd::Twin { common, listen, viewers, predictor, model, http } => {
            twin(common, listen, viewers, predictor, model, http, &stop)
        }
    }
}
