#!/usr/bin/env python3
"""The JSON of one long fuzz run (docs/data/fuzz/TARGET.json) from libFuzzer's log of it:
tools/fuzz/summary.py TARGET RUNS_ASKED EXIT_CODE SECONDS LOG. tools/fuzz/run.sh long calls it;
a run stopped by hand (SIGINT: libFuzzer prints "run interrupted" and its final stats) is
recorded as stopped early, not as a crash."""
import json
import re
import sys

t, runs, rc, secs, log = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
text = open(log, errors="replace").read()
stats = dict(re.findall(r"stat::(\w+):\s+(\d+)", text))
status = re.findall(r"#(\d+)\s+(?:DONE|REDUCE|NEW|pulse)\s+cov: (\d+) ft: (\d+) corp: (\d+)", text)
last = status[-1] if status else (None, None, None, None)
stopped = "libFuzzer: run interrupted" in text
crashed = rc != 0 and not stopped
print(json.dumps({
    "target": t, "engine": "libFuzzer via cargo-fuzz (RUSTC_BOOTSTRAP=1, sanitizer none, debug assertions)",
    "runs_asked": runs, "executions": int(stats.get("number_of_executed_units", last[0] or 0)),
    "coverage_edges": int(last[1]) if last[1] else None, "features": int(last[2]) if last[2] else None,
    "corpus": int(last[3]) if last[3] else None, "seconds": secs,
    "execs_per_s": int(stats.get("average_exec_per_sec", 0)), "peak_rss_mb": int(stats.get("peak_rss_mb", 0)),
    "stopped_early": stopped, "crashes": 1 if crashed else 0, "exit": rc,
}, indent=2))
