//! The pose stream from the twin endpoint to local viewers (Unity, the browser page, Foxglove,
//! tests): one UDP datagram per session per pose, little-endian, 160 bytes. Meant for viewers on
//! the twin's own host (loopback by default), so it is not encrypted.
//!
//! | offset | size | field |
//! |---:|---:|---|
//! | 0 | 4 | magic `TSPV` |
//! | 4 | 1 | version (1) |
//! | 5 | 1 | flags: bit 0 the shown pose is valid, bit 1 the ghost is valid |
//! | 6 | 2 | reserved, 0 |
//! | 8 | 8 | session id |
//! | 16 | 8 | slot of the shown pose (the device's slot now, 1 ms each) |
//! | 24 | 8 | twin clock when sent, ns |
//! | 32 | 56 | shown joint angles q1..q7, rad, f64 |
//! | 88 | 8 | slot of the ghost (the newest reading received) |
//! | 96 | 56 | ghost joint angles q1..q7, rad, f64 |
//! | 152 | 8 | samples accepted in the session so far |

use crate::wire::bytes::{Reader, Writer};

/// The stream's magic.
pub const MAGIC: [u8; 4] = *b"TSPV";
/// Bytes per pose datagram.
pub const POSE_LEN: usize = 160;

/// One pose of one session.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// The session.
    pub session_id: u64,
    /// The slot shown.
    pub slot: u64,
    /// Twin clock, ns.
    pub twin_time_ns: u64,
    /// What the twin shows (its prediction of the arm now), rad; `None` before its first close.
    pub shown: Option<[f64; 7]>,
    /// The newest reading received and its slot (the true arm, one delay ago).
    pub ghost: Option<(u64, [f64; 7])>,
    /// Samples accepted so far.
    pub samples_accepted: u64,
}

impl Pose {
    /// The datagram.
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(POSE_LEN);
        let flags = u8::from(self.shown.is_some()) | (u8::from(self.ghost.is_some()) << 1);
        w.bytes(&MAGIC).u8(1).u8(flags).u16(0).u64(self.session_id).u64(self.slot).u64(self.twin_time_ns);
        for v in self.shown.unwrap_or([0.0; 7]) {
            w.f64(v);
        }
        let (gs, gq) = self.ghost.unwrap_or((0, [0.0; 7]));
        w.u64(gs);
        for v in gq {
            w.f64(v);
        }
        w.u64(self.samples_accepted);
        w.buf
    }

    /// Parses a datagram; `None` if it is not a pose of this version.
    pub fn decode(d: &[u8]) -> Option<Pose> {
        if d.len() != POSE_LEN {
            return None;
        }
        let mut r = Reader::new(d);
        if r.bytes::<4>().ok()? != MAGIC || r.u8().ok()? != 1 {
            return None;
        }
        let flags = r.u8().ok()?;
        r.u16().ok()?;
        let (session_id, slot, twin_time_ns) = (r.u64().ok()?, r.u64().ok()?, r.u64().ok()?);
        let mut shown = [0.0; 7];
        for v in &mut shown {
            *v = r.f64().ok()?;
        }
        let gs = r.u64().ok()?;
        let mut gq = [0.0; 7];
        for v in &mut gq {
            *v = r.f64().ok()?;
        }
        let samples_accepted = r.u64().ok()?;
        Some(Pose {
            session_id,
            slot,
            twin_time_ns,
            shown: (flags & 1 != 0).then_some(shown),
            ghost: (flags & 2 != 0).then_some((gs, gq)),
            samples_accepted,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pose_round_trips_bit_for_bit() {
        let p = Pose {
            session_id: 42,
            slot: 1000,
            twin_time_ns: 5,
            shown: Some([0.1, 0.2, 0.3, -1.0, 0.0, 1.5, 0.7]),
            ghost: Some((950, [0.1 + 0.2; 7])),
            samples_accepted: 12,
        };
        let d = p.encode();
        assert_eq!(d.len(), POSE_LEN);
        assert_eq!(Pose::decode(&d), Some(p));
        assert_eq!(Pose::decode(&d[..100]), None);
        let none = Pose { shown: None, ghost: None, ..p };
        assert_eq!(Pose::decode(&none.encode()), Some(none));
    }

    /// The `pose_stream` fuzzer's seed: a real pose datagram.
    #[test]
    fn the_fuzz_seed_is_a_real_pose() {
        let p = Pose {
            session_id: 42,
            slot: 1000,
            twin_time_ns: 5,
            shown: Some([0.1, 0.2, 0.3, -1.0, 0.0, 1.5, 0.7]),
            ghost: Some((950, [0.3; 7])),
            samples_accepted: 12,
        };
        crate::fuzz_seeds::check("pose_stream/pose", &p.encode());
    }
}
