use super::*;
use crate::crypto::{Direction, SessionKeys};
use crate::wire::{FeedbackMode, Hello, Probe, Sample};

fn settings() -> TwinSettings {
    TwinSettings {
        listen: ([127, 0, 0, 1], 0).into(),
        twin: TwinConfig::default(),
        viewers: Vec::new(),
        pose_period: Duration::from_millis(10),
        max_sessions: 4,
        session_timeout: Duration::from_millis(500),
        duration: None,
        arrivals_prefix: None,
        http: None,
        http_origins: Vec::new(),
    }
}

/// A session opened with the key, as a device opens it: its keys and the device's socket.
fn open_session<P: Predictor, F: Fn() -> P>(
    ep: &mut TwinEndpoint<P, F>,
    psk: &Psk,
    now: u64,
) -> (SessionKeys, UdpSocket) {
    open_session_with(ep, psk, now, 1, 0)
}

fn open_session_with<P: Predictor, F: Fn() -> P>(
    ep: &mut TwinEndpoint<P, F>,
    psk: &Psk,
    now: u64,
    redundancy: u8,
    feedback_interval_ms: u16,
) -> (SessionKeys, UdpSocket) {
    let device = UdpSocket::bind("127.0.0.1:0").expect("device socket");
    device.set_read_timeout(Some(Duration::from_secs(2))).expect("timeout");
    let nonce = [3u8; 32];
    let mut buf = [0u8; 2048];
    let mut cookie = [0u8; crate::cookie::COOKIE_LEN];
    let from = device.local_addr().expect("addr");
    // the first Hello earns a challenge, the second (its cookie back) the session
    for round in 0..2 {
        let hello = Body::Hello(Hello {
            device_nonce: nonce,
            device_time_ns: now,
            feedback: FeedbackMode::Report,
            redundancy,
            cookie,
            feedback_interval_ms,
        });
        let d = psk
            .handshake()
            .seal(&Header { kind: MsgType::Hello, session_id: 0x5eed, seq: 0 }, &hello.encode())
            .expect("seal");
        ep.on_datagram(&d, from, now);
        let n = device.recv(&mut buf).expect("the twin answers the Hello");
        assert!(n <= d.len(), "answered with more than was asked");
        let plain = psk.handshake().open(&buf[..n]).expect("sealed under the key");
        let kind = Header::parse(&buf[..n]).expect("a header").kind;
        match (round, Body::decode(kind, &plain)) {
            (0, Ok(Body::Challenge(c))) => cookie = c.cookie,
            (1, Ok(Body::HelloAck(a))) => return (psk.session(0x5eed, &nonce, &a.twin_nonce), device),
            (r, other) => panic!("round {r}: {other:?}"),
        }
    }
    unreachable!("the second round returns")
}

