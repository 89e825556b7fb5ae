#!/usr/bin/env python3
"""Renders the held-out tables of docs/results.md from the JSON of `agent eval --json`
(docs/data/held-out-*.json, docs/data/table2-held-out-*.json).

Usage: tools/bench/held_out_table.py [--motion PREFIX] [--scored-on LIST] [--drop LIST] [--merge]
                                    [--full-grid FILE.json] FILE.json ...
  --motion PREFIX   only the held-out rows whose motion starts with PREFIX, e.g. "recording"
  --scored-on LIST  only these motions, comma-separated ("training" is a policy's own session),
                    e.g. "training,star"
  --drop LIST       leave out these policies, comma-separated (e.g. "deadband-resynced", which
                    without loss is the guarded deadband's rows again)
  --merge           one table from every file: each (policy, bound, split, motion) from the first
                    file that has it. The static senders are in every file of one evaluation; a
                    static row that differs between two files is an error (the runs did not
                    score the same thing), not a choice.
  --full-grid FILE  with --merge: a run of the static senders alone whose exhaustive search took
                    every W (--w-step 1); its search rows join the table as "exhaustive-search,
                    full W grid" beside the coarse grid's, and every other row it shares with
                    the merged files must be the same (the same sessions, tuned the same way).
"""
import argparse
import json
import sys


def fmt_est(e):
    if e is None:
        return "—"
    return f"{e['value']:.3f} [{e['lo']:.3f}, {e['hi']:.3f}]"


def ratio_name(r):
    return {0.0625: "1/16", 0.125: "1/8", 0.4375: "7/16", 1.0: "—"}.get(r, str(r))


def key(r):
    return (r["policy"], r["constraint_ratio"], r["split"], r["motion"])


def load(path):
    doc = json.load(open(path))
    groups = {}
    for r in doc["rows"]:
        groups.setdefault(key(r), []).append(r)
    tails = {key(p): p["tail_deg2"] for p in doc["pooled_tails"]}
    return groups, tails


def same_rows(a, b):
    """Two runs' rows of one static sender agree on what was scored (plan, load, error)."""
    fields = ("session", "tuned_on", "plan", "threshold_deg", "load", "avg_error_deg2", "constraint_met")
    return len(a) == len(b) and all(all(x.get(f) == y.get(f) for f in fields) for x, y in zip(a, b))


def merged(paths, drop=()):
    groups, tails, origin = {}, {}, {}
    for path in paths:
        g, t = load(path)
        for k, rows in g.items():
            if k[0] in drop:
                continue
            if k not in groups:
                groups[k], tails[k], origin[k] = rows, t[k], path
            elif not same_rows(groups[k], rows):
                sys.exit(f"{k} differs between {origin[k]} and {path}: not the same evaluation")
    return groups, tails


FULL_GRID = "exhaustive-search, full W grid"


def with_full_grid(groups, tails, path):
    g, t = load(path)
    for k, rows in g.items():
        if k[0] == "exhaustive-search":
            groups[(FULL_GRID,) + k[1:]], tails[(FULL_GRID,) + k[1:]] = rows, t[k]
        elif k in groups and not same_rows(groups[k], rows):
            sys.exit(f"{k} differs between the merged files and {path}: not the same evaluation")
    return groups, tails


def table(groups, tails, motion=None, scored_on=None, drop=()):
    keys = [k for k in groups if k[0] not in drop]
    order = {"training": 0, "star": 1}
    if motion is not None:
        keys = [k for k in keys if k[2] == "held-out" and k[3].startswith(motion)]
    if scored_on is not None:
        keys = [k for k in keys if k[3] in scored_on]
    keys.sort(key=lambda k: (k[0] != "baseline", k[1], order.get(k[3], 2), k[3], k[0]))
    print("| policy | bound | scored on | load | kB/s on the wire | error / bound, mean (max) | time-weighted / per-segment error | met | p99 deg² [95 %] | p99.9 deg² [95 %] |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for k in keys:
        g = groups[k]
        n = len(g)
        load_ = sum(r["load"] for r in g) / n
        kbs = sum(r["wire_bytes_per_s"] for r in g) / n / 1000
        ob = [r["avg_error_deg2"] / (r["constraint_ratio"] * r["baseline_error_deg2"]) for r in g]
        tw = sum(r["time_avg_error_deg2"] / r["avg_error_deg2"] for r in g) / n
        met = sum(1 for r in g if r["constraint_met"])
        t = tails[k]
        scored = "its own session" if k[2] == "train" else f"held-out {k[3]}"
        if k[0] == "baseline":
            print(f"| Baseline | — | its own session | {100*load_:.0f} % | {kbs:.1f} | — | {tw:.3f} | — | {fmt_est(t['p99'])} | {fmt_est(t['p999'])} |")
            continue
        print(f"| {k[0]} | {ratio_name(k[1])} | {scored} | {100*load_:.2f} % | {kbs:.1f} | {sum(ob)/n:.3f} ({max(ob):.2f}) | {tw:.3f} | {met}/{n} | {fmt_est(t['p99'])} | {fmt_est(t['p999'])} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--motion")
    ap.add_argument("--scored-on", type=lambda s: set(s.split(",")))
    ap.add_argument("--drop", type=lambda s: set(s.split(",")), default=set())
    ap.add_argument("--merge", action="store_true")
    ap.add_argument("--full-grid")
    ap.add_argument("files", nargs="+")
    a = ap.parse_args()
    if a.merge:
        print(f"\n{' + '.join(a.files + ([a.full_grid] if a.full_grid else []))}\n")
        groups, tails = merged(a.files, a.drop)
        if a.full_grid:
            groups, tails = with_full_grid(groups, tails, a.full_grid)
        table(groups, tails, a.motion, a.scored_on, a.drop)
        return
    if a.full_grid:
        sys.exit("--full-grid needs --merge")
    for path in a.files:
        print(f"\n{path}\n")
        table(*load(path), a.motion, a.scored_on, a.drop)


if __name__ == "__main__":
    main()
