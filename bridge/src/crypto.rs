//! Authenticated encryption of the datagrams (RustCrypto).
//!
//! - The pre-shared key (32 bytes, from a key file) never leaves this module's types: it has no
//!   `Debug` that prints it and is wiped on drop.
//! - Handshake messages (Hello, Challenge, HelloAck) are sealed with XChaCha20-Poly1305 under
//!   `HKDF-SHA256(psk, salt "twinsync/v1", info "handshake")` with a fresh random 24-byte nonce
//!   carried after the header; the operator stream's handshake under its own key (info
//!   `"operator handshake"`), so a message of one can never be taken for the other's.
//! - An operator stream's poses are sealed under
//!   `HKDF-SHA256(psk, salt = sender nonce || receiver's challenge cookie, info "operator" || stream id)`:
//!   both sides' freshness is in the key, so nothing captured before a receiver's restart (or
//!   before another handshake) opens under it.
//! - Randomness comes from the operating system alone: its failure is an error
//!   ([`RandomError`]), never a fall-back. Sealing returns its failure ([`SealError`]): a
//!   datagram without its tag is never made.
//! - A session's messages are sealed with ChaCha20-Poly1305 under per-direction keys
//!   `HKDF-SHA256(psk, salt = device nonce || twin nonce, info "twinsync/v1 d2t|t2d" || session id)`:
//!   fresh for every session (both nonces are fresh), so nothing of one session verifies in
//!   another. The 96-bit AEAD nonce is the direction (4 bytes) and the sequence number (8 bytes),
//!   never reused under a key. The clear header is the associated data.

use crate::drops::DropReason;
use crate::wire::{Header, HANDSHAKE_NONCE_LEN, HEADER_LEN, TAG_LEN};
use chacha20poly1305::aead::{AeadInPlace, KeyInit};
use chacha20poly1305::{ChaCha20Poly1305, Key, Nonce, Tag, XChaCha20Poly1305, XNonce};
use hkdf::Hkdf;
use sha2::Sha256;
use zeroize::Zeroizing;

/// The pre-shared key.
pub struct Psk(Zeroizing<[u8; 32]>);

impl core::fmt::Debug for Psk {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("Psk(<redacted>)")
    }
}

impl Psk {
    /// A key from its bytes.
    pub fn from_bytes(bytes: [u8; 32]) -> Self {
        Self(Zeroizing::new(bytes))
    }

    fn derive(&self, salt: &[u8], info: &[&[u8]]) -> Zeroizing<[u8; 32]> {
        let hk = Hkdf::<Sha256>::new(Some(salt), &self.0[..]);
        let mut okm = Zeroizing::new([0u8; 32]);
        // 32 bytes is far below HKDF-SHA256's limit of 8160: expand cannot fail
        let _ = hk.expand_multi_info(info, &mut okm[..]);
        okm
    }

    /// The cipher of one operator pose stream, keyed from both sides' freshness: the sender's
    /// nonce and the receiver's challenge cookie (`crate::operator`).
    pub fn operator_stream(&self, stream_id: u64, sender_nonce: &[u8; 32], cookie: &[u8]) -> OperatorCipher {
        let mut salt = Vec::with_capacity(32 + cookie.len());
        salt.extend_from_slice(sender_nonce);
        salt.extend_from_slice(cookie);
        let k = self.derive(&salt, &[b"twinsync/v2 operator", &stream_id.to_le_bytes()]);
        OperatorCipher(ChaCha20Poly1305::new(Key::from_slice(&k[..])))
    }

    /// The handshake cipher of the bridge (device and twin).
    pub fn handshake(&self) -> HandshakeCipher {
        let k = self.derive(b"twinsync/v1", &[b"handshake"]);
        HandshakeCipher(XChaCha20Poly1305::new(Key::from_slice(&k[..])))
    }

    /// The handshake cipher of the operator stream.
    pub fn operator_handshake(&self) -> HandshakeCipher {
        let k = self.derive(b"twinsync/v2", &[b"operator handshake"]);
        HandshakeCipher(XChaCha20Poly1305::new(Key::from_slice(&k[..])))
    }