/// Security review (2026-12-23): a Hello captured and replayed after the twin restarted
/// opened a full session (about 0.45 MB, up to 256 of them) and was answered with a reply
/// 1.3 times its size. Now a Hello without a cookie of this twin's keeps nothing and is
/// answered with less than it is.
#[test]
fn regression_replayed_hellos_after_a_restart_allocate_nothing_and_get_less_than_they_are() {
    let psk = Psk::from_bytes([7; 32]);
    let mk = || {
        TwinEndpoint::bind(settings(), Psk::from_bytes([7; 32]), codesign::predict::KalmanCa::default).expect("bind")
    };
    let mut first = mk();
    let (device, now) = (UdpSocket::bind("127.0.0.1:0").expect("socket"), 1_000_000_000);
    device.set_read_timeout(Some(Duration::from_secs(2))).expect("timeout");
    let from = device.local_addr().expect("addr");
    // a real handshake, captured: both Hellos
    let mut captured = Vec::new();
    let mut cookie = [0u8; crate::cookie::COOKIE_LEN];
    let mut buf = [0u8; 2048];
    for _ in 0..2 {
        let hello = Body::Hello(Hello {
            device_nonce: [4; 32],
            device_time_ns: now,
            feedback: FeedbackMode::Report,
            redundancy: 1,
            cookie,
            feedback_interval_ms: 0,
        });
        let d = psk.handshake().seal(&Header { kind: MsgType::Hello, session_id: 9, seq: 0 }, &hello.encode());
        let d = d.expect("seal");
        first.on_datagram(&d, from, now);
        captured.push(d);
        let n = device.recv(&mut buf).expect("answer");
        if let Ok(Body::Challenge(c)) =
            Body::decode(MsgType::Challenge, &psk.handshake().open(&buf[..n]).expect("sealed"))
        {
            cookie = c.cookie;
        }
    }
    assert_eq!(first.session_count(), 1);
    // the twin restarts; the capture is replayed, many times, from the device's address
    let mut restarted = mk();
    let (mut bytes_in, mut bytes_out) = (0usize, 0usize);
    // the twin answers (if at all) before on_datagram returns: what it sent is already queued
    device.set_nonblocking(true).expect("non-blocking");
    for k in 0..200 {
        let d = &captured[k % 2];
        bytes_in += d.len();
        restarted.on_datagram(d, from, now + k as u64 * 1_000_000);
        while let Ok(n) = device.recv(&mut buf) {
            bytes_out += n;
        }
    }
    assert_eq!(restarted.session_count(), 0, "no session for a replay");
    let sum = restarted.summary(1.0);
    assert_eq!(sum.sessions_opened, 0);
    assert_eq!(sum.challenges, 200, "each answered statelessly");
    assert!(bytes_out < bytes_in, "{bytes_out} bytes out for {bytes_in} in");
}

/// The twin_endpoint fuzz target's find (2026-12-18, in 15 s from its seeds): a probe from a
/// device with the key whose clock offset is near i64's limit overflowed the twin's slot
/// clock (`now - offset`) on its next tick. Every device-clock difference now saturates, and a
/// sample the offset makes older than D_max is dropped as stale and counted.
#[test]
fn regression_a_probe_with_a_wild_clock_offset_is_ridden_out_not_a_panic() {
    let psk = Psk::from_bytes([7; 32]);
    let mut ep =
        TwinEndpoint::bind(settings(), Psk::from_bytes([7; 32]), codesign::predict::KalmanCa::default).expect("bind");
    let mut now: u64 = 1_000_000_000;
    let (keys, device) = open_session(&mut ep, &psk, now);
    let from = device.local_addr().expect("addr");
    let mut log = |_: &str| {};
    let mut seq = 0;
    let mut send = |ep: &mut TwinEndpoint<_, _>, body: Body, now: u64| {
        seq += 1;
        let d = keys
            .seal(Direction::DeviceToTwin, &Header { kind: body.kind(), session_id: 0x5eed, seq }, &body.encode())
            .expect("seal");
        ep.on_datagram(&d, from, now);
    };
    for offset_ns in [i64::MIN, i64::MAX, -1] {
        let probe = Probe { probe_id: 1, t1_ns: now, offset_ns, slot_ref: 5, stamp_ref_ns: u64::MAX, d_max_us: 50_000 };
        send(&mut ep, Body::Probe(probe), now);
        now += 10_000_000;
        ep.tick(now, &mut log);
        let sample =
            Sample { slot: 40, stamp_ns: 1, segment_id: 0, w: 50, n: 2, index: 0, d_max_us: 50_000, q: [0.1; 7] };
        send(&mut ep, Body::Sample(sample), now);
        ep.tick(now + 1_000_000, &mut log);
    }
    let sum = ep.summary(1.0);
    assert_eq!(sum.sessions_opened, 1);
    // the offset is the device's word: i64::MIN puts the sample 2^63 ns in the past (stale),
    // i64::MAX in the future (taken), -1 one second in the past (stale at a D_max of 50 ms)
    assert_eq!(sum.drops_total.get(DropReason::Stale), 2, "{:?}", sum.drops_total);
}

