"""The calibrated sender's controllers per frame (tools/bench/calibrator-cost.sh): a Markdown table."""

import json
import sys
from pathlib import Path


def main() -> None:
    d = json.loads(Path(sys.argv[1]).read_text())
    print(
        "| decision per frame | frames | mean (µs) | p50 (µs) | p99 (µs) | p99.9 (µs) | largest (µs) | mean / reference | p99 / reference |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    names = {
        "deadband": "deadband, fixed threshold (reference)",
        "ratio": "calibrated, ratio",
        "bank": "calibrated, bank",
    }
    for r in d["rows"]:
        print(
            f"| {names.get(r['controller'], r['controller'])} | {r['frames']} | {r['mean_us']:.2f} | {r['p50_us']:.2f} | "
            f"{r['p99_us']:.2f} | {r['p999_us']:.2f} | {r['max_us']:.1f} | {r['mean_over_reference']:.1f}× | "
            f"{r['p99_over_reference']:.1f}× |"
        )


if __name__ == "__main__":
    main()
