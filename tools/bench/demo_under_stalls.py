#!/usr/bin/env python3
"""The demo with this VM's stall spells imitated: every part of it (rt-core, the agent, the bridge
device, the proxy, the twin, the recorder) frozen together with SIGSTOP, as a stall of the host
freezes them all, for a random 4-16 ms (or as set) at random moments ~150 ms apart, then let go
with SIGCONT. Each setting is one demo of 20 s; what the demo's summary says of the host's stalls
and of the constraint, whole and over the undisturbed segments, and how
tools/check/check_recording.py judges it, go to one JSON file.

  tools/bench/demo_under_stalls.py [--out docs/data/demo-under-stalls.json]   (root; release build)

Settings: none (no stall added), mild (4-16 ms every ~600 ms), spell (4-16 ms every ~150 ms),
long (40-120 ms every ~2 s: reflexes, communication_constraints_violation)."""
import argparse
import json
import os
import random
import signal
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "check"))
from check_recording import judge_constraint  # noqa: E402

SETTINGS = {
    "none": None,
    "mild": (0.6, 0.004, 0.016),
    "spell": (0.15, 0.004, 0.016),
    "long": (2.0, 0.040, 0.120),
}


def freezer(session_file, setting, seed, stop, out):
    """Freezes every process whose command line names the session file, again and again."""
    mean_gap, lo, hi = setting
    rng = random.Random(seed)
    frozen_ms = []
    while not stop.is_set():
        time.sleep(rng.expovariate(1 / mean_gap))
        pids = [int(p) for p in subprocess.run(["pgrep", "-f", session_file], capture_output=True,
                                               text=True).stdout.split()]
        pids = [p for p in pids if p != os.getpid()]
        if not pids:
            continue
        for p in pids:
            try:
                os.kill(p, signal.SIGSTOP)
            except ProcessLookupError:
                pass
        length = rng.uniform(lo, hi)
        time.sleep(length)
        for p in pids:
            try:
                os.kill(p, signal.SIGCONT)
            except ProcessLookupError:
                pass
        frozen_ms.append(round(1e3 * length, 1))
    out["freezes"] = len(frozen_ms)
    out["frozen_ms_total"] = round(sum(frozen_ms), 1)


def one(name, setting, seed, root):
    out_dir = os.path.join(root, "out", f"demo-under-stalls-{name}")
    summary_path = out_dir + ".json"
    subprocess.run(["rm", "-rf", out_dir, summary_path], check=True)
    stop = threading.Event()
    frozen = {"freezes": 0, "frozen_ms_total": 0.0}
    t = None
    if setting:
        # the parts' command lines hold the session file's path: out_dir/session.toml
        session_file = os.path.join(os.path.realpath(root), "out", f"demo-under-stalls-{name}", "session.toml")
        t = threading.Thread(target=freezer, args=(session_file, setting, seed, stop, frozen))
        t.start()
    run = subprocess.run([os.path.join(root, "target", "release", "twinsync"), "demo", "--out-dir", out_dir,
                          "--json", summary_path], capture_output=True, text=True, cwd=root)
    stop.set()
    if t:
        t.join()
    if run.returncode != 0:
        return {"setting": name, "error": run.stdout[-2000:] + run.stderr[-2000:]}
    s = json.load(open(summary_path))
    problems = []
    verdict = judge_constraint(s, lambda ok, what: ok or problems.append(what))
    rt = json.load(open(os.path.join(out_dir, "rt.json")))
    device = json.load(open(os.path.join(out_dir, "device.json")))
    return {
        "setting": name,
        "freeze": None if not setting else {"mean_gap_s": setting[0], "length_s": [setting[1], setting[2]]},
        **frozen,
        "frames_published": s["frames_published"],
        "states_lost": rt["states_lost"],
        "reflexes_recovered": len(rt.get("reflexes_recovered") or []),
        "rt_end": rt["end"],
        "machine_stalls": s["machine_stalls"],
        "segments_disturbed": s["segments_disturbed"],
        "load": s["load"],
        "avg_error_deg2": s["avg_error_deg2"],
        "undisturbed_avg_error_deg2": s["undisturbed_avg_error_deg2"],
        "bound_deg2": s["bound_deg2"],
        "constraint_met": s["constraint_met"],
        "undisturbed_constraint_met": s["undisturbed_constraint_met"],
        "d_max_ms": s["d_max_ms"],
        "probings_disturbed": device["link"].get("probings_disturbed"),
        "default_segments": s.get("default_segments"),
        "packets_sent": s["packets_sent"],
        "packets_lost": s["packets_lost"],
        "verdict": verdict,
        "problems": problems,
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="docs/data/demo-under-stalls.json")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("settings", nargs="*", default=list(SETTINGS))
    a = ap.parse_args()
    root = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
    rows = []
    for name in a.settings:
        r = one(name, SETTINGS[name], a.seed, root)
        rows.append(r)
        print(json.dumps(r), flush=True)
    with open(os.path.join(root, a.out), "w") as f:
        json.dump({"command": "tools/bench/demo_under_stalls.py " + " ".join(sys.argv[1:]), "seed": a.seed,
                   "runs": rows}, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
