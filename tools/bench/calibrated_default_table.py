"""The demo's default against KC-TD3 (tools/bench/calibrated-default.sh): a Markdown table."""

import json
import sys
from pathlib import Path


def rel(live: float, offline: float | None) -> str:
    return "—" if offline is None else f"{live / offline - 1:+.1%}"


def row(path: Path) -> str:
    s = json.loads(path.read_text())
    stale = path.with_suffix(".stale").read_text().strip()
    off_load, off_err = s["offline"] if s.get("offline") else (None, None)
    spread = s.get("offline_seeds")
    if spread:
        (lm, ls), within = spread["load"], spread["live_load_within"]
        seeds = f"{lm * 100:.2f} ± {ls * 100:.2f} % | {'yes' if within else 'no'}"
    else:
        seeds = "— | —"
    load, err = s["load"], s["avg_error_deg2"]
    hold = s["sample_hold_us"]
    total = s["datagrams_per_s"]["total"]
    samples = s["datagrams_per_s"]["sample"]
    bound = f"{s['bound_deg2']:.3e}"
    cpu = f"{s['agent_cpu_s']:.1f}" if s.get("agent_cpu_s") is not None else "—"
    if s.get("bound_fraction"):
        bound += f" ({s['bound_fraction']} of {s['baseline_online_deg2']:.3e})"
    return (
        f"| {path.stem} | {s['d_max_ms']:.0f} | {hold[0] / 1e3:.2f} / {hold[1] / 1e3:.2f} / {hold[2] / 1e3:.1f} | "
        f"{load * 100:.2f} % | {'—' if off_load is None else f'{off_load * 100:.2f} %'} | {rel(load, off_load)} | "
        f"{seeds} | "
        f"{err:.3e} | {'—' if off_err is None else f'{off_err:.3e}'} | {rel(err, off_err)} | {bound} | "
        f"{'yes' if s['constraint_met'] else 'no'} | {s['packets_sent']} | {s['packets_lost']} | {stale} | "
        f"{s['wire_bytes_per_s']:.0f} | {s['wire_bytes_per_s'] / s['sample_wire_bytes_per_s']:.2f}× | "
        f"{total / samples:.2f}× | {s['machine_stalls'][0]} ({s['machine_stalls'][1]}) | {cpu} |"
    )


def main() -> None:
    print(
        "| run | D_max (ms) | reading held p50 / p99 / max (ms) | load live | offline | live − offline "
        "| offline, 8 channel seeds | live within them "
        "| error live (deg²) | offline | live − offline | bound (deg²) | met live | samples sent | lost "
        "| of them stale | B/s both ways | of samples' bytes | datagrams of samples' | host stalls (states lost) "
        "| agent CPU (s) |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for p in sys.argv[1:]:
        print(row(Path(p)))


if __name__ == "__main__":
    main()
