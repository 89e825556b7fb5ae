//! The sending side of one operator stream, without a socket or a clock: datagrams go in through
//! [`Sender::handle`], time through [`Sender::poll`], poses through [`Sender::seal_pose`]; each
//! returns what to send. `twinsync operator` drives it; a haptic device's bridge would too.

use super::{
    encode_u64s, u64s, Challenge, Header, Hello, Kind, OperatorPose, Ownership, CONFIRM_CLEAR_LEN, HEADER_LEN,
    NONCE_LEN,
};
use crate::cookie::Cookie;
use crate::crypto::{random_bytes, HandshakeCipher, OperatorCipher, OperatorDirection, Psk, SealError};
use crate::drops::DropReason;

/// A Hello or a Confirm without an answer is sent again after this long.
pub const RETRY_NS: u64 = 200_000_000;
/// A handshake that has not finished in this long starts over with a new stream.
pub const HANDSHAKE_TIMEOUT_NS: u64 = 1_000_000_000;
/// A receiver's Retry is honoured at most this often (it is unauthenticated: one forged by an
/// on-path host costs a handshake, not the stream).
pub const RETRY_HONOURED_EVERY_NS: u64 = 500_000_000;

/// What the sender learnt from a datagram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SenderEvent {
    /// The receiver kept the stream: poses may flow.
    Accepted {
        /// The receiver's estimate of this clock minus its own, ns.
        offset_ns: i64,
        /// The handshake's round trip, ns.
        rtt_ns: u64,
        /// Poses older than this on arrival are refused, ns.
        max_age_ns: u64,
    },
    /// The receiver says who owns the arm.
    Ownership(Ownership),
    /// The receiver knows no such stream (it restarted): a new handshake began.
    Restarted,
}

enum Phase {
    Hello {
        first_t1: u64,
        last_t1: u64,
        since: u64,
    },
    /// `t4`: when the challenge arrived.
    Confirm {
        cookie: Cookie,
        cipher: OperatorCipher,
        since: u64,
        t4: u64,
    },
    Streaming {
        cipher: OperatorCipher,
        rx_seq: u64,
        ownership: Ownership,
    },
}

/// The sending side.
pub struct Sender {
    psk: Psk,
    handshake: HandshakeCipher,
    stream_id: u64,
    nonce: [u8; NONCE_LEN],
    seq: u64,
    phase: Phase,
    next_send_ns: u64,
    retry_honoured_ns: Option<u64>,
    /// Handshakes begun (the first included).
    pub handshakes: u64,
}

impl core::fmt::Debug for Sender {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Sender").field("stream_id", &self.stream_id).field("streaming", &self.is_streaming()).finish()
    }
}

impl Sender {
    /// A new stream under `psk`, its handshake begun at `now_ns` (the Hello comes from [`Sender::poll`]).
    pub fn new(psk: Psk, now_ns: u64) -> Result<Self, SealError> {
        let handshake = psk.operator_handshake();
        let mut s = Self {
            psk,
            handshake,
            stream_id: 0,
            nonce: [0; NONCE_LEN],
            seq: 0,
            phase: Phase::Hello { first_t1: now_ns, last_t1: now_ns, since: now_ns },
            next_send_ns: now_ns,
            retry_honoured_ns: None,
            handshakes: 0,
        };
        s.restart(now_ns)?;
        Ok(s)
    }

    fn restart(&mut self, now_ns: u64) -> Result<(), SealError> {
        self.stream_id = u64::from_le_bytes(random_bytes()?);
        self.nonce = random_bytes()?;
        self.seq = 0;
        self.phase = Phase::Hello { first_t1: now_ns, last_t1: now_ns, since: now_ns };
        self.next_send_ns = now_ns;
        self.handshakes += 1;
        Ok(())
    }

    /// The stream id (a new one after each restart).
    pub fn stream_id(&self) -> u64 {
        self.stream_id
    }

    /// Whether the receiver has kept the stream.
    pub fn is_streaming(&self) -> bool {
        matches!(self.phase, Phase::Streaming { .. })
    }

    /// Who owns the arm, as the receiver last said.
    pub fn ownership(&self) -> Option<Ownership> {
        match &self.phase {
            Phase::Streaming { ownership, .. } => Some(*ownership),
            _ => None,
        }
    }

    /// A handshake datagram due at `now_ns` (a Hello, or the Confirm again), if any.
    pub fn poll(&mut self, now_ns: u64) -> Result<Option<Vec<u8>>, SealError> {
        if now_ns < self.next_send_ns {
            return Ok(None);
        }
        let since = match &self.phase {
            Phase::Streaming { .. } => return Ok(None),
            Phase::Hello { since, .. } | Phase::Confirm { since, .. } => *since,
        };
        if now_ns.saturating_sub(since) > HANDSHAKE_TIMEOUT_NS {
            self.restart(now_ns)?;
        }
        self.next_send_ns = now_ns + RETRY_NS;
        match &mut self.phase {
            Phase::Hello { last_t1, .. } => {
                *last_t1 = now_ns;
                let h = Header { kind: Kind::Hello, stream_id: self.stream_id, seq: 0 };
                let body = Hello { sender_nonce: self.nonce, t1_ns: now_ns }.encode();
                self.handshake.seal_with_header(&h.encode(), &body).map(Some)
            }
            Phase::Confirm { cookie, t4, .. } => {
                let (cookie, t4) = (*cookie, *t4);
                self.confirm(cookie, t4, now_ns).map(Some)
            }
            Phase::Streaming { .. } => Ok(None),
        }
    }

