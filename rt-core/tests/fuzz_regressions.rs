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
    let err = outcome.expect_err("the damaged recording is refused");
    assert!(err.contains("fuzzed.mcap is corrupt") && err.contains("past its chunk"), "{err}");
}
