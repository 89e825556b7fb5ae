//! The teleop receiver of operator streams, without a socket or a clock: a datagram and the time
//! go in through [`Receiver::handle`], out comes what to answer and what happened ([`Event`]);
//! [`Receiver::poll`] makes the clock probes that are due.
//!
//! - **Nothing is kept for a Hello**: it is answered with a stateless challenge no larger than
//!   itself; a stream is kept only once its Confirm brings back a cookie this receiver made for
//!   that address, stream and nonce in the last second, sealed under the key derived from both
//!   sides' nonces.
//! - **A pose must be fresh**: newer than the newest accepted (sequence number and sender's
//!   time both strictly increasing), and no older than `max-age` on the receiver's clock (the
//!   sender's time with the offset measured in the handshake and kept measured every second). A
//!   sequence number seen before is a replay; an authentic datagram overtaken by a newer one of
//!   its stream (held on the path, reordered) is stale.
//! - **One stream owns the arm**: the first whose enable switch rises (the first enabled pose of
//!   a stream, or enabled after released). Another stream's poses are refused and counted
//!   ([`Event::Refused`]) until the owner has been silent longer than `owner-timeout` and the
//!   other's switch rises. The owner's pose with the switch released is an [`Event::Hold`].
//! - Streams followed at once are bounded ([`MAX_STREAMS`]); the one heard from longest ago
//!   makes room (never the owner while it streams).

use super::{
    encode_u64s, u64s, Challenge, Header, Hello, Kind, OperatorPose, CONFIRM_CLEAR_LEN, HEADER_LEN, NONCE_LEN,
};
use crate::cookie::{Cookie, CookieError, CookieJar, COOKIE_LEN};
use crate::crypto::{HandshakeCipher, OperatorCipher, OperatorDirection, Psk, RandomError};
use crate::drops::{DropCounts, DropReason};
use crate::replay::ReplayWindow;
use std::collections::HashMap;
use std::net::SocketAddr;

/// Streams one receiver follows at once.
pub const MAX_STREAMS: usize = 16;
/// Clock samples kept per stream (the offset is the one of the smallest round trip).
const SYNC_SAMPLES: usize = 8;
/// Retry answers to unknown streams, at most per second (unauthenticated: a budget, not a
/// reflector).
const RETRIES_PER_S: u32 = 10;

/// Validated settings (`[operator]` in the session file).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReceiverSettings {
    /// A pose older than this on arrival (receiver's clock) is refused as stale, ns.
    pub max_age_ns: u64,
    /// The owner is replaced only after this long without a fresh pose from it, ns.
    pub owner_timeout_ns: u64,
    /// A challenge's cookie is good for this long, ns.
    pub cookie_lifetime_ns: u64,
    /// A handshake (or clock probe) with a longer round trip is not believed, ns.
    pub max_rtt_ns: u64,
    /// Clock probes to each stream, every this long, ns.
    pub sync_period_ns: u64,
}

impl Default for ReceiverSettings {
    fn default() -> Self {
        Self {
            max_age_ns: 50_000_000,
            owner_timeout_ns: 500_000_000,
            cookie_lifetime_ns: 1_000_000_000,
            max_rtt_ns: 100_000_000,
            sync_period_ns: 1_000_000_000,
        }
    }
}

/// A stream's standing with the arm, as the receiver tells its sender.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Ownership {
    /// Not commanding (no enable yet, or nobody owns the arm).
    Idle = 0,
    /// This stream commands the arm.
    Owner = 1,
    /// Another stream owns the arm: this one's poses are refused.
    Refused = 2,
}

impl TryFrom<u8> for Ownership {
    type Error = u8;
    fn try_from(v: u8) -> Result<Self, u8> {
        match v {
            0 => Ok(Ownership::Idle),
            1 => Ok(Ownership::Owner),
            2 => Ok(Ownership::Refused),
            other => Err(other),
        }
    }
}

