//! The bridge twin (on the twin's host): one UDP socket, many sessions (device address +
//! session id). For each it rebuilds and predicts with the co-design core, returns the receive
//! reports, and streams the predicted "now" pose to local viewers.
//!
//! Every datagram that is not accepted is dropped and counted by reason: per session where the
//! session is known, per endpoint otherwise. Nothing any datagram says can make it panic, and a
//! flood of them can only cost the time to classify each (sessions are bounded in number and
//! half-open ones expire).

pub mod session;

use crate::crypto::Psk;
use crate::drops::{DropCounts, DropReason};
use crate::wire::{Body, Challenge, Header, HelloAck, MsgType, MAX_DATAGRAM};
use codesign::predict::Predictor;
use codesign::twin::TwinConfig;
use session::{Outgoing, SessionCounters, TwinSession};
use std::collections::{HashMap, HashSet, VecDeque};
use std::net::{SocketAddr, UdpSocket};
use std::os::fd::AsRawFd;
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::time::Duration;

/// A session the device closed is kept this long, so copies still on the way count as replays.
const CLOSED_LINGER_NS: u64 = 2_000_000_000;

/// Validated settings of the twin endpoint.
#[derive(Debug, Clone)]
pub struct TwinSettings {
    /// Where it listens.
    pub listen: SocketAddr,
    /// The twin's reconstruction and horizon.
    pub twin: TwinConfig,
    /// Where poses go.
    pub viewers: Vec<SocketAddr>,
    /// Time between poses of a session.
    pub pose_period: Duration,
    /// Sessions at once.
    pub max_sessions: usize,
    /// A session with nothing from its device for this long is closed.
    pub session_timeout: Duration,
    /// Stop after this long (None: until stopped).
    pub duration: Option<Duration>,
    /// Publish every accepted sample over iceoryx2 under this service prefix (None: don't).
    pub arrivals_prefix: Option<String>,
    /// Serve the twin's page here (None: don't).
    pub http: Option<SocketAddr>,
    /// Other origins whose pages may open the page's WebSocket (besides its own).
    pub http_origins: Vec<String>,
}

/// Why the endpoint could not run.
#[derive(Debug, thiserror::Error)]
pub enum TwinError {
    /// The page server.
    #[error(transparent)]
    Web(#[from] crate::web::WebError),
    /// The socket.
    #[error("cannot listen on {addr}: {source}")]
    Socket {
        /// Address.
        addr: SocketAddr,
        /// Cause.
        source: std::io::Error,
    },
    /// No cookie secret.
    #[error(transparent)]
    Random(crate::crypto::RandomError),
}

/// A latency histogram, ns (1 ns to a minute, 3 significant digits).
pub fn histogram() -> hdrhistogram::Histogram<u64> {
    hdrhistogram::Histogram::new_with_bounds(1, 60_000_000_000, 3)
        .unwrap_or_else(|_| hdrhistogram::Histogram::new(3).unwrap_or_else(|_| unreachable_hist()))
}

/// One session's line in the summary.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SessionSummary {
    /// Session id, hex.
    pub session: String,
    /// The device's address.
    pub peer: String,
    /// Counters.
    pub counters: SessionCounters,
    /// Drops attributed to it.
    pub drops: DropCounts,
    /// Age of its samples on acceptance: robot time of the reading to accepted here, µs.
    pub sample_age_us: LatencyUs,
    /// Why it ended ("open" while it was still up at exit).
    pub end: &'static str,
}

/// Percentiles, µs.
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct LatencyUs {
    /// Samples.
    pub count: u64,
    /// Median.
    pub p50: f64,
    /// 99th percentile.
    pub p99: f64,
    /// 99.9th percentile.
    pub p999: f64,
    /// Largest.
    pub max: f64,
}

impl LatencyUs {
    /// From a histogram of ns; all zero for an empty one (as its quantiles are), without the walk
    /// over every bucket a quantile of an empty histogram takes.
    pub fn of(h: &hdrhistogram::Histogram<u64>) -> Self {
        if h.is_empty() {
            return Self::default();
        }
        let us = |q: f64| h.value_at_quantile(q) as f64 / 1e3;
        Self { count: h.len(), p50: us(0.5), p99: us(0.99), p999: us(0.999), max: h.max() as f64 / 1e3 }
    }
}

