//! What a session costs on the wire, so the evaluation reports bytes per second beside the load:
//! the sizes of the bridge's datagrams (docs/protocol.md), checked against its real encoder by
//! the bridge's tests (`bridge::wire::example`), plus IPv4 and UDP headers, and the link's timers
//! at their defaults (`LinkTimers`).

/// A sealed sample datagram: 20-byte header, 58-byte body, 16-byte tag.
pub const SAMPLE_DATAGRAM_BYTES: u64 = 94;
/// A sealed feedback datagram with the four receive reports of the link before issue 35.
pub const FEEDBACK_DATAGRAM_BYTES: u64 = 105;
/// A sealed feedback datagram without its reports: header, as-of and count, tag.
pub const FEEDBACK_EMPTY_BYTES: u64 = 45;
/// One receive report of a segment of at most 8 samples (its arrival bits in one byte).
pub const REPORT_BYTES: u64 = 15;
/// A sealed heartbeat probe.
pub const PROBE_DATAGRAM_BYTES: u64 = 76;
/// The answer to a probe.
pub const PROBE_REPLY_DATAGRAM_BYTES: u64 = 96;
/// Heartbeat probes a second of the link before issue 35 (one every 20 ms).
pub const HEARTBEATS_PER_S: u64 = 50;
/// IPv4 (20) and UDP (8) headers per datagram.
pub const IP_UDP_HEADER_BYTES: u64 = 28;

/// The link's timers, in slots of 1 ms (the session file's `[link]` defaults).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LinkTimers {
    /// The twin's feedback interval: its reports held up to it, and one datagram at least per
    /// interval (`feedback-interval-ms`).
    pub feedback_interval_slots: u64,
    /// Reports in a feedback datagram: its new ones and those before them (`feedback-redundancy`).
    pub redundancy: u64,
    /// A probe and its answer this often (`clock-refresh-ms`).
    pub clock_refresh_slots: u64,
}

impl Default for LinkTimers {
    fn default() -> Self {
        Self { feedback_interval_slots: 100, redundancy: 2, clock_refresh_slots: 2000 }
    }
}

/// Bytes a second on the wire, both directions, IP and UDP headers included, of a session of
/// `slots` slots that sent `samples` samples and closed `closes` segments, on the link as it runs
/// by default: one feedback datagram per feedback interval (the closes within it together, or the
/// newest report again when there were none), each repeating `redundancy - 1` reports before
/// its new ones, and a probe with its answer per clock refresh. Not priced: the handshake and the
/// path's measurement at session start (once a session), the reports sent at once for a segment
/// that lost a sample (one datagram each, at most the losses), and reports asked for again.
pub fn bytes_per_s(samples: u64, closes: u64, slots: u64) -> f64 {
    link_bytes_per_s(samples, closes, slots, LinkTimers::default())
}

/// [`bytes_per_s`] with timers of one's own.
pub fn link_bytes_per_s(samples: u64, closes: u64, slots: u64, t: LinkTimers) -> f64 {
    let secs = slots.max(1) as f64 / 1000.0;
    let feedback = slots.div_ceil(t.feedback_interval_slots.max(1));
    let reports = closes + feedback * t.redundancy.saturating_sub(1).max(1);
    let probes = slots / t.clock_refresh_slots.max(1);
    let bytes = samples * (SAMPLE_DATAGRAM_BYTES + IP_UDP_HEADER_BYTES)
        + feedback * (FEEDBACK_EMPTY_BYTES + IP_UDP_HEADER_BYTES)
        + reports * REPORT_BYTES
        + probes * (PROBE_DATAGRAM_BYTES + PROBE_REPLY_DATAGRAM_BYTES + 2 * IP_UDP_HEADER_BYTES);
    bytes as f64 / secs
}

/// The price of the link before issue 35, which the evaluation files made before it carry: a
/// feedback datagram of four reports per closed segment, and a probe with its answer every
/// 20 ms.
pub fn per_close_bytes_per_s(samples: u64, closes: u64, slots: u64) -> f64 {
    let secs = slots.max(1) as f64 / 1000.0;
    let sample = (samples * (SAMPLE_DATAGRAM_BYTES + IP_UDP_HEADER_BYTES)) as f64;
    let feedback = (closes * (FEEDBACK_DATAGRAM_BYTES + IP_UDP_HEADER_BYTES)) as f64;
    let heartbeat =
        (HEARTBEATS_PER_S * (PROBE_DATAGRAM_BYTES + PROBE_REPLY_DATAGRAM_BYTES + 2 * IP_UDP_HEADER_BYTES)) as f64;
    (sample + feedback) / secs + heartbeat
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_link_before_issue_35_cost_what_its_datagrams_add_up_to() {
        // 1,000 samples and 1,000 closes a second: 122 + 133 bytes each, plus 50 x 228 bytes
        assert_eq!(per_close_bytes_per_s(10_000, 10_000, 10_000), 255_000.0 + 11_400.0);
        // silence still costs the heartbeat
        assert_eq!(per_close_bytes_per_s(0, 0, 5_000), 11_400.0);
        // the four reports of its feedback datagram
        assert_eq!(FEEDBACK_EMPTY_BYTES + 4 * REPORT_BYTES, FEEDBACK_DATAGRAM_BYTES);
    }

    #[test]
    fn the_link_of_today_costs_a_feedback_datagram_an_interval_whatever_closes() {
        // 10 s idle: 100 keepalives of 73 + 15 bytes, 5 probes and answers of 228
        assert_eq!(bytes_per_s(0, 0, 10_000), (100.0 * 88.0 + 5.0 * 228.0) / 10.0);
        // 8 samples and 8 closes a second (the deadband at 1/8 of the Baseline on star): the
        // closes ride on the ten datagrams a second that go anyway, 15 bytes a report
        let eight = bytes_per_s(80, 80, 10_000);
        assert_eq!(eight, (80.0 * 122.0 + 100.0 * 73.0 + 180.0 * 15.0 + 5.0 * 228.0) / 10.0);
        // a close a slot: the same ten datagrams carry a thousand reports a second
        let every = bytes_per_s(10_000, 10_000, 10_000);
        assert_eq!(every, (10_000.0 * 122.0 + 100.0 * 73.0 + 10_100.0 * 15.0 + 5.0 * 228.0) / 10.0);
        assert!(every < per_close_bytes_per_s(10_000, 10_000, 10_000));
    }
}
