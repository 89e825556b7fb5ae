"""The oracle beside the learners' held-out rows (docs/results.md, "How far each policy is from the
best static choice"): each held-out (policy, session, bound) row of the Table II re-run files is
given `oracle_load`, the least load of a static choice tuned on that very session (exhaustive
search or the plain deadband, in-sample) that met its bound, as `calibrated.sh` computed it for the
same sessions (docs/data/calibrated-held-out.json). The join is made only where the two runs are
one setting: every static row the two files share (exhaustive search and the deadbands, tuned on
the same seed and scored on the same session at the same bound) must have the same load and error,
and every session the same Baseline; otherwise the script stops and says which differ.

Usage: oracle_beside_learners.py ORACLE.json TABLE2.json... [--json OUT.json]
Prints per policy, motion family and bound: the pairs that met the bound, the mean load, the mean
oracle load and the mean of load / oracle over the pairs that met the bound (a load under the
oracle's is possible only for a pair that did not keep its bound, or for a sender the static
choices do not include).
"""
import json
import sys

RATIOS = {0.0625: "1/16", 0.125: "1/8", 0.4375: "7/16"}
STATIC = {"exhaustive-search", "deadband", "deadband-guarded", "deadband-resynced"}
OWN = {"calibrated", "baseline"} | STATIC


def key(r):
    return (r["policy"], r["tuned_on"], r["session"], r["constraint_ratio"])


def same_setting(oracle_rows, rows, path):
    theirs = {key(r): r for r in oracle_rows if r["split"] == "held-out" and r["policy"] in STATIC}
    shared = 0
    for r in rows:
        if r["split"] != "held-out" or r["policy"] not in STATIC or key(r) not in theirs:
            continue
        o = theirs[key(r)]
        if (o["load"], o["avg_error_deg2"], o["baseline_error_deg2"]) != (
                r["load"], r["avg_error_deg2"], r["baseline_error_deg2"]):
            sys.exit(f"{path}: {key(r)} differs from the oracle's run: not one setting")
        shared += 1
    if shared == 0:
        sys.exit(f"{path}: no static row in common with the oracle's run")
    return shared


def main():
    args = sys.argv[1:]
    out = None
    if "--json" in args:
        i = args.index("--json")
        out = args[i + 1]
        del args[i:i + 2]
    if len(args) < 2:
        sys.exit(__doc__)
    oracle_rows = json.load(open(args[0]))["rows"]
    oracle = {(r["session"], r["constraint_ratio"]): r["oracle_load"]
              for r in oracle_rows if r["split"] == "held-out" and r.get("oracle_load")}
    joined = []
    for path in args[1:]:
        rows = json.load(open(path))["rows"]
        shared = same_setting(oracle_rows, rows, path)
        for r in rows:
            if r["split"] == "held-out" and r["policy"] not in OWN:
                o = oracle.get((r["session"], r["constraint_ratio"]))
                joined.append(dict(r, oracle_load=o, source=path, static_rows_checked=shared))
    print("| policy | motion | bound | met | load | oracle | load / oracle where met |")
    print("|---|---|---|---:|---:|---:|---:|")
    groups = {}
    for r in joined:
        groups.setdefault((r["policy"], r["motion"], r["constraint_ratio"]), []).append(r)
    for (policy, motion, ratio), g in groups.items():
        with_oracle = [r for r in g if r["oracle_load"]]
        met = [r for r in with_oracle if r["constraint_met"]]
        load = sum(r["load"] for r in g) / len(g)
        orl = sum(r["oracle_load"] for r in with_oracle) / len(with_oracle) if with_oracle else float("nan")
        over = f"{sum(r['load'] / r['oracle_load'] for r in met) / len(met):.2f}" if met else "—"
        print(f"| {policy} | {motion} | {RATIOS.get(ratio, ratio)} | "
              f"{100 * sum(r['constraint_met'] for r in g) / len(g):.0f} % | {100 * load:.2f} % | "
              f"{100 * orl:.2f} % | {over} |")
    if out:
        with open(out, "w") as f:
            json.dump({"oracle_from": args[0], "rows": joined}, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
