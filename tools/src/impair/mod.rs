//! The impairment proxy: a UDP relay between the bridge device and the bridge twin that does in
//! user space what netem would (this kernel has none). Per direction: a delay (constant, uniform
//! jitter or an exponential queueing tail), Bernoulli or Gilbert–Elliott loss, reordering,
//! duplication and a rate limit; and, on demand, a partition (every datagram both ways dropped
//! until it ends: `twinsync proxy` starts one on SIGUSR1 and ends it on SIGUSR2).
//!
//! Each packet's delay and loss come from `codesign::channel`, seeded: samples from the
//! session's forward stream and feedback datagrams from its feedback stream, in the order they
//! pass, exactly as the offline environment draws them for the same seed — so a live session and
//! the offline one see the same fate per packet. Other messages (handshake, probes) draw from
//! streams of their own, and reordering, duplication and the rate limit from another, so they
//! never shift those fates. Loopback addresses only; bounded in time, packets and memory.

mod relay;

pub use relay::{Held, Relay, Source};

use codesign::channel::{ChannelConfig, DelayModel, LossModel};
use rt_core::config::{parse_duration, ConfigError, FileConfig};
use rt_core::session_config::DirectionSection;
use std::collections::HashMap;
use std::net::{SocketAddr, UdpSocket};
use std::os::fd::AsRawFd;
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::time::Duration;

/// The extra impairments of one direction.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Extras {
    /// Probability a packet is held back.
    pub reorder: f64,
    /// By how long, ms.
    pub reorder_ms: f64,
    /// Probability a packet is sent twice.
    pub duplicate: f64,
    /// Packets per second at most (0: no limit).
    pub rate_pps: f64,
}

/// Validated settings of the proxy.
#[derive(Debug, Clone)]
pub struct ProxySettings {
    /// Where the device sends.
    pub listen: SocketAddr,
    /// The twin.
    pub twin: SocketAddr,
    /// Both directions' delay and loss (forward: device to twin; feedback: back).
    pub channel: ChannelConfig,
    /// Forward extras.
    pub forward_extras: Extras,
    /// Backward extras.
    pub backward_extras: Extras,
    /// The seed.
    pub seed: u64,
    /// Stop after this long.
    pub duration: Option<Duration>,
    /// Stop after this many packets.
    pub max_packets: Option<u64>,
    /// Packets held at once, at most.
    pub max_in_flight: usize,
}

fn invalid(key: &'static str, message: impl Into<String>) -> ConfigError {
    ConfigError::Invalid { key, message: message.into() }
}

fn loopback(key: &'static str, text: &str) -> Result<SocketAddr, ConfigError> {
    let a: SocketAddr = text.parse().map_err(|_| invalid(key, format!("`{text}` is not an address")))?;
    if !a.ip().is_loopback() {
        return Err(invalid(key, format!("{a} is not a loopback address: the proxy is for tests on one host")));
    }
    Ok(a)
}

fn prob(key: &'static str, v: Option<f64>) -> Result<f64, ConfigError> {
    let v = v.unwrap_or(0.0);
    if !(0.0..1.0).contains(&v) {
        return Err(invalid(key, format!("must be within [0, 1), got {v}")));
    }
    Ok(v)
}