/// The same class, found by CI's 10 s smoke of `twin_endpoint` after the fix above: the
/// endpoint times a segment closed by a sample from the sample's device stamp to the
/// feedback sent (`sent - offset - stamp`), and that difference overflowed under a wild
/// offset and stamp. It now goes through the same saturating `device_ns_since`.
#[test]
fn regression_a_segment_closed_under_a_wild_clock_offset_is_timed_not_a_panic() {
    let psk = Psk::from_bytes([7; 32]);
    let mut ep =
        TwinEndpoint::bind(settings(), Psk::from_bytes([7; 32]), codesign::predict::KalmanCa::default).expect("bind");
    let now: u64 = 1_000_000_000;
    let (keys, device) = open_session(&mut ep, &psk, now);
    let from = device.local_addr().expect("addr");
    let mut log = |_: &str| {};
    let bodies = [
        Body::Probe(Probe {
            probe_id: 1,
            t1_ns: now,
            offset_ns: i64::MAX,
            slot_ref: 0,
            stamp_ref_ns: 0,
            d_max_us: 50_000,
        }),
        // both samples of a segment, stamped 2^62 ns: "from the future" under that offset,
        // so taken, and the second closes the segment in its own pass
        Body::Sample(Sample {
            slot: 40,
            stamp_ns: 1 << 62,
            segment_id: 0,
            w: 50,
            n: 2,
            index: 0,
            d_max_us: 50_000,
            q: [0.1; 7],
        }),
        Body::Sample(Sample {
            slot: 65,
            stamp_ns: 1 << 62,
            segment_id: 0,
            w: 50,
            n: 2,
            index: 1,
            d_max_us: 50_000,
            q: [0.1; 7],
        }),
    ];
    for (seq, body) in bodies.into_iter().enumerate() {
        let h = Header { kind: body.kind(), session_id: 0x5eed, seq: seq as u64 + 1 };
        ep.on_datagram(&keys.seal(Direction::DeviceToTwin, &h, &body.encode()).expect("seal"), from, now);
        ep.tick(now, &mut log);
    }
    let sum = ep.summary(1.0);
    assert_eq!(sum.drops_total.get(DropReason::Stale), 0, "{:?}", sum.drops_total);
    assert_eq!(
        sum.sample_to_feedback_us.count, 1,
        "the close was timed once, saturated: {:?}",
        sum.sample_to_feedback_us
    );
}

/// Every report a device is sent, as (datagrams, the segment ids of each).
fn feedback_received(device: &UdpSocket, keys: &SessionKeys) -> Vec<Vec<u32>> {
    feedback_with_as_of(device, keys).into_iter().map(|(ids, _)| ids).collect()
}

/// [`feedback_received`], each datagram with its as-of.
fn feedback_with_as_of(device: &UdpSocket, keys: &SessionKeys) -> Vec<(Vec<u32>, u64)> {
    device.set_nonblocking(true).expect("nonblocking");
    let mut buf = [0u8; 2048];
    let mut got = Vec::new();
    while let Ok(n) = device.recv(&mut buf) {
        let h = Header::parse(&buf[..n]).expect("a header");
        let plain = keys.open(Direction::TwinToDevice, &h, &buf[..n]).expect("sealed under the session");
        if let Ok(Body::Feedback(f)) = Body::decode(h.kind, &plain) {
            got.push((f.reports.iter().map(|r| r.segment_id).collect(), f.as_of_slot));
        }
    }
    got
}

/// The segment ids the datagrams reported, each once, in order.
fn reported_ids(got: &[Vec<u32>]) -> Vec<u32> {
    let mut ids: Vec<u32> = got.iter().flatten().copied().collect();
    ids.sort_unstable();
    ids.dedup();
    ids
}

