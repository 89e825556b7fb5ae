"""The calibrated sender live against offline (tools/bench/calibrated-live.sh): a Markdown table."""

import json
import sys
from pathlib import Path


def row(path: Path) -> str:
    s = json.loads(path.read_text())
    stale = path.with_suffix(".stale").read_text().strip()
    off_load, off_err = s["offline"]
    load, err = s["load"], s["avg_error_deg2"]
    return (
        f"| {path.stem} | {load * 100:.2f} % | {off_load * 100:.2f} % | {load / off_load - 1:+.1%} | "
        f"{err:.3e} | {off_err:.3e} | {err / off_err - 1:+.1%} | {s['bound_deg2']:.3e} | "
        f"{'yes' if s['constraint_met'] else 'no'} | {s['packets_sent']} | {s['packets_lost']} | {stale} | "
        f"{s['fallbacks']} | {s['machine_stalls'][0]} ({s['machine_stalls'][1]}) | {s['frames_published']} |"
    )


def main() -> None:
    print(
        "| run | load live | offline | live − offline | error live (deg²) | offline | live − offline "
        "| bound | met live | samples sent | lost | of them stale | fallbacks | host stalls (states lost) | frames |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|")
    for p in sys.argv[1:]:
        print(row(Path(p)))


if __name__ == "__main__":
    main()
