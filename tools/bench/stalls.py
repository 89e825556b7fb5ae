#!/usr/bin/env python3
"""The machine's stalls as the arm saw them: every gap of 5 ms or more between consecutive
frames in rt-core's own recording (`--record`, the `stamp_ns` column: the robot's clock), with
when it came, and how the long ones (20 ms or more: the Panda stops with
communication_constraints_violation) fall on a 120 s period.

Usage: tools/bench/stalls.py FRAMES_CSV [--json docs/data/soak-stalls.json] [--period 120]
"""
import argparse
import csv
import json
import statistics


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frames_csv")
    ap.add_argument("--json", default="docs/data/soak-stalls.json")
    ap.add_argument("--period", type=float, default=120.0)
    ap.add_argument("--min-ms", type=int, default=5)
    a = ap.parse_args()
    gaps, reflexes, n = [], 0, 0
    first = prev = None
    prev_reflex = False
    with open(a.frames_csv) as f:
        rows = csv.reader(f)
        head = next(rows)
        stamp, status = head.index("stamp_ns"), head.index("status")
        for r in rows:
            n += 1
            slot = int(r[stamp]) // 1_000_000
            st = int(r[status])
            if first is None:
                first = slot
            if prev is not None and slot - prev >= a.min_ms:
                gaps.append({"at_s": round((prev - first) / 1000, 3), "ms": slot - prev})
            reflex = bool(st & 16)
            if reflex and not prev_reflex:
                reflexes += 1
            prev_reflex = reflex
            prev = slot
    seconds = (prev - first) / 1000 if prev is not None else 0
    long = [g for g in gaps if g["ms"] >= 20]
    # phase of every gap on the period, and how tightly the long ones share one phase
    phase_of = lambda g: g["at_s"] % a.period
    phases = [phase_of(g) for g in long]
    spread = None
    if phases:
        ref = phases[0]
        d = [((p - ref + a.period / 2) % a.period) - a.period / 2 for p in phases]
        spread = round(max(d) - min(d), 3)
    # for each period, the longest gap within 0.5 s of the long gaps' phase
    on_phase = []
    if phases:
        ph = phases[0]
        k = 0
        while k * a.period + ph <= seconds:
            t = k * a.period + ph
            near = [g["ms"] for g in gaps if abs(g["at_s"] - t) <= 0.5]
            on_phase.append({"period": k, "at_s": round(t, 3), "longest_gap_ms": max(near) if near else 0})
            k += 1
    intervals = [round(b["at_s"] - a_["at_s"], 3) for a_, b in zip(long, long[1:])]
    out = {
        "command": f"tools/bench/stalls.py {a.frames_csv}",
        "frames": n,
        "seconds": round(seconds, 3),
        "gaps_at_least_ms": a.min_ms,
        "gaps": len(gaps),
        "gaps_per_minute": round(60 * len(gaps) / seconds, 2) if seconds else None,
        "gap_ms_median": statistics.median([g["ms"] for g in gaps]) if gaps else None,
        "long_gaps_20ms": long,
        "long_gap_intervals_s": intervals,
        "long_gap_phase_spread_s": spread,
        "period_s": a.period,
        "on_phase_per_period": on_phase,
        "reflexes": reflexes,
        "all_gaps": gaps,
    }
    with open(a.json, "w") as f:
        json.dump(out, f, indent=1)
    print(json.dumps({k: v for k, v in out.items() if k != "all_gaps"}, indent=1))


if __name__ == "__main__":
    main()
