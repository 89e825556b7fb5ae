//! The operator pose stream's receiver (`bridge::operator::Receiver`) on any datagram, and on
//! datagrams sealed under its key whose plaintext is the input (an operator's device sending
//! nonsense with the right key). Nothing may panic; a pose it accepts is finite and in range.
#![no_main]
use bridge::crypto::Psk;
use bridge::operator::{OperatorPose, Receiver, Sender};
use libfuzzer_sys::fuzz_target;

fn sane(p: &OperatorPose) {
    assert!(p.position.iter().chain(&p.orientation).all(|v| v.is_finite()), "{p:?}");
    assert!(p.position.iter().all(|c| c.abs() < 10.0), "{p:?}");
}

fuzz_target!(|data: &[u8]| {
    let psk = Psk::from_bytes([9; 32]);
    let mut r = Receiver::new(Psk::from_bytes([9; 32]));
    if let Ok((_, pose)) = r.accept(data) {
        sane(&pose);
    }
    let mut s = Sender::new(&psk);
    for chunk in data.chunks(68) {
        if let Ok((_, pose)) = r.accept(&s.seal_bytes(chunk)) {
            sane(&pose);
        }
    }
});