    /// The keys of a session.
    pub fn session(&self, session_id: u64, device_nonce: &[u8; 32], twin_nonce: &[u8; 32]) -> SessionKeys {
        let mut salt = [0u8; 64];
        salt[..32].copy_from_slice(device_nonce);
        salt[32..].copy_from_slice(twin_nonce);
        let id = session_id.to_le_bytes();
        let d2t = self.derive(&salt, &[b"twinsync/v1 d2t", &id]);
        let t2d = self.derive(&salt, &[b"twinsync/v1 t2d", &id]);
        SessionKeys {
            d2t: ChaCha20Poly1305::new(Key::from_slice(&d2t[..])),
            t2d: ChaCha20Poly1305::new(Key::from_slice(&t2d[..])),
        }
    }
}

/// The operating system's random source failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("the operating system's random source failed: no key, nonce or session id can be made")]
pub struct RandomError;

/// A datagram could not be sealed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum SealError {
    /// No fresh nonce.
    #[error(transparent)]
    Random(#[from] RandomError),
    /// The AEAD refused the message (longer than it can seal).
    #[error("the AEAD could not seal the message")]
    Aead,
}

/// Fresh random bytes from the operating system.
pub fn random_bytes<const N: usize>() -> Result<[u8; N], RandomError> {
    let mut b = [0u8; N];
    getrandom::getrandom(&mut b).map_err(|_| RandomError)?;
    Ok(b)
}

/// The handshake cipher (derived from the pre-shared key).
pub struct HandshakeCipher(XChaCha20Poly1305);

impl core::fmt::Debug for HandshakeCipher {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("HandshakeCipher(<redacted>)")
    }
}

impl HandshakeCipher {
    /// `header || nonce || sealed body || tag`.
    pub fn seal(&self, header: &Header, plain: &[u8]) -> Result<Vec<u8>, SealError> {
        self.seal_raw(&header.encode(), plain, random_bytes()?)
    }

    /// `seal` with a given nonce: for the worked example in the tests only (a handshake nonce must
    /// be fresh every time).
    #[cfg(test)]
    pub(crate) fn seal_with_nonce(
        &self,
        header: &Header,
        plain: &[u8],
        nonce: [u8; HANDSHAKE_NONCE_LEN],
    ) -> Result<Vec<u8>, SealError> {
        self.seal_raw(&header.encode(), plain, nonce)
    }

    /// `header || nonce || sealed body || tag` for any clear header (the operator stream's are
    /// its own), with a fresh nonce.
    pub fn seal_with_header(&self, header: &[u8], plain: &[u8]) -> Result<Vec<u8>, SealError> {
        self.seal_raw(header, plain, random_bytes()?)
    }

    fn seal_raw(&self, h: &[u8], plain: &[u8], nonce: [u8; HANDSHAKE_NONCE_LEN]) -> Result<Vec<u8>, SealError> {
        let mut out = Vec::with_capacity(h.len() + HANDSHAKE_NONCE_LEN + plain.len() + TAG_LEN);
        out.extend_from_slice(h);
        out.extend_from_slice(&nonce);
        let start = out.len();
        out.extend_from_slice(plain);
        let tag = self
            .0
            .encrypt_in_place_detached(XNonce::from_slice(&nonce), h, &mut out[start..])
            .map_err(|_| SealError::Aead)?;
        out.extend_from_slice(&tag);
        Ok(out)
    }

    /// The body of a handshake datagram whose clear header is its first `header_len` bytes, or
    /// `BadTag`.
    pub fn open_with_header(&self, datagram: &[u8], header_len: usize) -> Result<Vec<u8>, DropReason> {
        open_with(datagram, header_len, HANDSHAKE_NONCE_LEN, |h, nonce, body, tag| {
            self.0.decrypt_in_place_detached(XNonce::from_slice(nonce), h, body, Tag::from_slice(tag))
        })
    }

    /// The plaintext body of a handshake datagram, or `BadTag`.
    pub fn open(&self, datagram: &[u8]) -> Result<Vec<u8>, DropReason> {
        open_with(datagram, HEADER_LEN, HANDSHAKE_NONCE_LEN, |h, nonce, body, tag| {
            self.0.decrypt_in_place_detached(XNonce::from_slice(nonce), h, body, Tag::from_slice(tag))
        })
    }
}

