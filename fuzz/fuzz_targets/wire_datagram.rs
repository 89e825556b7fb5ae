//! The bridge's wire decoders on any bytes: the clear header of a datagram, and every message
//! body (the first byte picks the type, 1..=9). A body that decodes must encode to bytes that
//! decode to the same encoding (no field is lost or invented on the way).
#![no_main]
use bridge::wire::{Body, Header, MsgType};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = Header::parse(data);
    let Some((&kind, body)) = data.split_first() else { return };
    let Ok(kind) = MsgType::try_from(kind) else { return };
    if let Ok(b) = Body::decode(kind, body) {
        let once = b.encode();
        let again = Body::decode(kind, &once).expect("a body's own encoding decodes");
        assert_eq!(again.encode(), once, "{kind:?} does not round-trip");
    }
});
