#!/usr/bin/env python3
"""Checks a twinsync demo's recording with readers that are not ours.

  check_recording.py DEMO_SUMMARY.json FOXGLOVE_SCHEMAS.json [PROFILE.json [WITNESS.log]]

DEMO_SUMMARY.json is `twinsync demo --json`; FOXGLOVE_SCHEMAS.json holds Foxglove's own JSON
Schemas (from the npm package @foxglove/schemas, see .ci/run). The recording is read with the
`mcap` package from PyPI (its zstd chunks through `zstandard`); every foxglove.JointStates,
foxglove.FrameTransforms and foxglove.Log message is validated against Foxglove's schema with
`jsonschema`. With PROFILE.json (`twinsync profile --json` of the same recording), every stage of
the profile must be there with counts matching the frames, the samples the twin accepted and the
poses. Exits 1 with the reasons when anything disagrees.

The constraint is judged on figures this check recomputes from the recording itself, never on
the demo's own: the arm's joint states (`/arm/joint_states`, slot by slot through
`/arm/frame_timing`) against the twin's shown pose (`/twin/pose`, with its slot), squared in
degrees, averaged over the joints and the slots of each 50-slot window and then over the windows
(the offline environment's e(k), `codesign::error`); the machine's disturbances found in
the frames as the agent finds them (a gap of 5 states or more, or a reflex, and the 200 slots
after: `agent::live::stalls`); and the Baseline (every reading, shown on arrival 50 ms later)
recomputed on the same frames. The recomputed figures are printed beside the demo's, with their
difference; a summary whose error or Baseline differs from the recording's by more than
`AGREE` fails, naming both. The bound is met over the whole session, or, when the host disturbed
it, over the windows it did not disturb. When the host disturbed half the windows or more, the
session cannot be judged: exit 2, so that CI runs the demo once more; the summary's stall counts
are checked against the recording's.

A session that ended early (rt-core's end not "finished": a reflex it could not recover from)
fails, unless WITNESS.log (what `stall-witness`, a process of its own, said beside the demo:
`stall WOKE_NS LATE_NS MISSED` lines on CLOCK_MONOTONIC) shows the host stalled in the 250 ms
before rt-core's loop ended, in one stall of 10 ms or more (20 commands lost in a row take a
stall of 20 ms; the witness may see half of it on another CPU); then it is not judged (exit 2).
Many short stalls do not add up to one that stops the arm."""
import json
import math
import sys
import xml.etree.ElementTree as ET
from collections import Counter

import jsonschema
from mcap.reader import make_reader

FOXGLOVE = ("foxglove.JointStates", "foxglove.FrameTransforms", "foxglove.Log")
WINDOW = 50          # slots per window of the error (the Baseline's reporting window)
STALL_STATES = 5     # states lost in one gap that make it a stall (agent::live::stalls)
REACH_SLOTS = 200    # slots after a stall or a reflex that still count as disturbed
REFLEX = 1 << 4      # rt_core::frames::status::REFLEX
AGREE = 0.10         # how far the demo's own figures may be from the recording's (relative)


