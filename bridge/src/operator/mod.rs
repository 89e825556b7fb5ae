//! The operator pose stream: where a person (a haptic device, a tracked controller, or
//! `twinsync operator` replaying a path) wants the end effector, about 120 times a second, over
//! UDP, from a sender that holds the pre-shared key to the teleop receiver beside rt-core.
//!
//! A stream opens with a handshake that carries both sides' freshness (docs/teleop.md has the
//! threat model, docs/protocol.md every field):
//!
//! ```text
//!  sender                                             receiver (keeps nothing until Confirm)
//!    Hello     {sender nonce, t1}              ──▶    stateless: a cookie over (address,
//!                                                      stream id, sender nonce, now, salt)
//!              {t1, cookie}    Challenge       ◀──
//!    Confirm   {nonce, cookie | t4, t5}        ──▶    cookie checked (its secret, ≤ 1 s old),
//!                                                      key K from both, clock offset from
//!                                                      (cookie's time, t4, t5, now): stream kept
//!              {offset, rtt, max age}  Accept  ◀──
//!    Pose      {sent_ns, position, orientation, enable}  ──▶  fresh (≤ max-age), newer, owner?
//!              {t1, ownership}  Sync           ◀──    every second: the offset kept measured
//!    SyncReply {t1, t2, t3}                    ──▶
//! ```
//!
//! The stream's key K is `HKDF(psk, sender nonce || cookie, "operator" || stream id)`: a receiver
//! that restarts has a new cookie secret, so nothing captured before it (Hello, Confirm, poses)
//! opens a stream or moves the arm. A pose is judged on the receiver's clock with the offset the
//! handshake measured: one older than `max-age` is refused as stale, so a relay that holds the
//! stream and releases it later moves nothing. One stream owns the arm (the first to raise its
//! enable switch); releasing the switch is a hold, not silence ([`receiver`]).
//!
//! Every datagram shares a 24-byte clear header (authenticated):
//!
//! | offset | size | field |
//! |---:|---:|---|
//! | 0 | 4 | magic `TSOP` |
//! | 4 | 1 | version (2) |
//! | 5 | 1 | kind ([`Kind`]) |
//! | 6 | 2 | reserved, 0 |
//! | 8 | 8 | stream id (the sender's, random) |
//! | 16 | 8 | sequence number (the AEAD nonce's; 0 in the handshake) |

pub mod receiver;
pub mod sender;

pub use receiver::{Event, Ownership, Receiver, ReceiverCounters, ReceiverSettings, MAX_STREAMS};
pub use sender::{Sender, SenderEvent};

use crate::cookie::{Cookie, COOKIE_LEN};
use crate::drops::DropReason;
use crate::wire::bytes::{Reader, Writer};

/// The stream's magic.
pub const MAGIC: [u8; 4] = *b"TSOP";
/// The version.
pub const VERSION: u8 = 2;
/// The clear header.
pub const HEADER_LEN: usize = 24;
/// Bytes of a pose's sealed body.
pub const POSE_LEN: usize = 68;
/// A whole pose datagram.
pub const DATAGRAM_LEN: usize = HEADER_LEN + POSE_LEN + crate::wire::TAG_LEN;
/// The largest operator datagram either side takes.
pub const MAX_DATAGRAM: usize = 256;
/// Bytes of a nonce.
pub const NONCE_LEN: usize = 32;

/// Kinds of operator datagram (the header's sixth byte).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Kind {
    /// Sender to receiver: opens a handshake (sealed under the operator handshake key).
    Hello = 1,
    /// Receiver to sender: the stateless challenge (handshake key).
    Challenge = 2,
    /// Sender to receiver: the cookie back, and the first message under the stream's key.
    Confirm = 3,
    /// Receiver to sender: the stream is kept (stream key).
    Accept = 4,
    /// Sender to receiver: one pose (stream key).
    Pose = 5,
    /// Receiver to sender, unauthenticated and smaller than what it answers: "I know no such
    /// stream: handshake again" (after the receiver restarted).
    Retry = 6,
    /// Receiver to sender: a clock probe and the stream's ownership (stream key).
    Sync = 7,
    /// Sender to receiver: the probe's answer (stream key).
    SyncReply = 8,
}

impl TryFrom<u8> for Kind {
    type Error = u8;
    fn try_from(v: u8) -> Result<Self, u8> {
        Ok(match v {
            1 => Kind::Hello,
            2 => Kind::Challenge,
            3 => Kind::Confirm,
            4 => Kind::Accept,
            5 => Kind::Pose,
            6 => Kind::Retry,
            7 => Kind::Sync,
            8 => Kind::SyncReply,
            other => return Err(other),
        })
    }
}

/// The clear header.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Header {
    /// What follows.
    pub kind: Kind,
    /// The stream.
    pub stream_id: u64,
    /// Sequence number.
    pub seq: u64,
}

impl Header {
    /// Its 24 bytes.
    pub fn encode(&self) -> [u8; HEADER_LEN] {
        let mut w = Writer::with_capacity(HEADER_LEN);
        w.bytes(&MAGIC).u8(VERSION).u8(self.kind as u8).u8(0).u8(0).u64(self.stream_id).u64(self.seq);
        let mut out = [0u8; HEADER_LEN];
        out.copy_from_slice(&w.buf);
        out
    }

