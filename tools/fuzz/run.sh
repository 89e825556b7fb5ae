#!/usr/bin/env bash
# Coverage-guided fuzzing of every decoder of outside input: cargo-fuzz (libFuzzer) on the
# machine's stable toolchain (RUSTC_BOOTSTRAP=1 lets it take the sanitizer flags).
#
#   tools/fuzz/run.sh smoke [SECONDS]     every target: replay its corpus, then SECONDS of fuzzing (CI)
#   tools/fuzz/run.sh long TARGET RUNS    one target for RUNS executions; its figures to docs/data/fuzz/
#   tools/fuzz/run.sh resume TARGET RUNS  RUNS more from the kept corpus, added to the recorded run(s)
#                                         (each run's commit, executions and time kept in the JSON)
#
# For long and resume: FUZZ_FORKS=N fuzzes in N processes (libFuzzer's -fork=N: one corpus, the
# executions counted over all of them), FUZZ_MAX_SECONDS=S stops the run after S seconds (recorded
# as stopped early while its executions are short of RUNS).
#
# Corpora grow in fuzz/corpus/TARGET (not committed); seeds are in fuzz/seeds/TARGET; a crash
# is written to fuzz/artifacts/TARGET and makes the run fail.
set -euo pipefail
cd "$(dirname "$0")/../../fuzz"
export RUSTC_BOOTSTRAP=1
TARGETS=(wire_datagram twin_endpoint device_link device_feedback operator_stream pose_stream fci_requests session_toml trajectory_csv mcap_replay onnx_model)
max_len() {
    case "$1" in
        mcap_replay) echo 65536 ;;
        onnx_model) echo 262144 ;;
        *) echo 4096 ;;
    esac
}
build() {
    # address sanitizer off: the code fuzzed is safe Rust (the unsafe is in socket and clock calls
    # the targets do not reach with their input); debug assertions on, so an overflow is a crash
    cargo fuzz build --sanitizer none --debug-assertions "$@"
}
run_one() {
    local t="$1"; shift
    mkdir -p "corpus/$t" "artifacts/$t"
    "target/x86_64-unknown-linux-gnu/release/$t" "corpus/$t" "seeds/$t" \
        -artifact_prefix="artifacts/$t/" -max_len="$(max_len "$t")" -rss_limit_mb=2048 -timeout=10 "$@"
}
# the commit the run fuzzes, taken before it starts; "-dirty" only when what is built into the
# targets differs from it (an edit of docs/ or of these scripts is not a change of what is fuzzed)
fuzzed_commit() {
    echo "$(git rev-parse --short HEAD)$(git -C .. diff --quiet HEAD -- . ':(exclude)docs' ':(exclude)tools' || echo -dirty)"
}
case "${1:-smoke}" in
    smoke)
        secs="${2:-10}"
        build
        for t in "${TARGETS[@]}"; do
            echo "== fuzz $t: the corpus, then ${secs} s"
            run_one "$t" -runs=0
            run_one "$t" -max_total_time="$secs" -print_final_stats=1 2>&1 | grep -E "^#[0-9]+ +DONE|stat::|ERROR|panicked|SUMMARY" || true
            found=$(find "artifacts/$t" -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' \) | head -1)
            if [ -n "$found" ]; then
                echo "fuzz $t found a crash: $found (reproduce: fuzz/target/x86_64-unknown-linux-gnu/release/$t $found)"; exit 1
            fi
        done
        ;;
    long|resume)
        mode="$1"; t="$2"; runs="$3"
        before=()
        if [ "$mode" = resume ]; then
            [ -f "../docs/data/fuzz/$t.json" ] || { echo "fuzz $t: no recorded run to resume (docs/data/fuzz/$t.json)"; exit 2; }
            [ -n "$(ls -A "corpus/$t" 2>/dev/null)" ] || { echo "fuzz $t: no kept corpus in fuzz/corpus/$t to resume from"; exit 2; }
            cp "../docs/data/fuzz/$t.json" "${TMPDIR:-/tmp}/fuzz-$t-before.json"
            before=(--before "${TMPDIR:-/tmp}/fuzz-$t-before.json")
        fi
        build "$t"
        mkdir -p ../docs/data/fuzz
        commit="$(fuzzed_commit)"
        forks="${FUZZ_FORKS:-1}"
        extra=()
        [ "$forks" -gt 1 ] && extra+=(-fork="$forks")
        [ -n "${FUZZ_MAX_SECONDS:-}" ] && extra+=(-max_total_time="$FUZZ_MAX_SECONDS")
        log="$(mktemp)"
        echo "fuzz $t: $runs executions in $forks process(es), log $log"
        start=$(date +%s)
        set +e
        run_one "$t" -runs="$runs" -print_final_stats=1 "${extra[@]}" > "$log" 2>&1
        rc=$?
        set -e
        secs=$(( $(date +%s) - start ))
        python3 ../tools/fuzz/summary.py "$t" "$runs" "$rc" "$secs" "$log" --commit "$commit" --forks "$forks" "${before[@]}" > "../docs/data/fuzz/$t.json"
        cat "../docs/data/fuzz/$t.json"
        if grep -qE "libFuzzer: (run|a child was) interrupted" "$log"; then echo "fuzz $t: stopped by hand (recorded as stopped early)"; exit 0; fi
        [ "$rc" -eq 0 ] || { echo "fuzz $t: crash, see fuzz/artifacts/$t"; tail -40 "$log"; exit 1; }
        rm -f "$log"
        ;;
    *) echo "usage: tools/fuzz/run.sh smoke [SECONDS] | long TARGET RUNS | resume TARGET RUNS"; exit 2 ;;
esac
