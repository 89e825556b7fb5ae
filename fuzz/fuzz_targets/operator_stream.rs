//! The operator pose stream's receiver (`bridge::operator::Receiver`) on any datagram, and on
//! datagrams sealed under a stream's key whose plaintext is the input (an operator's device
//! sending nonsense with the right key) after a real handshake. Nothing may panic; a pose it
//! accepts is finite and in range; no answer to an unauthenticated datagram is larger than it.
#![no_main]
use bridge::crypto::Psk;
use bridge::operator::{Event, OperatorPose, Receiver, ReceiverSettings, Sender};
use libfuzzer_sys::fuzz_target;

fn sane(e: &Option<Event>) {
    let p: Option<&OperatorPose> = match e {
        Some(Event::Command { pose, .. }) | Some(Event::OwnerChanged { pose, .. }) => Some(pose),
        _ => None,
    };
    if let Some(p) = p {
        assert!(p.position.iter().chain(&p.orientation).all(|v| v.is_finite()), "{p:?}");
        assert!(p.position.iter().all(|c| c.abs() < 10.0), "{p:?}");
    }
}

fuzz_target!(|data: &[u8]| {
    let from = std::net::SocketAddr::from(([127, 0, 0, 1], 9));
    let Ok(mut r) = Receiver::new(Psk::from_bytes([9; 32]), ReceiverSettings::default()) else { return };
    let (reply, e) = r.handle(data, from, 1_000);
    sane(&e);
    if let Some(reply) = reply {
        assert!(reply.len() <= data.len(), "{} bytes answered with {}", data.len(), reply.len());
    }
    let Ok(mut s) = Sender::new(Psk::from_bytes([9; 32]), 1_000) else { return };
    let Ok(Some(hello)) = s.poll(1_000) else { return };
    let Some(challenge) = r.handle(&hello, from, 1_000).0 else { return };
    let Ok((Some(confirm), _)) = s.handle(&challenge, 1_000) else { return };
    let Some(accept) = r.handle(&confirm, from, 1_000).0 else { return };
    if s.handle(&accept, 1_000).is_err() {
        return;
    }
    for chunk in data.chunks(68) {
        if let Ok(Some(d)) = s.seal_bytes(chunk) {
            sane(&r.handle(&d, from, 2_000).1);
        }
    }
});