/// What a datagram did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Event {
    /// A handshake finished: the stream is kept.
    StreamUp {
        /// Its id.
        stream_id: u64,
        /// Where it comes from.
        peer: SocketAddr,
        /// The sender's clock minus the receiver's, ns.
        offset_ns: i64,
        /// The handshake's round trip, ns.
        rtt_ns: u64,
    },
    /// The owner's pose: command the arm there.
    Command {
        /// The stream.
        stream_id: u64,
        /// The pose.
        pose: OperatorPose,
        /// When the sender made it, on the receiver's clock, ns.
        made_ns: u64,
    },
    /// The owner released its enable switch: hold the arm.
    Hold {
        /// The stream.
        stream_id: u64,
        /// When, on the receiver's clock, ns.
        made_ns: u64,
    },
    /// A fresh, authenticated pose with the enable switch held of a stream that does not own
    /// the arm: another does, or (`owner: None`) the switch was not pressed anew since the arm
    /// was last owned (ownership passes only on a rising switch).
    Refused {
        /// The stream refused.
        stream_id: u64,
        /// The owner, if any.
        owner: Option<u64>,
    },
    /// A stream took the arm with this pose (its switch rose): command the arm there.
    OwnerChanged {
        /// The new owner.
        stream_id: u64,
        /// The one it replaced (silent past the time-out), if any.
        previous: Option<u64>,
        /// The pose.
        pose: OperatorPose,
        /// When the sender made it, on the receiver's clock, ns.
        made_ns: u64,
    },
}

/// What the receiver counted.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct ReceiverCounters {
    /// Datagrams not accepted, by reason (a stale pose is `stale`).
    pub drops: DropCounts,
    /// Hellos answered with a challenge (nothing kept for them).
    pub challenges: u64,
    /// Streams kept (handshakes finished).
    pub streams_opened: u64,
    /// Confirms seen again (the Accept was lost): answered from the stream, nothing new kept.
    pub confirms_repeated: u64,
    /// Retry answers sent to datagrams of unknown streams.
    pub retries_sent: u64,
    /// Poses accepted (fresh, authenticated, any owner).
    pub poses: u64,
    /// Poses that commanded the arm.
    pub commands: u64,
    /// Poses of the owner with its switch released (holds).
    pub holds: u64,
    /// Poses of a stream that did not own the arm.
    pub refused_not_owner: u64,
    /// Poses with the switch released from a stream that owns nothing (asking for nothing).
    pub idle: u64,
    /// Times the arm changed owner (the first owner included).
    pub ownership_changes: u64,
    /// Streams dropped to make room.
    pub evicted: u64,
    /// Clock samples taken from sync replies.
    pub sync_samples: u64,
}

struct Stream {
    peer: SocketAddr,
    cipher: OperatorCipher,
    cookie: Cookie,
    accept: Vec<u8>,
    window: ReplayWindow,
    newest: u64,
    last_sent_ns: u64,
    /// (round trip, offset) samples; the offset in use is the one of the smallest round trip.
    samples: [(u64, i64); SYNC_SAMPLES],
    sample_count: usize,
    offset_ns: i64,
    last_heard_ns: u64,
    enabled: bool,
    tx_seq: u64,
    next_sync_ns: u64,
    sync_t1_ns: Option<u64>,
    told: Option<super::Ownership>,
}

impl Stream {
    /// The plaintext of the stream's next datagram `d` (header `h`): a sequence number seen
    /// before is a replay; one never seen and authentic but overtaken by a newer datagram of the
    /// stream (held on the path, reordered) is late, so stale. Only an authentic datagram moves
    /// the window.
    fn open_next(&mut self, h: &Header, d: &[u8]) -> Result<Vec<u8>, DropReason> {
        if !self.window.check(h.seq) {
            return Err(DropReason::Replayed);
        }
        let body = self.cipher.open(OperatorDirection::ToReceiver, d, HEADER_LEN, h.seq)?;
        self.window.accept(h.seq);
        if h.seq <= self.newest {
            return Err(DropReason::Stale);
        }
        self.newest = h.seq;
        Ok(body)
    }
}