fn open_with(
    datagram: &[u8],
    header_len: usize,
    nonce_len: usize,
    decrypt: impl FnOnce(&[u8], &[u8], &mut Vec<u8>, &[u8]) -> Result<(), chacha20poly1305::aead::Error>,
) -> Result<Vec<u8>, DropReason> {
    let min = header_len + nonce_len + TAG_LEN;
    if datagram.len() < min {
        return Err(DropReason::Truncated);
    }
    let (h, rest) = datagram.split_at(header_len);
    let (nonce, rest) = rest.split_at(nonce_len);
    let (body, tag) = rest.split_at(rest.len() - TAG_LEN);
    let mut body = body.to_vec();
    decrypt(h, nonce, &mut body, tag).map_err(|_| DropReason::BadTag)?;
    Ok(body)
}

/// An operator stream's AEAD (ChaCha20-Poly1305). Its 96-bit nonces are a direction label and
/// a sequence number: the sender's poses and sync replies count up from 1 under `"op>r"` (its
/// Confirm is 0), the receiver's Accept and syncs under `"r>op"`, so no nonce repeats under a
/// stream's key.
pub struct OperatorCipher(ChaCha20Poly1305);

impl core::fmt::Debug for OperatorCipher {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("OperatorCipher(<redacted>)")
    }
}

/// Which way an operator stream's datagram travels (its nonce's label).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OperatorDirection {
    /// The operator's sender to the teleop receiver.
    ToReceiver,
    /// The receiver back to the sender.
    ToSender,
}

impl OperatorCipher {
    fn nonce(dir: OperatorDirection, seq: u64) -> [u8; 12] {
        let mut n = [0u8; 12];
        n[..4].copy_from_slice(match dir {
            OperatorDirection::ToReceiver => b"op>r",
            OperatorDirection::ToSender => b"r>op",
        });
        n[4..].copy_from_slice(&seq.to_le_bytes());
        n
    }

    /// `header || sealed body || tag`, the header authenticated.
    pub fn seal(&self, dir: OperatorDirection, header: &[u8], seq: u64, plain: &[u8]) -> Result<Vec<u8>, SealError> {
        let mut out = Vec::with_capacity(header.len() + plain.len() + TAG_LEN);
        out.extend_from_slice(header);
        out.extend_from_slice(plain);
        let tag = self
            .0
            .encrypt_in_place_detached(Nonce::from_slice(&Self::nonce(dir, seq)), header, &mut out[header.len()..])
            .map_err(|_| SealError::Aead)?;
        out.extend_from_slice(&tag);
        Ok(out)
    }

    /// The body of a datagram whose first `header_len` bytes are its header, or `BadTag`.
    pub fn open(
        &self,
        dir: OperatorDirection,
        datagram: &[u8],
        header_len: usize,
        seq: u64,
    ) -> Result<Vec<u8>, DropReason> {
        open_with(datagram, header_len, 0, |h, _, body, tag| {
            self.0.decrypt_in_place_detached(Nonce::from_slice(&Self::nonce(dir, seq)), h, body, Tag::from_slice(tag))
        })
    }
}

/// Direction byte of the session nonce.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Device to twin.
    DeviceToTwin = 1,
    /// Twin to device.
    TwinToDevice = 2,
}

/// A session's two keys.
pub struct SessionKeys {
    d2t: ChaCha20Poly1305,
    t2d: ChaCha20Poly1305,
}

impl core::fmt::Debug for SessionKeys {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("SessionKeys(<redacted>)")
    }
}

fn session_nonce(dir: Direction, seq: u64) -> [u8; 12] {
    let mut n = [0u8; 12];
    n[..4].copy_from_slice(&(dir as u32).to_le_bytes());
    n[4..].copy_from_slice(&seq.to_le_bytes());
    n
}

impl SessionKeys {
    fn cipher(&self, dir: Direction) -> &ChaCha20Poly1305 {
        match dir {
            Direction::DeviceToTwin => &self.d2t,
            Direction::TwinToDevice => &self.t2d,
        }
    }

    /// `header || sealed body || tag` (the header's seq is the nonce).
    pub fn seal(&self, dir: Direction, header: &Header, plain: &[u8]) -> Result<Vec<u8>, SealError> {
        let h = header.encode();
        let mut out = Vec::with_capacity(HEADER_LEN + plain.len() + TAG_LEN);
        out.extend_from_slice(&h);
        out.extend_from_slice(plain);
        let nonce = session_nonce(dir, header.seq);
        let tag = self
            .cipher(dir)
            .encrypt_in_place_detached(Nonce::from_slice(&nonce), &h, &mut out[HEADER_LEN..])
            .map_err(|_| SealError::Aead)?;
        out.extend_from_slice(&tag);
        Ok(out)
    }

