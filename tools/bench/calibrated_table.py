#!/usr/bin/env python3
"""Renders the self-calibrating sender's held-out table of docs/results.md from the JSON of
`agent eval --calibrated --json` (tools/bench/calibrated.sh).

Usage: tools/bench/calibrated_table.py FILE.json ...   (one table per file)

For each held-out motion family and bound: the share of (policy, session) pairs that met the
bound for the calibrated sender (tuned on nothing: one pair a session) and for the static senders
tuned on star seeds 1-10 (ten pairs a session); the calibrated sender's mean load, the oracle's
(the least load of a static choice tuned on that very session that met the bound: exhaustive
search or the plain deadband) and the mean of the ratio of the two; the pooled p99.9 of the
error over 100 ms windows of the calibrated sender and of the tuned deadband (a maximum where
the pool holds fewer than 1000 windows).
"""
import json
import sys

RATIOS = {0.0625: "1/16", 0.125: "1/8", 0.4375: "7/16"}


def families(rows):
    out = []
    for r in rows:
        if r["split"] == "held-out" and r["motion"] not in out:
            out.append(r["motion"])
    return out


def tail(doc, policy, ratio, motion):
    for p in doc["pooled_tails"]:
        if (p["policy"], p["constraint_ratio"], p["split"], p["motion"]) == (policy, ratio, "held-out", motion):
            t = p["tail_deg2"]
            if t is None:
                return "—"
            if t.get("count", 0) < 1000:
                return f"max {t['max']:.3f}"
            return f"{t['p999']['value']:.3f}"
    return "—"


def group(rows, motion, ratio, policy):
    return [r for r in rows if r["split"] == "held-out" and r["motion"] == motion
            and r["constraint_ratio"] == ratio and r["policy"] == policy]


def met(g):
    return f"{100 * sum(r['constraint_met'] for r in g) / len(g):.0f} %" if g else "—"


def table(path):
    doc = json.load(open(path))
    rows = doc["rows"]
    print(f"{path}")
    print()
    print("| motion | bound | met: calibrated | deadband | deadband-resynced | exhaustive search "
          "| load: calibrated | oracle | ratio | p99.9: calibrated | deadband |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for motion in families(rows):
        for ratio in sorted({r["constraint_ratio"] for r in rows if r["split"] == "held-out"}):
            cal = group(rows, motion, ratio, "calibrated")
            if not cal:
                continue
            load = sum(r["load"] for r in cal) / len(cal)
            with_oracle = [r for r in cal if r.get("oracle_load")]
            oracle = sum(r["oracle_load"] for r in with_oracle) / len(with_oracle) if with_oracle else float("nan")
            over = (sum(r["load"] / r["oracle_load"] for r in with_oracle) / len(with_oracle)
                    if with_oracle else float("nan"))
            print(f"| {motion} | {RATIOS.get(ratio, ratio)} | {met(cal)} "
                  f"| {met(group(rows, motion, ratio, 'deadband'))} "
                  f"| {met(group(rows, motion, ratio, 'deadband-resynced'))} "
                  f"| {met(group(rows, motion, ratio, 'exhaustive-search'))} "
                  f"| {100 * load:.2f} % | {100 * oracle:.2f} % | {over:.2f} "
                  f"| {tail(doc, 'calibrated', ratio, motion)} | {tail(doc, 'deadband', ratio, motion)} |")
    print()


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        table(path)


if __name__ == "__main__":
    main()
