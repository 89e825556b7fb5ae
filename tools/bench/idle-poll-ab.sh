#!/usr/bin/env bash
# Idle CPUs that poll against idle CPUs that sleep, on the FCI path: fci-latency (the simulated
# robot's FCI server and libfranka-rs running the control tick, with a bare UDP client as its
# floor) with the CPU wake-up latency request of 0 us held (rt-core's default) and without it,
# taking turns so that both meet the same drift of the host. Each run says the round trips, the
# commands the robot lost and the host's steal time.
#   tools/bench/idle-poll-ab.sh [RUNS] [SECONDS]   (root)  -> docs/data/idle-poll-ab.json
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-3}
secs=${2:-10}
[ -x target/release/fci-latency ] || cargo build --release -p tools --features franka --bin fci-latency
out=out/idle-poll-ab
mkdir -p "$out" docs/data
for i in $(seq 1 "$runs"); do
    for mode in false true; do
        echo "== run $i, idle poll $mode"
        ./target/release/fci-latency --seconds "$secs" --rounds 1 --idle-poll "$mode" --json "$out/$mode-$i.json"
    done
done
python3 - "$out" "$runs" "$secs" <<'PY'
import json, sys
out, runs, secs = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
rows = []
for i in range(1, runs + 1):
    for mode in ("false", "true"):
        d = json.load(open(f"{out}/{mode}-{i}.json"))
        for r in d["rounds"]:
            steal = r["steal_ms_per_cpu"]
            rows.append({"run": i, "idle_poll": mode == "true", "client": r["client"], "p50_us": r["p50_us"],
                         "p99_us": r["p99_us"], "p999_us": r["p999_us"], "commands_lost": r["commands_lost"],
                         "round_trips": r["round_trips"],
                         "steal_pct": round(100 * sum(steal) / (len(steal) * 1000 * secs), 2) if steal else None})
def pooled(poll, client):
    sel = [r for r in rows if r["idle_poll"] == poll and r["client"] == client]
    return {"commands_lost": sum(r["commands_lost"] for r in sel), "round_trips": sum(r["round_trips"] for r in sel),
            "p99_us_per_run": [r["p99_us"] for r in sel], "steal_pct_per_run": [r["steal_pct"] for r in sel]}
summary = {c: {"sleep": pooled(False, c), "poll": pooled(True, c)} for c in ("bare-udp", "libfranka-rs")}
json.dump({"command": f"tools/bench/idle-poll-ab.sh {runs} {secs}", "seconds_per_round": secs, "runs": rows,
           "pooled": summary}, open("docs/data/idle-poll-ab.json", "w"), indent=1)
for c, v in summary.items():
    for m in ("sleep", "poll"):
        print(f"{c:<13} idle CPUs {m:<5}: {v[m]['commands_lost']} commands lost in {v[m]['round_trips']} round trips; "
              f"p99 per run {v[m]['p99_us_per_run']} us; steal % per run {v[m]['steal_pct_per_run']}")
PY
