//! The wire protocol between the bridge device and the bridge twin (docs/protocol.md has every
//! message field by field, with a worked example).
//!
//! Every datagram is at most [`MAX_DATAGRAM`] bytes: a 20-byte clear header (authenticated as
//! associated data), then the body sealed with ChaCha20-Poly1305 (16-byte tag). Fields are
//! little-endian and encoded one by one, never as a raw struct. Decoding never panics: anything
//! that does not parse is a [`DropReason`].

pub mod bytes;
#[cfg(test)]
mod example;
pub mod messages;
pub mod traffic;

pub use messages::*;

use crate::drops::DropReason;
use bytes::{Reader, Writer};

/// The first two bytes of every datagram.
pub const MAGIC: [u8; 2] = *b"TS";
/// The protocol version this bridge speaks (2: the stateless challenge before a session).
pub const VERSION: u8 = 2;
/// Bytes of the clear header.
pub const HEADER_LEN: usize = 20;
/// Bytes of the Poly1305 tag.
pub const TAG_LEN: usize = 16;
/// Bytes of the handshake messages' random nonce (XChaCha20-Poly1305), after the header.
pub const HANDSHAKE_NONCE_LEN: usize = 24;
/// The largest datagram either endpoint sends or accepts (fits any path's MTU).
pub const MAX_DATAGRAM: usize = 1200;

/// Message types (the header's fourth byte).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum MsgType {
    /// Device to twin: opens a session.
    Hello = 1,
    /// Twin to device: accepts it.
    HelloAck = 2,
    /// Device to twin: one joint reading.
    Sample = 3,
    /// Twin to device: receive reports of closed segments.
    Feedback = 4,
    /// Twin to device: a chunk of the twin's predicted trajectory (feedback mode `predictions`).
    Prediction = 5,
    /// Device to twin: clock and path probe, also the heartbeat.
    Probe = 6,
    /// Twin to device: the probe's answer.
    ProbeReply = 7,
    /// Device to twin: send these segment reports again (a gap in the feedback).
    ReportRequest = 8,
    /// Either way: the session ends.
    Close = 9,
    /// Twin to device: the stateless challenge a first Hello is answered with.
    Challenge = 10,
}

impl TryFrom<u8> for MsgType {
    type Error = u8;
    fn try_from(v: u8) -> Result<Self, u8> {
        Ok(match v {
            1 => MsgType::Hello,
            2 => MsgType::HelloAck,
            3 => MsgType::Sample,
            4 => MsgType::Feedback,
            5 => MsgType::Prediction,
            6 => MsgType::Probe,
            7 => MsgType::ProbeReply,
            8 => MsgType::ReportRequest,
            9 => MsgType::Close,
            10 => MsgType::Challenge,
            other => return Err(other),
        })
    }
}

impl MsgType {
    /// Whether it is sealed with the handshake key (and carries its own nonce).
    pub fn is_handshake(self) -> bool {
        matches!(self, MsgType::Hello | MsgType::HelloAck | MsgType::Challenge)
    }

    /// Which way it travels: true for device to twin.
    pub fn device_to_twin(self) -> bool {
        matches!(self, MsgType::Hello | MsgType::Sample | MsgType::Probe | MsgType::ReportRequest | MsgType::Close)
    }
}

/// The clear header: magic, version, type, session id, sequence number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Header {
    /// Message type.
    pub kind: MsgType,
    /// The session, chosen at random by the device.
    pub session_id: u64,
    /// Per session and direction, from 1 (the AEAD nonce; 0 in handshake messages).
    pub seq: u64,
}

impl Header {
    /// The header's 20 bytes.
    pub fn encode(&self) -> [u8; HEADER_LEN] {
        let mut w = Writer::with_capacity(HEADER_LEN);
        w.bytes(&MAGIC).u8(VERSION).u8(self.kind as u8).u64(self.session_id).u64(self.seq);
        let mut out = [0u8; HEADER_LEN];
        out.copy_from_slice(&w.buf);
        out
    }

    /// Parses and classifies a datagram's header: size first, then magic and version, then type.
    pub fn parse(datagram: &[u8]) -> Result<Header, DropReason> {
        if datagram.len() > MAX_DATAGRAM {
            return Err(DropReason::Oversized);
        }
        if datagram.len() < HEADER_LEN + TAG_LEN {
            return Err(DropReason::Truncated);
        }
        let mut r = Reader::new(datagram);
        let (magic, version) = (r.bytes::<2>(), r.u8());
        if magic != Ok(MAGIC) || version != Ok(VERSION) {
            return Err(DropReason::WrongVersion);
        }
        let kind = r.u8().ok().and_then(|k| MsgType::try_from(k).ok()).ok_or(DropReason::Malformed)?;
        let session_id = r.u64().map_err(|_| DropReason::Truncated)?;
        let seq = r.u64().map_err(|_| DropReason::Truncated)?;
        if kind.is_handshake() && datagram.len() < HEADER_LEN + HANDSHAKE_NONCE_LEN + TAG_LEN {
            return Err(DropReason::Truncated);
        }
        Ok(Header { kind, session_id, seq })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_round_trips_and_bad_ones_are_classified() {
        let h = Header { kind: MsgType::Sample, session_id: 0x0102_0304_0506_0708, seq: 9 };
        let bytes = h.encode();
        assert_eq!(&bytes[..4], &[b'T', b'S', VERSION, 3]);
        let mut d = bytes.to_vec();
        d.extend_from_slice(&[0u8; TAG_LEN]);
        assert_eq!(Header::parse(&d), Ok(h));
        assert_eq!(Header::parse(&d[..HEADER_LEN + TAG_LEN - 1]), Err(DropReason::Truncated));
        assert_eq!(Header::parse(&vec![0u8; MAX_DATAGRAM + 1]), Err(DropReason::Oversized));
        let mut v1 = d.clone();
        v1[2] = 1;
        assert_eq!(Header::parse(&v1), Err(DropReason::WrongVersion), "version 1 (no stateless challenge)");
        let mut junk = d.clone();
        junk[0] = b'X';
        assert_eq!(Header::parse(&junk), Err(DropReason::WrongVersion));
        let mut unknown = d.clone();
        unknown[3] = 77;
        assert_eq!(Header::parse(&unknown), Err(DropReason::Malformed));
        let mut hello = d;
        hello[3] = MsgType::Hello as u8;
        assert_eq!(Header::parse(&hello), Err(DropReason::Truncated), "a handshake carries its nonce");
    }
}
