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

rows = [r for r in d["rows"] if "loop_late_wakeups" in r]
if rows:
    print()
    print("| load | run | late wake-ups: loop (behind its work + woken late) / cyclictest | woken-late ratio | sim arm's work p50 / p99.9 / max µs | tick p50 / p99.9 / max µs | host steal ms (CPU 0, 1) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        wl = "—" if not r["cyclictest_overruns"] else f"{r['loop_woken_late'] / r['cyclictest_overruns']:.2f}"
        print(f"| {r['load']} | {r['run']} | {r['loop_late_wakeups']} ({r['loop_late_overdue']} + {r['loop_woken_late']}) / {r['cyclictest_overruns']} "
              f"| {wl} | {r['backend_p50_us']:.0f} / {r['backend_p999_us']:.0f} / {r['backend_max_us']:.0f} "
              f"| {r['tick_p50_us']:.0f} / {r['tick_p999_us']:.0f} / {r['tick_max_us']:.0f} "
              f"| {', '.join(f'{v:.0f}' for v in r['steal_ms_per_cpu'])} |")
    print()
    print("| load | late wake-ups, all runs: loop / cyclictest (ratio) | woken late only: loop / cyclictest (ratio) | host steal, all runs, ms |")
    print("|---|---:|---:|---:|")
    for load, s in d["by_load"].items():
        if "late_wakeups_loop" not in s:
            continue
        f = lambda v: "—" if v is None else f"{v:.2f}"
        print(f"| {load} | {s['late_wakeups_loop']} / {s['overruns_cyclictest']} ({f(s['ratio_late_wakeups_pooled'])}) "
              f"| {s['woken_late_loop']} / {s['overruns_cyclictest']} ({f(s['ratio_woken_late_pooled'])}) | {s['steal_ms_total']:.0f} |")
