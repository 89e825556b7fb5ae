"""The link's cost by kind from demo summaries (tools/bench/link-overhead.sh): a Markdown table."""

import json
import sys
from pathlib import Path

KINDS = ["sample", "feedback", "heartbeat", "handshake", "request", "close"]


def row(path: Path) -> str:
    s = json.loads(path.read_text())
    d = s["datagrams_per_s"]
    b = s["wire_bytes_per_s"]
    sb = s["sample_wire_bytes_per_s"]
    by_kind = s["wire_bytes_per_s_by_kind"]
    kinds = " / ".join(f"{d.get(k, 0.0):.1f}" for k in KINDS[:3])
    kind_bytes = " / ".join(f"{by_kind.get(k, 0.0):.0f}" for k in KINDS[:3])
    return (
        f"| {path.stem} | {s['load'] * 100:.2f} % | {b:.0f} | {sb:.0f} | {b / max(sb, 1.0):.2f}× | "
        f"{kind_bytes} | {d['total']:.1f} | {d['total'] / max(d.get('sample', 0.0), 1e-9):.2f}× | {kinds} |"
    )


def main() -> None:
    print(
        "| run | load | B/s both ways | of it samples | ratio | B/s sample / feedback / heartbeat "
        "| datagrams/s | ratio to samples | sample / feedback / heartbeat |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for p in sys.argv[1:]:
        print(row(Path(p)))


if __name__ == "__main__":
    main()
