//! The device's side of the link: handshake, probing, heartbeats, sealing samples, and taking in
//! what the twin sends (every datagram that is not accepted is dropped and counted by reason).
//!
//! Phases: `Connecting` (Hello every 200 ms until a HelloAck; the twin answers the first with a
//! stateless challenge, and the Hello carrying its cookie back opens the session), `Probing` (the path is measured:
//! clock offset, one-way delay, loss; D_max and N_min follow), `Up` (samples go out; the twin's
//! feedback, at least one datagram per feedback interval, says it lives; a probe only when it was
//! quiet past the heartbeat, and one per clock refresh for the estimates). A twin silent for
//! `twin_silence` is reported; silent
//! for `rehandshake_after` it is taken as gone (a restarted twin has forgotten the session), and
//! a new session is opened until one answers.

use super::loss_watch::{LossWatch, LossWatchSummary, NminChange};
use crate::crypto::{Direction, HandshakeCipher, Psk, SessionKeys};
use crate::drops::{DropCounts, DropReason};
use crate::probe::{d_max_us, PathEstimate, PathEstimator};
use crate::replay::ReplayWindow;
use crate::wire::traffic::Traffic;
use crate::wire::{
    Body, Close, FeedbackMode, Header, Hello, MsgType, PredictionChunk, Probe, Report, ReportRequest, Sample,
    MAX_DATAGRAM,
};
use std::net::{SocketAddr, UdpSocket};
use std::time::Duration;

/// How D_max is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DMax {
    /// Fixed, µs.
    Fixed(u64),
    /// Measured at session start: the one-way delay's percentile plus a margin.
    Probe {
        /// Percentile, e.g. 99.
        percentile: f64,
        /// Margin, ms.
        margin_ms: f64,
    },
}

/// Settings of the device's link.
#[derive(Debug, Clone)]
pub struct LinkConfig {
    /// The twin (or the proxy in front of it).
    pub twin: SocketAddr,
    /// Local address.
    pub bind: SocketAddr,
    /// D_max.
    pub d_max: DMax,
    /// Outage target for N_min.
    pub outage: f64,
    /// N_min instead of the measured one.
    pub n_min: Option<u32>,
    /// Probes at session start.
    pub probes: u32,
    /// Their spacing.
    pub probe_interval: Duration,
    /// Once up, a probe when the twin has been quiet this long (none while it is heard).
    pub heartbeat: Duration,
    /// ... and one at least this often, for the clock and path estimates.
    pub clock_refresh: Duration,
    /// Silence after which the twin is reported silent: the liveness budget.
    pub twin_silence: Duration,
    /// The longest the twin may hold a report, and stay silent (asked for in the Hello; zero:
    /// a feedback datagram per close, and none between).
    pub feedback_interval: Duration,
    /// Feedback asked for.
    pub feedback: FeedbackMode,
    /// Reports per feedback datagram.
    pub redundancy: u8,
}

/// The phase of the link.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Handshaking.
    Connecting,
    /// Measuring the path.
    Probing,
    /// Sending.
    Up,
}

/// What the link heard, for the bridge's loop.
#[derive(Debug, Clone, PartialEq)]
pub enum LinkEvent {
    /// A session is up (probing done): its id (the epoch) and what the probe found.
    SessionUp {
        /// Session id.
        epoch: u64,
        /// D_max, µs.
        d_max_us: u64,
        /// N_min.
        n_min: u32,
        /// The probe's estimate.
        estimate: Option<PathEstimate>,
        /// The longest stall of the device by this host during the measurement taken when it
        /// was longer than D_max's margin (every attempt was stalled), µs; else 0.
        host_stall_us: u64,
        /// Measurements of the path made for this session.
        attempts: u32,
    },
    /// Segment reports, in order without gaps (repeats already removed), and the twin's as-of.
    Reports {
        /// Reports.
        reports: Vec<Report>,
        /// As of.
        as_of_slot: u64,
    },
    /// The twin's as-of advanced (from a probe answer).
    AsOf(u64),
    /// A chunk of a prediction (feedback mode `predictions`).
    Prediction(PredictionChunk),
    /// Nothing from the twin for the silence limit.
    TwinSilent {
        /// How long, µs.
        silent_us: u64,
    },
    /// The twin was gone and a new session is being opened.
    Reconnecting,
    /// This host stalled the device while it measured the path (longer than D_max's margin and
    /// [`PROBE_STALL_FLOOR_NS`]):
    /// the delays it measured are the host's, so it measures again.
    ProbeDisturbed {
        /// The longest stall, µs.
        stalled_us: u64,
        /// The measurement now starting (2 is the first made again).
        attempt: u32,
    },
}