/// The summary at exit (`--json`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct TwinSummary {
    /// Datagrams received.
    pub datagrams: u64,
    /// Bytes received.
    pub bytes: u64,
    /// Drops not attributable to a session, by reason.
    pub drops_unattributed: DropCounts,
    /// Drops of every kind, sessions included.
    pub drops_total: DropCounts,
    /// Hellos accepted (sessions opened).
    pub sessions_opened: u64,
    /// Hellos refused because the endpoint was full.
    pub sessions_refused: u64,
    /// Hellos answered with a stateless challenge (nothing kept for them).
    pub challenges: u64,
    /// Lines of ended sessions dropped from `sessions` (more than [`MAX_SESSIONS_SUMMARISED`]).
    pub sessions_forgotten: u64,
    /// Every session.
    pub sessions: Vec<SessionSummary>,
    /// Reading a datagram to sending the feedback it caused, µs.
    pub arrival_to_feedback_us: LatencyUs,
    /// The device's sending of the sample that closed a segment (its robot time, on the device's
    /// clock) to the feedback sent, µs: the socket's queue included.
    pub sample_to_feedback_us: LatencyUs,
    /// Seconds run.
    pub seconds: f64,
    /// Accepted samples whose iceoryx2 publish (`--arrivals-prefix`) failed.
    pub arrivals_unpublished: u64,
}

/// The nonces of the Hellos that opened sessions, while their cookies could still be good (a
/// Hello replayed within its cookie's lifetime is refused; after it, the cookie is): bounded by
/// time, and by count against a flood.
struct SeenNonces {
    set: HashSet<[u8; 32]>,
    order: VecDeque<([u8; 32], u64)>,
    keep_ns: u64,
}

impl SeenNonces {
    fn insert(&mut self, n: [u8; 32], now: u64) -> bool {
        while let Some((old, at)) = self.order.front().copied() {
            if now.saturating_sub(at) <= self.keep_ns && self.order.len() < 65_536 {
                break;
            }
            self.order.pop_front();
            self.set.remove(&old);
        }
        if !self.set.insert(n) {
            return false;
        }
        self.order.push_back((n, now));
        true
    }
}

/// What a twin's cookie is bound to: the device's address, the session and its nonce.
fn cookie_binding(from: &SocketAddr, session_id: u64, nonce: &[u8; 32]) -> [u8; 18 + 8 + 32] {
    let mut b = [0u8; 18 + 8 + 32];
    match from {
        SocketAddr::V4(a) => b[..4].copy_from_slice(&a.ip().octets()),
        SocketAddr::V6(a) => b[..16].copy_from_slice(&a.ip().octets()),
    }
    b[16..18].copy_from_slice(&from.port().to_le_bytes());
    b[18..26].copy_from_slice(&session_id.to_le_bytes());
    b[26..].copy_from_slice(nonce);
    b
}

/// Lines of ended sessions the summary keeps (the oldest go first; counted in
/// `sessions_forgotten`, their drops still in the totals).
pub const MAX_SESSIONS_SUMMARISED: usize = 1024;

/// A twin's challenge cookie is good for this long.
pub const COOKIE_LIFETIME_NS: u64 = 1_000_000_000;

/// The endpoint.
pub struct TwinEndpoint<P: Predictor, F: FnMut() -> P> {
    s: TwinSettings,
    psk: Psk,
    handshake: crate::crypto::HandshakeCipher,
    socket: UdpSocket,
    viewer_socket: UdpSocket,
    sessions: HashMap<(SocketAddr, u64), TwinSession<P>>,
    make_predictor: F,
    seen: SeenNonces,
    cookies: crate::cookie::CookieJar,
    sum: TwinSummary,
    latency: hdrhistogram::Histogram<u64>,
    stamp_latency: hdrhistogram::Histogram<u64>,
    out: Vec<Outgoing>,
    web: Option<crate::web::PoseTap>,
}

impl<P: Predictor, F: FnMut() -> P> core::fmt::Debug for TwinEndpoint<P, F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("TwinEndpoint").field("listen", &self.s.listen).field("sessions", &self.sessions.len()).finish()
    }
}

impl<P: Predictor, F: FnMut() -> P> TwinEndpoint<P, F> {
    /// Hands every sample accepted since the last call to `f` (sessions that keep them).
    pub fn drain_arrivals(&mut self, f: &mut dyn FnMut(&rt_core::link::SampleArrival)) {
        for s in self.sessions.values_mut() {
            if let Some(a) = s.arrivals.as_mut() {
                for x in a.drain(..) {
                    f(&x);
                }
            }
        }
    }

