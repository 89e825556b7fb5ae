#!/usr/bin/env python3
"""docs/data/cyclictest-pair.json from the runs of tools/bench/cyclictest-pair.sh, and its table.
Usage: cyclictest_pair.py OUT_DIR RUNS SECONDS LOAD...   (writes the JSON, prints the tables)
       cyclictest_pair.py                                (prints the tables of the committed JSON)"""
import json
import statistics
import sys

DEST = "docs/data/cyclictest-pair.json"


def parse(path):
    """cyclictest -h: 'BUCKET_US COUNT' lines, then '# Max Latencies' and '# Histogram Overflows'."""
    hist, mx, over = [], None, 0
    for line in open(path):
        text = line.strip()
        if text.startswith("# Max Latencies:"):
            mx = max(int(v) for v in text.split(":")[1].split())
        elif text.startswith("# Histogram Overflows:"):
            over = sum(int(v) for v in text.split(":")[1].split())
        elif text and not text.startswith("#"):
            b, c = text.split()[:2]
            if int(c):
                hist.append((int(b), int(c)))
    if mx is None:
        raise SystemExit(f"{path}: no '# Max Latencies' line (cyclictest failed?)")
    if over:
        hist.append((mx, over))
    n = sum(c for _, c in hist)

    def q(p):
        # the smallest bucket at or above the quantile, as hdrhistogram's value_at_quantile
        k, acc = max(1, round(p * n)), 0
        for b, c in hist:
            acc += c
            if acc >= k:
                return b
        return mx

    return {"wakeups": n, "p50_us": q(0.5), "p99_us": q(0.99), "p999_us": q(0.999), "max_us": mx,
            "overruns": sum(c for b, c in hist if b > 1000)}


def ratio(a, b):
    return a / b if b else None


def table(d):
    print("| load | run | A p99 / p99.9 / max µs | B p99 / p99.9 / max µs | p99.9 ratio A/B | late wake-ups A / B |")
    print("|---|---:|---:|---:|---:|---:|")
    for r in d["rows"]:
        a, b = r["a"], r["b"]
        rr = "—" if r["ratio_p999"] is None else f"{r['ratio_p999']:.2f}"
        print(f"| {r['load']} | {r['run']} | {a['p99_us']} / {a['p999_us']} / {a['max_us']} "
              f"| {b['p99_us']} / {b['p999_us']} / {b['max_us']} | {rr} | {a['overruns']} / {b['overruns']} |")
    print()
    print("| load | runs | p99.9 ratio A/B: min – max | runs outside 1/1.2 – 1.2 | late wake-ups, all runs: A / B |")
    print("|---|---:|---:|---:|---:|")
    for load, s in d["by_load"].items():
        print(f"| {load} | {s['runs']} | {s['ratio_p999_min']:.2f} – {s['ratio_p999_max']:.2f} "
              f"| {s['runs_outside_1_2x']}/{s['runs']} | {s['overruns_a']} / {s['overruns_b']} |")


def main():
    if len(sys.argv) == 1:
        table(json.load(open(DEST)))
        return
    out, runs, secs, loads = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
    rows = []
    for load in loads:
        for i in range(1, runs + 1):
            a, b = parse(f"{out}/{load}-{i}-a.txt"), parse(f"{out}/{load}-{i}-b.txt")
            rows.append({"load": load, "run": i, "load_average_1min": float(open(f"{out}/{load}-{i}.loadavg").read()),
                         "a": a, "b": b, "ratio_p999": ratio(a["p999_us"], b["p999_us"]),
                         "ratio_overruns": ratio(a["overruns"], b["overruns"])})
    by = {}
    for load in loads:
        r = [x for x in rows if x["load"] == load]
        rs = [x["ratio_p999"] for x in r if x["ratio_p999"] is not None]
        by[load] = {"runs": len(r), "ratio_p999_min": min(rs), "ratio_p999_max": max(rs),
                    "ratio_p999_median": statistics.median(rs),
                    "runs_outside_1_2x": sum(1 for v in rs if v > 1.2 or v < 1 / 1.2),
                    "overruns_a": sum(x["a"]["overruns"] for x in r), "overruns_b": sum(x["b"]["overruns"] for x in r)}
    d = {"command": "tools/bench/cyclictest-pair.sh " + " ".join(sys.argv[2:4] + loads), "seconds_each": secs,
         "what": "two identical cyclictest processes (SCHED_FIFO 90, 1 kHz, mlockall, unpinned) side by side",
         "rows": rows, "by_load": by}
    json.dump(d, open(DEST, "w"), indent=1)
    table(d)


main()