    /// The plaintext body of a session datagram whose header is `header`, or `BadTag`.
    pub fn open(&self, dir: Direction, header: &Header, datagram: &[u8]) -> Result<Vec<u8>, DropReason> {
        let nonce = session_nonce(dir, header.seq);
        let cipher = self.cipher(dir);
        open_with(datagram, HEADER_LEN, 0, |h, _, body, tag| {
            cipher.decrypt_in_place_detached(Nonce::from_slice(&nonce), h, body, Tag::from_slice(tag))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire::MsgType;

    #[test]
    fn a_session_datagram_opens_only_with_its_keys_direction_and_header() {
        let psk = Psk::from_bytes([1; 32]);
        let keys = psk.session(7, &[2; 32], &[3; 32]);
        let h = Header { kind: MsgType::Sample, session_id: 7, seq: 1 };
        let d = keys.seal(Direction::DeviceToTwin, &h, b"hello twin").expect("sealed");
        assert_eq!(d.len(), HEADER_LEN + 10 + TAG_LEN);
        assert_eq!(keys.open(Direction::DeviceToTwin, &h, &d).as_deref(), Ok(&b"hello twin"[..]));
        assert_eq!(keys.open(Direction::TwinToDevice, &h, &d), Err(DropReason::BadTag), "other direction");
        let other_session = psk.session(7, &[2; 32], &[4; 32]);
        assert_eq!(other_session.open(Direction::DeviceToTwin, &h, &d), Err(DropReason::BadTag));
        let wrong_key = Psk::from_bytes([9; 32]).session(7, &[2; 32], &[3; 32]);
        assert_eq!(wrong_key.open(Direction::DeviceToTwin, &h, &d), Err(DropReason::BadTag));
        // any flipped bit, header included, fails
        for i in 0..d.len() {
            let mut bad = d.clone();
            bad[i] ^= 0x10;
            let hb = Header::parse(&bad).unwrap_or(h);
            assert!(keys.open(Direction::DeviceToTwin, &hb, &bad).is_err(), "bit in byte {i}");
        }
    }

    #[test]
    fn handshakes_carry_fresh_nonces_and_need_the_key() {
        let hs = Psk::from_bytes([5; 32]).handshake();
        let h = Header { kind: MsgType::Hello, session_id: 1, seq: 0 };
        let a = hs.seal(&h, b"hi").expect("sealed");
        let b = hs.seal(&h, b"hi").expect("sealed");
        assert_ne!(a, b, "a fresh nonce each time");
        assert_eq!(hs.open(&a).as_deref(), Ok(&b"hi"[..]));
        assert_eq!(Psk::from_bytes([6; 32]).handshake().open(&a), Err(DropReason::BadTag));
        assert_eq!(format!("{:?}", Psk::from_bytes([5; 32])), "Psk(<redacted>)");
        let op = Psk::from_bytes([5; 32]).operator_handshake();
        assert_eq!(op.open(&a), Err(DropReason::BadTag), "the operator's handshake key is not the bridge's");
    }

    #[test]
    fn an_operator_stream_key_needs_both_sides_freshness() {
        let psk = Psk::from_bytes([5; 32]);
        let k = psk.operator_stream(9, &[1; 32], &[2; 40]);
        let d = k.seal(OperatorDirection::ToReceiver, b"head", 3, b"pose").expect("sealed");
        assert_eq!(k.open(OperatorDirection::ToReceiver, &d, 4, 3).as_deref(), Ok(&b"pose"[..]));
        assert!(k.open(OperatorDirection::ToSender, &d, 4, 3).is_err(), "the other direction's nonce");
        assert!(k.open(OperatorDirection::ToReceiver, &d, 4, 4).is_err(), "another sequence number");
        for other in [
            psk.operator_stream(9, &[1; 32], &[3; 40]),
            psk.operator_stream(9, &[4; 32], &[2; 40]),
            psk.operator_stream(8, &[1; 32], &[2; 40]),
        ] {
            assert_eq!(other.open(OperatorDirection::ToReceiver, &d, 4, 3), Err(DropReason::BadTag));
        }
    }
}