def check_profile(profile, summary, counted, check):
    stages = {s["name"]: s for s in profile["stages"]}
    want = ["rt.deadline_to_handoff", "ipc.handoff_to_recorder", "link.reading_to_twin", "link.feedback_return",
            "twin.display_lag"]
    check(sorted(stages) == sorted(want), f"profile stages {sorted(stages)}")
    count = lambda name: stages.get(name, {}).get("count", -1) + stages.get(name, {}).get("negative", 0)
    frames = summary["frames_published"]
    accepted = summary["packets_sent"] - summary["packets_lost"]
    check(count("rt.deadline_to_handoff") == frames, f"rt stage: {count('rt.deadline_to_handoff')} of {frames}")
    check(count("ipc.handoff_to_recorder") == frames, f"ipc stage: {count('ipc.handoff_to_recorder')} of {frames}")
    check(count("link.reading_to_twin") == accepted == counted["/twin/arrivals"],
          f"one-way stage: {count('link.reading_to_twin')}, accepted {accepted}, arrivals {counted['/twin/arrivals']}")
    # a segment the device ran on its default plan (the agent's plan came too late) is reported
    # like a planned one but has no plan in the recording
    defaults = summary.get("default_segments", 0)
    check(0 < count("link.feedback_return") <= counted["/link/plans"] + defaults + 1,
          f"feedback stage: {count('link.feedback_return')} segments, {counted['/link/plans']} plans, "
          f"{defaults} on the device's default plan")
    # poses shown after the arm's last frame are counted apart, not as values of the stage
    after_arm = stages.get("twin.display_lag", {}).get("after_arm", 0)
    check(count("twin.display_lag") + after_arm == counted["/twin/joint_states"],
          f"display stage: {count('twin.display_lag')} + {after_arm} after the arm's end, shown poses {counted['/twin/joint_states']}")


def mse_deg2(a, b):
    """The offline environment's e: mean over the joints of the squared difference, deg^2."""
    return sum(math.degrees(x - y) ** 2 for x, y in zip(a, b)) / len(a)


def disturbed_slots(frames):
    """(first, last) spans of slots the machine disturbed, as agent::live::stalls marks them."""
    spans, prev = [], None
    for slot in sorted(frames):
        status = frames[slot][1]
        if prev is not None and slot - prev - 1 >= STALL_STATES:
            spans.append((prev + 1, slot + REACH_SLOTS))
        if status & REFLEX:
            spans.append((slot, slot + REACH_SLOTS))
        prev = slot
    return spans