fn direction(d: &DirectionSection, keys: [&'static str; 8]) -> Result<(DelayModel, LossModel, Extras), ConfigError> {
    let non_neg = |key, v: Option<f64>| -> Result<f64, ConfigError> {
        let v = v.unwrap_or(0.0);
        if !(v.is_finite() && (0.0..=60_000.0).contains(&v)) {
            return Err(invalid(key, format!("must be within 0..=60000 ms, got {v}")));
        }
        Ok(v)
    };
    let delay = non_neg(keys[0], d.delay_ms)?;
    let delay_model = match (d.jitter_ms, d.tail_ms) {
        (Some(_), Some(_)) => return Err(invalid(keys[1], "give jitter-ms or tail-ms, not both")),
        (Some(j), None) => {
            let j = non_neg(keys[1], Some(j))?;
            if j > delay {
                return Err(invalid(keys[1], format!("jitter {j} ms is more than the delay {delay} ms")));
            }
            DelayModel::Uniform { min_ms: delay - j, max_ms: delay + j }
        }
        (None, Some(t)) => DelayModel::ShiftedExponential { floor_ms: delay, mean_tail_ms: non_neg(keys[2], Some(t))? },
        (None, None) => DelayModel::Constant { ms: delay },
    };
    let loss = prob(keys[3], d.loss)?;
    let loss_model = match d.burst {
        _ if loss == 0.0 => LossModel::None,
        None => LossModel::Bernoulli { p: loss },
        Some(b) if b.is_finite() && b >= 1.0 => {
            let p_bad_to_good = 1.0 / b;
            LossModel::GilbertElliott {
                p_good_to_bad: (loss * p_bad_to_good / (1.0 - loss)).min(1.0),
                p_bad_to_good,
                loss_good: 0.0,
                loss_bad: 1.0,
            }
        }
        Some(b) => return Err(invalid(keys[4], format!("a mean burst is at least 1 packet, got {b}"))),
    };
    let extras = Extras {
        reorder: prob(keys[5], d.reorder)?,
        reorder_ms: non_neg(keys[5], Some(d.reorder_ms.unwrap_or(5.0)))?,
        duplicate: prob(keys[6], d.duplicate)?,
        rate_pps: {
            let r = d.rate_pps.unwrap_or(0.0);
            if !(r.is_finite() && r >= 0.0) {
                return Err(invalid(keys[7], format!("must be non-negative, got {r}")));
            }
            r
        },
    };
    Ok((delay_model, loss_model, extras))
}

impl ProxySettings {
    /// From the session file's `[proxy]` (flags already merged).
    pub fn from_file_config(c: &FileConfig) -> Result<Self, ConfigError> {
        let p = &c.proxy;
        let listen = loopback("proxy.listen", p.listen.as_deref().unwrap_or("127.0.0.1:47101"))?;
        let twin = loopback("proxy.twin", p.twin.as_deref().unwrap_or("127.0.0.1:47100"))?;
        let f = [
            "proxy.forward.delay-ms",
            "proxy.forward.jitter-ms",
            "proxy.forward.tail-ms",
            "proxy.forward.loss",
            "proxy.forward.burst",
            "proxy.forward.reorder",
            "proxy.forward.duplicate",
            "proxy.forward.rate-pps",
        ];
        let b = [
            "proxy.backward.delay-ms",
            "proxy.backward.jitter-ms",
            "proxy.backward.tail-ms",
            "proxy.backward.loss",
            "proxy.backward.burst",
            "proxy.backward.reorder",
            "proxy.backward.duplicate",
            "proxy.backward.rate-pps",
        ];
        let (fd, fl, fe) = direction(&p.forward, f)?;
        let (bd, bl, be) = direction(&p.backward, b)?;
        let d_max = c.link.d_max_ms.unwrap_or(0.0).max(0.0).ceil() as u32;
        Ok(Self {
            listen,
            twin,
            channel: ChannelConfig { forward: fd, feedback: bd, d_max_slots: d_max, loss: fl, feedback_loss: bl },
            forward_extras: fe,
            backward_extras: be,
            seed: p.seed.unwrap_or(1),
            duration: p
                .duration
                .as_deref()
                .map(parse_duration)
                .transpose()
                .map_err(|m| invalid("proxy.duration", m.to_string()))?,
            max_packets: p.max_packets,
            max_in_flight: p.max_in_flight.unwrap_or(65_536).clamp(16, 1 << 22),
        })
    }
}

/// Counters of one direction.
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct DirectionCounts {
    /// Packets in.
    pub received: u64,
    /// Samples (forward) or feedback datagrams (backward) in.
    pub data: u64,
    /// Lost by the channel.
    pub lost: u64,
    /// Of the data (samples or feedback): lost by the channel.
    pub data_lost: u64,
    /// Of the data: dropped by a partition.
    pub data_partitioned: u64,
    /// Of the data: delivered (duplicates included).
    pub data_delivered: u64,
    /// Delivered (duplicates included).
    pub delivered: u64,
    /// Sent twice.
    pub duplicated: u64,
    /// Of those, session datagrams (not the handshake): the receiver's replay window drops the
    /// second copy of each.
    pub duplicated_session: u64,
    /// Held back (reordering).
    pub reordered: u64,
    /// Dropped by the rate limit.
    pub rate_dropped: u64,
    /// Dropped because too many were held.
    pub overflow_dropped: u64,
    /// Dropped by a partition.
    pub partitioned: u64,
    /// Due, but the send to the twin or the device failed.
    pub send_failed: u64,
}

/// The summary at exit.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ProxySummary {
    /// Device to twin.
    pub forward: DirectionCounts,
    /// Twin to device.
    pub backward: DirectionCounts,
    /// Devices seen.
    pub devices: usize,
    /// Datagrams dropped because they came from a new source when [`MAX_SOURCES`] had their
    /// own upstream socket already.
    pub sources_refused: u64,
    /// Seconds run.
    pub seconds: f64,
    /// The seed.
    pub seed: u64,
    /// Partitions started.
    pub partitions: u64,
    /// Their total length, s.
    pub partitioned_s: f64,
}

