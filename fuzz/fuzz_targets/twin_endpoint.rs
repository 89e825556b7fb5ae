//! The twin endpoint (`bridge::twin::TwinEndpoint`) fed what a device may send, in two halves:
//! the input's datagrams as they are (unauthenticated junk, forged handshakes), then the same
//! records sealed under a real session (a handshake done with the key first), so the session's
//! own logic (samples, segments, reports, closes) sees arbitrary authenticated content. Time
//! advances by a byte of each record; the endpoint ticks between them. Nothing may panic.
//!
//! Input: records of [kind u8][dt_ms u8][len u8][body ...].
#![no_main]
use bridge::crypto::{Direction, Psk};
use bridge::twin::{TwinEndpoint, TwinSettings};
use bridge::wire::{Body, FeedbackMode, Header, Hello, MsgType};
use libfuzzer_sys::fuzz_target;
use std::net::{SocketAddr, UdpSocket};
use std::time::Duration;

fn settings() -> TwinSettings {
    TwinSettings {
        listen: ([127, 0, 0, 1], 0).into(),
        twin: codesign::twin::TwinConfig::default(),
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

fn records(data: &[u8]) -> Vec<(u8, u64, &[u8])> {
    let mut out = Vec::new();
    let mut rest = data;
    while rest.len() >= 3 {
        let (kind, dt, len) = (rest[0], u64::from(rest[1]), usize::from(rest[2]));
        let body = &rest[3..(3 + len).min(rest.len())];
        out.push((kind, dt, body));
        rest = &rest[3 + body.len()..];
    }
    out
}

fuzz_target!(|data: &[u8]| {
    let psk = Psk::from_bytes([7; 32]);
    let Ok(mut ep) =
        TwinEndpoint::bind(settings(), Psk::from_bytes([7; 32]), codesign::predict::KalmanCa::default)
    else {
        return;
    };
    let Ok(device) = UdpSocket::bind("127.0.0.1:0") else { return };
    let _ = device.set_nonblocking(true);
    let Ok(from) = device.local_addr() else { return };
    let mut now: u64 = 1_000_000_000;
    let mut log = |_: &str| {};
    // 1. the bytes as they are
    for (_, dt, body) in records(data) {
        now += dt * 1_000_000;
        ep.on_datagram(body, from, now);
        ep.tick(now, &mut log);
    }
    // 2. a real session, then the records sealed under it
    let id = 0x5eed;
    let nonce = [3u8; 32];
    // the twin's stateless challenge first, then the Hello again with its cookie
    let mut buf = [0u8; 2048];
    let mut keys = None;
    let mut cookie = [0u8; bridge::cookie::COOKIE_LEN];
    for _ in 0..2 {
        let hello = Body::Hello(Hello {
            device_nonce: nonce,
            device_time_ns: now,
            feedback: FeedbackMode::Report,
            redundancy: 4,
            cookie,
            feedback_interval_ms: 100,
        });
        let Ok(d) = psk.handshake().seal(&Header { kind: MsgType::Hello, session_id: id, seq: 0 }, &hello.encode())
        else {
            return;
        };
        ep.on_datagram(&d, from, now);
        while let Ok(n) = device.recv(&mut buf) {
            let (Ok(h), Ok(plain)) = (Header::parse(&buf[..n]), psk.handshake().open(&buf[..n])) else { continue };
            match Body::decode(h.kind, &plain) {
                Ok(Body::Challenge(c)) => cookie = c.cookie,
                Ok(Body::HelloAck(a)) => keys = Some(psk.session(id, &nonce, &a.twin_nonce)),
                _ => {}
            }
        }
    }
    let Some(keys) = keys else { return };
    let twin: SocketAddr = ep.local_addr().unwrap_or_else(|_| from);
    let _ = twin;
    for (seq, (kind, dt, body)) in records(data).into_iter().enumerate() {
        let Ok(kind) = MsgType::try_from(kind) else { continue };
        now += dt * 1_000_000;
        let Ok(d) = keys.seal(Direction::DeviceToTwin, &Header { kind, session_id: id, seq: seq as u64 + 1 }, body)
        else {
            continue;
        };
        ep.on_datagram(&d, from, now);
        ep.tick(now, &mut log);
        while device.recv(&mut buf).is_ok() {}
    }
    let _ = ep.summary(1.0);
});
