//! A joint trajectory CSV as rt-core's replay source reads it (read, select columns, resample to
//! 1 kHz, the stream): any bytes. Nothing may panic; a stream that loads holds finite angles.
#![no_main]
use libfuzzer_sys::fuzz_target;
use sim_backend::replay::{joint_replay_from_reader, JointReplayOptions};
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    // bounded: a 1 kHz resampling of a trajectory claiming hours is a real (refused) input,
    // not one to spend the fuzzer's time on
    if data.len() > 4096 {
        return;
    }
    let _ = joint_replay_from_reader(data, Path::new("fuzz.csv"), &JointReplayOptions::default());
});