/// Sources (devices) the proxy relays for at once, each with its own upstream socket: a flood of
/// datagrams from forged addresses cannot make it open a socket for each.
pub const MAX_SOURCES: usize = 64;

fn now_ns() -> u64 {
    bridge::device::link::now_ns()
}

/// Runs the proxy until `stop`, the duration or the packet limit. While `partition` is set, every
/// datagram either way is dropped (counted as `partitioned`; none is held for later), as a cut
/// cable or a dead route does. `ready` gets the listening address, `say` a line for each start
/// and end of a partition.
pub fn run(
    s: &ProxySettings,
    stop: &AtomicBool,
    partition: &AtomicBool,
    ready: &mut dyn FnMut(SocketAddr),
    say: &mut dyn FnMut(String),
) -> std::io::Result<ProxySummary> {
    let front = UdpSocket::bind(s.listen)?;
    front.set_nonblocking(true)?;
    ready(front.local_addr()?);
    let mut relay = Relay::new(s, now_ns());
    // one upstream socket per device, so the twin tells devices apart by address
    let mut upstream: HashMap<SocketAddr, UdpSocket> = HashMap::new();
    let mut by_fd: Vec<(i32, SocketAddr)> = Vec::new();
    let mut buf = vec![0u8; 65_536];
    while !stop.load(Relaxed) {
        let now = now_ns();
        if s.duration.is_some_and(|d| now - relay.start_ns() > d.as_nanos() as u64)
            || s.max_packets.is_some_and(|m| relay.packets() >= m)
        {
            break;
        }
        if let Some(line) = relay.on_partition(partition.load(Relaxed), now) {
            say(line);
        }
        // device side
        while let Ok((len, from)) = front.recv_from(&mut buf) {
            match relay.on_source(from) {
                Source::Refused => continue,
                Source::Known => {}
                Source::New => {
                    let local = if s.twin.is_ipv4() { "127.0.0.1:0" } else { "[::1]:0" };
                    let up = UdpSocket::bind(local)?;
                    up.set_nonblocking(true)?;
                    by_fd.push((up.as_raw_fd(), from));
                    upstream.insert(from, up);
                }
            }
            relay.on_datagram(true, from, &buf[..len], now_ns());
        }
        // twin side
        for (_, device) in &by_fd {
            let Some(up) = upstream.get(device) else { continue };
            while let Ok((len, from)) = up.recv_from(&mut buf) {
                if from != s.twin {
                    continue;
                }
                relay.on_datagram(false, *device, &buf[..len], now_ns());
            }
        }
        // release what is due
        let now = now_ns();
        while let Some(h) = relay.due(now) {
            let sent = if h.forward {
                upstream.get(&h.device).is_some_and(|up| up.send_to(&h.bytes, s.twin).is_ok())
            } else {
                front.send_to(&h.bytes, h.device).is_ok()
            };
            relay.sent(&h, sent);
        }
        // sleep until the next release or a packet, at most 1 ms
        let wait = relay.wait_ns(now_ns());
        let mut fds: Vec<libc::pollfd> = std::iter::once(front.as_raw_fd())
            .chain(by_fd.iter().map(|(fd, _)| *fd))
            .map(|fd| libc::pollfd { fd, events: libc::POLLIN, revents: 0 })
            .collect();
        let ts = libc::timespec { tv_sec: 0, tv_nsec: wait as libc::c_long };
        // SAFETY: the pollfds and the timespec are ours for the duration of the call.
        unsafe { libc::ppoll(fds.as_mut_ptr(), fds.len() as libc::nfds_t, &ts, std::ptr::null()) };
    }
    Ok(relay.finish(now_ns()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(t: &str) -> Result<ProxySettings, ConfigError> {
        ProxySettings::from_file_config(&FileConfig::parse(t, std::path::Path::new("t.toml")).expect("toml"))
    }

    /// Security review (2026-12-23): every new source address got an upstream socket of its
    /// own, without bound (a datagram flood from forged addresses ran the proxy out of files).
    #[test]
    fn regression_a_flood_of_sources_cannot_make_the_proxy_open_a_socket_for_each() {
        let extra = 6;
        let s = parse(&format!(
            "[proxy]\nlisten = \"127.0.0.1:0\"\ntwin = \"127.0.0.1:9\"\nmax-packets = {}\n",
            MAX_SOURCES + extra
        ))
        .expect("valid");
        let (stop, partition) = (AtomicBool::new(false), AtomicBool::new(false));
        let sum = std::thread::scope(|sc| {
            let (tx, rx) = std::sync::mpsc::channel();
            let (s, stop, partition) = (&s, &stop, &partition);
            let proxy =
                sc.spawn(move || run(s, stop, partition, &mut |a| tx.send(a).expect("the test listens"), &mut |_| {}));
            let addr = rx.recv().expect("the proxy listens");
            let socks: Vec<UdpSocket> =
                (0..MAX_SOURCES + extra).map(|_| UdpSocket::bind("127.0.0.1:0").expect("bind")).collect();
            for s in &socks {
                s.send_to(b"TS\x02\x03 a datagram", addr).expect("send");
            }
            proxy.join().expect("no panic").expect("ran")
        });
        assert_eq!(sum.devices, MAX_SOURCES);
        assert_eq!(sum.sources_refused, extra as u64);
    }

    #[test]
    fn settings_become_the_channel_models() {
        let s = parse("[proxy]\nforward = { delay-ms = 50, loss = 0.01 }\nbackward = { delay-ms = 20, jitter-ms = 5, loss = 0.2, burst = 4 }\n")
            .expect("valid");
        assert_eq!(s.channel.forward, DelayModel::Constant { ms: 50.0 });
        assert_eq!(s.channel.loss, LossModel::Bernoulli { p: 0.01 });
        assert_eq!(s.channel.feedback, DelayModel::Uniform { min_ms: 15.0, max_ms: 25.0 });
        assert!((s.channel.feedback_loss.mean_loss() - 0.2).abs() < 1e-12, "{:?}", s.channel.feedback_loss);
        for (t, key) in [
            ("[proxy]\nlisten = \"10.0.0.1:5\"\n", "proxy.listen"),
            ("[proxy]\nforward = { loss = 1.5 }\n", "proxy.forward.loss"),
            ("[proxy]\nforward = { delay-ms = 1, jitter-ms = 2 }\n", "proxy.forward.jitter-ms"),
            ("[proxy]\nbackward = { loss = 0.1, burst = 0.5 }\n", "proxy.backward.burst"),
        ] {
            match parse(t) {
                Err(ConfigError::Invalid { key: k, .. }) => assert_eq!(k, key, "{t}"),
                other => panic!("{t}: {other:?}"),
            }
        }
    }
}