/// Many segments closing in one pass (here a sample 200 segments ahead: a partition's end
/// looks the same) are reported in as few datagrams as hold them, not one each; a single
/// close is one datagram repeating the reports before it, as always.
#[test]
fn many_closes_in_one_pass_are_reported_in_few_datagrams_and_every_one_is_reported() {
    let psk = Psk::from_bytes([7; 32]);
    let s = TwinSettings { session_timeout: Duration::from_secs(60), ..settings() };
    let mut ep = TwinEndpoint::bind(s, Psk::from_bytes([7; 32]), codesign::predict::KalmanCa::default).expect("bind");
    let t0: u64 = 1_000_000_000;
    let (keys, device) = open_session_with(&mut ep, &psk, t0, 4, 0);
    let from = device.local_addr().expect("addr");
    let mut seq = 0;
    let mut send = |ep: &mut TwinEndpoint<_, _>, body: Body, now: u64| {
        seq += 1;
        let h = Header { kind: body.kind(), session_id: 0x5eed, seq };
        ep.on_datagram(&keys.seal(Direction::DeviceToTwin, &h, &body.encode()).expect("seal"), from, now);
    };
    // slot 0 is t0 on both clocks; segments of W = 50, n = 2 from slot 40 on
    let probe = Probe { probe_id: 1, t1_ns: t0, offset_ns: 0, slot_ref: 0, stamp_ref_ns: t0, d_max_us: 50_000 };
    send(&mut ep, Body::Probe(probe), t0);
    let sample = |segment_id: u32, index: u16| {
        let slot = 40 + 50 * u64::from(segment_id) + 25 * u64::from(index);
        let stamp_ns = t0 + slot * 1_000_000;
        (Sample { slot, stamp_ns, segment_id, w: 50, n: 2, index, d_max_us: 50_000, q: [0.1; 7] }, stamp_ns)
    };
    let (s0, at) = sample(0, 0);
    send(&mut ep, Body::Sample(s0), at);
    // segment 200's first sample: segment 0 closes (its deadline is past), the ones between
    // wait for 200 to close
    let (s200, at) = sample(200, 0);
    send(&mut ep, Body::Sample(s200), at + 1_000_000);
    assert_eq!(feedback_received(&device, &keys), vec![vec![0]]);
    // its second sample completes it: segments 1 to 200 close in this one pass
    let (s200b, at) = sample(200, 1);
    send(&mut ep, Body::Sample(s200b), at + 1_000_000);
    let (got, as_of): (Vec<Vec<u32>>, Vec<u64>) = feedback_with_as_of(&device, &keys).into_iter().unzip();
    // the device may hand a datagram's reports to the agent before the next datagram comes:
    // only the pass's last says how far the closes are all reported
    assert!(as_of[..as_of.len() - 1].iter().all(|&a| a == 0), "{as_of:?}");
    assert!(as_of.last().is_some_and(|&a| a > 40 + 50 * 200), "{as_of:?}");
    let ids = reported_ids(&got);
    assert_eq!(ids, (0..=200).collect::<Vec<u32>>(), "every closed segment is reported");
    // sent 61 new at a time with the 3 before them (the first time there is 1 before), the
    // last 17 with their 3
    assert_eq!(got.iter().map(Vec::len).collect::<Vec<_>>(), vec![62, 64, 64, 20], "{got:?}");
    // segment 201 alone: one datagram, the last four reports
    for i in 0..2 {
        let (s, at) = sample(201, i);
        send(&mut ep, Body::Sample(s), at + 1_000_000);
    }
    assert_eq!(feedback_received(&device, &keys), vec![vec![198, 199, 200, 201]]);
    // more closes in one pass than the twin keeps reports for (4096): each still reported
    for i in 0..2 {
        let (s, at) = sample(5201, i);
        send(&mut ep, Body::Sample(s), at + 1_000_000);
    }
    let got = feedback_received(&device, &keys);
    let ids = reported_ids(&got);
    assert_eq!(ids, (199..=5201).collect::<Vec<u32>>(), "every closed segment is reported");
    assert!(got.len() <= 5000usize.div_ceil(61), "{} datagrams for 5000 closes", got.len());
}

