//! A twinsync recording (MCAP) as rt-core's `--source mcap` reads it: any bytes (the seeds are
//! real recordings, cut and whole). Nothing may panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let _ = rt_core::recording_source::recording_from_bytes(data, Path::new("fuzz.mcap"));
});