    /// Binds the socket; `make_predictor` gives each new session its predictor.
    pub fn bind(s: TwinSettings, psk: Psk, make_predictor: F) -> Result<Self, TwinError> {
        let socket = UdpSocket::bind(s.listen).map_err(|source| TwinError::Socket { addr: s.listen, source })?;
        socket.set_nonblocking(true).map_err(|source| TwinError::Socket { addr: s.listen, source })?;
        grow_receive_buffer(&socket, RECEIVE_BUFFER_BYTES);
        let local = if s.listen.is_ipv4() { "127.0.0.1:0" } else { "[::1]:0" };
        let viewer_socket = UdpSocket::bind(local).map_err(|source| TwinError::Socket { addr: s.listen, source })?;
        viewer_socket.set_nonblocking(true).map_err(|source| TwinError::Socket { addr: s.listen, source })?;
        let handshake = psk.handshake();
        Ok(Self {
            s,
            psk,
            handshake,
            socket,
            viewer_socket,
            sessions: HashMap::new(),
            make_predictor,
            seen: SeenNonces { set: HashSet::new(), order: VecDeque::new(), keep_ns: 2 * COOKIE_LIFETIME_NS },
            cookies: crate::cookie::CookieJar::new(COOKIE_LIFETIME_NS).map_err(TwinError::Random)?,
            sum: TwinSummary {
                datagrams: 0,
                bytes: 0,
                drops_unattributed: DropCounts::default(),
                drops_total: DropCounts::default(),
                sessions_opened: 0,
                sessions_refused: 0,
                challenges: 0,
                sessions_forgotten: 0,
                sessions: Vec::new(),
                arrival_to_feedback_us: LatencyUs::default(),
                sample_to_feedback_us: LatencyUs::default(),
                seconds: 0.0,
                arrivals_unpublished: 0,
            },
            latency: histogram(),
            stamp_latency: histogram(),
            out: Vec::new(),
            web: None,
        })
    }

    /// Every pose from now on also goes to the page server.
    pub fn attach_web(&mut self, tap: crate::web::PoseTap) {
        self.web = Some(tap);
    }