impl Stream {
    fn add_sample(&mut self, rtt_ns: u64, offset_ns: i64) {
        self.samples[self.sample_count % SYNC_SAMPLES] = (rtt_ns, offset_ns);
        self.sample_count += 1;
        let n = self.sample_count.min(SYNC_SAMPLES);
        if let Some(best) = self.samples[..n].iter().min_by_key(|s| s.0) {
            self.offset_ns = best.1;
        }
    }
}

/// The receiver.
pub struct Receiver {
    psk: Psk,
    handshake: HandshakeCipher,
    jar: CookieJar,
    s: ReceiverSettings,
    streams: HashMap<u64, Stream>,
    owner: Option<u64>,
    counters: ReceiverCounters,
    retry_window: (u64, u32),
}

impl core::fmt::Debug for Receiver {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Receiver").field("streams", &self.streams.len()).field("owner", &self.owner).finish()
    }
}

/// What a cookie is bound to: the peer's address, the stream and the sender's nonce.
fn binding(from: &SocketAddr, stream_id: u64, nonce: &[u8]) -> [u8; 18 + 8 + NONCE_LEN] {
    let mut b = [0u8; 18 + 8 + NONCE_LEN];
    match from {
        SocketAddr::V4(a) => b[..4].copy_from_slice(&a.ip().octets()),
        SocketAddr::V6(a) => b[..16].copy_from_slice(&a.ip().octets()),
    }
    b[16..18].copy_from_slice(&from.port().to_le_bytes());
    b[18..26].copy_from_slice(&stream_id.to_le_bytes());
    b[26..].copy_from_slice(&nonce[..NONCE_LEN]);
    b
}

/// `a - b` of two clocks' readings, in i128 (no u64 difference overflows).
fn diff(a: u64, b: u64) -> i128 {
    i128::from(a) - i128::from(b)
}

fn saturate(v: i128) -> i64 {
    v.clamp(i128::from(i64::MIN), i128::from(i64::MAX)) as i64
}

impl Receiver {
    /// A receiver for streams under `psk`, with a fresh cookie secret.
    pub fn new(psk: Psk, s: ReceiverSettings) -> Result<Self, RandomError> {
        Ok(Self {
            handshake: psk.operator_handshake(),
            jar: CookieJar::new(s.cookie_lifetime_ns)?,
            psk,
            s,
            streams: HashMap::new(),
            owner: None,
            counters: ReceiverCounters::default(),
            retry_window: (0, 0),
        })
    }

    /// What it counted.
    pub fn counters(&self) -> &ReceiverCounters {
        &self.counters
    }

    /// The stream that owns the arm.
    pub fn owner(&self) -> Option<u64> {
        self.owner
    }

    /// Streams followed now.
    pub fn stream_count(&self) -> usize {
        self.streams.len()
    }

    /// The offset in use for `stream_id` (its sender's clock minus ours), ns.
    pub fn offset_ns(&self, stream_id: u64) -> Option<i64> {
        self.streams.get(&stream_id).map(|s| s.offset_ns)
    }

    /// Takes in one datagram from `from` at `now_ns`: the answer to send back to `from`, if
    /// any, and what it did. Anything not accepted is counted by reason.
    pub fn handle(&mut self, d: &[u8], from: SocketAddr, now_ns: u64) -> (Option<Vec<u8>>, Option<Event>) {
        let r = match Header::parse(d) {
            Ok(h) => match h.kind {
                Kind::Hello => self.on_hello(&h, d, &from, now_ns).map(|reply| (Some(reply), None)),
                Kind::Confirm => self.on_confirm(&h, d, from, now_ns),
                Kind::Pose => self.on_pose(&h, d, now_ns).map(|e| (None, e)),
                Kind::SyncReply => self.on_sync_reply(&h, d, now_ns).map(|_| (None, None)),
                Kind::Challenge | Kind::Accept | Kind::Retry | Kind::Sync => Err(DropReason::Malformed),
            }
            .or_else(|why| {
                // a receiver that restarted answers its old streams: handshake again
                let retry = (why == DropReason::UnknownSession).then(|| self.retry(&h, now_ns)).flatten();
                self.counters.drops.add(why);
                Ok::<_, DropReason>((retry, None))
            }),
            Err(why) => {
                self.counters.drops.add(why);
                Ok((None, None))
            }
        };
        r.unwrap_or((None, None))
    }

