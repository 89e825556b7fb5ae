//! The operator pose stream: where a person (a haptic device, a tracked controller, or
//! `twinsync operator` replaying a path) wants the end effector, about 120 times a second, over
//! UDP, authenticated and encrypted under the session's pre-shared key as the bridge is. One
//! datagram per pose, little-endian, 108 bytes:
//!
//! | offset | size | field |
//! |---:|---:|---|
//! | 0 | 4 | magic `TSOP` (clear, authenticated) |
//! | 4 | 1 | version (1) |
//! | 5 | 3 | reserved, 0 |
//! | 8 | 8 | stream id (the sender's, random) |
//! | 16 | 8 | sequence number, from 1 (the AEAD nonce) |
//! | 24 | 8 | sender's clock when sent, ns (sealed from here on) |
//! | 32 | 24 | position x, y, z in the robot's base frame, m, f64 |
//! | 56 | 32 | orientation as a unit quaternion x, y, z, w, f64 |
//! | 88 | 4 | flags: bit 0 the operator's enable switch is held |
//! | 92 | 16 | Poly1305 tag |
//!
//! The key is the pre-shared key derived for the stream id (HKDF-SHA256), the nonce the sequence
//! number: a stream never reuses a nonce. The receiver keeps a replay window per stream and only
//! moves forward: a pose older than the newest accepted is dropped as replayed (a target stream
//! wants the newest pose, not every pose). Every datagram not accepted is counted by reason.

use crate::crypto::{OperatorCipher, Psk};
use crate::drops::{DropCounts, DropReason};
use crate::replay::ReplayWindow;
use crate::wire::bytes::{Reader, Writer};
use std::collections::HashMap;

/// The stream's magic.
pub const MAGIC: [u8; 4] = *b"TSOP";
/// The version.
pub const VERSION: u8 = 1;
/// The clear header.
pub const HEADER_LEN: usize = 24;
/// A whole datagram.
pub const DATAGRAM_LEN: usize = HEADER_LEN + 68 + 16;
/// Streams one receiver follows at once.
pub const MAX_STREAMS: usize = 16;

/// One operator pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatorPose {
    /// Sender's clock, ns.
    pub sent_ns: u64,
    /// Position, m.
    pub position: [f64; 3],
    /// Unit quaternion x, y, z, w.
    pub orientation: [f64; 4],
    /// The enable switch is held.
    pub enabled: bool,
}

impl OperatorPose {
    fn encode(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(68);
        w.u64(self.sent_ns);
        for v in self.position.iter().chain(&self.orientation) {
            w.f64(*v);
        }
        w.u32(u32::from(self.enabled));
        w.buf
    }