    /// The bound address.
    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.socket.local_addr()
    }

    /// Sessions open now.
    pub fn session_count(&self) -> usize {
        self.sessions.len()
    }

    fn drop_unattributed(&mut self, r: DropReason) {
        self.sum.drops_unattributed.add(r);
    }

    /// A Hello: without the cookie of a challenge this twin made for this address, session and
    /// nonce in the last second, it is answered with one (`crate::cookie`) and nothing is kept
    /// — a Hello captured and replayed after a restart, or sprayed from forged addresses, costs
    /// a MAC and a datagram no larger than itself. With the cookie, the session is allocated.
    fn on_hello(&mut self, h: &Header, d: &[u8], from: SocketAddr, now: u64) -> Result<(), DropReason> {
        let plain = self.handshake.open(d)?;
        let Ok(Body::Hello(hello)) = Body::decode(MsgType::Hello, &plain) else {
            return Err(DropReason::Malformed);
        };
        let binding = cookie_binding(&from, h.session_id, &hello.device_nonce);
        if self.cookies.check(&hello.cookie, &[&binding], now).is_err() {
            let cookie = self.cookies.issue(now, &[&binding]).map_err(|_| DropReason::Malformed)?;
            let body = Body::Challenge(Challenge { device_time_ns: hello.device_time_ns, cookie });
            let reply = Header { kind: MsgType::Challenge, session_id: h.session_id, seq: 0 };
            let reply = self.handshake.seal(&reply, &body.encode()).map_err(|_| DropReason::Malformed)?;
            debug_assert!(reply.len() <= d.len(), "a challenge is never larger than its Hello");
            self.sum.challenges += 1;
            self.send(&Outgoing { to: from, bytes: reply });
            return Ok(());
        }
        if let Some(s) = self.sessions.get(&(from, h.session_id)) {
            if s.device_nonce == hello.device_nonce && !s.used {
                // our HelloAck was lost: the same answer again (never larger than the Hello)
                let ack = s.ack.clone();
                self.send(&Outgoing { to: from, bytes: ack });
                return Ok(());
            }
        }
        if !self.seen.insert(hello.device_nonce, now) {
            return Err(DropReason::Replayed);
        }
        if self.sessions.len() >= self.s.max_sessions && !self.sessions.contains_key(&(from, h.session_id)) {
            // evict a half-open session first; with none, refuse
            let half_open = self.sessions.iter().find(|(_, s)| !s.used).map(|(k, _)| *k);
            match half_open {
                Some(k) => {
                    self.sessions.remove(&k);
                }
                None => {
                    self.sum.sessions_refused += 1;
                    return Ok(());
                }
            }
        }
        let twin_nonce: [u8; 32] = crate::crypto::random_bytes().map_err(|_| DropReason::Malformed)?;
        let keys = self.psk.session(h.session_id, &hello.device_nonce, &twin_nonce);
        let ack_body = Body::HelloAck(HelloAck { device_nonce: hello.device_nonce, twin_nonce, twin_time_ns: now });
        let ack_h = Header { kind: MsgType::HelloAck, session_id: h.session_id, seq: 0 };
        let ack = self.handshake.seal(&ack_h, &ack_body.encode()).map_err(|_| DropReason::Malformed)?;
        debug_assert!(ack.len() <= d.len(), "a HelloAck is never larger than its Hello");
        let mut session = TwinSession::new(
            h.session_id,
            from,
            hello.device_nonce,
            ack.clone(),
            keys,
            hello.feedback,
            hello.redundancy,
            hello.feedback_interval_ms,
            self.s.twin,
            (self.make_predictor)(),
            now,
        );
        if self.s.arrivals_prefix.is_some() {
            session.arrivals = Some(Vec::new());
        }
        if let Some(old) = self.sessions.insert((from, h.session_id), session) {
            self.retire(old, "replaced");
        }
        self.sum.sessions_opened += 1;
        self.send(&Outgoing { to: from, bytes: ack });
        Ok(())
    }

    fn retire(&mut self, s: TwinSession<P>, end: &'static str) {
        self.sum.drops_total.merge(&s.drops);
        if self.sum.sessions.len() >= MAX_SESSIONS_SUMMARISED {
            // the oldest ended session's line goes (its drops stay in the totals)
            self.sum.sessions.remove(0);
            self.sum.sessions_forgotten += 1;
        }
        self.sum.sessions.push(SessionSummary {
            session: format!("{:016x}", s.id),
            peer: s.peer.to_string(),
            counters: s.counters,
            drops: s.drops,
            sample_age_us: LatencyUs::of(&s.sample_age),
            end,
        });
    }

    fn send(&self, o: &Outgoing) {
        let _ = self.socket.send_to(&o.bytes, o.to);
    }

    /// One datagram from `from`, received at `now` (twin clock, ns).
    pub fn on_datagram(&mut self, d: &[u8], from: SocketAddr, now: u64) {
        self.sum.datagrams += 1;
        self.sum.bytes += d.len() as u64;
        let h = match Header::parse(d) {
            Ok(h) => h,
            Err(r) => return self.drop_unattributed(r),
        };
        if h.kind == MsgType::Hello {
            if let Err(r) = self.on_hello(&h, d, from, now) {
                self.drop_unattributed(r);
            }
            return;
        }
        if !h.kind.device_to_twin() {
            return self.drop_unattributed(DropReason::Malformed);
        }
        let Some(s) = self.sessions.get_mut(&(from, h.session_id)) else {
            return self.drop_unattributed(DropReason::UnknownSession);
        };
        let mut out = std::mem::take(&mut self.out);
        if let Err(r) = s.on_datagram(&h, d, now, &mut out) {
            s.drops.add(r);
        }
        // a sample that completes a segment closes it in this same pass
        let (outcome, pose) = s.tick(now, self.s.pose_period.as_nanos() as u64, &mut out);
        if outcome.feedback_sent > 0 {
            let sent = crate::device::link::now_ns();
            let _ = self.latency.record(sent.saturating_sub(now).max(1));
            if h.kind == MsgType::Sample {
                if let Some(stamp) = s.last_accepted_stamp_ns {
                    let age = session::device_ns_since(sent, s.offset_ns(), stamp);
                    let _ = self.stamp_latency.record(age.max(1) as u64);
                }
            }
        }
        for o in out.drain(..) {
            self.send(&o);
        }
        self.out = out;
        if let Some(p) = pose {
            self.send_pose(&p);
        }
    }

    fn send_pose(&self, p: &crate::viewer::Pose) {
        let bytes = p.encode();
        for v in &self.s.viewers {
            let _ = self.viewer_socket.send_to(&bytes, v);
        }
        if let Some(w) = &self.web {
            w.offer(p);
        }
    }

    /// Timers of every session: closes due, display, poses, time-outs.
    pub fn tick(&mut self, now: u64, log: &mut dyn FnMut(&str)) {
        let period = self.s.pose_period.as_nanos() as u64;
        let mut out = std::mem::take(&mut self.out);
        let mut poses = Vec::new();
        for s in self.sessions.values_mut() {
            let (_, pose) = s.tick(now, period, &mut out);
            poses.extend(pose);
        }
        for o in out.drain(..) {
            self.send(&o);
        }
        self.out = out;
        for p in &poses {
            self.send_pose(p);
        }
        let timeout = self.s.session_timeout.as_nanos() as u64;
        let expired: Vec<_> = self
            .sessions
            .iter()
            .filter(|(_, s)| {
                s.closed.is_some_and(|(c, _)| now.saturating_sub(c) > CLOSED_LINGER_NS)
                    || now.saturating_sub(s.last_rx_ns) > timeout
            })
            .map(|(k, _)| *k)
            .collect();
        for k in expired {
            if let Some(s) = self.sessions.remove(&k) {
                let (why, end) = match s.closed {
                    Some((_, reason)) => (crate::wire::Close::why(reason), "closed"),
                    None => ("nothing from the device (the link or the device is down)", "timed out"),
                };
                log(&format!(
                    "session {:016x} from {} ended: {why} ({} samples accepted, {} segments closed)",
                    s.id, s.peer, s.counters.samples_accepted, s.counters.segments_closed
                ));
                self.retire(s, end);
            }
        }
    }

    /// Receives until nothing is waiting (at most `max` datagrams).
    pub fn receive(&mut self, max: usize) -> usize {
        let mut buf = [0u8; MAX_DATAGRAM + 64];
        let mut n = 0;
        while n < max {
            match self.socket.recv_from(&mut buf) {
                Ok((len, from)) => {
                    let now = crate::device::link::now_ns();
                    self.on_datagram(&buf[..len.min(buf.len())], from, now);
                    n += 1;
                }
                Err(_) => break,
            }
        }
        n
    }

    /// Waits up to `timeout` for a datagram.
    pub fn wait(&self, timeout: Duration) {
        let mut fds = libc::pollfd { fd: self.socket.as_raw_fd(), events: libc::POLLIN, revents: 0 };
        let t = timeout.min(Duration::from_secs(1));
        let ts = libc::timespec { tv_sec: t.as_secs() as libc::time_t, tv_nsec: t.subsec_nanos() as libc::c_long };
        // SAFETY: one pollfd and one timespec we own, for the duration of the call; no signal mask.
        unsafe { libc::ppoll(&mut fds, 1, &ts, std::ptr::null()) };
    }

    /// The open sessions' histograms of sample age on acceptance, ns, with the device's clock
    /// offset taken out and (second) on one clock (benchmarks on loopback).
    pub fn sample_age_histograms(&self) -> Vec<(hdrhistogram::Histogram<u64>, hdrhistogram::Histogram<u64>)> {
        self.sessions.values().map(|s| (s.sample_age.clone(), s.sample_age_one_clock.clone())).collect()
    }

    /// The open sessions' clock offsets (the devices' estimates), ns.
    pub fn offsets_ns(&self) -> Vec<i64> {
        self.sessions.values().map(|s| s.offset_ns()).collect()
    }

    /// The summary so far (sessions still open included as "open").
    pub fn summary(&self, seconds: f64) -> TwinSummary {
        let mut sum = self.sum.clone();
        for s in self.sessions.values() {
            sum.drops_total.merge(&s.drops);
            sum.sessions.push(SessionSummary {
                session: format!("{:016x}", s.id),
                peer: s.peer.to_string(),
                counters: s.counters,
                drops: s.drops,
                sample_age_us: LatencyUs::of(&s.sample_age),
                end: "open",
            });
        }
        sum.drops_total.merge(&self.sum.drops_unattributed);
        sum.arrival_to_feedback_us = LatencyUs::of(&self.latency);
        sum.sample_to_feedback_us = LatencyUs::of(&self.stamp_latency);
        sum.seconds = seconds;
        sum
    }
}