    fn retry(&mut self, h: &Header, now_ns: u64) -> Option<Vec<u8>> {
        if now_ns.saturating_sub(self.retry_window.0) >= 1_000_000_000 {
            self.retry_window = (now_ns, 0);
        }
        if self.retry_window.1 >= RETRIES_PER_S {
            return None;
        }
        self.retry_window.1 += 1;
        self.counters.retries_sent += 1;
        Some(Header { kind: Kind::Retry, stream_id: h.stream_id, seq: 0 }.encode().to_vec())
    }

    fn on_hello(&mut self, h: &Header, d: &[u8], from: &SocketAddr, now_ns: u64) -> Result<Vec<u8>, DropReason> {
        let body = self.handshake.open_with_header(d, HEADER_LEN)?;
        let hello = Hello::decode(&body).ok_or(DropReason::Malformed)?;
        let b = binding(from, h.stream_id, &hello.sender_nonce);
        let cookie = self.jar.issue(now_ns, &[&b]).map_err(|_| DropReason::Malformed)?;
        let reply_h = Header { kind: Kind::Challenge, stream_id: h.stream_id, seq: 0 };
        let reply = self
            .handshake
            .seal_with_header(&reply_h.encode(), &Challenge { t1_ns: hello.t1_ns, cookie }.encode())
            .map_err(|_| DropReason::Malformed)?;
        debug_assert!(reply.len() <= d.len(), "a challenge is never larger than its Hello");
        self.counters.challenges += 1;
        Ok(reply)
    }

    fn on_confirm(
        &mut self,
        h: &Header,
        d: &[u8],
        from: SocketAddr,
        now_ns: u64,
    ) -> Result<(Option<Vec<u8>>, Option<Event>), DropReason> {
        if d.len() < CONFIRM_CLEAR_LEN + 16 + crate::wire::TAG_LEN {
            return Err(DropReason::Truncated);
        }
        let nonce = &d[HEADER_LEN..HEADER_LEN + NONCE_LEN];
        let mut cookie = [0u8; COOKIE_LEN];
        cookie.copy_from_slice(&d[HEADER_LEN + NONCE_LEN..CONFIRM_CLEAR_LEN]);
        let b = binding(&from, h.stream_id, nonce);
        self.jar.check(&cookie, &[&b], now_ns).map_err(|e| match e {
            CookieError::Forged => DropReason::BadTag,
            CookieError::Expired => DropReason::Stale,
        })?;
        let mut sender_nonce = [0u8; NONCE_LEN];
        sender_nonce.copy_from_slice(nonce);
        if let Some(s) = self.streams.get(&h.stream_id) {
            if s.cookie == cookie {
                // our Accept was lost: the same answer again, if this one is genuine
                s.cipher.open(OperatorDirection::ToReceiver, d, CONFIRM_CLEAR_LEN, h.seq)?;
                self.counters.confirms_repeated += 1;
                return Ok((Some(s.accept.clone()), None));
            }
        }
        let cipher = self.psk.operator_stream(h.stream_id, &sender_nonce, &cookie);
        let body = cipher.open(OperatorDirection::ToReceiver, d, CONFIRM_CLEAR_LEN, h.seq)?;
        let (offset, rtt) = self.confirm_times(&body, &cookie, now_ns)?;
        let accept_h = Header { kind: Kind::Accept, stream_id: h.stream_id, seq: 1 };
        let accept = cipher
            .seal(
                OperatorDirection::ToSender,
                &accept_h.encode(),
                1,
                &encode_u64s(&[offset as u64, rtt, self.s.max_age_ns, self.s.owner_timeout_ns], &[]),
            )
            .map_err(|_| DropReason::Malformed)?;
        if !self.streams.contains_key(&h.stream_id) {
            self.make_room(now_ns);
        }
        let mut window = ReplayWindow::default();
        window.accept(h.seq);
        let mut stream = Stream {
            peer: from,
            cipher,
            cookie,
            accept: accept.clone(),
            window,
            newest: h.seq,
            last_sent_ns: 0,
            samples: [(u64::MAX, 0); SYNC_SAMPLES],
            sample_count: 0,
            offset_ns: offset,
            last_heard_ns: now_ns,
            enabled: false,
            tx_seq: 1,
            next_sync_ns: now_ns + self.s.sync_period_ns,
            sync_t1_ns: None,
            told: None,
        };
        stream.add_sample(rtt, offset);
        if self.streams.insert(h.stream_id, stream).is_some() && self.owner == Some(h.stream_id) {
            // the same stream id, handshaken again: it starts with its switch down
            self.owner = None;
        }
        self.counters.streams_opened += 1;
        Ok((Some(accept), Some(Event::StreamUp { stream_id: h.stream_id, peer: from, offset_ns: offset, rtt_ns: rtt })))
    }

