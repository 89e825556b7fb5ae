#!/usr/bin/env python3
"""Renders the held-out tables of docs/results.md from docs/data/held-out-*.json (written by
tools/bench/held-out.sh). Usage: tools/bench/held_out_table.py [--motion PREFIX] FILE.json ...
(--motion: only the held-out rows whose motion starts with PREFIX, e.g. "recording")."""
import json
import sys


def fmt_est(e):
    if e is None:
        return "—"
    return f"{e['value']:.3f} [{e['lo']:.3f}, {e['hi']:.3f}]"


def ratio_name(r):
    return {0.0625: "1/16", 0.125: "1/8", 0.4375: "7/16", 1.0: "—"}.get(r, str(r))


args = sys.argv[1:]
motion = None
if args[:1] == ["--motion"]:
    motion, args = args[1], args[2:]

for path in args:
    doc = json.load(open(path))
    rows = doc["rows"]
    tails = {(p["policy"], p["constraint_ratio"], p["split"], p["motion"]): p["tail_deg2"] for p in doc["pooled_tails"]}
    keys = []
    for r in rows:
        k = (r["policy"], r["constraint_ratio"], r["split"], r["motion"])
        if k not in keys:
            keys.append(k)
    print(f"\n{path}\n")
    print("| policy | bound | scored on | load | kB/s on the wire | error / bound, mean (max) | time-weighted / per-segment error | met | p99 deg² [95 %] | p99.9 deg² [95 %] |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|")
    order = {"training": 0, "star": 1}
    if motion is not None:
        keys = [k for k in keys if k[2] == "held-out" and k[3].startswith(motion)]
    keys.sort(key=lambda k: (k[0] != "baseline", k[1], order.get(k[3], 2), k[3], k[0]))
    for k in keys:
        g = [r for r in rows if (r["policy"], r["constraint_ratio"], r["split"], r["motion"]) == k]
        n = len(g)
        load = sum(r["load"] for r in g) / n
        kbs = sum(r["wire_bytes_per_s"] for r in g) / n / 1000
        ob = [r["avg_error_deg2"] / (r["constraint_ratio"] * r["baseline_error_deg2"]) for r in g]
        tw = sum(r["time_avg_error_deg2"] / r["avg_error_deg2"] for r in g) / n
        met = sum(1 for r in g if r["constraint_met"])
        t = tails[k]
        scored = "its own session" if k[2] == "train" else f"held-out {k[3]}"
        if k[0] == "baseline":
            print(f"| Baseline | — | its own session | {100*load:.0f} % | {kbs:.1f} | — | {tw:.3f} | — | {fmt_est(t['p99'])} | {fmt_est(t['p999'])} |")
            continue
        print(f"| {k[0]} | {ratio_name(k[1])} | {scored} | {100*load:.2f} % | {kbs:.1f} | {sum(ob)/n:.3f} ({max(ob):.2f}) | {tw:.3f} | {met}/{n} | {fmt_est(t['p99'])} | {fmt_est(t['p999'])} |")
