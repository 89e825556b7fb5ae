#!/usr/bin/env bash
# Shows that CI fails a test the host keeps from judging twice: one live test run with the host
# made to stall on purpose (TWINSYNC_HOST_HOG: the witness process spins at SCHED_FIFO 99 on every
# CPU, 40 ms of every 300), so rt-core's arm stops for lost commands in every run and the witness
# sees the stall; the test says "not judged"; `.ci/judge-reruns` runs it again (the stall still
# made) and fails, naming it with the witness's evidence. Writes docs/data/never-judged-demo.log.
#
#   tools/check/show-never-judged.sh        (root: SCHED_FIFO; about 3 minutes)
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
out=docs/data/never-judged-demo.log
test=a_fixed_plan_live_agrees_with_offline_and_the_device_knows_the_twins_display_bit_for_bit
args=(--workspace --features system-tests/franka --locked)
export TWINSYNC_HOST_HOG=40/300 TWINSYNC_RERUN_SPACING_S=5
rm -f target/not-judged.log
# the tree as it is before this writes its log (the log is tracked)
rev=$(git describe --always --dirty)
{
    echo "# $(date -u +%FT%TZ) $rev: TWINSYNC_HOST_HOG=$TWINSYNC_HOST_HOG"
    cargo nextest run "${args[@]}" --no-fail-fast -E "binary_id(=system-tests::live_loop) & test(=$test)" \
        2>&1 | tee target/nextest-hog.out | grep -E "NOT JUDGED|PASS|FAIL|Summary"
    echo "# .ci/judge-reruns:"
    .ci/judge-reruns target/nextest-hog.out "${args[@]}" 2>&1 | grep -vE "^\s+(at |[0-9]+: )"
    echo "# exit $?"
} | tee "$out"
