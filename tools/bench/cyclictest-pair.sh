#!/usr/bin/env bash
# The control for rt-bench-series.sh: two identical cyclictest processes (SCHED_FIFO 90, 1 kHz,
# mlockall, unpinned) side by side, under the same loads, the same number of runs and length. The
# ratio of one to the other says how far apart two identical processes land on this machine, which
# is the resolution of any "loop within 1.2x of cyclictest" comparison made on it.
# Usage: tools/bench/cyclictest-pair.sh [RUNS] [SECONDS] [LOADS...]   (root)
#   -> docs/data/cyclictest-pair.json (python3 tools/bench/cyclictest_pair.py renders the table)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-3}
secs=${2:-30}
shift $(( $# > 2 ? 2 : $# )) || true
loads=("$@")
[ ${#loads[@]} -gt 0 ] || loads=(quiet cpu memory)
. tools/bench/loads.sh
load_tools
out=out/cyclictest-pair
mkdir -p "$out" docs/data
for i in $(seq 1 "$runs"); do
    for load in "${loads[@]}"; do
        load_start "$load"
        echo "== run $i, load $load: $(cut -d' ' -f1-3 /proc/loadavg)"
        cut -d' ' -f1 /proc/loadavg > "$out/$load-$i.loadavg"
        sides=()
        for side in a b; do
            cyclictest -m -q -p 90 -i 1000 -l $((secs * 1000)) -h 20000 > "$out/$load-$i-$side.txt" 2>&1 &
            sides+=($!)
        done
        wait "${sides[@]}" || true
        load_stop
    done
done
python3 tools/bench/cyclictest_pair.py "$out" "$runs" "$secs" "${loads[@]}"
