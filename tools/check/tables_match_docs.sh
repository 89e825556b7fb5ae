#!/usr/bin/env bash
# Every table docs/ shows from a renderer is re-made from its committed JSON and must be there
# row for row: a renderer that rots, or a table edited by hand away from its data, fails CI.
# Each renderer runs once, on the data it was written for (seconds in all).
#   tools/check/tables_match_docs.sh
set -uo pipefail
cd "$(dirname "$0")/../.." || exit 1
failed=0
check() {
    local doc=$1
    shift
    local out rows n missing=0
    if ! out=$("$@" 2>&1); then
        echo "FAIL: $* exited with an error:"
        printf '%s\n' "$out" | tail -5
        failed=1
        return
    fi
    rows=$(printf '%s\n' "$out" | grep '^| ' | grep -v '^|---')
    n=$(printf '%s\n' "$rows" | grep -c .)
    if [ "$n" -eq 0 ]; then
        echo "FAIL: $* printed no table row"
        failed=1
        return
    fi
    while IFS= read -r r; do
        if ! grep -qxF -- "$r" "$doc"; then
            [ "$missing" -eq 0 ] && echo "FAIL: rows of $* not in $doc:"
            echo "  $r"
            missing=$((missing + 1))
        fi
    done <<< "$rows"
    if [ "$missing" -gt 0 ]; then
        failed=1
    else
        echo "ok: $n rows of $1 $(basename "$2") in $doc"
    fi
}
table2=(docs/data/table2-held-out-learners-kalman.json docs/data/table2-held-out-ddpg-lag-kalman.json
    docs/data/table2-held-out-event-triggered-kalman.json docs/data/table2-held-out-event-triggered-kalman-best-feasible.json
    --full-grid docs/data/table2-held-out-static-full-grid-kalman.json)
held=tools/bench/held_out_table.py
check docs/results.md python3 "$held" --merge --scored-on training,star --drop deadband-resynced "${table2[@]}"
check docs/results.md python3 "$held" --merge --scored-on "star at 2x speed" --drop deadband-resynced "${table2[@]}"
check docs/results.md python3 "$held" --merge --motion recording --drop deadband-resynced "${table2[@]}"
check docs/results.md python3 tools/bench/loss_table.py
check docs/results.md python3 tools/bench/loss_table.py --prefix kalman- 0.0625 0.125 0.4375
check docs/results.md python3 tools/bench/event_loss_table.py docs/data/event-triggered-loss0.01.json \
    docs/data/event-triggered-loss0.1.json docs/data/event-triggered-loss0.1-burst5.json
check docs/results.md python3 tools/bench/calibrated_table.py docs/data/calibrated-held-out.json \
    docs/data/calibrated-held-out-loss0.1.json docs/data/calibrated-held-out-burst0.01x5.json
check docs/results.md python3 tools/bench/link_overhead_table.py docs/data/link-overhead/*.json
check docs/results.md python3 tools/bench/calibrated_live_table.py docs/data/calibrated-live/*.json
check docs/results.md python3 tools/bench/calibrated_default_table.py docs/data/calibrated-default/*.json
check docs/results.md python3 tools/bench/calibrated_bounds_table.py \
    docs/data/calibrated-bounds.json docs/data/calibrated-held-out.json \
    docs/data/calibrated-bounds-loss0.1.json docs/data/calibrated-held-out-loss0.1.json \
    docs/data/calibrated-bounds-burst0.01x5.json docs/data/calibrated-held-out-burst0.01x5.json
check docs/results.md python3 tools/bench/bank_grid_table.py docs/data/bank-grid
check docs/results.md python3 tools/bench/bank_beside_ratio.py docs/data
check docs/results.md python3 tools/bench/oracle_beside_learners.py docs/data/calibrated-held-out.json \
    docs/data/table2-held-out-learners-kalman.json docs/data/table2-held-out-ddpg-lag-kalman.json \
    docs/data/table2-held-out-event-triggered-kalman-best-feasible.json
check docs/benchmarks.md python3 tools/bench/calibrator_cost_table.py docs/data/calibrator-cost.json
check docs/reliability.md python3 tools/bench/fault_table.py
check docs/reliability.md python3 tools/bench/rt_series_table.py
check docs/reliability.md python3 tools/fuzz/table.py
exit "$failed"