    fn decode(b: &[u8]) -> Option<Self> {
        if b.len() != 68 {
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

/// The sending side of one stream.
#[derive(Debug)]
pub struct Sender {
    id: u64,
    seq: u64,
    cipher: OperatorCipher,
}

impl Sender {
    /// A new stream (random id) under `psk`.
    pub fn new(psk: &Psk) -> Self {
        let id = u64::from_le_bytes(crate::crypto::random_bytes());
        Self { id, seq: 0, cipher: psk.operator_stream(id) }
    }

    /// The stream id.
    pub fn id(&self) -> u64 {
        self.id
    }

    /// The next datagram.
    pub fn seal(&mut self, pose: &OperatorPose) -> Vec<u8> {
        self.seal_bytes(&pose.encode())
    }

    /// The next datagram with any plaintext in place of a pose: what a sender holding the key
    /// but sending nonsense would send (tests and fuzzing).
    pub fn seal_bytes(&mut self, plain: &[u8]) -> Vec<u8> {
        self.seq += 1;
        let mut h = Writer::with_capacity(HEADER_LEN);
        h.bytes(&MAGIC).u8(VERSION).u8(0).u8(0).u8(0).u64(self.id).u64(self.seq);
        self.cipher.seal(&h.buf, self.seq, plain)
    }
}

struct Stream {
    cipher: OperatorCipher,
    window: ReplayWindow,
    newest: u64,
}

/// The receiving side: every stream under one key.
pub struct Receiver {
    psk: Psk,
    streams: HashMap<u64, Stream>,
    /// Datagrams not accepted, by reason.
    pub drops: DropCounts,
    /// Poses accepted.
    pub accepted: u64,
}

impl core::fmt::Debug for Receiver {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Receiver").field("streams", &self.streams.len()).field("accepted", &self.accepted).finish()
    }
}

impl Receiver {
    /// A receiver for streams under `psk`.
    pub fn new(psk: Psk) -> Self {
        Self { psk, streams: HashMap::new(), drops: DropCounts::default(), accepted: 0 }
    }

    /// The pose in `datagram` and its stream, or why it was dropped (and counted).
    pub fn accept(&mut self, datagram: &[u8]) -> Result<(u64, OperatorPose), DropReason> {
        let r = self.open(datagram);
        match &r {
            Ok(_) => self.accepted += 1,
            Err(why) => self.drops.add(*why),
        }
        r
    }

    fn open(&mut self, d: &[u8]) -> Result<(u64, OperatorPose), DropReason> {
        if d.len() > DATAGRAM_LEN {
            return Err(DropReason::Oversized);
        }
        if d.len() < 5 || d[..4] != MAGIC || d[4] != VERSION {
            return Err(if d.len() < 5 { DropReason::Truncated } else { DropReason::WrongVersion });
        }
        if d.len() < DATAGRAM_LEN {
            return Err(DropReason::Truncated);
        }
        let mut r = Reader::new(&d[8..HEADER_LEN]);
        let (id, seq) = (r.u64().map_err(|_| DropReason::Truncated)?, r.u64().map_err(|_| DropReason::Truncated)?);
        if !self.streams.contains_key(&id) {
            // a stream is only kept once a datagram of it authenticates
            let cipher = self.psk.operator_stream(id);
            let body = cipher.open(d, HEADER_LEN, seq)?;
            let pose = OperatorPose::decode(&body).ok_or(DropReason::Malformed)?;
            if self.streams.len() >= MAX_STREAMS {
                // the stream heard from longest ago makes room
                if let Some(old) = self.streams.iter().min_by_key(|(_, s)| s.newest).map(|(k, _)| *k) {
                    self.streams.remove(&old);
                }
            }
            let mut window = ReplayWindow::default();
            window.accept(seq);
            self.streams.insert(id, Stream { cipher, window, newest: seq });
            return Ok((id, pose));
        }
        let s = self.streams.get_mut(&id).ok_or(DropReason::UnknownSession)?;
        if !s.window.check(seq) || seq <= s.newest {
            return Err(DropReason::Replayed);
        }
        let body = s.cipher.open(d, HEADER_LEN, seq)?;
        let pose = OperatorPose::decode(&body).ok_or(DropReason::Malformed)?;
        s.window.accept(seq);
        s.newest = seq;
        Ok((id, pose))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose() -> OperatorPose {
        OperatorPose { sent_ns: 5, position: [0.4, 0.1, 0.5], orientation: [1.0, 0.0, 0.0, 0.0], enabled: true }
    }

    #[test]
    fn a_pose_crosses_and_nothing_else_does() {
        let psk = Psk::from_bytes([9; 32]);
        let mut tx = Sender::new(&psk);
        let mut rx = Receiver::new(Psk::from_bytes([9; 32]));
        let d1 = tx.seal(&pose());
        assert_eq!(d1.len(), DATAGRAM_LEN);
        assert_eq!(rx.accept(&d1).map(|p| p.1), Ok(pose()));
        assert_eq!(rx.accept(&d1), Err(DropReason::Replayed), "a replay");
        let d2 = tx.seal(&pose());
        let d3 = tx.seal(&pose());
        assert!(rx.accept(&d3).is_ok());
        assert_eq!(rx.accept(&d2), Err(DropReason::Replayed), "older than the newest");
        let mut forged = tx.seal(&pose());
        forged[40] ^= 1;
        assert_eq!(rx.accept(&forged), Err(DropReason::BadTag));
        let other = Sender::new(&Psk::from_bytes([8; 32])).seal(&pose());
        assert_eq!(rx.accept(&other), Err(DropReason::BadTag), "another key");
        assert_eq!(rx.accept(&d1[..50]), Err(DropReason::Truncated));
        assert_eq!(rx.accept(b"TSPV\x01junk"), Err(DropReason::WrongVersion));
        assert_eq!(rx.accept(&[0u8; 1500]), Err(DropReason::Oversized));
        let mut bad = pose();
        bad.orientation = [0.0, 0.0, 0.0, 0.5];
        assert_eq!(rx.accept(&tx.seal(&bad)), Err(DropReason::Malformed), "not a unit quaternion");
        assert_eq!(rx.accepted, 2);
        assert_eq!(rx.drops.get(DropReason::Replayed), 2);
        assert_eq!(rx.drops.get(DropReason::BadTag), 2);
    }

    /// The `operator_stream` fuzzer's seed: a pose's plaintext (the target seals it).
    #[test]
    fn the_fuzz_seed_is_a_real_pose() {
        let p = pose().encode();
        assert_eq!(OperatorPose::decode(&p), Some(pose()));
        crate::fuzz_seeds::check("operator_stream/pose", &p);
    }
}
