#!/usr/bin/env bash
# The loop's tail against cyclictest over many runs, quiet and under load: rt-bench RUNS times for
# each load, the loads taking turns so that each meets the same drift of the machine.
#   quiet   nothing added (whatever else the machine runs is said in the JSON: its load average)
#   cpu     stress-ng: one busy worker per CPU (matrix products) at normal priority
#   memory  stress-ng: one worker per CPU streaming through 256 MiB each (caches and memory bus)
# Each run writes out/rt-bench-series/LOAD-I.json; the summary of all of them goes to
# docs/data/rt-bench-series.json (tools/bench/rt_series_table.py renders the table).
# Usage: tools/bench/rt-bench-series.sh [RUNS] [SECONDS] [LOADS...]   (root: SCHED_FIFO, mlockall)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-3}
secs=${2:-60}
shift $(( $# > 2 ? 2 : $# )) || true
loads=("$@")
[ ${#loads[@]} -gt 0 ] || loads=(quiet cpu memory)
command -v cyclictest >/dev/null || apt-get install -y -q rt-tests >/dev/null
command -v stress-ng >/dev/null || apt-get install -y -q stress-ng >/dev/null
[ -x target/release/rt-bench ] || cargo build --release -p rt-core -p agent -p bridge -p tools
out=out/rt-bench-series
mkdir -p "$out" docs/data
cpus=$(nproc)
for i in $(seq 1 "$runs"); do
    for load in "${loads[@]}"; do
        pid=""
        case "$load" in
            quiet) ;;
            cpu) stress-ng --cpu "$cpus" --cpu-method matrixprod --quiet & pid=$! ;;
            memory) stress-ng --vm "$cpus" --vm-bytes 256M --vm-method read64 --quiet & pid=$! ;;
            *) echo "unknown load $load (quiet, cpu, memory)"; exit 2 ;;
        esac
        sleep 2
        echo "== run $i, load $load: $(cut -d' ' -f1-3 /proc/loadavg)"
        cut -d' ' -f1 /proc/loadavg > "$out/$load-$i.loadavg"
        ./target/release/rt-bench --seconds "$secs" --json "$out/$load-$i.json" > "$out/$load-$i.log" 2>&1 || {
            echo "rt-bench failed (run $i, $load):"; tail -20 "$out/$load-$i.log"; [ -n "$pid" ] && kill "$pid"; exit 1; }
        if [ -n "$pid" ]; then kill "$pid"; wait "$pid" 2>/dev/null || true; fi
    done
done
python3 tools/bench/rt_series_summary.py "$out" "$runs" "$secs" "${loads[@]}"
