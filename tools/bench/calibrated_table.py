#!/usr/bin/env python3
"""Renders the self-calibrating sender's held-out table of docs/results.md from the JSON of
`agent eval --calibrated --json` (tools/bench/calibrated.sh).

Usage: tools/bench/calibrated_table.py FILE.json ...   (one table per file)

For each held-out motion family and bound, each policy's share of (policy, session) pairs that
met the bound, its mean load, the mean of its load over the oracle's on the sessions the oracle
has a load for (the least load of a static choice tuned on that very session that met the
bound), and the pooled p99.9 of the error over 100 ms windows (a maximum where the pool holds
fewer than 1000 windows).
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


def policies(rows):
    out = []
    for r in rows:
        if r["split"] == "held-out" and r["policy"] not in out:
            out.append(r["policy"])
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


def table(path):
    doc = json.load(open(path))
    rows = doc["rows"]
    print(f"{path}")
    print()
    print("| motion | bound | policy | met | mean load | load / oracle | pooled p99.9 (deg²) |")
    print("|---|---|---|---:|---:|---:|---:|")
    for motion in families(rows):
        for ratio in sorted({r["constraint_ratio"] for r in rows if r["split"] == "held-out"}):
            for policy in policies(rows):
                g = [r for r in rows if r["split"] == "held-out" and r["motion"] == motion
                     and r["constraint_ratio"] == ratio and r["policy"] == policy]
                if not g:
                    continue
                met = sum(r["constraint_met"] for r in g)
                load = sum(r["load"] for r in g) / len(g)
                with_oracle = [r for r in g if r.get("oracle_load")]
                over = (sum(r["load"] / r["oracle_load"] for r in with_oracle) / len(with_oracle)
                        if with_oracle else float("nan"))
                print(f"| {motion} | {RATIOS.get(ratio, ratio)} | {policy} | {met}/{len(g)} ({100 * met / len(g):.0f} %) "
                      f"| {100 * load:.2f} % | {over:.2f} | {tail(doc, policy, ratio, motion)} |")
    print()


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        table(path)


if __name__ == "__main__":
    main()
