#!/usr/bin/env python3
"""Checks a twinsync demo's recording with readers that are not ours.

  check_recording.py DEMO_SUMMARY.json FOXGLOVE_SCHEMAS.json [PROFILE.json]

DEMO_SUMMARY.json is `twinsync demo --json`; FOXGLOVE_SCHEMAS.json holds Foxglove's own JSON
Schemas (from the npm package @foxglove/schemas, see .ci/run). The recording is read with the
`mcap` package from PyPI (its zstd chunks through `zstandard`); every foxglove.JointStates,
foxglove.FrameTransforms and foxglove.Log message is validated against Foxglove's schema with
`jsonschema`. With PROFILE.json (`twinsync profile --json` of the same recording), every stage of
the profile must be there with counts matching the frames, the samples the twin accepted and the
poses. Exits 1 with the reasons when anything disagrees.

The constraint: met over the whole session, or, when the host stalled rt-core (the demo's
summary counts the stalls and the segments they disturbed), met over the segments the host did
not disturb, as the live tests judge. When the host disturbed half the segments or more, the
session cannot be judged: exit 2, so that CI runs the demo once more."""
import json
import sys
import xml.etree.ElementTree as ET
from collections import Counter

import jsonschema
from mcap.reader import make_reader

FOXGLOVE = ("foxglove.JointStates", "foxglove.FrameTransforms", "foxglove.Log")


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


def main(summary_path, schemas_path, profile_path=None):
    summary = json.load(open(summary_path))
    official = json.load(open(schemas_path))
    validators = {name: jsonschema.Draft7Validator(official[name.split(".")[1]]) for name in FOXGLOVE}
    problems = []

    def check(cond, what):
        if not cond:
            problems.append(what)

    verdict = judge_constraint(summary, check)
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
        for schema, channel, message in reader.iter_messages():
            counted[channel.topic] += 1
            schema_of[channel.topic] = (schema.name if schema else None, schema.encoding if schema else None,
                                        channel.message_encoding)
            if schema is None:
                continue
            data = json.loads(message.data)
            if schema.name in validators:
                errors = list(validators[schema.name].iter_errors(data))
                if errors and validated[schema.name + " invalid"] < 3:
                    problems.append(f"{channel.topic} message {message.sequence} is not a valid {schema.name}: "
                                    f"{errors[0].message}")
                validated[schema.name + (" invalid" if errors else "")] += 1
            if channel.topic in tf_children:
                tf_children[channel.topic].update(t["child_frame_id"] for t in data["transforms"])
            if channel.topic == "/robot_description":
                urdf_links = {l.get("name") for l in ET.fromstring(data["data"]).iter("link")}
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
    check(tf_children["/twin/tf"] == {"twin/" + l for l in urdf_links}, "the twin's tree is not under twin/")
    if profile_path:
        check_profile(json.load(open(profile_path)), summary, counted, check)
    report = {"messages": dict(counted), "validated": dict(validated), "constraint": verdict, "problems": problems}
    print(json.dumps(report, indent=1))
    if problems:
        return 1
    return 2 if verdict.startswith("not judged") else 0


def judge_constraint(summary, check):
    """How the constraint is judged, in words; a failure is a problem."""
    bound = summary.get("bound_deg2")
    (stalls, lost), (counted, disturbed) = summary["machine_stalls"], summary["segments_disturbed"]
    if summary.get("constraint_met") is True:
        return "met over the whole session"
    whole = f"{summary.get('avg_error_deg2')} against {bound} over the whole session"
    if stalls == 0 and disturbed == 0:
        check(False, f"constraint not met: {whole}")
        return "not met"
    host = f"the host stalled rt-core {stalls} times ({lost} states lost), disturbing {disturbed} of {counted} segments"
    if 2 * disturbed >= counted:
        return f"not judged: {host}; {whole}"
    clean = summary.get("undisturbed_avg_error_deg2")
    if summary.get("undisturbed_constraint_met") is True:
        return f"met over the {counted - disturbed} segments the host did not disturb ({clean}); {host}; {whole}"
    check(False, f"constraint not met over the segments the host did not disturb: {clean} against {bound}; {host}")
    return "not met"


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
