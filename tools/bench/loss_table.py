#!/usr/bin/env python3
"""The loss table of docs/results.md ("Loss, fairly") from docs/data/loss-*.json (written by
tools/bench/loss-tradeoff.sh): per loss setting and bound, the held-out rows of exhaustive search,
the bare deadband, the guarded deadband (heartbeat and loss-aware redundancy) and the resynchronised
deadband (heartbeat and a mirror rebuilt from the receive reports), with the pooled
p99.9 over 100 ms windows and its 95 % bootstrap interval.
Usage: tools/bench/loss_table.py [--prefix PREFIX] [BOUND ...]   (default 0.0625 0.125; --prefix kalman-
reads docs/data/loss-kalman-*.json, the runs over the Kalman twin)"""
import json
import os
import sys

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
SETTINGS = [
    ("none", "none"),
    ("bernoulli-1pct", "1 % Bernoulli"),
    ("bernoulli-10pct", "10 % Bernoulli"),
    ("burst5-1pct", "1 %, bursts of 5"),
    ("burst5-10pct", "10 %, bursts of 5"),
]
POLICIES = [("exhaustive-search", "exhaustive search"), ("deadband", "deadband"), ("deadband-guarded", "deadband, guarded"), ("deadband-resynced", "deadband, resynced")]
NAMES = {0.0625: "1/16", 0.125: "1/8", 0.4375: "7/16"}
args = sys.argv[1:]
prefix = ""
if args[:1] == ["--prefix"]:
    prefix, args = args[1], args[2:]
bounds = [float(b) for b in args] or [0.0625, 0.125]

print("| loss | bound | policy | load | kB/s | error / bound, mean (max) | met | p99.9 deg² [95 %] |")
print("|---|---|---|---:|---:|---:|---:|---:|")
for name, label in SETTINGS:
    path = os.path.join(ROOT, "docs", "data", f"loss-{prefix}{name}.json")
    if not os.path.exists(path):
        continue
    doc = json.load(open(path))
    tails = {(t["policy"], t["constraint_ratio"], t["split"]): t["tail_deg2"] for t in doc["pooled_tails"]}
    for b in bounds:
        for policy, plabel in POLICIES:
            g = [r for r in doc["rows"] if r["policy"] == policy and r["constraint_ratio"] == b and r["split"] == "held-out"]
            if not g:
                continue
            ob = [r["avg_error_deg2"] / (b * r["baseline_error_deg2"]) for r in g]
            met = sum(r["constraint_met"] for r in g)
            load = sum(r["load"] for r in g) / len(g)
            kbs = sum(r["wire_bytes_per_s"] for r in g) / len(g) / 1000
            t = tails[(policy, b, "held-out")]["p999"]
            tail = "—" if t is None else f"{t['value']:.3g} [{t['lo']:.3g}, {t['hi']:.3g}]"
            print(f"| {label} | {NAMES.get(b, b)} | {plabel} | {100 * load:.2f} % | {kbs:.1f} | {sum(ob) / len(ob):.2f} ({max(ob):.2f}) | {met}/{len(g)} | {tail} |")
