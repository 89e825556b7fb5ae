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
python3 - "$out" "$runs" "$secs" "${loads[@]}" <<'PY'
import json, sys, statistics
out, runs, secs, loads = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
rows = []
for load in loads:
    for i in range(1, runs + 1):
        d = json.load(open(f"{out}/{load}-{i}.json"))
        lp, cy = d["loop"], d["cyclictest"]
        rows.append({
            "load": load, "run": i, "load_average_1min": float(open(f"{out}/{load}-{i}.loadavg").read()),
            "loop_p50_us": lp["lateness_us"]["p50"], "loop_p99_us": lp["lateness_us"]["p99"],
            "loop_p999_us": lp["lateness_us"]["p999"], "loop_max_us": lp["lateness_us"]["max"],
            "loop_overruns": lp["overruns"], "loop_reflexes": len(lp.get("reflexes_recovered", [])),
            "cyclictest_p50_us": cy["latency_us"]["p50"], "cyclictest_p99_us": cy["latency_us"]["p99"],
            "cyclictest_p999_us": cy["latency_us"]["p999"], "cyclictest_max_us": cy["latency_us"]["max"],
            "cyclictest_overruns": cy["overruns"],
            "ratio_p99": d["ratio_loop_to_cyclictest"]["p99"], "ratio_p999": d["ratio_loop_to_cyclictest"]["p999"],
            "ratio_overruns": d["ratio_overruns_loop_to_cyclictest"],
        })
summary = {}
for load in loads:
    r = [x for x in rows if x["load"] == load]
    # pooled over the runs of one load: the sums of overruns, the median and worst of the ratios
    lo, cy = sum(x["loop_overruns"] for x in r), sum(x["cyclictest_overruns"] for x in r)
    summary[load] = {
        "runs": len(r),
        "ratio_p999_median": statistics.median(x["ratio_p999"] for x in r),
        "ratio_p999_max": max(x["ratio_p999"] for x in r),
        "ratio_p99_median": statistics.median(x["ratio_p99"] for x in r),
        "overruns_loop": lo, "overruns_cyclictest": cy,
        "ratio_overruns_pooled": (lo / cy) if cy else None,
        "runs_within_1_2x_p999": sum(1 for x in r if x["ratio_p999"] <= 1.2),
    }
res = {"command": "tools/bench/rt-bench-series.sh " + " ".join(sys.argv[2:4] + loads), "seconds_each": secs,
       "rows": rows, "by_load": summary}
json.dump(res, open("docs/data/rt-bench-series.json", "w"), indent=1)
print(json.dumps(summary, indent=1))
PY
