//! The link's datagrams and bytes by kind, both ways, and the rates the summaries report: what
//! the link costs beside what it carries. The kinds are rt-core's ([`TRAFFIC_KIND_NAMES`]), so
//! the device's summary, its link statistics (and the recording of them) and the twin's counters
//! name them alike; the wire bytes add the IPv4 and UDP headers to each datagram's payload.

use super::MsgType;
use rt_core::link::{IP_UDP_HEADER_BYTES, TRAFFIC_KIND_NAMES};
use std::collections::BTreeMap;

/// Kinds counted.
pub const KINDS: usize = TRAFFIC_KIND_NAMES.len();

/// The index of a message type's kind in [`TRAFFIC_KIND_NAMES`].
pub fn kind_index(t: MsgType) -> usize {
    match t {
        MsgType::Sample => 0,
        MsgType::Feedback | MsgType::Prediction => 1,
        MsgType::Probe | MsgType::ProbeReply => 2,
        MsgType::Hello | MsgType::Challenge | MsgType::HelloAck => 3,
        MsgType::ReportRequest => 4,
        MsgType::Close => 5,
    }
}

/// Datagrams and their UDP payload bytes, by kind, one way.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Traffic {
    /// Datagrams, by kind.
    pub datagrams: [u64; KINDS],
    /// UDP payload bytes, by kind.
    pub bytes: [u64; KINDS],
}

impl Traffic {
    /// One datagram of type `t`, `len` payload bytes.
    pub fn add(&mut self, t: MsgType, len: usize) {
        let i = kind_index(t);
        self.datagrams[i] += 1;
        self.bytes[i] += len as u64;
    }

    /// One datagram as it goes out, its type read from its header (every datagram an endpoint
    /// sends has one).
    pub fn add_datagram(&mut self, d: &[u8]) {
        if let Some(t) = d.get(3).and_then(|&b| MsgType::try_from(b).ok()) {
            self.add(t, d.len());
        }
    }

    /// Bytes on the wire of kind `i`: payload and IP/UDP headers.
    pub fn wire_bytes(&self, i: usize) -> u64 {
        self.bytes[i] + self.datagrams[i] * IP_UDP_HEADER_BYTES
    }

    /// Datagrams of every kind.
    pub fn total_datagrams(&self) -> u64 {
        self.datagrams.iter().sum()
    }

    /// Wire bytes of every kind.
    pub fn total_wire_bytes(&self) -> u64 {
        (0..KINDS).map(|i| self.wire_bytes(i)).sum()
    }
}

impl serde::Serialize for Traffic {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(KINDS))?;
        for (i, name) in TRAFFIC_KIND_NAMES.iter().enumerate() {
            let v = serde_json::json!({
                "datagrams": self.datagrams[i], "bytes": self.bytes[i], "wire_bytes": self.wire_bytes(i)
            });
            m.serialize_entry(name, &v)?;
        }
        m.end()
    }
}

/// What the link cost a second, both ways, IP and UDP headers included.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct TrafficRates {
    /// Over how long, s.
    pub seconds: f64,
    /// Bytes a second on the wire, both ways, every kind.
    pub wire_bytes_per_s: f64,
    /// Of which the samples'.
    pub sample_wire_bytes_per_s: f64,
    /// Bytes a second by kind, both ways.
    pub wire_bytes_per_s_by_kind: BTreeMap<&'static str, f64>,
    /// Datagrams a second by kind, both ways, and their `total`.
    pub datagrams_per_s: BTreeMap<&'static str, f64>,
    /// The counts sent.
    pub sent: Traffic,
    /// The counts received (and accepted).
    pub received: Traffic,
}

impl TrafficRates {
    /// The rates of `sent` and `received` over `seconds`.
    pub fn new(sent: Traffic, received: Traffic, seconds: f64) -> Self {
        let per_s = |x: u64| if seconds > 0.0 { x as f64 / seconds } else { 0.0 };
        let mut by_kind = BTreeMap::new();
        let mut datagrams = BTreeMap::new();
        for (i, name) in TRAFFIC_KIND_NAMES.iter().enumerate() {
            by_kind.insert(*name, per_s(sent.wire_bytes(i) + received.wire_bytes(i)));
            datagrams.insert(*name, per_s(sent.datagrams[i] + received.datagrams[i]));
        }
        datagrams.insert("total", per_s(sent.total_datagrams() + received.total_datagrams()));
        Self {
            seconds,
            wire_bytes_per_s: per_s(sent.total_wire_bytes() + received.total_wire_bytes()),
            sample_wire_bytes_per_s: per_s(sent.wire_bytes(0) + received.wire_bytes(0)),
            wire_bytes_per_s_by_kind: by_kind,
            datagrams_per_s: datagrams,
            sent,
            received,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_type_has_a_kind_and_the_rates_add_up_both_ways() {
        let mut sent = Traffic::default();
        let mut received = Traffic::default();
        for t in 1..=10u8 {
            let t = MsgType::try_from(t).expect("a type");
            assert!(!TRAFFIC_KIND_NAMES[kind_index(t)].is_empty());
        }
        // 8 samples of 94 bytes and 10 feedback datagrams of 60 in 2 s; one probe and its answer
        for _ in 0..8 {
            sent.add(MsgType::Sample, 94);
        }
        for _ in 0..10 {
            received.add(MsgType::Feedback, 60);
        }
        sent.add(MsgType::Probe, 76);
        received.add(MsgType::ProbeReply, 96);
        let r = TrafficRates::new(sent, received, 2.0);
        assert_eq!(r.sample_wire_bytes_per_s, 8.0 * 122.0 / 2.0);
        assert_eq!(r.wire_bytes_per_s_by_kind["feedback"], 10.0 * 88.0 / 2.0);
        assert_eq!(r.wire_bytes_per_s_by_kind["heartbeat"], (104.0 + 124.0) / 2.0);
        assert_eq!(r.wire_bytes_per_s, (8.0 * 122.0 + 10.0 * 88.0 + 228.0) / 2.0);
        assert_eq!(r.datagrams_per_s["total"], 20.0 / 2.0);
        assert_eq!(r.datagrams_per_s["sample"], 4.0);
        // a datagram's kind is read from its header
        let mut t = Traffic::default();
        t.add_datagram(&[b'T', b'S', 2, MsgType::Close as u8, 0]);
        t.add_datagram(b"TS");
        assert_eq!((t.datagrams[5], t.bytes[5], t.total_datagrams()), (1, 5, 1));
    }
}
