//! Inputs the fuzzers (fuzz/, tools/fuzz/run.sh) found that broke a decoder, each kept as the
//! test named for what it found. The files are the fuzzer's own (minimised) inputs.

use std::path::Path;

fn data(name: &str) -> Vec<u8> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(name);
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// `mcap_replay`: a chunk whose header claims 3.4e18 bytes uncompressed made the `mcap`
/// reader reserve that much up front and the process abort (no panic to catch). `--source mcap`
/// (and `twinsync profile` and `recover`) now refuse the file with an error.
#[test]
fn fuzz_mcap_chunk_claims_exabytes_is_refused_not_aborting() {
    let bytes = data("fuzz-mcap-chunk-claims-exabytes.mcap");
    let err = rt_core::recording_source::recording_from_bytes(&bytes, Path::new("fuzzed.mcap"))
        .expect_err("a chunk claiming exabytes is refused");
    assert!(
        matches!(
            err,
            rt_core::recording_source::RecordingError::Corrupt {
                why: rt_core::recording_source::Corruption::TooLarge(_),
                ..
            }
        ),
        "{err}"
    );
    let err = err.to_string();
    assert!(err.contains("is corrupt") && err.contains("at most"), "{err}");
}

/// The same check passes every chunk of a real recording: the fuzzer's seed, a demo cut short.
#[test]
fn a_real_recording_passes_the_chunk_check() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz/seeds/mcap_replay/demo-cut.mcap");
    let bytes = std::fs::read(&p).expect("the seed recording");
    rt_core::recording_source::check_chunk_sizes(&bytes, &p).expect("a real recording's chunks");
}

/// Fuzz find (`mcap_replay`, CI smoke, 2026-12-18): a record inside an uncompressed chunk longer
/// than what is left of the chunk. mcap 0.26's linear reader subtracts the two unchecked
/// (sans_io/linear_reader.rs:745), which panicked wherever overflow checks were on (debug, test
/// and fuzz builds). The chunk check now walks uncompressed chunks first and refuses the file.
#[test]
fn fuzz_mcap_uncompressed_chunk_record_overruns_is_not_a_panic() {
    let bytes = data("fuzz-mcap-uncompressed-chunk-record-overruns.mcap");
    let outcome = std::panic::catch_unwind(|| {
        rt_core::recording_source::recording_from_bytes(&bytes, Path::new("fuzzed.mcap")).map(|(_, report)| report.cut)
    });
    let outcome = outcome.expect("reading the damaged recording does not panic");
    let err = outcome.expect_err("the damaged recording is refused").to_string();
    assert!(err.contains("fuzzed.mcap is corrupt") && err.contains("past its chunk"), "{err}");
}

/// Fuzz find (`mcap_replay`, its 10^7 run, 2026-12-21, after 5.0 million executions): an
/// attachment record whose body ends inside its 4-byte checksum. mcap 0.26's record parser slices
/// the body from the header's end to 4 bytes before its end unchecked (read.rs:176), a panic in
/// every build. The chunk check now looks at every attachment the reader gives and refuses the file.
#[test]
fn fuzz_mcap_attachment_ends_inside_its_checksum_is_refused_not_a_panic() {
    let bytes = data("fuzz-mcap-attachment-ends-inside-its-checksum.mcap");
    let outcome = std::panic::catch_unwind(|| {
        rt_core::recording_source::recording_from_bytes(&bytes, Path::new("fuzzed.mcap")).map(|(_, report)| report.cut)
    });
    let err = outcome.expect("no panic").expect_err("the damaged recording is refused").to_string();
    assert!(err.contains("fuzzed.mcap is corrupt") && err.contains("inside its checksum"), "{err}");
}

/// The same attachment inside a chunk (uncompressed here; a zstd chunk's records reach the same
/// parser after decompression) is refused too: the check sees the records the reader gives, not
/// only the file's top level.
#[test]
fn an_attachment_that_ends_inside_its_checksum_inside_a_chunk_is_refused_not_a_panic() {
    let found = data("fuzz-mcap-attachment-ends-inside-its-checksum.mcap");
    let magic = &found[..8];
    let len = u64::from_le_bytes(found[9..17].try_into().expect("a record length")) as usize;
    assert_eq!(found[8], 0x09, "the find is an attachment");
    let record = &found[8..17 + len];
    let mut chunk = Vec::new();
    chunk.extend_from_slice(&0u64.to_le_bytes()); // message start time
    chunk.extend_from_slice(&0u64.to_le_bytes()); // message end time
    chunk.extend_from_slice(&(record.len() as u64).to_le_bytes()); // uncompressed size
    chunk.extend_from_slice(&0u32.to_le_bytes()); // uncompressed CRC: none
    chunk.extend_from_slice(&0u32.to_le_bytes()); // compression: "" (none)
    chunk.extend_from_slice(&(record.len() as u64).to_le_bytes()); // compressed size
    chunk.extend_from_slice(record);
    let mut file = magic.to_vec();
    file.push(0x06);
    file.extend_from_slice(&(chunk.len() as u64).to_le_bytes());
    file.extend_from_slice(&chunk);
    let outcome = std::panic::catch_unwind(|| {
        rt_core::recording_source::recording_from_bytes(&file, Path::new("chunked.mcap")).map(|(_, report)| report.cut)
    });
    let err = outcome.expect("no panic").expect_err("the damaged recording is refused").to_string();
    assert!(err.contains("chunked.mcap is corrupt") && err.contains("inside its checksum"), "{err}");
}
