#!/usr/bin/env python3
"""docs/data/rt-bench-series.json from the runs of tools/bench/rt-bench-series.sh (out/rt-bench-series).
Usage: tools/bench/rt_series_summary.py OUT_DIR RUNS SECONDS LOAD...   (SERIES_JSON: where to write it)"""
import json
import os
import statistics
import sys
dest = os.environ.get("SERIES_JSON", "docs/data/rt-bench-series.json")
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
            "tick_p999_us": lp["tick_us"]["p999"], "tick_max_us": lp["tick_us"]["max"],
            "bare_publisher_p999_us": d["bare_publisher"]["lateness_us"]["p999"],
            "bare_publisher_cyclictest_p999_us": d["bare_publisher"]["cyclictest"]["latency_us"]["p999"],
        })
        if "late_wakeups_overdue" in lp:
            # like for like with cyclictest's overruns: wake-ups more than a period late, split by
            # whether the loop was asleep (woken late) or still working when the deadline came
            rows[-1].update({
                "loop_late_wakeups": lp["late_wakeups"], "loop_late_overdue": lp["late_wakeups_overdue"],
                "loop_woken_late": lp["late_wakeups"] - lp["late_wakeups_overdue"],
                "backend_p50_us": lp["backend_us"]["p50"], "backend_p999_us": lp["backend_us"]["p999"],
                "backend_max_us": lp["backend_us"]["max"], "tick_p50_us": lp["tick_us"]["p50"],
                "steal_ms_per_cpu": d["steal_ms_per_cpu"],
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
    if all("loop_late_wakeups" in x for x in r):
        lw, wl = sum(x["loop_late_wakeups"] for x in r), sum(x["loop_woken_late"] for x in r)
        summary[load].update({
            "late_wakeups_loop": lw, "late_overdue_loop": lw - wl, "woken_late_loop": wl,
            "ratio_late_wakeups_pooled": (lw / cy) if cy else None,
            "ratio_woken_late_pooled": (wl / cy) if cy else None,
            "steal_ms_total": sum(sum(x["steal_ms_per_cpu"]) for x in r),
        })
prefix = "" if dest == "docs/data/rt-bench-series.json" else f"SERIES_JSON={dest} "
res = {"command": prefix + "tools/bench/rt-bench-series.sh " + " ".join(sys.argv[2:4] + loads), "seconds_each": secs,
       "rows": rows, "by_load": summary}
json.dump(res, open(dest, "w"), indent=1)
print(json.dumps(summary, indent=1))
