//! The viewers' pose stream decoder (`bridge::viewer::Pose`): any bytes; a pose that decodes
//! re-encodes to the same 160 bytes, flags and all, save the zeros of absent fields.
#![no_main]
use bridge::viewer::Pose;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Some(p) = Pose::decode(data) {
        let again = Pose::decode(&p.encode()).expect("a pose's own encoding decodes");
        assert_eq!(again.encode(), p.encode());
    }
});
