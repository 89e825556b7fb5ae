#!/usr/bin/env python3
"""Markdown table of docs/data/rt-bench-series.json (tools/bench/rt-bench-series.sh)."""
import json
import sys

d = json.load(open(sys.argv[1] if len(sys.argv) > 1 else "docs/data/rt-bench-series.json"))
print("| load | run | load avg | loop p99 / p99.9 / max µs | cyclictest p99 / p99.9 / max µs | p99.9 ratio | overruns loop / cyclictest |")
print("|---|---:|---:|---:|---:|---:|---:|")
for r in d["rows"]:
    print(f"| {r['load']} | {r['run']} | {r['load_average_1min']:.2f} "
          f"| {r['loop_p99_us']:.0f} / {r['loop_p999_us']:.0f} / {r['loop_max_us']:.0f} "
          f"| {r['cyclictest_p99_us']:.0f} / {r['cyclictest_p999_us']:.0f} / {r['cyclictest_max_us']:.0f} "
          f"| {r['ratio_p999']:.2f} | {r['loop_overruns']} / {r['cyclictest_overruns']} |")
print()
print("| load | runs | p99.9 ratio median (max) | runs within 1.2x | overruns, all runs: loop / cyclictest (ratio) |")
print("|---|---:|---:|---:|---:|")
for load, s in d["by_load"].items():
    ratio = "—" if s["ratio_overruns_pooled"] is None else f"{s['ratio_overruns_pooled']:.2f}"
    print(f"| {load} | {s['runs']} | {s['ratio_p999_median']:.2f} ({s['ratio_p999_max']:.2f}) "
          f"| {s['runs_within_1_2x_p999']}/{s['runs']} | {s['overruns_loop']} / {s['overruns_cyclictest']} ({ratio}) |")
