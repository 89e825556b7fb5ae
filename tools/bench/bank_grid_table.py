"""The bank controller's tuning runs (tools/bench/bank-grid.sh) as one markdown table: per
variant and condition, for each bound, the share of the ten tuning sessions that met it, the mean
load and the mean error over the bound."""

import json
import pathlib
import sys

ORDER = ["ratio", "first", "mean-h200", "start-middle", "chosen", "floor-tolerance-0.1",
         "floor-tolerance-1", "horizon-80", "quantile-0.9", "loss-ratio", "bank-lossless", "lossy-mean", "lossy-quantile-0.97",
         "lossy-margin-0.05"]
CONDITIONS = {"none": "none", "loss0.1": "10 % Bernoulli", "burst": "1 % in bursts of 5"}


def bound_name(mode, ratio):
    if mode == "absolute":
        return "7.008e-2 deg²"
    return {0.0625: "1/16", 0.125: "1/8", 0.4375: "7/16"}[ratio]


def main(folder):
    files = sorted(pathlib.Path(folder).glob("*.json"))
    if not files:
        sys.exit(f"no runs in {folder}")
    bounds = ["1/16", "1/8", "7/16", "7.008e-2 deg²"]
    print("| variant | loss | " + " | ".join(f"{b}: met, load, error/bound" for b in bounds) + " |")
    print("|---|---|" + "---|" * len(bounds))
    keyed = []
    for f in files:
        name, cond = f.stem.rsplit("-", 1)
        keyed.append((list(CONDITIONS).index(cond), ORDER.index(name), name, cond, f))
    for _, _, name, cond, f in sorted(keyed):
        rows = json.loads(f.read_text())["rows"]
        if {r["motion"] for r in rows} != {"star"} or len({r["session"] for r in rows}) != 10:
            sys.exit(f"{f}: not the ten tuning star sessions")
        cells = []
        for b in bounds:
            sel = [r for r in rows if bound_name(r["mode"], r["constraint_ratio"]) == b]
            met = sum(r["constraint_met"] for r in sel) / len(sel)
            load = sum(r["load"] for r in sel) / len(sel)
            over = sum(r["avg_error_deg2"] / r["bound_deg2"] for r in sel) / len(sel)
            cells.append(f"{met:.0%}, {100 * load:.2f} %, {over:.2f}")
        print(f"| {name} | {CONDITIONS[cond]} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/data/bank-grid")
