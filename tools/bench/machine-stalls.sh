#!/usr/bin/env bash
# The machine's own stalls, without twinsync: cyclictest (Debian rt-tests) alone at SCHED_FIFO 90,
# 1 kHz, every wake-up printed (-v); every wake-up 5 ms or more late, with when it came, and the
# period the long ones fall on -> docs/data/machine-stalls.json.
# Usage: tools/bench/machine-stalls.sh [SECONDS]   (root; default 400 s: three 120 s periods)
set -euo pipefail
cd "$(dirname "$0")/../.."
secs=${1:-400}
command -v cyclictest >/dev/null || apt-get install -y -q rt-tests >/dev/null
mkdir -p out docs/data
cyclictest -m -p 90 -i 1000 -l $((secs * 1000)) -v -q > out/machine-stalls.txt 2>&1 || cyclictest -m -p 90 -i 1000 -l $((secs * 1000)) -v > out/machine-stalls.txt
python3 - "$secs" <<'PY'
import json, re, sys
lat = [(int(m.group(2)), int(m.group(3))) for m in (re.match(r"\s*(\d+):\s*(\d+):\s*(\d+)", l) for l in open("out/machine-stalls.txt")) if m]
vals = sorted(v for _, v in lat)
n = len(vals)
late = [{"at_s": i / 1000, "us": v} for i, v in lat if v >= 5000]
# one event per stall: wake-ups within 0.5 s of each other belong to it
events = []
for e in late:
    if events and e["at_s"] - events[-1]["last_s"] <= 0.5:
        events[-1]["longest_us"] = max(events[-1]["longest_us"], e["us"]); events[-1]["last_s"] = e["at_s"]
    else:
        events.append({"at_s": e["at_s"], "last_s": e["at_s"], "longest_us": e["us"]})
out = {
    "command": f"tools/bench/machine-stalls.sh {sys.argv[1]}",
    "wakeups": n,
    "lateness_us": {"p50": vals[n // 2], "p99": vals[int(n * 0.99)], "p999": vals[int(n * 0.999)], "max": vals[-1]},
    "late_over_1ms": sum(1 for v in vals if v > 1000),
    "stalls_5ms": events,
    "intervals_s": [round(b["at_s"] - a["at_s"], 3) for a, b in zip(events, events[1:])],
}
json.dump(out, open("docs/data/machine-stalls.json", "w"), indent=1)
print(json.dumps(out, indent=1))
PY