def recompute(frames, shown, delay_slots):
    """The error of the twin's shown poses against the arm's, per 50-slot window (windows with a
    shown pose and the arm's state at the same slot), the windows the machine disturbed, and the
    Baseline's error on the same frames (every reading shown `delay_slots` after it was read)."""
    spans = disturbed_slots(frames)
    hit = lambda a, b: any(f <= b and a <= last for f, last in spans)
    windows = {}
    for slot, q in shown.items():
        if slot in frames:
            windows.setdefault(slot // WINDOW, []).append(mse_deg2(frames[slot][0], q))
    errors = [(k, sum(v) / len(v)) for k, v in sorted(windows.items())]
    clean = [e for k, e in errors if not hit(k * WINDOW, k * WINDOW + WINDOW - 1)]
    slots = sorted(frames)
    base = {}
    last = {}  # the newest reading that has arrived, by slot
    held = None
    for slot in range(slots[0], slots[-1] + 1):
        src = slot - delay_slots
        if src in frames:
            held = frames[src][0]
        if held is not None and slot in frames:
            base.setdefault(slot // WINDOW, []).append(mse_deg2(frames[slot][0], held))
    del last
    base_errors = [sum(v) / len(v) for _, v in sorted(base.items())]
    mean = lambda v: sum(v) / len(v) if v else float("nan")
    return {"windows": len(errors), "windows_disturbed": len(errors) - len(clean),
            "avg_error_deg2": mean([e for _, e in errors]), "undisturbed_avg_error_deg2": mean(clean),
            "baseline_avg_error_deg2": mean(base_errors), "disturbances": len(spans)}


def main(summary_path, schemas_path, profile_path=None, witness_path=None):
    summary = json.load(open(summary_path))
    official = json.load(open(schemas_path))
    validators = {name: jsonschema.Draft7Validator(official[name.split(".")[1]]) for name in FOXGLOVE}
    problems = []

    def check(cond, what):
        if not cond:
            problems.append(what)

    check(summary.get("recording_finished") is True, "the recording was not finished")
    with open(summary["recording"], "rb") as f:
        reader = make_reader(f)
        s = reader.get_summary()
        check(s is not None and s.statistics is not None, "the recording has no summary statistics")
        stats = {s.channels[cid].topic: n for cid, n in s.statistics.channel_message_counts.items()}
        counted = Counter()
        validated = Counter()
        schema_of = {}
        urdf_links = set()
        tf_children = {"/arm/tf": set(), "/twin/tf": set()}
        timing, arm_q, shown = [], [], {}
        for schema, channel, message in reader.iter_messages():
            counted[channel.topic] += 1
            schema_of[channel.topic] = (schema.name if schema else None, schema.encoding if schema else None,
                                        channel.message_encoding)
            if schema is None:
                continue
            data = json.loads(message.data)
            if channel.topic == "/arm/frame_timing":
                timing.append((data["slot"], data["status"]))
            elif channel.topic == "/arm/joint_states":
                arm_q.append([j["position"] for j in data["joints"]])
            elif channel.topic == "/twin/pose" and data.get("shown") is not None:
                shown[data["slot"]] = data["shown"]
            if schema.name in validators:
                errors = list(validators[schema.name].iter_errors(data))
                if errors and validated[schema.name + " invalid"] < 3:
                    problems.append(f"{channel.topic} message {message.sequence} is not a valid {schema.name}: "
                                    f"{errors[0].message}")
                validated[schema.name + (" invalid" if errors else "")] += 1
            if channel.topic in tf_children:
                tf_children[channel.topic].update(t["child_frame_id"] for t in data["transforms"])
            if channel.topic == "/robot_description":
                urdf_links = {link.get("name") for link in ET.fromstring(data["data"]).iter("link")}
    recorded = summary["recorded_messages"]
    check(dict(counted) == stats, f"messages read {dict(counted)} differ from the file's statistics {stats}")
    check(dict(counted) == recorded, f"messages read {dict(counted)} differ from the demo's summary {recorded}")
    check(counted["/arm/joint_states"] == summary["frames_published"],
          f"{counted['/arm/joint_states']} frames recorded, {summary['frames_published']} published")
    for topic, want in [("/arm/joint_states", "foxglove.JointStates"), ("/arm/tf", "foxglove.FrameTransforms"),
                        ("/twin/joint_states", "foxglove.JointStates"), ("/twin/tf", "foxglove.FrameTransforms"),
                        ("/log", "foxglove.Log")]:
        check(schema_of.get(topic) == (want, "jsonschema", "json"), f"{topic}: schema {schema_of.get(topic)}")
        check(counted[topic] > 0, f"{topic}: no messages")
    for name in FOXGLOVE:
        check(validated[name + " invalid"] == 0, f"{validated[name + ' invalid']} invalid {name} messages")
    check(tf_children["/arm/tf"] == urdf_links, f"arm frames {sorted(tf_children['/arm/tf'])} are not the "
                                                f"robot description's links {sorted(urdf_links)}")
    check(tf_children["/twin/tf"] == {"twin/" + link for link in urdf_links}, "the twin's tree is not under twin/")
    if profile_path:
        check_profile(json.load(open(profile_path)), summary, counted, check)
    check(len(timing) == len(arm_q), f"{len(timing)} frame timings against {len(arm_q)} arm states")
    frames = {slot: (q, status) for (slot, status), q in zip(timing, arm_q)}
    ours = recompute(frames, shown, round(summary["delay_ms"])) if frames else None
    verdict = judge_end(summary, witness_path, check) or judge_constraint(summary, ours, check)
    report = {"messages": dict(counted), "validated": dict(validated), "recomputed": ours, "constraint": verdict,
              "problems": problems}
    print(json.dumps(report, indent=1))
    if problems:
        return 1
    return 2 if verdict.startswith("not judged") else 0


BEFORE_END_NS = 250_000_000
LONGEST_FOR_A_REFLEX_NS = 10_000_000


def judge_end(summary, witness_path, check):
    """None when the session ran to its end; else why it is not judged, or a problem."""
    end, reflex = summary.get("rt_end"), summary.get("rt_reflex")
    if end == "finished":
        return None
    window = summary.get("rt_loop_mono_ns")
    if not witness_path or not window:
        check(False, f"the session ended early ({end}, {reflex}) and no witness of the host says why")
        return "not met"
    stalls = []
    for line in open(witness_path):
        f = line.split()
        if len(f) == 4 and f[0] == "stall":
            stalls.append(tuple(int(x) for x in f[1:]))
    lo, hi = window[1] - BEFORE_END_NS, window[1]
    near = [(w, length, m) for w, length, m in stalls if w >= lo and w - length <= hi]
    missed = sum(m for _, _, m in near)
    seen = (f"the witness process saw {len(near)} stalls missing {missed} 1 ms deadlines in the "
            f"{BEFORE_END_NS // 1_000_000} ms before rt-core's loop ended (longest "
            f"{max((length for _, length, _ in near), default=0) / 1e6:.1f} ms; {len(stalls)} stalls in all)")
    if max((length for _, length, _ in near), default=0) >= LONGEST_FOR_A_REFLEX_NS:
        return f"not judged: the session ended early ({end}, {reflex}); {seen}"
    check(False, f"the session ended early ({end}, {reflex}), and not the host's doing: {seen}")
    return "not met"


def judge_constraint(summary, ours, check):
    """How the constraint is judged on the recording's own figures, in words; a failure is a
    problem. The demo's figures are printed beside them and must agree."""
    if ours is None:
        check(False, "the recording holds no frames: nothing to judge the constraint on")
        return "not met"
    bound = summary.get("bound_deg2")
    print("the constraint, recomputed from the recording (the demo's own figure beside it):")
    for key, label in [("avg_error_deg2", "average error"), ("undisturbed_avg_error_deg2", "undisturbed"),
                       ("baseline_avg_error_deg2", "Baseline")]:
        mine, theirs = ours[key], summary.get(key)
        diff = (mine - theirs) / theirs if theirs else float("nan")
        print(f"  {label:<14} {mine:.4e} deg^2 from the recording, {theirs:.4e} the demo's ({diff:+.1%})")
        if key != "undisturbed_avg_error_deg2" or ours["windows_disturbed"]:
            check(theirs is not None and math.isfinite(mine) and abs(mine - theirs) <= AGREE * abs(mine),
                  f"the demo's {label} {theirs} deg^2 is not the recording's {mine:.4e} deg^2 "
                  f"(more than {AGREE:.0%} apart)")
    print(f"  bound          {bound} deg^2; windows {ours['windows']}, disturbed {ours['windows_disturbed']}")
    if bound is None:
        check(False, "the demo's summary gives no bound")
        return "not met"
    (stalls, lost), (counted, disturbed) = summary["machine_stalls"], summary["segments_disturbed"]
    whole = f"{ours['avg_error_deg2']:.4e} deg^2 from the recording against {bound} over the whole session"
    if ours["avg_error_deg2"] <= bound:
        return f"met over the whole session: {whole}"
    if ours["windows_disturbed"] == 0:
        check(False, f"constraint not met: {whole} (the demo's own: {summary.get('avg_error_deg2')})")
        return "not met"
    host = (f"the recording shows {ours['disturbances']} disturbances of the machine, {ours['windows_disturbed']} "
            f"of {ours['windows']} windows disturbed (the demo counted {stalls} stalls, {lost} states lost, "
            f"{disturbed} of {counted} segments)")
    if 2 * ours["windows_disturbed"] >= ours["windows"]:
        return f"not judged: {host}; {whole}"
    clean = ours["undisturbed_avg_error_deg2"]
    if clean <= bound:
        return f"met over the {ours['windows'] - ours['windows_disturbed']} windows the host did not disturb " \
               f"({clean:.4e} deg^2); {host}; {whole}"
    check(False, f"constraint not met over the windows the host did not disturb: {clean:.4e} deg^2 from the "
                 f"recording against {bound} (the demo's own: {summary.get('undisturbed_avg_error_deg2')}); {host}")
    return "not met"


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:5]))
