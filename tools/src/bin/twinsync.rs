//! `twinsync`: the launcher. `twinsync demo` runs the main job on the simulated Panda;
//! `twinsync fci-server` serves the simulated Panda over the arm's own network interface (FCI
//! protocol version 5), for rt-core's franka backend to run against without an arm.
//!
//! Until the agent, bridge and twin exist (later issues), the demo is the real-time core on the
//! sim backend with the star-drawing operator, publishing every frame over iceoryx2.

use clap::{Parser, Subcommand};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// twinsync: keep a robot arm's digital twin in step over a real network.
#[derive(Debug, Parser)]
#[command(name = "twinsync", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Debug, Subcommand)]
enum Cmd {
    /// Run the demo on the simulated Panda: the star operator drives the arm at 1 kHz.
    Demo {
        /// Length, e.g. 5s, 20s.
        #[arg(long, default_value = "5s")]
        duration: String,
        /// Seed of the simulated world and the operator.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Write the JSON summary here.
        #[arg(long)]
        json: Option<std::path::PathBuf>,
    },
    /// The impairment proxy between bridge device and twin (delay, loss, reordering, duplication,
    /// rate limit; every packet's fate seeded as the offline environment draws it).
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
    /// Serve the simulated Panda as an FCI v5 robot (TCP 1337, UDP state stream at 1 kHz) until
    /// Ctrl-C or `--duration`.
    FciServer {
        /// Address to serve on (libfranka-rs's port is fixed: one robot per address).
        #[arg(long, default_value = "127.0.0.2")]
        address: std::net::IpAddr,
        /// Protocol version to speak (5: Panda system 4.2.1 and later).
        #[arg(long, default_value_t = sim_backend::fci::wire::VERSION)]
        version: u16,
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

static STOP: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

extern "C" fn on_signal(_: libc::c_int) {
    STOP.store(true, std::sync::atomic::Ordering::Relaxed);
}

fn fci_server(
    address: std::net::IpAddr,
    version: u16,
    seed: u64,
    priority: u8,
    duration: Option<String>,
) -> anyhow::Result<()> {
    use sim_backend::fci::server::{FciServer, FciServerConfig};
    let limit = duration.map(|d| rt_core::config::parse_duration(&d).map_err(anyhow::Error::msg)).transpose()?;
    let server = FciServer::start(FciServerConfig {
        address,
        version,
        world: sim_backend::world::SimConfig { seed, ..Default::default() },
        fifo_priority: (priority > 0).then_some(priority),
        ..FciServerConfig::default()
    })
    .map_err(|e| anyhow::anyhow!("cannot serve on {address}:1337: {e}"))?;
    // SAFETY: the handler only stores to an atomic, which is async-signal-safe.
    unsafe {
        libc::signal(libc::SIGINT, on_signal as *const () as libc::sighandler_t);
        libc::signal(libc::SIGTERM, on_signal as *const () as libc::sighandler_t);
    }
    println!(
        "twinsync fci-server: a simulated Panda speaking FCI v{version} on {} (rt-core --backend franka --robot {address})",
        server.address()
    );
    let start = std::time::Instant::now();
    while !STOP.load(std::sync::atomic::Ordering::Relaxed) && limit.is_none_or(|l| start.elapsed() < l) {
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
    // SAFETY: the handler only stores to an atomic, which is async-signal-safe.
    unsafe {
        libc::signal(libc::SIGINT, on_signal as *const () as libc::sighandler_t);
        libc::signal(libc::SIGTERM, on_signal as *const () as libc::sighandler_t);
    }
    let sum = tools::impair::run(&s, &STOP, &mut |a| {
        use std::io::Write;
        let mut o = std::io::stdout().lock();
        let _ = writeln!(o, "twinsync proxy: listening on {a}, relaying to {} (seed {})", s.twin, s.seed);
        let _ = o.flush();
    })?;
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

fn main() -> anyhow::Result<()> {
    let (duration, seed, json) = match Cli::parse().command {
        Cmd::Demo { duration, seed, json } => (duration, seed, json),
        Cmd::Proxy { config, listen, twin, seed, delay_ms, loss, duration, json } => {
            return proxy(config, listen, twin, seed, delay_ms, loss, duration, json)
        }
        Cmd::FciServer { address, version, seed, priority, duration } => {
            return fci_server(address, version, seed, priority, duration)
        }
    };
    let settings = rt_core::cli::Args {
        duration: Some(duration),
        seed: Some(seed),
        json: json.clone(),
        ..rt_core::cli::Args::default_for_demo()
    }
    .settings()?;
    println!(
        "twinsync demo: the simulated Panda follows a person drawing a star, 1 kHz, frames over iceoryx2 (`{}`)",
        rt_core::ipc::ServiceNames::new(&settings.service_prefix).joint_frames()
    );
    let summary = rt_core::session::run_session(&settings, Arc::new(AtomicBool::new(false)))?;
    for w in &summary.rt.warnings {
        eprintln!("twinsync: warning: {w}");
    }
    if let Some(path) = &json {
        std::fs::write(path, serde_json::to_string_pretty(&summary)?)?;
    }
    print!("{summary}");
    anyhow::ensure!(summary.end == "finished", "the session ended early: {}", summary.error.unwrap_or_default());
    Ok(())
}
