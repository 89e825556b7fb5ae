//! The worked example of docs/protocol.md, byte for byte: a session opened with a known key
//! and nonces, one sample, and one feedback datagram. The test fails if the protocol changes
//! without the document.

use crate::crypto::{Direction, Psk};
use crate::wire::{Body, Feedback, FeedbackMode, Header, Hello, MsgType, Report, Sample};
use core::f32::consts::{FRAC_PI_2, FRAC_PI_4};

/// The example's pre-shared key: bytes 0x00..=0x1f.
pub fn key() -> Psk {
    Psk::from_bytes(core::array::from_fn(|i| i as u8))
}

/// The example's session id.
pub const SESSION: u64 = 0x0123_4567_89ab_cdef;

fn hex(b: &[u8]) -> String {
    b.chunks(16)
        .map(|l| l.iter().map(|x| format!("{x:02x}")).collect::<Vec<_>>().join(" "))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The example's datagrams, as hex lines: (name, plaintext, datagram).
pub fn datagrams() -> Vec<(&'static str, String, String)> {
    let psk = key();
    let hello = Body::Hello(Hello {
        device_nonce: [0x11; 32],
        device_time_ns: 1_000_000_000,
        feedback: FeedbackMode::Report,
        redundancy: 2,
        cookie: [0; crate::cookie::COOKIE_LEN],
        feedback_interval_ms: 100,
    });
    let hello_h = Header { kind: MsgType::Hello, session_id: SESSION, seq: 0 };
    let hello_d = psk.handshake().seal_with_nonce(&hello_h, &hello.encode(), [0x33; 24]).expect("sealed");
    let keys = psk.session(SESSION, &[0x11; 32], &[0x22; 32]);
    let sample = Body::Sample(Sample {
        slot: 5_000_123,
        stamp_ns: 5_000_123_000_000,
        segment_id: 42,
        w: 70,
        n: 2,
        index: 1,
        d_max_us: 53_000,
        q: [0.0, -FRAC_PI_4, 0.0, -3.0 * FRAC_PI_4, 0.0, FRAC_PI_2, FRAC_PI_4],
    });
    let sample_h = Header { kind: MsgType::Sample, session_id: SESSION, seq: 1 };
    let sample_d = keys.seal(Direction::DeviceToTwin, &sample_h, &sample.encode()).expect("sealed");
    let mut arrived = [0u64; 16];
    arrived[0] = 0b11;
    let feedback = Body::Feedback(Feedback {
        as_of_slot: 5_000_212,
        reports: vec![Report {
            segment_id: 42,
            effective_delta: 88,
            n: 2,
            arrived,
            mean_delay_10us: 5_004,
            max_delay_10us: 5_007,
        }],
    });
    let feedback_h = Header { kind: MsgType::Feedback, session_id: SESSION, seq: 1 };
    let feedback_d = keys.seal(Direction::TwinToDevice, &feedback_h, &feedback.encode()).expect("sealed");
    vec![
        ("hello", hex(&hello.encode()), hex(&hello_d)),
        ("sample", hex(&sample.encode()), hex(&sample_d)),
        ("feedback", hex(&feedback.encode()), hex(&feedback_d)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `cargo test -p bridge worked_example -- --nocapture` prints what docs/protocol.md shows.
    #[test]
    fn worked_example() {
        let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/protocol.md"))
            .expect("docs/protocol.md");
        for (name, plain, datagram) in datagrams() {
            println!("{name} plaintext:\n{plain}\n{name} datagram:\n{datagram}\n");
        }
        for (name, plain, datagram) in datagrams() {
            assert!(doc.contains(&plain), "docs/protocol.md lacks the {name} plaintext:\n{plain}");
            assert!(doc.contains(&datagram), "docs/protocol.md lacks the {name} datagram:\n{datagram}");
        }
        // and it opens: the twin's side of the example
        let keys = key().session(SESSION, &[0x11; 32], &[0x22; 32]);
        let d = datagrams();
        let bytes: Vec<u8> = d[1].2.split_whitespace().filter_map(|h| u8::from_str_radix(h, 16).ok()).collect();
        let h = Header::parse(&bytes).expect("header");
        let plain = keys.open(Direction::DeviceToTwin, &h, &bytes).expect("opens");
        assert!(matches!(Body::decode(h.kind, &plain), Ok(Body::Sample(s)) if s.segment_id == 42));
    }

    /// The sizes the evaluation prices a session with (`codesign::wire_cost`) are the
    /// real encoder's.
    #[test]
    fn the_evaluations_datagram_sizes_are_the_encoders() {
        use crate::wire::{Probe, ProbeReply};
        use codesign::wire_cost as cost;
        let keys = key().session(SESSION, &[0x11; 32], &[0x22; 32]);
        let sealed = |dir: Direction, kind: MsgType, body: &Body| {
            keys.seal(dir, &Header { kind, session_id: SESSION, seq: 9 }, &body.encode()).map_or(0, |d| d.len() as u64)
        };
        let d = datagrams();
        let sample_len = d[1].2.split_whitespace().count() as u64;
        assert_eq!(sample_len, cost::SAMPLE_DATAGRAM_BYTES);
        let report =
            Report { segment_id: 1, effective_delta: 1, n: 2, arrived: [0; 16], mean_delay_10us: 1, max_delay_10us: 1 };
        let four = Body::Feedback(Feedback { as_of_slot: 9, reports: vec![report; 4] });
        assert_eq!(sealed(Direction::TwinToDevice, MsgType::Feedback, &four), cost::FEEDBACK_DATAGRAM_BYTES);
        let none = Body::Feedback(Feedback { as_of_slot: 9, reports: Vec::new() });
        assert_eq!(sealed(Direction::TwinToDevice, MsgType::Feedback, &none), cost::FEEDBACK_EMPTY_BYTES);
        let one = Body::Feedback(Feedback { as_of_slot: 9, reports: vec![report] });
        assert_eq!(
            sealed(Direction::TwinToDevice, MsgType::Feedback, &one),
            cost::FEEDBACK_EMPTY_BYTES + cost::REPORT_BYTES
        );
        let probe =
            Body::Probe(Probe { probe_id: 1, t1_ns: 2, offset_ns: 3, slot_ref: 4, stamp_ref_ns: 5, d_max_us: 6 });
        assert_eq!(sealed(Direction::DeviceToTwin, MsgType::Probe, &probe), cost::PROBE_DATAGRAM_BYTES);
        let reply = Body::ProbeReply(ProbeReply {
            probe_id: 1,
            t1_ns: 2,
            t2_ns: 3,
            t3_ns: 4,
            as_of_slot: 5,
            accepted: 6,
            stale: 7,
            duplicates: 8,
            next_report_id: 9,
        });
        assert_eq!(sealed(Direction::TwinToDevice, MsgType::ProbeReply, &reply), cost::PROBE_REPLY_DATAGRAM_BYTES);
    }
}
