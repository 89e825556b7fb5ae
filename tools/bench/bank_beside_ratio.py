"""The two controllers of the calibrated sender side by side on the held-out families
(tools/bench/calibrated-bounds.sh): for each loss, motion family and bound, the share of sessions
that met it and the mean of load over the oracle's (told the fraction), or the mean load (told
the absolute bound), with the ratio controller and with the bank controller.

Usage: bank_beside_ratio.py [DATA_DIR]   (docs/data by default)
The oracle's rows are those of calibrated.sh's file of the same loss; the script stops where a
session's Baseline differs from the oracle file's (not the same session and channel) or where the
two controllers' files do not hold the same sessions and bounds.
"""
import json
import pathlib
import sys

LOSSES = [("", "none"), ("-loss0.1", "10 % Bernoulli"), ("-burst0.01x5", "1 % in bursts of 5")]
RATIOS = {0.0625: "1/16", 0.125: "1/8", 0.4375: "7/16"}


def load(path):
    return json.loads(pathlib.Path(path).read_text())


def cells(rows, oracle, motion, mode, ratio):
    g = [r for r in rows if r["motion"] == motion and r["mode"] == mode and r["constraint_ratio"] == ratio]
    met = sum(r["constraint_met"] for r in g) / len(g)
    if mode == "absolute":
        return f"{met:.0%}", f"{100 * sum(r['load'] for r in g) / len(g):.2f} %"
    over = [r["load"] / oracle[(r["session"], ratio)] for r in g if oracle.get((r["session"], ratio))]
    return f"{met:.0%}", (f"{sum(over) / len(over):.2f}×" if over else "—")


def main(folder):
    d = pathlib.Path(folder)
    print("| loss | motion | bound | met, ratio | met, bank | load over the oracle (absolute: load), ratio | the same, bank |")
    print("|---|---|---|---:|---:|---:|---:|")
    for suffix, loss in LOSSES:
        ratio_doc = load(d / f"calibrated-bounds{suffix}.json")
        bank_doc = load(d / f"calibrated-bounds-bank{suffix}.json")
        held = [r for r in load(d / f"calibrated-held-out{suffix}.json")["rows"] if r["split"] == "held-out"]
        base = {r["session"]: r["baseline_error_deg2"] for r in held}
        oracle = {(r["session"], r["constraint_ratio"]): r.get("oracle_load") for r in held
                  if r["policy"] == "calibrated"}
        key = lambda doc: sorted((r["session"], r["mode"], r["constraint_ratio"]) for r in doc["rows"])
        if key(ratio_doc) != key(bank_doc):
            sys.exit(f"{suffix or 'no loss'}: the two controllers' files hold different sessions or bounds")
        for doc in (ratio_doc, bank_doc):
            for r in doc["rows"]:
                b = base.get(r["session"])
                if b is None or abs(b - r["baseline_error_deg2"]) > 1e-12 * b:
                    sys.exit(f"{r['session']}: Baseline {r['baseline_error_deg2']} is not the oracle file's {b}")
        motions = list(dict.fromkeys(r["motion"] for r in ratio_doc["rows"]))
        bounds = [("fraction", q) for q in sorted(RATIOS)] + [("absolute", None)]
        for motion in motions:
            for mode, q in bounds:
                name = RATIOS[q] if mode == "fraction" else f"{ratio_doc['absolute_bound_deg2']:.3e} deg²"
                (mr, lr), (mb, lb) = (cells(doc["rows"], oracle, motion, mode, q) for doc in (ratio_doc, bank_doc))
                print(f"| {loss} | {motion} | {name} | {mr} | {mb} | {lr} | {lb} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/data")