/// Counters of the link.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct LinkCounters {
    /// Datagrams sent.
    pub datagrams_sent: u64,
    /// Bytes sent (UDP payload).
    pub bytes_sent: u64,
    /// Datagrams received and accepted.
    pub datagrams_accepted: u64,
    /// Bytes received (UDP payload), accepted or not.
    pub bytes_received: u64,
    /// Samples sent.
    pub samples_sent: u64,
    /// Samples not sent because the link was not up.
    pub samples_unsent: u64,
    /// Feedback datagrams accepted.
    pub feedback_datagrams: u64,
    /// Feedback bytes received (accepted feedback and prediction datagrams).
    pub feedback_bytes: u64,
    /// Reports asked for again.
    pub report_requests: u64,
    /// Sessions opened.
    pub sessions: u64,
    /// Send calls that failed.
    pub send_errors: u64,
    /// Measurements of the path made again because this host stalled the device during them.
    pub probings_disturbed: u64,
    /// Challenges of the twin answered with their cookie.
    pub challenges: u64,
    /// Sessions that could not be started or datagrams not sealed (the operating system's random
    /// source or the AEAD failed): nothing is sent without fresh nonces and a tag.
    pub crypto_failures: u64,
    /// Datagrams sent, by kind.
    pub sent: Traffic,
    /// Datagrams received and accepted, by kind.
    pub received: Traffic,
}

/// The device's link.
pub struct DeviceLink {
    cfg: LinkConfig,
    socket: UdpSocket,
    psk: Psk,
    handshake: HandshakeCipher,
    phase: Phase,
    session_id: u64,
    device_nonce: [u8; 32],
    /// The twin's cookie for this session's Hello, and when it came.
    cookie: Option<(crate::cookie::Cookie, u64)>,
    /// The first and the last Hello of this session (a challenge answers one of them).
    hellos_ns: (u64, u64),
    keys: Option<SessionKeys>,
    tx_seq: u64,
    rx_window: ReplayWindow,
    estimator: PathEstimator,
    probe_id: u32,
    last_probe_ns: u64,
    probes_sent_in_phase: u32,
    next_probe_ns: u64,
    next_hello_ns: u64,
    probing_since_ns: u64,
    d_max_us: u64,
    n_min: u32,
    last_rx_ns: u64,
    silent_reported: bool,
    /// The next report id the agent gets (None until the first report of the session).
    next_report: Option<u32>,
    early_reports: std::collections::BTreeMap<u32, Report>,
    last_request_ns: u64,
    last_as_of: u64,
    drops: DropCounts,
    counters: LinkCounters,
    /// Newest (slot, robot time) of the frames, for the twin's slot clock.
    slot_ref: (u64, u64),
    reconnect_probes: bool,
    /// When `poll` was last called, and the longest time between two calls while probing: a
    /// stall of this host, which would be measured as the path's delay.
    last_poll_ns: u64,
    probe_stall_ns: u64,
    /// Measurements of this session's path begun.
    probe_attempts: u32,
    /// The samples' loss, which moves N_min within a session.
    loss_watch: LossWatch,
}

impl core::fmt::Debug for DeviceLink {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("DeviceLink").field("phase", &self.phase).field("session", &self.session_id).finish()
    }
}

/// `CLOCK_MONOTONIC` in ns: the one clock of `franka-facts`.
pub use franka_facts::clock::monotonic_ns as now_ns;

