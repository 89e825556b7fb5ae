#!/usr/bin/env python3
"""Shows that the demo's check judges the recording, not the demo's word for it.

  check_recording_refuses_lies.py DEMO_SUMMARY.json FOXGLOVE_SCHEMAS.json [PROFILE.json [WITNESS.log]]

Run after check_recording.py passed the same session: it hands the check two altered copies of
the summary, one whose error was halved (a demo that claims to track better than it did) and one
whose bound was set below the recording's own error, and requires each to fail (exit 1) naming
both figures: the one recomputed from the recording and the summary's; and a third that says
the session ended early in a reflex, handed with a witness that saw no stall: it fails. Exits 1
otherwise."""
import json
import os
import subprocess
import sys
import tempfile

CHECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_recording.py")


def run_check(summary, rest):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(summary, f)
    try:
        p = subprocess.run([sys.executable, CHECK, f.name, *rest], capture_output=True, text=True)
    finally:
        os.unlink(f.name)
    return p.returncode, p.stdout + p.stderr


def main(summary_path, *rest):
    honest = json.load(open(summary_path))
    code, out = run_check(honest, rest)
    if code != 0:
        print(f"the honest summary does not pass (exit {code}):\n{out}")
        return 1
    ours = json.loads(out[out.index("\n{") + 1:])["recomputed"]
    failures = []

    def refused(what, summary, theirs, failure):
        """The check fails `summary` (whose figure `theirs` is altered) naming both figures."""
        code, out = run_check(summary, rest)
        named = f"{theirs}" in out and f"{ours['avg_error_deg2']:.4e}" in out
        print(f"{what} ({theirs:.4e} against the recording's {ours['avg_error_deg2']:.4e}): "
              f"exit {code}, both figures named: {named}")
        if code != 1 or not named:
            failures.append(f"{failure}:\n{out}")

    lied = dict(honest, avg_error_deg2=honest["avg_error_deg2"] / 2,
                undisturbed_avg_error_deg2=honest["undisturbed_avg_error_deg2"] / 2)
    refused("error halved in the summary", lied, lied["avg_error_deg2"], "an altered error passed or was not named")
    low = dict(honest, bound_deg2=ours["avg_error_deg2"] / 2)
    refused("bound set below the recording's error", low, low["bound_deg2"],
            "a bound below the error passed or was not named")
    early = dict(honest, rt_end="reflex", rt_reflex="communication_constraints_violation")
    # a witness that saw no stall at all: the false end is then the summary's alone
    with tempfile.NamedTemporaryFile("w", suffix=".log", delete=False) as quiet:
        quiet.write("now 0 0\n")
    try:
        code, out = run_check(early, [*rest[:2], quiet.name])
    finally:
        os.unlink(quiet.name)
    said = "ended early" in out
    print(f"a session said to have ended early in a reflex the witness did not see: exit {code}, said: {said}")
    if code != 1 or not said:
        failures.append(f"a session that ended early passed:\n{out}")
    for f in failures:
        print(f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
