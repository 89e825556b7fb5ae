#!/usr/bin/env python3
"""Tunes the twin's Kalman filter so that it does not lose from more data (docs/results.md, "The
twin and more data"): every setting of a small grid runs `n-sweep` at W = 50, 75 and 100 with
n = 2, 3, 5, 10, 25 and W on star seeds 101-110 (none of the sessions the filter is then judged
on); the chosen setting has the fewest n marked worse than a smaller n (3 standard errors,
paired over segments), then the least summed error. Writes docs/data/kalman-tuning.json.

Usage: tools/bench/kalman_tuning.py [--sweep target/release/n-sweep] [--out FILE]
"""
import argparse
import itertools
import json
import os
import subprocess
import tempfile

GRID = {
    "readings_only": [False, True],
    "window": [60, 250],
    "accel_fade_per_s": [10, 20, 40, 80],
    "jerk_psd": [5, 50, 500],  # with r = 1e-4 rad: only jerk_psd / r^2 shapes the filter
}
SEEDS = "101,102,103,104,105,106,107,108,109,110"


def sweep(binary, setting):
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        subprocess.run(
            [binary, "--seeds", SEEDS, "--only", "kalman", "--json", f.name,
             "--kalman-readings-only", str(setting["readings_only"]).lower(),
             "--kalman-window", str(setting["window"]),
             "--kalman-fade", str(setting["accel_fade_per_s"]),
             "--kalman-jerk-psd", str(setting["jerk_psd"]), "--kalman-r-rad", "1e-4"],
            check=True, stdout=subprocess.DEVNULL)
        return json.load(open(f.name))["sweeps"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sweep", default="target/release/n-sweep")
    ap.add_argument("--out", default="docs/data/kalman-tuning.json")
    a = ap.parse_args()
    rows = []
    keys = list(GRID)
    for values in itertools.product(*(GRID[k] for k in keys)):
        setting = dict(zip(keys, values))
        sweeps = sweep(a.sweep, setting)
        errors = {str(s["w"]): {str(p["n"]): p["avg_error_deg2"] for p in s["points"]} for s in sweeps}
        grows = sum(p["grows"] for s in sweeps for p in s["points"])
        total = sum(v for e in errors.values() for v in e.values())
        rows.append({**setting, "r_rad": 1e-4, "marked_worse": grows, "summed_error_deg2": total,
                     "avg_error_deg2": errors})
        print(f"{setting} marked {grows} summed {total:.4f}", flush=True)
    best = min(rows, key=lambda r: (r["marked_worse"], r["summed_error_deg2"]))
    doc = {"tuning_seeds": SEEDS, "w": [50, 75, 100], "n": [2, 3, 5, 10, 25, "w"], "grid": GRID,
           "rule": "fewest marked worse, then least summed error", "chosen": best, "settings": rows}
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out, "w") as f:
        json.dump(doc, f, indent=1)
    print("chosen:", {k: best[k] for k in keys}, "marked", best["marked_worse"])


if __name__ == "__main__":
    main()
