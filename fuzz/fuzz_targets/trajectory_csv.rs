//! A joint trajectory CSV as rt-core's replay source reads it (read, select columns, resample to
//! 1 kHz, the stream): any bytes. Nothing may panic; a stream that loads holds finite angles.
#![no_main]
use libfuzzer_sys::fuzz_target;
use motion::replay::{joint_replay_from_reader, JointReplayOptions};
use motion::series::{read_csv_from, CsvSelection};
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    // bounded: a 1 kHz resampling of a trajectory claiming hours is a real (refused) input,
    // not one to spend the fuzzer's time on
    if data.len() > 4096 {
        return;
    }
    // the reader sees every input; the 1 kHz resampling only those spanning a minute or less
    // (a 4 KiB file may claim up to the hour the reader allows: gigabytes of slots, by design)
    let sel = CsvSelection {
        time_columns: &["t_s"],
        time_scale: 1.0,
        columns: &["q1"],
        group_columns: &["run", "rec"],
        group: None,
    };
    let Ok(series) = read_csv_from(data, Path::new("fuzz.csv"), &sel) else { return };
    if series.t_ns.last().is_some_and(|t| *t > 60_000_000_000) {
        return;
    }
    let _ = joint_replay_from_reader(data, Path::new("fuzz.csv"), &JointReplayOptions::default());
});
