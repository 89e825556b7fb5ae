#!/usr/bin/env python3
"""rt-core's memory with `--record` (the frames CSV the demo's Baseline is computed from), against
the same binary without it, in the same run; and, given --reference-bin, against another build
(the one before the recording was written as the session runs, which kept every frame in memory).

Each case runs rt-core on the simulated Panda with no IPC and samples its resident memory
(VmRSS, KiB) every 0.5 s from /proc:
  real-time clock: sessions asked for D1 and D2 (say 10 min and 1 h), stopped with SIGINT after
                   --seconds; the CSV must then hold every frame published;
  virtual clock:   a session of --virtual-duration run to its end (as fast as the machine goes),
                   its peak RSS, and the CSV's rows against the frames published.

Writes docs/data/record-memory.json.
Usage: tools/bench/record_memory.py [--bin-dir target/debug] [--reference-bin /tmp/rt-core-before]
                                    [--durations 10m,1h] [--seconds 15] [--virtual-duration 10m]
"""
import argparse
import json
import os
import signal
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def rss_kib(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))
    except (OSError, StopIteration):
        return None


def csv_rows(path):
    """Complete data rows of a frames CSV (the header and a cut last line not counted)."""
    if not os.path.exists(path):
        return None
    n = 0
    with open(path, "rb") as f:
        next(f, None)
        for line in f:
            n += line.endswith(b"\n")
    return n


def run(binary, clock, duration, record, seconds, tmp):
    """One rt-core session; its RSS samples, its summary and the CSV's rows."""
    out = os.path.join(tmp, "frames.csv")
    js = os.path.join(tmp, "rt.json")
    for p in (out, out + ".partial", js):
        if os.path.exists(p):
            os.remove(p)
    args = [binary, "--no-ipc", "--clock", clock, "--duration", duration, "--seed", "1", "-q", "--json", js]
    if record:
        args += ["--record", out]
    p = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=ROOT)
    t0, samples = time.monotonic(), []
    while p.poll() is None:
        t = time.monotonic() - t0
        r = rss_kib(p.pid)
        if r is not None:
            samples.append((round(t, 2), r))
        if seconds is not None and t >= seconds:
            p.send_signal(signal.SIGINT)
            break
        time.sleep(0.5)
    _, err = p.communicate(timeout=600)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(args)} failed ({p.returncode}): {err.decode(errors='replace')[-2000:]}")
    with open(js) as f:
        summary = json.load(f)
    rows = csv_rows(out) if record else None
    return {
        "binary": binary, "clock": clock, "duration": duration, "record": record,
        "wall_s": round(time.monotonic() - t0, 2),
        "rss_kib_samples": samples,
        "rss_kib_peak": max((r for _, r in samples), default=None),
        "rss_kib_last": samples[-1][1] if samples else None,
        "frames_published": summary["frames_published"],
        "recorded_frames": summary.get("recorded_frames"),
        "recording_dropped": summary.get("recording_dropped"),
        "csv_rows": rows,
        "every_frame_in_csv": None if rows is None else rows == summary["frames_published"],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin-dir", default=os.path.join(ROOT, "target", "debug"))
    ap.add_argument("--reference-bin", help="another rt-core build to measure the same way")
    ap.add_argument("--durations", default="10m,1h", help="real-time sessions asked for these lengths")
    ap.add_argument("--seconds", type=float, default=15, help="each real-time session is stopped after this")
    ap.add_argument("--virtual-duration", default="10m")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "data", "record-memory.json"))
    a = ap.parse_args()
    bins = {"this build": os.path.join(a.bin_dir, "rt-core")}
    if a.reference_bin:
        bins["reference build"] = a.reference_bin
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, b in bins.items():
            for d in a.durations.split(","):
                for record in (False, True):
                    r = run(b, "real-time", d, record, a.seconds, tmp)
                    r["build"] = name
                    runs.append(r)
                    print(f"{name:16} real-time {d:>4} record={record!s:5} peak RSS {r['rss_kib_peak'] / 1024:8.1f} MiB"
                          f"  frames {r['frames_published']}  csv rows {r['csv_rows']}", flush=True)
            for record in (False, True):
                r = run(b, "virtual", a.virtual_duration, record, None, tmp)
                r["build"] = name
                runs.append(r)
                print(f"{name:16} virtual  {a.virtual_duration:>4} record={record!s:5} peak RSS {r['rss_kib_peak'] / 1024:8.1f} MiB"
                      f"  frames {r['frames_published']}  csv rows {r['csv_rows']}  ({r['wall_s']} s)", flush=True)
    # rt-core's memory for the recording: peak RSS with --record over the same session without it
    cost = {}
    for name in bins:
        for r in runs:
            if r["build"] == name and r["record"]:
                base = next(x for x in runs if x["build"] == name and not x["record"]
                            and x["clock"] == r["clock"] and x["duration"] == r["duration"])
                cost[f"{name}, {r['clock']} {r['duration']}"] = {
                    "peak_rss_mib_with_record": round(r["rss_kib_peak"] / 1024, 1),
                    "peak_rss_mib_without": round(base["rss_kib_peak"] / 1024, 1),
                    "record_costs_mib": round((r["rss_kib_peak"] - base["rss_kib_peak"]) / 1024, 1),
                    "every_frame_in_csv": r["every_frame_in_csv"],
                }
    doc = {
        "command": "tools/bench/record_memory.py " + " ".join(
            x for x in [f"--durations {a.durations}", f"--seconds {a.seconds:g}", f"--virtual-duration {a.virtual_duration}",
                        f"--reference-bin {a.reference_bin}" if a.reference_bin else ""] if x),
        "bins": bins,
        "record_cost": cost,
        "runs": runs,
    }
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    for k, v in cost.items():
        print(f"{k:40} --record costs {v['record_costs_mib']:8.1f} MiB (peak {v['peak_rss_mib_with_record']} against "
              f"{v['peak_rss_mib_without']}), every frame in the CSV: {v['every_frame_in_csv']}")


if __name__ == "__main__":
    main()
