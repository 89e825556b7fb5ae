//! Why a datagram was not accepted, and counters of it (per session where the session is known,
//! per endpoint otherwise).

use rt_core::link::DROP_REASON_NAMES;

/// Why a datagram was dropped. The order is that of [`DROP_REASON_NAMES`] (and of
/// `LinkStats::drops`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DropReason {
    /// Not this protocol, or another version of it (magic or version byte).
    WrongVersion = 0,
    /// Shorter than a header and a tag (or a handshake without its nonce).
    Truncated = 1,
    /// Longer than the datagram limit.
    Oversized = 2,
    /// No session for this address and session id.
    UnknownSession = 3,
    /// The authentication tag does not verify: wrong key, forged or corrupted.
    BadTag = 4,
    /// A sequence number already seen or older than the replay window (or a handshake seen
    /// before).
    Replayed = 5,
    /// A sample older than D_max once the clock offset is taken out.
    Stale = 6,
    /// Unknown message type, a message in the wrong direction, or an authenticated body with a
    /// field out of range.
    Malformed = 7,
}

impl DropReason {
    /// Every reason, in counter order.
    pub const ALL: [DropReason; 8] = [
        DropReason::WrongVersion,
        DropReason::Truncated,
        DropReason::Oversized,
        DropReason::UnknownSession,
        DropReason::BadTag,
        DropReason::Replayed,
        DropReason::Stale,
        DropReason::Malformed,
    ];

    /// Its name in summaries and logs.
    pub fn name(self) -> &'static str {
        DROP_REASON_NAMES[self as usize]
    }
}

/// Counters by reason.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct DropCounts(pub [u64; 8]);

impl DropCounts {
    /// Counts one.
    pub fn add(&mut self, r: DropReason) {
        self.0[r as usize] += 1;
    }

    /// The count of `r`.
    pub fn get(&self, r: DropReason) -> u64 {
        self.0[r as usize]
    }

    /// All of them.
    pub fn total(&self) -> u64 {
        self.0.iter().sum()
    }

    /// Adds another set.
    pub fn merge(&mut self, o: &DropCounts) {
        for (a, b) in self.0.iter_mut().zip(o.0) {
            *a += b;
        }
    }
}

impl serde::Serialize for DropCounts {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(8))?;
        for r in DropReason::ALL {
            m.serialize_entry(r.name(), &self.get(r))?;
        }
        m.end()
    }
}