const HELLO_RETRY_NS: u64 = 200_000_000;
const PROBE_TIMEOUT_NS: u64 = 2_000_000_000;
/// A session's path is measured at most this many times when this host stalls the device
/// during the measurement; the last is taken as it is (and said).
pub const PROBE_ATTEMPTS: u32 = 3;
/// Stalls of the device shorter than this while it probes are not measured again, whatever the
/// margin: a process of the normal scheduler on a busy host is kept from running for a few ms
/// often enough that a smaller limit would measure most sessions three times; what such a stall
/// adds to D_max is at most this.
pub const PROBE_STALL_FLOOR_NS: u64 = 10_000_000;
const REHANDSHAKE_AFTER_NS: u64 = 500_000_000;

impl DeviceLink {
    /// Binds the socket; the handshake starts at the first `poll`.
    pub fn new(cfg: LinkConfig, psk: Psk) -> std::io::Result<Self> {
        let socket = UdpSocket::bind(cfg.bind)?;
        socket.set_nonblocking(true)?;
        let handshake = psk.handshake();
        let n_min = cfg.n_min.unwrap_or(2);
        Ok(Self {
            estimator: PathEstimator::new(256),
            d_max_us: match cfg.d_max {
                DMax::Fixed(us) => us,
                DMax::Probe { .. } => 0,
            },
            cfg,
            socket,
            psk,
            handshake,
            phase: Phase::Connecting,
            session_id: 0,
            device_nonce: [0; 32],
            cookie: None,
            hellos_ns: (0, 0),
            keys: None,
            tx_seq: 0,
            rx_window: ReplayWindow::default(),
            probe_id: 0,
            last_probe_ns: 0,
            probes_sent_in_phase: 0,
            next_probe_ns: 0,
            next_hello_ns: 0,
            probing_since_ns: 0,
            n_min,
            last_rx_ns: 0,
            silent_reported: false,
            next_report: None,
            early_reports: std::collections::BTreeMap::new(),
            last_request_ns: 0,
            last_as_of: 0,
            drops: DropCounts::default(),
            counters: LinkCounters::default(),
            slot_ref: (0, 0),
            reconnect_probes: false,
            last_poll_ns: 0,
            probe_stall_ns: 0,
            probe_attempts: 0,
            loss_watch: LossWatch::default(),
        })
    }