    /// The sender's clock offset and the round trip from a confirm's times: NTP's four, the
    /// challenge left (the cookie's time), reached the sender (t4), the confirm left it (t5) and
    /// reached us (now). A round trip below zero or past `max_rtt` refuses the stream.
    fn confirm_times(&self, body: &[u8], cookie: &[u8; COOKIE_LEN], now_ns: u64) -> Result<(i64, u64), DropReason> {
        let [t4, t5] = u64s::<2>(body, 0).ok_or(DropReason::Malformed)?;
        let t1 = CookieJar::issued_ns(cookie);
        let rtt = diff(now_ns, t1) - diff(t5, t4);
        if rtt < 0 || diff(t5, t4) < 0 {
            return Err(DropReason::Malformed);
        }
        if rtt > i128::from(self.s.max_rtt_ns) {
            return Err(DropReason::Stale);
        }
        Ok((saturate((diff(t4, t1) + diff(t5, now_ns)) / 2), rtt as u64))
    }

    /// Drops the stream heard from longest ago (the owner only when it is silent past its
    /// time-out and every other stream is newer).
    fn make_room(&mut self, now_ns: u64) {
        if self.streams.len() < MAX_STREAMS {
            return;
        }
        let owner_live = self.owner.is_some_and(|o| !self.silent(o, now_ns));
        let victim = self
            .streams
            .iter()
            .filter(|(id, _)| !(owner_live && Some(**id) == self.owner))
            .min_by_key(|(_, s)| s.last_heard_ns)
            .map(|(id, _)| *id);
        if let Some(v) = victim {
            self.streams.remove(&v);
            self.counters.evicted += 1;
            if self.owner == Some(v) {
                self.owner = None;
            }
        }
    }

    fn silent(&self, stream_id: u64, now_ns: u64) -> bool {
        self.streams.get(&stream_id).is_none_or(|s| now_ns.saturating_sub(s.last_heard_ns) > self.s.owner_timeout_ns)
    }

