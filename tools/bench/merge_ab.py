#!/usr/bin/env python3
"""Merges rt-bench JSON files into one: merge_ab.py OUT COMMAND REV:ROUND:FILE ...

Each run keeps its whole JSON under `result`; `summary` gives per run the tick's p50 and its
ratio to the same run's publish p50 (the tick includes the publish: the ratio is the tick's own
work against its reference in the same run)."""
import json
import sys


def main(out, command, *runs):
    merged = {"command": command, "runs": []}
    for spec in runs:
        rev, rnd, path = spec.split(":", 2)
        r = json.load(open(path))
        tick, pub = r["loop"]["tick_us"], r["loop"]["publish_us"]
        merged["runs"].append({
            "revision": rev, "round": int(rnd), "result": r,
            "summary": {"tick_p50_us": tick["p50"], "tick_p99_us": tick["p99"], "publish_p50_us": pub["p50"],
                        "tick_over_publish_p50": round(tick["p50"] / pub["p50"], 3)},
        })
    json.dump(merged, open(out, "w"), indent=1)
    for m in merged["runs"]:
        print(m["revision"], m["round"], m["summary"])


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
