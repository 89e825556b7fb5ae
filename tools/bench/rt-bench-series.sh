#!/usr/bin/env bash
# The loop's tail against cyclictest over many runs, quiet and under load: rt-bench RUNS times for
# each load (tools/bench/loads.sh: quiet, cpu, memory), the loads taking turns so that each meets
# the same drift of the machine.
# Each run writes out/rt-bench-series/LOAD-I.json; the summary of all of them goes to
# docs/data/rt-bench-series.json, or SERIES_JSON if set (tools/bench/rt_series_table.py [JSON] renders the tables).
# Usage: tools/bench/rt-bench-series.sh [RUNS] [SECONDS] [LOADS...]   (root: SCHED_FIFO, mlockall)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-3}
secs=${2:-60}
shift $(( $# > 2 ? 2 : $# )) || true
loads=("$@")
[ ${#loads[@]} -gt 0 ] || loads=(quiet cpu memory)
. tools/bench/loads.sh
load_tools
[ -x target/release/rt-bench ] || cargo build --release -p rt-core -p agent -p bridge -p tools
out=out/rt-bench-series
mkdir -p "$out" docs/data
for i in $(seq 1 "$runs"); do
    for load in "${loads[@]}"; do
        load_start "$load"
        echo "== run $i, load $load: $(cut -d' ' -f1-3 /proc/loadavg)"
        cut -d' ' -f1 /proc/loadavg > "$out/$load-$i.loadavg"
        ./target/release/rt-bench --seconds "$secs" --json "$out/$load-$i.json" > "$out/$load-$i.log" 2>&1 || {
            echo "rt-bench failed (run $i, $load):"; tail -20 "$out/$load-$i.log"; load_stop; exit 1; }
        load_stop
    done
done
python3 tools/bench/rt_series_summary.py "$out" "$runs" "$secs" "${loads[@]}"