    fn on_pose(&mut self, h: &Header, d: &[u8], now_ns: u64) -> Result<Option<Event>, DropReason> {
        let max_age = self.s.max_age_ns;
        let s = self.streams.get_mut(&h.stream_id).ok_or(DropReason::UnknownSession)?;
        let body = s.open_next(h, d)?;
        let pose = OperatorPose::decode(&body).ok_or(DropReason::Malformed)?;
        if pose.sent_ns <= s.last_sent_ns {
            return Err(DropReason::Stale);
        }
        let made = diff(pose.sent_ns, 0) - i128::from(s.offset_ns);
        if made > i128::from(now_ns) + i128::from(max_age) || made < 0 {
            // ahead of our clock by more than the age we allow: the offset or its clock is wrong
            return Err(DropReason::Malformed);
        }
        let made_ns = (made as u64).min(now_ns);
        if now_ns - made_ns > max_age {
            return Err(DropReason::Stale);
        }
        s.last_sent_ns = pose.sent_ns;
        s.last_heard_ns = now_ns;
        let rising = pose.enabled && !s.enabled;
        s.enabled = pose.enabled;
        self.counters.poses += 1;
        let id = h.stream_id;
        let event = match self.owner {
            Some(o) if o == id => self.owner_pose(id, pose, made_ns),
            _ if !pose.enabled => {
                // asks for nothing: not an alarm
                self.counters.idle += 1;
                return Ok(None);
            }
            owner if !rising || owner.is_some_and(|o| !self.silent(o, now_ns)) => {
                self.counters.refused_not_owner += 1;
                self.set_told(id, super::Ownership::Refused, now_ns);
                Event::Refused { stream_id: id, owner }
            }
            previous => {
                self.owner = Some(id);
                self.counters.ownership_changes += 1;
                self.counters.commands += 1;
                self.set_told(id, super::Ownership::Owner, now_ns);
                if let Some(p) = previous {
                    self.set_told(p, super::Ownership::Refused, now_ns);
                }
                Event::OwnerChanged { stream_id: id, previous, pose, made_ns }
            }
        };
        Ok(Some(event))
    }

    fn owner_pose(&mut self, id: u64, pose: OperatorPose, made_ns: u64) -> Event {
        if pose.enabled {
            self.counters.commands += 1;
            Event::Command { stream_id: id, pose, made_ns }
        } else {
            self.counters.holds += 1;
            Event::Hold { stream_id: id, made_ns }
        }
    }

    /// Marks what `id` should be told, and tells it at once when that changed.
    fn set_told(&mut self, id: u64, o: super::Ownership, now_ns: u64) {
        if let Some(s) = self.streams.get_mut(&id) {
            if s.told != Some(o) {
                s.told = Some(o);
                s.next_sync_ns = now_ns;
            }
        }
    }

    fn on_sync_reply(&mut self, h: &Header, d: &[u8], now_ns: u64) -> Result<(), DropReason> {
        let max_rtt = i128::from(self.s.max_rtt_ns);
        let s = self.streams.get_mut(&h.stream_id).ok_or(DropReason::UnknownSession)?;
        let body = s.open_next(h, d)?;
        let [t1, t2, t3] = u64s::<3>(&body, 0).ok_or(DropReason::Malformed)?;
        if s.sync_t1_ns != Some(t1) {
            return Err(DropReason::Replayed);
        }
        s.sync_t1_ns = None;
        // we probed: t1 and now on our clock, t2 and t3 on the sender's
        let rtt = diff(now_ns, t1) - diff(t3, t2);
        if rtt < 0 || rtt > max_rtt {
            return Err(DropReason::Stale);
        }
        s.add_sample(rtt as u64, saturate((diff(t2, t1) + diff(t3, now_ns)) / 2));
        self.counters.sync_samples += 1;
        Ok(())
    }

    /// The clock probes due at `now_ns`, each with where it goes.
    pub fn poll(&mut self, now_ns: u64, out: &mut Vec<(SocketAddr, Vec<u8>)>) {
        let owner = self.owner;
        for (id, s) in self.streams.iter_mut() {
            if now_ns < s.next_sync_ns {
                continue;
            }
            s.next_sync_ns = now_ns + self.s.sync_period_ns;
            let ownership = match (owner, s.told) {
                (Some(o), _) if o == *id => super::Ownership::Owner,
                (Some(_), Some(super::Ownership::Refused)) => super::Ownership::Refused,
                _ => super::Ownership::Idle,
            };
            s.tx_seq += 1;
            let h = Header { kind: Kind::Sync, stream_id: *id, seq: s.tx_seq };
            if let Ok(d) = s.cipher.seal(
                OperatorDirection::ToSender,
                &h.encode(),
                s.tx_seq,
                &encode_u64s(&[now_ns], &[ownership as u8]),
            ) {
                s.sync_t1_ns = Some(now_ns);
                out.push((s.peer, d));
            }
        }
    }
}
