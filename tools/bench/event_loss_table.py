#!/usr/bin/env python3
"""The under-loss table of docs/results.md ("A learned event-triggered sender") from the JSON
tools/bench/event-triggered.sh writes: held-out rows at the training speed only.
Usage: tools/bench/event_loss_table.py docs/data/event-triggered-loss0.01.json ..."""
import json
import sys

NAMES = {"loss0.01": "1 % Bernoulli", "loss0.1": "10 % Bernoulli", "loss0.1-burst5": "10 %, bursts of 5"}
ORDER = ["event-triggered", "deadband", "deadband-guarded", "exhaustive-search"]


def est(e):
    return "—" if e is None else f"{e['value']:.3g} [{e['lo']:.3g}, {e['hi']:.3g}]"


for path in sys.argv[1:]:
    doc = json.load(open(path))
    setting = path.rsplit("event-triggered-", 1)[-1].removesuffix(".json")
    tails = {(p["policy"], p["split"], p["motion"]): p["tail_deg2"] for p in doc["pooled_tails"]}
    for policy in ORDER:
        g = [r for r in doc["rows"] if r["policy"] == policy and r["split"] == "held-out" and r["motion"] == "star"]
        if not g:
            continue
        ob = [r["avg_error_deg2"] / (r["constraint_ratio"] * r["baseline_error_deg2"]) for r in g]
        met = sum(r["constraint_met"] for r in g)
        load = sum(r["load"] for r in g) / len(g)
        t = tails[(policy, "held-out", "star")]
        print(f"| {NAMES.get(setting, setting)} | {policy} | {100 * load:.2f} % | {sum(ob) / len(ob):.2f} ({max(ob):.2f}) | {met}/{len(g)} | {est(t['p999'])} |")
