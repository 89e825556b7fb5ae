//! The device's link (`bridge::device::link::DeviceLink`) fed what a twin may send, as the twin
//! endpoint target is fed what a device may send: the input's datagrams as they are, from the
//! twin's address (junk, forged answers), then a real handshake (the link's Hello answered under
//! the key) and the same records sealed under the session, so the link's own logic (probe
//! answers, reports in order, predictions, closes) sees arbitrary authenticated content. A probe
//! answer takes the id and send time of the device's latest probe (opened with the session's
//! keys, as the twin opens it), so that it is matched and its twin-side times reach the clock
//! estimate. Each record is handed to the link as its socket would (`DeviceLink::on_datagram`,
//! from the twin's address, stamped with the machine's clock as `poll` stamps what it receives:
//! a time of the harness's making would put every answer before its probe), then the link is
//! polled. What the link sends goes out of its real socket to the harness's twin socket. Its timers (the twin's silence, a new handshake) are left to the
//! fault campaign's tests. Nothing may panic.
//!
//! Input: records of [kind u8][len u16 LE][body ...] (a u16 length: a prediction chunk is
//! longer than 255 bytes).
#![no_main]
use bridge::crypto::{Direction, Psk, SessionKeys};
use bridge::device::link::{now_ns, DMax, DeviceLink, LinkConfig};
use bridge::wire::{Body, FeedbackMode, Header, HelloAck, MsgType};
use libfuzzer_sys::fuzz_target;
use std::net::UdpSocket;
use std::time::Duration;

#[path = "../common/records.rs"]
mod records;
use records::records;

/// Everything the device sent since the last call, read as the twin reads it: the Hello's
/// session id and nonce, and (with the session's keys) the latest probe's id and send time.
fn heard(
    twin: &UdpSocket,
    psk: &Psk,
    keys: Option<&SessionKeys>,
    probe: &mut Option<(u32, u64)>,
    hello: &mut Option<(u64, [u8; 32])>,
) {
    let mut buf = [0u8; 2048];
    while let Ok(n) = twin.recv(&mut buf) {
        let d = &buf[..n];
        let Ok(h) = Header::parse(d) else { continue };
        if h.kind == MsgType::Hello {
            if let Ok(Ok(Body::Hello(x))) = psk.handshake().open(d).map(|p| Body::decode(MsgType::Hello, &p)) {
                *hello = Some((h.session_id, x.device_nonce));
            }
        } else if let Some(k) = keys {
            if let Ok(Ok(Body::Probe(p))) = k.open(Direction::DeviceToTwin, &h, d).map(|p| Body::decode(h.kind, &p)) {
                *probe = Some((p.probe_id, p.t1_ns));
            }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let psk = Psk::from_bytes([7; 32]);
    let Ok(twin) = UdpSocket::bind("127.0.0.1:0") else { return };
    let _ = twin.set_nonblocking(true);
    let Ok(twin_addr) = twin.local_addr() else { return };
    let cfg = LinkConfig {
        twin: twin_addr,
        bind: ([127, 0, 0, 1], 0).into(),
        d_max: DMax::Fixed(50_000),
        outage: 1e-3,
        n_min: None,
        probes: 4,
        probe_interval: Duration::from_millis(1),
        heartbeat: Duration::from_millis(150),
        clock_refresh: Duration::from_secs(2),
        twin_silence: Duration::from_millis(250),
        feedback_interval: Duration::from_millis(100),
        feedback: FeedbackMode::Predictions,
        redundancy: 4,
    };
    let Ok(mut link) = DeviceLink::new(cfg, Psk::from_bytes([7; 32])) else { return };
    let mut events = Vec::new();
    link.poll(now_ns(), &mut events); // the Hello
    let (mut probe, mut hello) = (None, None);
    heard(&twin, &psk, None, &mut probe, &mut hello);
    // 1. the bytes as they are, from the twin's address
    for (_, body) in records(data) {
        link.on_datagram(body, twin_addr, now_ns(), &mut events);
        link.poll(now_ns(), &mut events);
        events.clear();
    }
    heard(&twin, &psk, None, &mut probe, &mut hello);
    // 2. the Hello answered under the key, then the records sealed under the session
    let Some((id, device_nonce)) = hello else { return };
    let twin_nonce = [9u8; 32];
    let ack = Body::HelloAck(HelloAck { device_nonce, twin_nonce, twin_time_ns: now_ns() });
    let Ok(d) = psk.handshake().seal(&Header { kind: MsgType::HelloAck, session_id: id, seq: 0 }, &ack.encode()) else {
        return;
    };
    link.on_datagram(&d, twin_addr, now_ns(), &mut events);
    link.poll(now_ns(), &mut events);
    let keys = psk.session(id, &device_nonce, &twin_nonce);
    for (seq, (kind, body)) in records(data).into_iter().enumerate() {
        let Ok(kind) = MsgType::try_from(kind) else { continue };
        heard(&twin, &psk, Some(&keys), &mut probe, &mut hello);
        let mut body = body.to_vec();
        // a probe answer answers the device's latest probe (its id and send time are the link's)
        if let (MsgType::ProbeReply, Some((probe_id, t1_ns))) = (kind, probe) {
            if let Ok(Body::ProbeReply(mut r)) = Body::decode(kind, &body) {
                (r.probe_id, r.t1_ns) = (probe_id, t1_ns);
                body = Body::ProbeReply(r).encode();
            }
        }
        let Ok(d) = keys.seal(Direction::TwinToDevice, &Header { kind, session_id: id, seq: seq as u64 + 1 }, &body)
        else {
            continue;
        };
        link.on_datagram(&d, twin_addr, now_ns(), &mut events);
        link.poll(now_ns(), &mut events);
        events.clear();
    }
    let _ = (link.counters(), link.drops(), link.estimate(), link.drift_ppm());
});
