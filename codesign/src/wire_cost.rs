//! What a session costs on the wire, so the evaluation reports bytes per second beside the load:
//! the sizes of the bridge's datagrams (docs/protocol.md), checked against its real encoder by
//! the bridge's tests (`bridge::wire::example`), plus IPv4 and UDP headers.

/// A sealed sample datagram: 20-byte header, 58-byte body, 16-byte tag.
pub const SAMPLE_DATAGRAM_BYTES: u64 = 94;
/// A sealed feedback datagram with the default four receive reports (one per closed segment).
pub const FEEDBACK_DATAGRAM_BYTES: u64 = 105;
/// A sealed heartbeat probe.
pub const PROBE_DATAGRAM_BYTES: u64 = 76;
/// The answer to a probe.
pub const PROBE_REPLY_DATAGRAM_BYTES: u64 = 96;
/// Heartbeat probes a second (one every 20 ms).
pub const HEARTBEATS_PER_S: u64 = 50;
/// IPv4 (20) and UDP (8) headers per datagram.
pub const IP_UDP_HEADER_BYTES: u64 = 28;

/// Bytes a second on the wire, both directions, IP and UDP headers included: `samples` sample
/// datagrams and `closes` feedback datagrams (receive reports, one per closed segment) over
/// `slots` slots of 1 ms, plus the heartbeat.
pub fn bytes_per_s(samples: u64, closes: u64, slots: u64) -> f64 {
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
    fn every_sample_at_1_khz_with_a_close_each_costs_what_the_datagrams_add_up_to() {
        // 1,000 samples and 1,000 closes a second: 122 + 133 bytes each, plus 50 x 228 bytes
        assert_eq!(bytes_per_s(10_000, 10_000, 10_000), 255_000.0 + 11_400.0);
        // silence still costs the heartbeat
        assert_eq!(bytes_per_s(0, 0, 5_000), 11_400.0);
    }
}
