//! `DeviceLink::on_datagram`, the entry that takes a datagram without the socket: it is the
//! path `poll` gives every datagram it receives, so a caller holding the bytes (the fuzz target)
//! drives the same handshake and the same drops by reason.

use super::*;
use crate::wire::{Header, Hello, HelloAck};

#[test]
fn a_datagram_handed_over_takes_the_sockets_path_junk_and_strangers_counted_the_answer_taken() {
    let key = [5u8; 32];
    let twin = UdpSocket::bind("127.0.0.1:0").expect("bind the twin's socket");
    twin.set_read_timeout(Some(Duration::from_secs(5))).expect("timeout");
    let twin_addr = twin.local_addr().expect("twin address");
    let cfg = LinkConfig {
        twin: twin_addr,
        bind: ([127, 0, 0, 1], 0).into(),
        d_max: DMax::Fixed(50_000),
        outage: 1e-3,
        n_min: Some(2),
        probes: 4,
        probe_interval: Duration::from_millis(1),
        heartbeat: Duration::from_millis(20),
        clock_refresh: Duration::from_secs(2),
        twin_silence: Duration::from_secs(5),
        feedback_interval: Duration::ZERO,
        feedback: FeedbackMode::Report,
        redundancy: 1,
    };
    let mut link = DeviceLink::new(cfg, Psk::from_bytes(key)).expect("bind the device");
    let mut events = Vec::new();
    link.poll(now_ns(), &mut events);
    // the Hello the link sent, read as the twin reads it
    let mut buf = [0u8; 2048];
    let n = twin.recv(&mut buf).expect("the link's Hello");
    let psk = Psk::from_bytes(key);
    let h = Header::parse(&buf[..n]).expect("a header");
    let plain = psk.handshake().open(&buf[..n]).expect("sealed under the key");
    let Ok(Body::Hello(Hello { device_nonce, .. })) = Body::decode(MsgType::Hello, &plain) else {
        panic!("not a Hello")
    };
    let ack = Body::HelloAck(HelloAck { device_nonce, twin_nonce: [8; 32], twin_time_ns: now_ns() }).encode();
    let answer = psk
        .handshake()
        .seal(&Header { kind: MsgType::HelloAck, session_id: h.session_id, seq: 0 }, &ack)
        .expect("seal");
    let stranger: SocketAddr = ([127, 0, 0, 1], 9).into();

    link.on_datagram(&[1, 2, 3], twin_addr, now_ns(), &mut events);
    link.on_datagram(&answer, stranger, now_ns(), &mut events);
    assert_eq!(link.phase(), Phase::Connecting, "the answer from a stranger's address is not taken");
    let mut forged = answer.clone();
    *forged.last_mut().expect("a tag") ^= 1;
    link.on_datagram(&forged, twin_addr, now_ns(), &mut events);
    assert_eq!(link.phase(), Phase::Connecting, "an answer with a broken tag is not taken");
    link.on_datagram(&answer, twin_addr, now_ns(), &mut events);
    assert_eq!(link.phase(), Phase::Probing, "the twin's answer opens the session");

    let drops = link.drops();
    assert_eq!(drops.get(DropReason::Truncated), 1, "{drops:?}");
    assert_eq!(drops.get(DropReason::UnknownSession), 1, "{drops:?}");
    assert_eq!(drops.get(DropReason::BadTag), 1, "{drops:?}");
    assert_eq!(drops.total(), 3, "{drops:?}");
    let c = link.counters();
    assert_eq!(c.bytes_received, (3 + 3 * answer.len()) as u64);
    assert_eq!(c.datagrams_accepted, 1);
}