    /// A Confirm (its own sequence number: each attempt is sealed under a fresh nonce).
    fn confirm(&mut self, cookie: Cookie, t4_ns: u64, now_ns: u64) -> Result<Vec<u8>, SealError> {
        self.seq += 1;
        let h = Header { kind: Kind::Confirm, stream_id: self.stream_id, seq: self.seq };
        let mut clear = Vec::with_capacity(CONFIRM_CLEAR_LEN);
        clear.extend_from_slice(&h.encode());
        clear.extend_from_slice(&self.nonce);
        clear.extend_from_slice(&cookie);
        let cipher = match &self.phase {
            Phase::Confirm { cipher, .. } => cipher,
            _ => return Err(SealError::Aead),
        };
        cipher.seal(OperatorDirection::ToReceiver, &clear, self.seq, &encode_u64s(&[t4_ns, now_ns], &[]))
    }

    /// Takes in a datagram from the receiver at `now_ns`: what to send back, and what it said.
    pub fn handle(&mut self, d: &[u8], now_ns: u64) -> Result<(Option<Vec<u8>>, Option<SenderEvent>), DropReason> {
        let h = Header::parse(d)?;
        if h.stream_id != self.stream_id {
            return Err(DropReason::UnknownSession);
        }
        match h.kind {
            Kind::Challenge => {
                let Phase::Hello { first_t1, last_t1, .. } = self.phase else {
                    return Err(DropReason::Replayed);
                };
                let body = self.handshake.open_with_header(d, HEADER_LEN)?;
                let c = Challenge::decode(&body).ok_or(DropReason::Malformed)?;
                if !(first_t1..=last_t1).contains(&c.t1_ns) {
                    return Err(DropReason::Replayed);
                }
                let cipher = self.psk.operator_stream(self.stream_id, &self.nonce, &c.cookie);
                self.phase = Phase::Confirm { cookie: c.cookie, cipher, since: now_ns, t4: now_ns };
                self.next_send_ns = now_ns + RETRY_NS;
                let confirm = self.confirm(c.cookie, now_ns, now_ns).map_err(|_| DropReason::Malformed)?;
                Ok((Some(confirm), None))
            }
            Kind::Accept => {
                let Phase::Confirm { cipher, .. } = &self.phase else { return Err(DropReason::Replayed) };
                let body = cipher.open(OperatorDirection::ToSender, d, HEADER_LEN, h.seq)?;
                let [offset, rtt, max_age, _owner_timeout] = u64s::<4>(&body, 0).ok_or(DropReason::Malformed)?;
                let placeholder = Phase::Hello { first_t1: 0, last_t1: 0, since: now_ns };
                let Phase::Confirm { cipher, .. } = std::mem::replace(&mut self.phase, placeholder) else {
                    return Err(DropReason::Replayed);
                };
                self.phase = Phase::Streaming { cipher, rx_seq: h.seq, ownership: Ownership::Idle };
                let accepted = SenderEvent::Accepted { offset_ns: offset as i64, rtt_ns: rtt, max_age_ns: max_age };
                Ok((None, Some(accepted)))
            }
            Kind::Sync => {
                let Phase::Streaming { cipher, rx_seq, ownership } = &mut self.phase else {
                    return Err(DropReason::UnknownSession);
                };
                if h.seq <= *rx_seq {
                    return Err(DropReason::Replayed);
                }
                let body = cipher.open(OperatorDirection::ToSender, d, HEADER_LEN, h.seq)?;
                let Some([t1]) = u64s::<1>(&body, 1) else { return Err(DropReason::Malformed) };
                let now_owner = Ownership::try_from(body[8]).map_err(|_| DropReason::Malformed)?;
                *rx_seq = h.seq;
                let event = (now_owner != *ownership).then_some(SenderEvent::Ownership(now_owner));
                *ownership = now_owner;
                self.seq += 1;
                let reply_h = Header { kind: Kind::SyncReply, stream_id: self.stream_id, seq: self.seq };
                let reply = cipher
                    .seal(
                        OperatorDirection::ToReceiver,
                        &reply_h.encode(),
                        self.seq,
                        &encode_u64s(&[t1, now_ns, now_ns], &[]),
                    )
                    .map_err(|_| DropReason::Malformed)?;
                Ok((Some(reply), event))
            }
            Kind::Retry => {
                if self.retry_honoured_ns.is_some_and(|t| now_ns.saturating_sub(t) < RETRY_HONOURED_EVERY_NS)
                    || matches!(self.phase, Phase::Hello { .. })
                {
                    return Err(DropReason::Replayed);
                }
                self.retry_honoured_ns = Some(now_ns);
                self.restart(now_ns).map_err(|_| DropReason::Malformed)?;
                Ok((None, Some(SenderEvent::Restarted)))
            }
            Kind::Hello | Kind::Confirm | Kind::Pose | Kind::SyncReply => Err(DropReason::Malformed),
        }
    }

    /// The datagram of `pose`, once the stream is kept (`None` before: a pose during the
    /// handshake is not sent, as a stale one would be refused anyway).
    pub fn seal_pose(&mut self, pose: &OperatorPose) -> Result<Option<Vec<u8>>, SealError> {
        self.seal_bytes(&pose.encode())
    }

    /// A pose datagram with any plaintext in place of a pose: what a sender holding the key but
    /// sending nonsense would send (tests and fuzzing).
    pub fn seal_bytes(&mut self, plain: &[u8]) -> Result<Option<Vec<u8>>, SealError> {
        let Phase::Streaming { cipher, .. } = &self.phase else { return Ok(None) };
        self.seq += 1;
        let h = Header { kind: Kind::Pose, stream_id: self.stream_id, seq: self.seq };
        cipher.seal(OperatorDirection::ToReceiver, &h.encode(), self.seq, plain).map(Some)
    }
}