/// Asked for a feedback interval (100 ms here), the twin holds the reports of the closes within
/// it and sends them in one datagram (the newest repeating the one before: redundancy 2), sends
/// at once a report that lost a sample, and, with nothing to report for the interval, the
/// newest report again: at least one datagram an interval, which says it lives.
#[test]
fn coalesced_feedback_holds_reports_for_the_interval_sends_a_loss_at_once_and_keeps_the_device_told() {
    let psk = Psk::from_bytes([7; 32]);
    let s = TwinSettings { session_timeout: Duration::from_secs(60), ..settings() };
    let mut ep = TwinEndpoint::bind(s, Psk::from_bytes([7; 32]), codesign::predict::KalmanCa::default).expect("bind");
    let t0: u64 = 1_000_000_000;
    let ms = |m: u64| t0 + m * 1_000_000;
    let (keys, device) = open_session_with(&mut ep, &psk, t0, 2, 100);
    let from = device.local_addr().expect("addr");
    let mut log = |_: &str| {};
    let mut seq = 0;
    let mut send = |ep: &mut TwinEndpoint<_, _>, body: Body, now: u64| {
        seq += 1;
        let h = Header { kind: body.kind(), session_id: 0x5eed, seq };
        ep.on_datagram(&keys.seal(Direction::DeviceToTwin, &h, &body.encode()).expect("seal"), from, now);
    };
    let probe = Probe { probe_id: 1, t1_ns: t0, offset_ns: 0, slot_ref: 0, stamp_ref_ns: t0, d_max_us: 50_000 };
    send(&mut ep, Body::Probe(probe), t0);
    // segments of W = 50, n = 2 from slot 40 on; each sample sent in its own slot
    let sample = |segment_id: u32, index: u16| {
        let slot = 40 + 50 * u64::from(segment_id) + 25 * u64::from(index);
        Sample { slot, stamp_ns: ms(slot), segment_id, w: 50, n: 2, index, d_max_us: 50_000, q: [0.1; 7] }
    };
    let mut at = |ep: &mut TwinEndpoint<_, _>, segment: u32, index: u16| {
        let s = sample(segment, index);
        send(ep, Body::Sample(s), ms(s.slot));
        ep.tick(ms(s.slot), &mut log);
    };
    let _ = feedback_received(&device, &keys); // the probe's answer
    at(&mut ep, 0, 0);
    at(&mut ep, 0, 1); // segment 0 closes at 65 ms, 65 ms after the last datagram to the device
    at(&mut ep, 1, 0);
    assert_eq!(feedback_received(&device, &keys), Vec::<Vec<u32>>::new(), "held within the interval");
    ep.tick(ms(100), &mut |_| {});
    assert_eq!(feedback_received(&device, &keys), vec![vec![0]], "sent when the interval is over");
    at(&mut ep, 1, 1);
    at(&mut ep, 2, 0);
    at(&mut ep, 2, 1);
    ep.tick(ms(199), &mut |_| {});
    assert_eq!(feedback_received(&device, &keys), Vec::<Vec<u32>>::new());
    ep.tick(ms(200), &mut |_| {});
    assert_eq!(feedback_received(&device, &keys), vec![vec![0, 1, 2]], "two closes, one datagram");
    // segment 3 loses its second sample (slot 215): closed at its deadline, 50 ms after it,
    // and reported at once, not at 300 ms
    at(&mut ep, 3, 0);
    for m in 201..=280 {
        ep.tick(ms(m), &mut |_| {});
    }
    let got = feedback_received(&device, &keys);
    assert_eq!(got, vec![vec![2, 3]], "the loss is sent at once");
    // nothing more to report: the newest report again, once an interval
    for m in 281..=500 {
        ep.tick(ms(m), &mut |_| {});
    }
    let got = feedback_received(&device, &keys);
    assert_eq!(got, vec![vec![3], vec![3]], "a keepalive each 100 ms of nothing");
}

#[test]
fn latency_percentiles_of_an_empty_histogram_are_zero_and_of_a_filled_one_in_microseconds() {
    let mut h = histogram();
    let empty = LatencyUs::of(&h);
    assert_eq!((empty.count, empty.p50, empty.p99, empty.p999, empty.max), (0, 0.0, 0.0, 0.0, 0.0));
    assert_eq!(h.value_at_quantile(0.5), 0, "what the shortcut stands for");
    for us in 1..=1000u64 {
        h.record(us * 1000).expect("within the histogram's range");
    }
    let l = LatencyUs::of(&h);
    assert_eq!(l.count, 1000);
    assert!((l.p50 - 500.0).abs() <= 1.0 && (l.p99 - 990.0).abs() <= 1.0, "{l:?}");
    assert!((l.max - 1000.0).abs() <= 1.0, "{l:?}");
}