/// The twin's socket buffer: room for about 100 ms of 256 sessions sending every slot, so a
/// burst or a stall of the loop does not overflow it.
const RECEIVE_BUFFER_BYTES: usize = 8 << 20;

/// Asks for a larger receive buffer (beyond `net.core.rmem_max` when permitted); the kernel may
/// give less, never an error.
fn grow_receive_buffer(socket: &UdpSocket, bytes: usize) {
    let v = bytes as libc::c_int;
    let len = std::mem::size_of::<libc::c_int>() as libc::socklen_t;
    for opt in [libc::SO_RCVBUFFORCE, libc::SO_RCVBUF] {
        // SAFETY: setsockopt on our own socket with a c_int we own for the call.
        let r = unsafe {
            libc::setsockopt(socket.as_raw_fd(), libc::SOL_SOCKET, opt, (&v as *const libc::c_int).cast(), len)
        };
        if r == 0 {
            return;
        }
    }
}

fn unreachable_hist() -> hdrhistogram::Histogram<u64> {
    // new(3) only fails for sigfig > 5
    hdrhistogram::Histogram::new(2).unwrap_or_else(|_| std::process::abort())
}

/// Runs the endpoint until `stop` (or the duration).
pub fn run<P: Predictor, F: FnMut() -> P>(
    s: &TwinSettings,
    psk: Psk,
    make_predictor: F,
    stop: &AtomicBool,
    log: &mut dyn FnMut(&str),
    ready: &mut dyn FnMut(SocketAddr),
) -> Result<TwinSummary, TwinError> {
    let mut ep = TwinEndpoint::bind(s.clone(), psk, make_predictor)?;
    if let Some(addr) = s.http {
        let page_log: std::sync::Arc<dyn Fn(&str) + Send + Sync> = std::sync::Arc::new(|l: &str| {
            use std::io::Write;
            let mut out = std::io::stdout().lock();
            let _ = writeln!(out, "bridge twin: {l}");
            let _ = out.flush();
        });
        let web = crate::web::start(addr, s.http_origins.clone(), page_log)?;
        log(&format!("the twin's page: http://{}/", web.addr));
        if !addr.ip().is_loopback() {
            log(&format!(
                "warning: the twin's page is served on {addr}, not loopback: anyone who can reach it sees the twin (it is not authenticated)"
            ));
        }
        ep.attach_web(web.tap.clone());
    }
    if let Ok(a) = ep.local_addr() {
        ready(a);
    }
    let start = crate::device::link::now_ns();
    let mut known = 0usize;
    // the accepted samples, for a recorder on this host (best effort: a missing iceoryx2 is said once)
    let node = s.arrivals_prefix.as_ref().and_then(|_| rt_core::ipc::create_node("twinsync-twin").ok());
    let arrivals = match (&s.arrivals_prefix, &node) {
        (Some(prefix), Some(node)) => {
            let names = rt_core::ipc::ServiceNames::new(prefix);
            rt_core::ipc::sample_arrival_service(node, &names)
                .and_then(|svc| rt_core::ipc::publisher(&svc, &names.sample_arrivals()))
                .map_err(|e| log(&format!("warning: cannot publish the accepted samples: {e}")))
                .ok()
        }
        (Some(_), None) => {
            log("warning: cannot publish the accepted samples: no iceoryx2 node");
            None
        }
        _ => None,
    };
    let mut arrivals_unpublished = 0u64;
    while !stop.load(Relaxed) {
        let now = crate::device::link::now_ns();
        if s.duration.is_some_and(|d| now - start > d.as_nanos() as u64) {
            break;
        }
        ep.receive(4096);
        if let Some(p) = &arrivals {
            ep.drain_arrivals(&mut |a| {
                arrivals_unpublished += u64::from(rt_core::ipc::send_copy(p, *a).is_err());
            });
        }
        ep.tick(crate::device::link::now_ns(), log);
        if ep.session_count() > known {
            log(&format!("{} session(s) open", ep.session_count()));
        }
        known = ep.session_count();
        // wake for the next datagram or the next slot
        let into_ms = crate::device::link::now_ns() % 1_000_000;
        ep.wait(Duration::from_nanos(1_000_000 - into_ms));
    }
    let mut sum = ep.summary((crate::device::link::now_ns() - start) as f64 / 1e9);
    sum.arrivals_unpublished = arrivals_unpublished;
    Ok(sum)
}

#[cfg(test)]
#[path = "endpoint_tests.rs"]
mod tests;
