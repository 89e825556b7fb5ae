#!/usr/bin/env python3
"""docs/data/rt-bench-series.json from the runs of tools/bench/rt-bench-series.sh (out/rt-bench-series).
Usage: tools/bench/rt_series_summary.py OUT_DIR RUNS SECONDS LOAD..."""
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
            "tick_p999_us": lp["tick_us"]["p999"], "tick_max_us": lp["tick_us"]["max"],
            "bare_publisher_p999_us": d["bare_publisher"]["lateness_us"]["p999"],
            "bare_publisher_cyclictest_p999_us": d["bare_publisher"]["cyclictest"]["latency_us"]["p999"],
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
