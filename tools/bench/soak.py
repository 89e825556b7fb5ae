#!/usr/bin/env python3
"""The soak: one long demo session (rt-core on the simulated Panda at 1 kHz, the agent, the
bridge device, the impairment proxy, the twin and the recorder), with every part's resident
memory and open file descriptors sampled every 10 s from /proc, then the session's counters
checked end to end from each part's own JSON summary:

  frames:  rt-core's ticks = frames published = frames recorded + frames the recorder missed
  samples: sent by the device = seen by the proxy = lost by the channel + delivered;
           delivered = accepted by the twin + dropped by the twin (by reason)

Writes docs/data/soak.json and docs/figures/soak.svg (memory and descriptors over time).
Usage: tools/bench/soak.py [--duration 30m] [--every 10] [--loss 0.05] [--delay-ms 20]
                          [--record-split-every 2m]   (the recording in parts: frames checked across them)
       tools/bench/soak.py --plot-only        (redraw the SVG from docs/data/soak.json)
"""
import argparse
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PARTS = {"rt-core": "rt-core", "agent": "agent", "twinsync": None, "bridge": None}


def descendants(pid):
    """(pid, name) of every process under pid, named by its role."""
    kids = {}
    for p in os.listdir("/proc"):
        if not p.isdigit():
            continue
        try:
            with open(f"/proc/{p}/stat") as f:
                stat = f.read()
            ppid = int(stat.rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{p}/cmdline", "rb") as f:
                argv = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
        except (OSError, ValueError, IndexError):
            continue
        kids.setdefault(ppid, []).append((int(p), argv))
    out, todo = [], [pid]
    while todo:
        for child, argv in kids.get(todo.pop(), []):
            todo.append(child)
            if not argv:
                continue
            exe = os.path.basename(argv[0])
            sub = argv[1] if len(argv) > 1 else ""
            name = {"twinsync": f"twinsync {sub}", "bridge": f"bridge {sub}"}.get(exe, exe)
            out.append((child, name))
    return out


def sample(pid):
    """VmRSS in KiB and the number of open descriptors of pid (None when it is gone)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            rss = next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))
        fds = len(os.listdir(f"/proc/{pid}/fd"))
        return rss, fds
    except (OSError, StopIteration, ValueError):
        return None


def parse_duration(t):
    """Seconds of a duration like 30m, 90s or 1500ms."""
    for unit, k in (("ms", 1e-3), ("min", 60.0), ("m", 60.0), ("h", 3600.0), ("s", 1.0)):
        if t.endswith(unit):
            return float(t[: -len(unit)]) * k
    return float(t)


def load(path):
    with open(path) as f:
        return json.load(f)


def check_counters(d):
    rt, rec = load(f"{d}/rt.json"), load(f"{d}/recording.json")
    dev, px, twin = load(f"{d}/device.json"), load(f"{d}/proxy.json"), load(f"{d}/twin.json")
    frames_recorded = rec["messages"].get("/arm/joint_states", 0)
    fwd = px["forward"]
    accepted = sum(s["counters"]["samples_accepted"] for s in twin["sessions"])
    duplicates = sum(s["counters"]["samples_duplicate"] for s in twin["sessions"])
    inconsistent = sum(s["counters"]["samples_inconsistent"] for s in twin["sessions"])
    twin_drops = {k: v for k, v in twin["drops_total"].items() if v}
    c = {
        "ticks": rt["ticks"],
        "frames_published": rt["frames_published"],
        "frames_recorded": frames_recorded,
        "frames_missed_by_recorder": rec["frames_missed"],
        "recording_finished": rec["finished"],
        "states_lost_by_the_arm": rt["states_lost"],
        "overruns": rt["overruns"],
        "samples_sent": dev["link"]["samples_sent"],
        "samples_seen_by_proxy": fwd["data"],
        "samples_lost_by_channel": fwd["data_lost"],
        "samples_delivered": fwd["data_delivered"],
        "samples_accepted_by_twin": accepted,
        "samples_duplicate_at_twin": duplicates,
        "samples_inconsistent_at_twin": inconsistent,
        "twin_drops_by_reason": twin_drops,
        "samples_reported_arrived": dev["samples_arrived"],
        "sessions_opened": twin["sessions_opened"],
    }
    # a split recording: each part whole, and each part's first frame the one after the last part's
    parts = [p for p in rec.get("parts", []) if p.get("first_frame_seq") is not None]
    c["recording_parts"] = len(rec.get("parts", []))
    c["parts_finished"] = all(p["finished"] for p in rec.get("parts", []))
    c["parts_contiguous"] = all(b["first_frame_seq"] == a["last_frame_seq"] + 1 for a, b in zip(parts, parts[1:]))
    c["frames_consistent"] = (
        rt["ticks"] == rt["frames_published"] == frames_recorded + rec["frames_missed"] and c["parts_contiguous"]
    )
    c["samples_consistent"] = (
        c["samples_sent"] == c["samples_seen_by_proxy"] == c["samples_lost_by_channel"] + c["samples_delivered"]
        and c["samples_delivered"] == accepted + duplicates + inconsistent + sum(twin_drops.values())
    )
    c["nothing_lost"] = (
        c["frames_consistent"] and c["samples_consistent"] and rec["frames_missed"] == 0 and rec["finished"]
        and c["parts_finished"]
    )
    return c


def flatness(series, warmup_s, until_s=float("inf")):
    """Growth of each part's memory and descriptors after the warm-up and up to the session's end
    (the demo's summary afterwards reads rt-core's whole recording): first, last, max, min and the
    least-squares slope (KiB per minute)."""
    out = {}
    for name, pts in series.items():
        pts = [p for p in pts if warmup_s <= p[0] <= until_s]
        if len(pts) < 3:
            continue
        t = [p[0] / 60 for p in pts]
        r = [p[1] for p in pts]
        mt, mr = sum(t) / len(t), sum(r) / len(r)
        var = sum((x - mt) ** 2 for x in t)
        slope = sum((x - mt) * (y - mr) for x, y in zip(t, r)) / var if var else 0.0
        fds = [p[2] for p in pts]
        out[name] = {
            "rss_kib_first": r[0], "rss_kib_last": r[-1], "rss_kib_min": min(r), "rss_kib_max": max(r),
            "rss_kib_per_min": round(slope, 2),
            "fds_min": min(fds), "fds_max": max(fds),
        }
    return out


def svg(series, path, title, warmup_s=60.0, until_s=float("inf")):
    """Two panels: each part's resident memory growth since its first sample (MiB) and its open
    descriptors, over minutes, one line per part (the absolute values are in the JSON)."""
    # the session only: after it, the demo's summary reads rt-core's whole recording
    series = {k: [p for p in v if p[0] <= until_s] for k, v in series.items()}
    series = {k: v for k, v in series.items() if v}
    colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"]
    W, H, L, R, T, B = 900, 620, 70, 210, 40, 50
    ph = (H - T - B - 40) / 2
    tmax = max((p[0] for pts in series.values() for p in pts), default=1) / 60 or 1
    parts = []

    def panel(top, idx, label, scale, relative=False):
        # relative: each part's value minus its first sample (growth), so parts of very different
        # sizes (rt-core's frame buffer is locked in whole at its start) share one axis
        def base(pts):
            after = [p for p in pts if p[0] >= warmup_s]
            return (after or pts)[0][idx]

        val = lambda pts, p: (p[idx] - base(pts)) * scale if relative else p[idx] * scale
        vals = [val(pts, p) for pts in series.values() for p in pts] or [0, 1]
        vmin = min(0.0, min(vals))
        vmax = max(max(vals), vmin + 1e-9)
        vmax, vmin = vmax + 0.1 * (vmax - vmin) + (1 if vmax == vmin else 0), vmin - (0.1 * (vmax - vmin) if vmin < 0 else 0)
        x = lambda t: L + (W - L - R) * t / tmax
        y = lambda v: top + ph - ph * (v - vmin) / (vmax - vmin)
        parts.append(f'<rect x="{L}" y="{top}" width="{W-L-R}" height="{ph}" fill="none" stroke="#444"/>')
        for k in range(5):
            v = vmin + (vmax - vmin) * k / 4
            parts.append(f'<text x="{L-6}" y="{y(v)+4:.1f}" text-anchor="end" font-size="11">{v:.1f}</text>')
            parts.append(f'<line x1="{L}" x2="{W-R}" y1="{y(v):.1f}" y2="{y(v):.1f}" stroke="#ddd"/>')
        parts.append(f'<text x="16" y="{top+ph/2}" font-size="12" transform="rotate(-90 16 {top+ph/2})" '
                     f'text-anchor="middle">{label}</text>')
        for i, (name, pts) in enumerate(sorted(series.items())):
            d = " ".join(f"{x(p[0]/60):.1f},{y(val(pts, p)):.1f}" for p in pts)
            parts.append(f'<polyline points="{d}" fill="none" stroke="{colours[i % len(colours)]}" stroke-width="1.6"/>')
        return x

    x = panel(T, 1, "memory growth since minute 1, MiB", 1 / 1024, relative=True)
    panel(T + ph + 40, 2, "open file descriptors", 1)
    for k in range(7):
        t = tmax * k / 6
        parts.append(f'<text x="{x(t):.1f}" y="{H-B+18}" text-anchor="middle" font-size="11">{t:.0f}</text>')
    parts.append(f'<text x="{L+(W-L-R)/2}" y="{H-12}" text-anchor="middle" font-size="12">minutes into the session</text>')
    for i, name in enumerate(sorted(series)):
        yy = T + 16 + 18 * i
        c = colours[i % len(colours)]
        parts.append(f'<line x1="{W-R+14}" x2="{W-R+40}" y1="{yy}" y2="{yy}" stroke="{c}" stroke-width="2"/>')
        parts.append(f'<text x="{W-R+46}" y="{yy+4}" font-size="12">{name}</text>')
    parts.append(f'<text x="{W/2}" y="22" text-anchor="middle" font-size="14">{title}</text>')
    with open(path, "w") as f:
        f.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="DejaVu Sans, sans-serif">'
                f'<rect width="100%" height="100%" fill="white"/>{"".join(parts)}</svg>\n')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", default="30m")
    ap.add_argument("--every", type=float, default=10.0)
    ap.add_argument("--loss", default="0.05")
    ap.add_argument("--delay-ms", default="20")
    ap.add_argument("--seed", default="1")
    ap.add_argument("--record-split-every", help="split the recording into parts this long (e.g. 2m)")
    # this VM stalls every 120 s for 6-48 ms (docs/reliability.md): a stall of 20 ms or more
    # stops the arm (communication_constraints_violation) and rt-core recovers; the demo's
    # default of 5 recoveries would end a 30-minute session after about 20 minutes
    ap.add_argument("--auto-recover", default="100")
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "out", "soak"))
    ap.add_argument("--json", default=os.path.join(ROOT, "docs", "data", "soak.json"))
    ap.add_argument("--svg", default=os.path.join(ROOT, "docs", "figures", "soak.svg"))
    ap.add_argument("--plot-only", action="store_true", help="redraw the SVG from the JSON of an earlier run")
    ap.add_argument("--bin-dir", default=os.path.join(ROOT, "target", "release"),
                    help="where twinsync, rt-core, agent and bridge are (default target/release)")
    a = ap.parse_args()
    if a.plot_only:
        r = load(a.json)
        r["growth_after_warmup"] = flatness(r["series"], r["warmup_s"], r.get("session_s", float("inf")))
        with open(a.json, "w") as f:
            json.dump(r, f, indent=1)
        svg(r["series"], a.svg, r.get("title", "soak"), r["warmup_s"], r.get("session_s", float("inf")))
        return
    twinsync = os.path.join(a.bin_dir, "twinsync")
    if not os.path.exists(twinsync):
        sys.exit("build first: cargo build --release --no-default-features -p rt-core -p agent -p bridge -p tools")
    os.makedirs(a.out_dir, exist_ok=True)
    cmd = [twinsync, "demo", "--duration", a.duration, "--loss", a.loss, "--delay-ms", a.delay_ms,
           "--seed", a.seed, "--auto-recover", a.auto_recover, "--out-dir", a.out_dir, "--json", os.path.join(a.out_dir, "demo.json")]
    if a.record_split_every:
        cmd += ["--record-split-every", a.record_split_every]
    print("soak:", " ".join(cmd), flush=True)
    log = open(os.path.join(a.out_dir, "demo.out"), "w")
    demo = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    start = time.monotonic()
    series = {}
    while demo.poll() is None:
        t = time.monotonic() - start
        for pid, name in descendants(demo.pid) + [(demo.pid, "twinsync demo")]:
            s = sample(pid)
            if s:
                series.setdefault(name, []).append([round(t, 1), s[0], s[1]])
        time.sleep(a.every)
    elapsed = time.monotonic() - start
    print(f"soak: the demo ended ({demo.returncode}) after {elapsed:.0f} s", flush=True)
    counters = check_counters(a.out_dir)
    warmup = 60.0
    session_s = parse_duration(a.duration)
    result = {
        "command": "tools/bench/soak.py " + " ".join(sys.argv[1:]),
        "demo": cmd[1:],
        "binaries": os.path.relpath(a.bin_dir, ROOT),
        "demo_exit": demo.returncode,
        "seconds": round(elapsed, 1),
        "sample_every_s": a.every,
        "warmup_s": warmup,
        "session_s": session_s,
        "counters": counters,
        "growth_after_warmup": flatness(series, warmup, session_s),
        # the agent fills its mirror (65 s of segments) and its summary's 2,000 rows (~3 min) first
        "growth_after_3min": flatness(series, 180.0, session_s),
        "series": {k: v for k, v in series.items()},
        "series_columns": ["seconds", "rss_kib", "open_fds"],
        "title": f"soak: {a.duration} at 1 kHz, {a.delay_ms} ms each way, {float(a.loss)*100:.0f} % loss, recorder on"
        + (f", split every {a.record_split_every}" if a.record_split_every else ""),
    }
    os.makedirs(os.path.dirname(a.json), exist_ok=True)
    with open(a.json, "w") as f:
        json.dump(result, f, indent=1)
    os.makedirs(os.path.dirname(a.svg), exist_ok=True)
    svg(series, a.svg, result["title"], warmup, session_s)
    print(json.dumps({"counters": counters, "growth_after_warmup": result["growth_after_warmup"]}, indent=1))


if __name__ == "__main__":
    main()
