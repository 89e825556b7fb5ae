"""The calibrated sender told its bound as a user gives it (tools/bench/calibrated-bounds.sh).

Usage: calibrated_bounds_table.py BOUNDS.json ORACLE.json [BOUNDS.json ORACLE.json ...]
Each BOUNDS file (calibrated-bounds) is paired with the calibrated.sh file of the same loss, whose
held-out rows give the oracle's load for each (session, bound) and the session's Baseline, which
must equal (to rounding) the one the BOUNDS rows were judged against (the same session on the
same channel);
the script stops where it does not. For each motion family: told the fraction, the share of
sessions that met each bound, their mean load, the oracle's and the mean of load over oracle;
told one absolute bound, the share that met it and the mean load.
"""
import json
import sys

RATIOS = {0.0625: "1/16", 0.125: "1/8", 0.4375: "7/16"}


def table(bounds_path, oracle_path):
    doc = json.load(open(bounds_path))
    rows = doc["rows"]
    held = [r for r in json.load(open(oracle_path))["rows"] if r["split"] == "held-out"]
    base = {r["session"]: r["baseline_error_deg2"] for r in held}
    oracle = {(r["session"], r["constraint_ratio"]): r.get("oracle_load") for r in held
              if r["policy"] == "calibrated"}
    for r in rows:
        theirs = base.get(r["session"])
        # equal to rounding (the runs were built apart: a last digit may differ)
        if theirs is None or abs(theirs - r["baseline_error_deg2"]) > 1e-12 * theirs:
            sys.exit(f"{bounds_path}: {r['session']}'s Baseline {r['baseline_error_deg2']} is not "
                     f"{oracle_path}'s {base.get(r['session'])}: not the same session and channel")
    loss = "no loss" if not doc["loss"] else (
        f"{doc['loss']:.0%} loss" + (f" in bursts of mean length {doc['burst']:g}" if doc["burst"] else ""))
    print(f"{bounds_path} ({loss}; oracle from {oracle_path})")
    print()
    print("| motion | bound | met | load | oracle | ratio |")
    print("|---|---|---:|---:|---:|---:|")
    motions = list(dict.fromkeys(r["motion"] for r in rows))
    for motion in motions:
        for ratio in sorted({r["constraint_ratio"] for r in rows if r["mode"] == "fraction"}):
            g = [r for r in rows if r["motion"] == motion and r["mode"] == "fraction"
                 and r["constraint_ratio"] == ratio]
            with_oracle = [(r, oracle.get((r["session"], ratio))) for r in g]
            with_oracle = [(r, o) for r, o in with_oracle if o]
            met = 100 * sum(r["constraint_met"] for r in g) / len(g)
            load = sum(r["load"] for r in g) / len(g)
            orl = sum(o for _, o in with_oracle) / len(with_oracle) if with_oracle else float("nan")
            over = sum(r["load"] / o for r, o in with_oracle) / len(with_oracle) if with_oracle else float("nan")
            print(f"| {motion} | {RATIOS.get(ratio, ratio)} of its Baseline, measured | {met:.0f} % "
                  f"| {100 * load:.2f} % | {100 * orl:.2f} % | {over:.2f} |")
        g = [r for r in rows if r["motion"] == motion and r["mode"] == "absolute"]
        met = 100 * sum(r["constraint_met"] for r in g) / len(g)
        load = sum(r["load"] for r in g) / len(g)
        print(f"| {motion} | {doc['absolute_bound_deg2']:.3e} deg² | {met:.0f} % | {100 * load:.2f} % | — | — |")
    print()


def main():
    args = sys.argv[1:]
    if len(args) < 2 or len(args) % 2:
        sys.exit(__doc__)
    for i in range(0, len(args), 2):
        table(args[i], args[i + 1])


if __name__ == "__main__":
    main()
