#!/usr/bin/env python3
"""The JSON of one long fuzz run (docs/data/fuzz/TARGET.json) from libFuzzer's log of it:
tools/fuzz/summary.py TARGET RUNS_ASKED EXIT_CODE SECONDS LOG [--commit C] [--before JSON].
tools/fuzz/run.sh long calls it; a run stopped by hand (SIGINT: libFuzzer prints "run
interrupted" and its final stats) is recorded as stopped early, not as a crash.

With --before (tools/fuzz/run.sh resume), the run continued from the corpus the recorded run(s)
left: the record's executions and seconds are the sum over its runs, its coverage and corpus
the last run's (libFuzzer loads the whole kept corpus first), and `runs` lists each run with the
commit it fuzzed, so a total made over changed code says so.

With --forks N above 1 (libFuzzer's -fork=N) the parent's log has no final stats: executions,
coverage and corpus come from its per-job status lines ("#N: cov: ..."), the executions from the
last of them or from its "fuzzed for N iterations" when it stops at RUNS, whichever is larger."""
import argparse
import json
import re

ap = argparse.ArgumentParser()
ap.add_argument("target")
ap.add_argument("runs", type=int)
ap.add_argument("rc", type=int)
ap.add_argument("secs", type=int)
ap.add_argument("log")
ap.add_argument("--commit")
ap.add_argument("--before")
ap.add_argument("--forks", type=int, default=1)
a = ap.parse_args()

text = open(a.log, errors="replace").read()
stats = dict(re.findall(r"stat::(\w+):\s+(\d+)", text))
status = re.findall(r"#(\d+)\s+(?:DONE|REDUCE|NEW|pulse)\s+cov: (\d+) ft: (\d+) corp: (\d+)", text)
if a.forks > 1:
    status = re.findall(r"#(\d+): cov: (\d+) ft: (\d+) corp: (\d+) exec/s:? (\d+)", text)
    done = [int(n) for n in re.findall(r"INFO: fuzzed for (\d+) iterations", text)]
    n = max([int(s[0]) for s in status] + done + [0])
    stats = {"number_of_executed_units": n, "average_exec_per_sec": round(n / a.secs) if a.secs else 0}
last = status[-1] if status else (None, None, None, None)
stopped = "libFuzzer: run interrupted" in text or "libFuzzer: a child was interrupted" in text
crashed = a.rc != 0 and not stopped
executions = int(stats.get("number_of_executed_units", last[0] or 0))
this = {
    "commit": a.commit, "runs_asked": a.runs, "executions": executions,
    "seconds": a.secs, "execs_per_s": int(stats.get("average_exec_per_sec", 0)), "forks": a.forks,
    "stopped_early": stopped or executions < a.runs, "crashes": 1 if crashed else 0,
}
runs = [this]
asked = a.runs
if a.before:
    prev = json.load(open(a.before))
    if prev.get("crashes"):
        raise SystemExit(f"{a.before}: the recorded run crashed; fix the find and start a new run (long), not resume")
    earlier = prev.get("runs") or [{k: prev.get(k) for k in
                                    ("commit", "runs_asked", "executions", "seconds", "execs_per_s", "stopped_early", "crashes")}]
    runs = earlier + [this]
    asked = prev["runs_asked"]
total = sum(r["executions"] for r in runs)
print(json.dumps({
    "target": a.target, "engine": "libFuzzer via cargo-fuzz (RUSTC_BOOTSTRAP=1, sanitizer none, debug assertions)",
    "runs_asked": asked, "executions": total,
    "coverage_edges": int(last[1]) if last[1] else None, "features": int(last[2]) if last[2] else None,
    "corpus": int(last[3]) if last[3] else None, "seconds": sum(r["seconds"] for r in runs),
    "execs_per_s": this["execs_per_s"], "peak_rss_mb": int(stats["peak_rss_mb"]) if "peak_rss_mb" in stats else None,
    "stopped_early": total < asked, "crashes": this["crashes"], "exit": a.rc,
    "runs": runs,
}, indent=2))