    /// The local address.
    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.socket.local_addr()
    }

    /// The phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The session id (the epoch), 0 before the first.
    pub fn epoch(&self) -> u64 {
        if self.phase == Phase::Up {
            self.session_id
        } else {
            0
        }
    }

    /// D_max in use, µs (0 until known).
    pub fn d_max_us(&self) -> u64 {
        self.d_max_us
    }

    /// The feedback interval asked of the twin, ms.
    pub fn feedback_interval_ms(&self) -> u32 {
        self.cfg.feedback_interval.as_millis().min(u128::from(u16::MAX)) as u32
    }

    /// N_min.
    pub fn n_min(&self) -> u32 {
        self.n_min
    }

    /// Takes the device's cumulative counts of samples reported and arrived (the twin's word on
    /// the forward loss) and moves N_min when they say the session's is wrong (never when N_min
    /// is configured): the change, for the log.
    pub fn watch_loss(&mut self, reported: u64, arrived: u64) -> Option<NminChange> {
        self.loss_watch.observe(reported, arrived);
        if self.cfg.n_min.is_some() || self.phase != Phase::Up {
            return None;
        }
        let c = self.loss_watch.decide(self.n_min, self.cfg.outage)?;
        self.n_min = c.to;
        Some(c)
    }

    /// What the loss watch saw.
    pub fn loss_watch(&self) -> LossWatchSummary {
        self.loss_watch.summary()
    }

    /// The path estimate now.
    pub fn estimate(&self) -> Option<PathEstimate> {
        let pct = match self.cfg.d_max {
            DMax::Probe { percentile, .. } => percentile,
            DMax::Fixed(_) => 99.0,
        };
        self.estimator.estimate(pct)
    }

    /// Clock drift, ppm.
    pub fn drift_ppm(&self) -> f64 {
        self.estimator.drift_ppm()
    }

    /// Drops by reason.
    pub fn drops(&self) -> DropCounts {
        self.drops
    }

    /// Counters.
    pub fn counters(&self) -> LinkCounters {
        self.counters
    }

    /// Time since the twin was last heard from, ns.
    pub fn twin_silent_ns(&self, now: u64) -> u64 {
        if self.last_rx_ns == 0 {
            return 0;
        }
        now.saturating_sub(self.last_rx_ns)
    }

    /// Whether the twin has been silent past the limit.
    pub fn twin_is_silent(&self, now: u64) -> bool {
        self.twin_silent_ns(now) > self.cfg.twin_silence.as_nanos() as u64
    }

    /// The newest frame's slot and robot time (for the twin's clock).
    pub fn set_slot_ref(&mut self, slot: u64, stamp_ns: u64) {
        self.slot_ref = (slot, stamp_ns);
    }

    fn send_raw(&mut self, bytes: &[u8]) {
        match self.socket.send_to(bytes, self.cfg.twin) {
            Ok(_) => {
                self.counters.datagrams_sent += 1;
                self.counters.bytes_sent += bytes.len() as u64;
                self.counters.sent.add_datagram(bytes);
            }
            Err(_) => self.counters.send_errors += 1,
        }
    }

    fn send_session(&mut self, body: &Body) {
        let Some(keys) = self.keys.as_ref() else { return };
        self.tx_seq += 1;
        let h = Header { kind: body.kind(), session_id: self.session_id, seq: self.tx_seq };
        match keys.seal(Direction::DeviceToTwin, &h, &body.encode()) {
            Ok(d) => {
                debug_assert!(d.len() <= MAX_DATAGRAM);
                self.send_raw(&d);
            }
            Err(_) => self.counters.crypto_failures += 1,
        }
    }

    fn start_session(&mut self, now: u64) {
        let fresh = crate::crypto::random_bytes::<8>().and_then(|id| Ok((id, crate::crypto::random_bytes()?)));
        let Ok((id, nonce)) = fresh else {
            // no fresh nonce, no session: tried again at the next poll
            self.counters.crypto_failures += 1;
            self.session_id = 0;
            return;
        };
        self.session_id = u64::from_le_bytes(id);
        self.device_nonce = nonce;
        self.cookie = None;
        self.hellos_ns = (now, now);
        self.keys = None;
        self.tx_seq = 0;
        self.rx_window = ReplayWindow::default();
        self.phase = Phase::Connecting;
        self.next_hello_ns = now;
        self.next_report = None;
        self.early_reports.clear();
        self.silent_reported = false;
    }

    fn send_hello(&mut self, now: u64) {
        // a cookie near the end of the twin's lifetime for it is not sent back: a new challenge
        let lifetime = crate::twin::COOKIE_LIFETIME_NS;
        let cookie = self.cookie.filter(|(_, at)| now.saturating_sub(*at) < lifetime / 2).map(|(c, _)| c);
        if cookie.is_none() {
            self.cookie = None;
        }
        let body = Body::Hello(Hello {
            device_nonce: self.device_nonce,
            device_time_ns: now,
            feedback: self.cfg.feedback,
            redundancy: self.cfg.redundancy,
            cookie: cookie.unwrap_or([0; crate::cookie::COOKIE_LEN]),
            feedback_interval_ms: self.feedback_interval_ms() as u16,
        });
        let h = Header { kind: MsgType::Hello, session_id: self.session_id, seq: 0 };
        match self.handshake.seal(&h, &body.encode()) {
            Ok(d) => self.send_raw(&d),
            Err(_) => self.counters.crypto_failures += 1,
        }
        self.hellos_ns.1 = now;
        self.next_hello_ns = now + HELLO_RETRY_NS;
    }

    fn send_probe(&mut self, now: u64) {
        self.probe_id = self.probe_id.wrapping_add(1);
        let offset = self.estimator.offset_ns().unwrap_or(0);
        let body = Body::Probe(Probe {
            probe_id: self.probe_id,
            t1_ns: now,
            offset_ns: offset,
            slot_ref: self.slot_ref.0,
            stamp_ref_ns: self.slot_ref.1,
            d_max_us: self.d_max_us.min(u64::from(u32::MAX)) as u32,
        });
        self.estimator.sent(self.probe_id, now);
        self.last_probe_ns = now;
        self.send_session(&body);
        self.probes_sent_in_phase += 1;
    }

    /// Sends sample `sample` if the link is up; false otherwise (counted).
    pub fn send_sample(&mut self, sample: Sample) -> bool {
        if self.phase != Phase::Up {
            self.counters.samples_unsent += 1;
            return false;
        }
        self.counters.samples_sent += 1;
        self.send_session(&Body::Sample(Sample { d_max_us: self.d_max_us as u32, ..sample }));
        true
    }

    /// Ends the session (best effort), saying why ([`Close`]'s reasons).
    pub fn close(&mut self, reason: u8) {
        if self.keys.is_some() {
            self.send_session(&Body::Close(Close { reason }));
        }
    }

    /// Takes in what has arrived, without timers (after `close`).
    pub fn drain(&mut self, events: &mut Vec<LinkEvent>) {
        self.receive(events);
    }

    /// Timers and everything received since the last call.
    pub fn poll(&mut self, now: u64, events: &mut Vec<LinkEvent>) {
        if self.phase == Phase::Probing && self.last_poll_ns != 0 {
            self.probe_stall_ns = self.probe_stall_ns.max(now.saturating_sub(self.last_poll_ns));
        }
        self.last_poll_ns = now;
        self.receive(events);
        match self.phase {
            Phase::Connecting => {
                if self.session_id == 0 {
                    self.start_session(now);
                }
                if now >= self.next_hello_ns {
                    self.send_hello(now);
                }
            }
            Phase::Probing => {
                let wanted = if self.reconnect_probes { (self.cfg.probes / 4).max(8) } else { self.cfg.probes };
                if self.probes_sent_in_phase < wanted && now >= self.next_probe_ns {
                    self.send_probe(now);
                    self.next_probe_ns = now + self.cfg.probe_interval.as_nanos() as u64;
                }
                let enough = self.estimator.count() as u32 >= wanted.div_ceil(2);
                let all_sent = self.probes_sent_in_phase >= wanted;
                let waited = now.saturating_sub(self.probing_since_ns) > PROBE_TIMEOUT_NS;
                if (all_sent && enough && now >= self.next_probe_ns) || (waited && self.estimator.count() > 0) {
                    if !self.probe_again_after_a_stall(now, events) {
                        self.finish_probing(events);
                    }
                } else if waited {
                    // no answer to any probe: start over
                    self.start_session(now);
                }
            }
            Phase::Up => {
                // no heartbeat while the twin is heard (any datagram it sends is one): a probe
                // when it has been quiet for `heartbeat` (one of its feedback datagrams missed),
                // and one every `clock_refresh` for the clock and the path
                let heartbeat = self.cfg.heartbeat.as_nanos() as u64;
                let since_probe = now.saturating_sub(self.last_probe_ns);
                let quiet = now.saturating_sub(self.last_rx_ns) >= heartbeat && since_probe >= heartbeat;
                if quiet || since_probe >= self.cfg.clock_refresh.as_nanos() as u64 {
                    self.send_probe(now);
                }
                let silent = self.twin_silent_ns(now);
                if silent > self.cfg.twin_silence.as_nanos() as u64 && !self.silent_reported {
                    self.silent_reported = true;
                    events.push(LinkEvent::TwinSilent { silent_us: silent / 1000 });
                }
                if silent > REHANDSHAKE_AFTER_NS.max(2 * self.cfg.twin_silence.as_nanos() as u64) {
                    events.push(LinkEvent::Reconnecting);
                    self.reconnect_probes = true;
                    self.start_session(now);
                }
            }
        }
    }

    /// Whether the measurement just ended is made again: this host stalled the device in it for
    /// longer than D_max's margin (a delay the path did not add, which would be in D_max for
    /// the whole session), and it may be measured again.
    fn probe_again_after_a_stall(&mut self, now: u64, events: &mut Vec<LinkEvent>) -> bool {
        if !self.stalled_past_the_margin() || self.probe_attempts >= PROBE_ATTEMPTS {
            return false;
        }
        self.probe_attempts += 1;
        self.counters.probings_disturbed += 1;
        events.push(LinkEvent::ProbeDisturbed { stalled_us: self.probe_stall_ns / 1000, attempt: self.probe_attempts });
        self.begin_probing(now);
        true
    }

    /// A stall of the measurement longer than D_max's margin and than [`PROBE_STALL_FLOOR_NS`].
    fn stalled_past_the_margin(&self) -> bool {
        matches!(self.cfg.d_max, DMax::Probe { margin_ms, .. }
            if self.probe_stall_ns as f64 > (margin_ms * 1e6).max(PROBE_STALL_FLOOR_NS as f64))
    }

    fn begin_probing(&mut self, now: u64) {
        self.phase = Phase::Probing;
        self.probes_sent_in_phase = 0;
        self.probing_since_ns = now;
        self.next_probe_ns = now;
        self.estimator = PathEstimator::new(256);
        self.probe_stall_ns = 0;
    }

    fn finish_probing(&mut self, events: &mut Vec<LinkEvent>) {
        let estimate = self.estimate();
        if let (DMax::Probe { margin_ms, .. }, Some(e)) = (self.cfg.d_max, estimate.as_ref()) {
            self.d_max_us = d_max_us(e, margin_ms);
        }
        if self.cfg.n_min.is_none() {
            let loss = estimate.as_ref().map_or(0.0, |e| e.loss);
            self.n_min = codesign::outage::min_samples(loss, self.cfg.outage, 1024).unwrap_or(1024);
            self.loss_watch.reset_since_change();
        }
        self.phase = Phase::Up;
        self.counters.sessions += 1;
        events.push(LinkEvent::SessionUp {
            epoch: self.session_id,
            d_max_us: self.d_max_us,
            n_min: self.n_min,
            estimate,
            host_stall_us: if self.stalled_past_the_margin() { self.probe_stall_ns / 1000 } else { 0 },
            attempts: self.probe_attempts,
        });
    }

    fn receive(&mut self, events: &mut Vec<LinkEvent>) {
        let mut buf = [0u8; 2048];
        for _ in 0..256 {
            let (len, from) = match self.socket.recv_from(&mut buf) {
                Ok(x) => x,
                Err(_) => return,
            };
            self.on_datagram(&buf[..len], from, now_ns(), events);
        }
    }

    /// Takes in one datagram received at `t4` (this host's clock) from `from`: what `poll` does
    /// with each datagram its socket has, for a caller that has the bytes without the socket
    /// (the fuzz target). A datagram refused is dropped and counted by reason.
    pub fn on_datagram(&mut self, d: &[u8], from: SocketAddr, t4: u64, events: &mut Vec<LinkEvent>) {
        self.counters.bytes_received += d.len() as u64;
        if let Err(r) = self.accept(d, from, t4, events) {
            self.drops.add(r);
        }
    }

    /// Classifies and takes in one datagram: its size, version and type first, then who sent it
    /// and for which session, then its tag, its sequence number and its body.
    fn accept(&mut self, d: &[u8], from: SocketAddr, t4: u64, events: &mut Vec<LinkEvent>) -> Result<(), DropReason> {
        let h = Header::parse(d)?;
        if h.kind.device_to_twin() {
            return Err(DropReason::Malformed);
        }
        if from != self.cfg.twin || h.session_id != self.session_id || self.session_id == 0 {
            return Err(DropReason::UnknownSession);
        }
        if h.kind == MsgType::Challenge {
            let plain = self.handshake.open(d)?;
            let Ok(Body::Challenge(c)) = Body::decode(MsgType::Challenge, &plain) else {
                return Err(DropReason::Malformed);
            };
            let (first, last) = self.hellos_ns;
            if self.phase != Phase::Connecting || !(first..=last).contains(&c.device_time_ns) {
                return Err(DropReason::Replayed);
            }
            self.cookie = Some((c.cookie, t4));
            self.counters.challenges += 1;
            self.counters.datagrams_accepted += 1;
            self.counters.received.add(h.kind, d.len());
            // the Hello with its cookie at once: the twin allocates the session on it
            self.send_hello(t4);
            return Ok(());
        }
        if h.kind == MsgType::HelloAck {
            let plain = self.handshake.open(d)?;
            let Ok(Body::HelloAck(ack)) = Body::decode(MsgType::HelloAck, &plain) else {
                return Err(DropReason::Malformed);
            };
            if self.phase != Phase::Connecting || ack.device_nonce != self.device_nonce {
                return Err(DropReason::Replayed);
            }
            self.keys = Some(self.psk.session(self.session_id, &self.device_nonce, &ack.twin_nonce));
            self.probe_attempts = 1;
            self.begin_probing(t4);
            self.last_rx_ns = t4;
            self.counters.datagrams_accepted += 1;
            self.counters.received.add(h.kind, d.len());
            return Ok(());
        }
        let keys = self.keys.as_ref().ok_or(DropReason::UnknownSession)?;
        let plain = keys.open(Direction::TwinToDevice, &h, d)?;
        if !self.rx_window.accept(h.seq) {
            return Err(DropReason::Replayed);
        }
        let body = Body::decode(h.kind, &plain).map_err(|_| DropReason::Malformed)?;
        self.last_rx_ns = t4;
        self.silent_reported = false;
        self.counters.datagrams_accepted += 1;
        self.counters.received.add(h.kind, d.len());
        match body {
            Body::ProbeReply(r) => {
                self.estimator.answered(r.probe_id, r.t1_ns, r.t2_ns, r.t3_ns, t4);
                // the twin's as-of holds only with every report it made in hand
                let all_in = match (r.next_report_id, self.next_report) {
                    (0, _) => true,
                    (n, Some(next)) => u64::from(next) >= n && self.early_reports.is_empty(),
                    (_, None) => false,
                };
                if all_in {
                    self.as_of(r.as_of_slot, events);
                }
            }
            Body::Feedback(f) => {
                self.counters.feedback_datagrams += 1;
                self.counters.feedback_bytes += d.len() as u64;
                self.take_reports(f.reports, f.as_of_slot, t4, events);
            }
            Body::Prediction(p) => {
                self.counters.feedback_bytes += d.len() as u64;
                events.push(LinkEvent::Prediction(p));
            }
            Body::Close(_) => {
                // the twin ended the session: open a new one
                events.push(LinkEvent::Reconnecting);
                self.start_session(t4);
            }
            _ => return Err(DropReason::Malformed),
        }
        Ok(())
    }

    fn as_of(&mut self, as_of: u64, events: &mut Vec<LinkEvent>) {
        if as_of > self.last_as_of {
            self.last_as_of = as_of;
            events.push(LinkEvent::AsOf(as_of));
        }
    }

    /// Reports in order without gaps: repeats dropped, early ones kept until the gap is filled
    /// (asked for again, at most once per heartbeat).
    fn take_reports(&mut self, reports: Vec<Report>, as_of: u64, now: u64, events: &mut Vec<LinkEvent>) {
        let mut ready = Vec::new();
        for r in reports {
            let next = *self.next_report.get_or_insert(r.segment_id);
            if r.segment_id.wrapping_sub(next) > u32::MAX / 2 {
                continue; // already had it
            }
            self.early_reports.insert(r.segment_id, r);
        }
        while let Some(next) = self.next_report {
            let Some(r) = self.early_reports.remove(&next) else { break };
            ready.push(r);
            self.next_report = Some(next.wrapping_add(1));
        }
        if let (Some(next), Some((&first_early, _))) = (self.next_report, self.early_reports.iter().next()) {
            let heartbeat = self.cfg.heartbeat.as_nanos() as u64;
            if now.saturating_sub(self.last_request_ns) > heartbeat {
                self.last_request_ns = now;
                self.counters.report_requests += 1;
                let count = first_early.wrapping_sub(next).min(u32::from(u16::MAX)) as u16;
                self.send_session(&Body::ReportRequest(ReportRequest { from_segment_id: next, count }));
            }
            // a gap the twin cannot fill any more is given up after 4096 newer reports
            if self.early_reports.len() > 4096 {
                self.next_report = Some(first_early);
            }
        }
        // the datagram's as-of holds only without a gap before its reports
        let as_of = if self.early_reports.is_empty() { as_of } else { self.last_as_of };
        if !ready.is_empty() {
            self.last_as_of = self.last_as_of.max(as_of);
            events.push(LinkEvent::Reports { reports: ready, as_of_slot: as_of });
        } else {
            self.as_of(as_of, events);
        }
    }
}

#[cfg(test)]
#[path = "link_probing_tests.rs"]
mod probing_tests;

#[cfg(test)]
#[path = "link_datagram_tests.rs"]
mod datagram_tests;

#[cfg(test)]
#[path = "link_liveness_tests.rs"]
mod liveness_tests;