    /// Size, magic and version, then kind.
    pub fn parse(d: &[u8]) -> Result<Header, DropReason> {
        if d.len() > MAX_DATAGRAM {
            return Err(DropReason::Oversized);
        }
        if d.len() < 5 {
            return Err(DropReason::Truncated);
        }
        if d[..4] != MAGIC || d[4] != VERSION {
            return Err(DropReason::WrongVersion);
        }
        if d.len() < HEADER_LEN {
            return Err(DropReason::Truncated);
        }
        let kind = Kind::try_from(d[5]).map_err(|_| DropReason::Malformed)?;
        let mut r = Reader::new(&d[8..HEADER_LEN]);
        let stream_id = r.u64().map_err(|_| DropReason::Truncated)?;
        let seq = r.u64().map_err(|_| DropReason::Truncated)?;
        Ok(Header { kind, stream_id, seq })
    }
}

/// One operator pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatorPose {
    /// Sender's clock when the pose was made, ns (`CLOCK_MONOTONIC` of the sender's host).
    pub sent_ns: u64,
    /// Position in the robot's base frame, m.
    pub position: [f64; 3],
    /// Unit quaternion x, y, z, w.
    pub orientation: [f64; 4],
    /// The enable switch (dead-man switch) is held.
    pub enabled: bool,
}

impl OperatorPose {
    /// The sealed body's plaintext.
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(POSE_LEN);
        w.u64(self.sent_ns);
        for v in self.position.iter().chain(&self.orientation) {
            w.f64(*v);
        }
        w.u32(u32::from(self.enabled));
        w.buf
    }

    /// A pose from its plaintext: finite, a unit quaternion, within 10 m of the base (the
    /// workspace itself is rt-core's: `rt_core::envelope`).
    pub fn decode(b: &[u8]) -> Option<Self> {
        if b.len() != POSE_LEN {
            return None;
        }
        let mut r = Reader::new(b);
        let sent_ns = r.u64().ok()?;
        let mut v = [0.0; 7];
        for x in &mut v {
            *x = r.f64().ok()?;
        }
        let flags = r.u32().ok()?;
        let p = Self {
            sent_ns,
            position: [v[0], v[1], v[2]],
            orientation: [v[3], v[4], v[5], v[6]],
            enabled: flags & 1 != 0,
        };
        let norm: f64 = p.orientation.iter().map(|c| c * c).sum::<f64>().sqrt();
        (v.iter().all(|x| x.is_finite()) && (norm - 1.0).abs() < 1e-3 && p.position.iter().all(|c| c.abs() < 10.0))
            .then_some(p)
    }
}

/// Hello's sealed body: the sender's nonce, its clock, and padding so that the challenge it
/// earns is never larger than itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Hello {
    pub sender_nonce: [u8; NONCE_LEN],
    pub t1_ns: u64,
}

const HELLO_PAD: usize = 24;

impl Hello {
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(NONCE_LEN + 8 + HELLO_PAD);
        w.bytes(&self.sender_nonce).u64(self.t1_ns).bytes(&[0; HELLO_PAD]);
        w.buf
    }

    pub fn decode(b: &[u8]) -> Option<Self> {
        (b.len() == NONCE_LEN + 8 + HELLO_PAD).then_some(())?;
        let mut r = Reader::new(b);
        Some(Self { sender_nonce: r.bytes().ok()?, t1_ns: r.u64().ok()? })
    }
}

/// Challenge's sealed body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Challenge {
    pub t1_ns: u64,
    pub cookie: Cookie,
}

impl Challenge {
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(8 + COOKIE_LEN);
        w.u64(self.t1_ns).bytes(&self.cookie);
        w.buf
    }

    pub fn decode(b: &[u8]) -> Option<Self> {
        (b.len() == 8 + COOKIE_LEN).then_some(())?;
        let mut r = Reader::new(b);
        Some(Self { t1_ns: r.u64().ok()?, cookie: r.bytes().ok()? })
    }
}

/// Bytes of Confirm's clear part after the header: the sender's nonce and the cookie.
pub(crate) const CONFIRM_CLEAR_LEN: usize = HEADER_LEN + NONCE_LEN + COOKIE_LEN;

/// Reads `N` little-endian u64 from a body of exactly `8 N` (+ `extra`) bytes.
pub(crate) fn u64s<const N: usize>(b: &[u8], extra: usize) -> Option<[u64; N]> {
    (b.len() == 8 * N + extra).then_some(())?;
    let mut r = Reader::new(b);
    let mut out = [0u64; N];
    for v in &mut out {
        *v = r.u64().ok()?;
    }
    Some(out)
}

pub(crate) fn encode_u64s(v: &[u64], extra: &[u8]) -> Vec<u8> {
    let mut w = Writer::with_capacity(8 * v.len() + extra.len());
    for x in v {
        w.u64(*x);
    }
    w.bytes(extra);
    w.buf
}

#[cfg(test)]
mod tests;
