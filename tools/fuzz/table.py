#!/usr/bin/env python3
"""The long fuzz runs' table of docs/reliability.md, from docs/data/fuzz/*.json (written by
`tools/fuzz/run.sh long TARGET RUNS`). Run from the repository root."""
import glob
import json

ORDER = ["wire_datagram", "twin_endpoint", "device_link", "device_feedback", "operator_stream", "pose_stream", "fci_requests",
         "session_toml", "trajectory_csv", "mcap_replay", "onnx_model"]
rows = {json.load(open(p))["target"]: json.load(open(p)) for p in glob.glob("docs/data/fuzz/*.json")}
print("| target | executions | asked | edges covered | features | corpus | exec/s | seconds | crashes |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
for t in ORDER:
    r = rows.get(t)
    if r is None:
        print(f"| `{t}` | not run long | | | | | | | |")
        continue
    stopped = " (stopped)" if r.get("stopped_early") else ""
    if len(r.get("runs", [])) > 1:
        stopped += f" in {len(r['runs'])} runs"
    # a run in N processes (libFuzzer -fork): its rate is theirs together
    forks = (r.get("runs") or [{}])[-1].get("forks", 1)
    # over several runs, the mean of them all (each run's own rate is in the JSON)
    runs = len(r.get("runs", []))
    per_s = round(r["executions"] / r["seconds"]) if runs > 1 and r["seconds"] else r["execs_per_s"]
    rate = f"{per_s:,}" + (" mean" if runs > 1 else "") + (f" in {forks} processes" if forks > 1 else "")
    print(f"| `{t}` | {r['executions']:,}{stopped} | {r['runs_asked']:,} | {r['coverage_edges'] or '–'} | {r['features'] or '–'} "
          f"| {r['corpus'] or '–'} | {rate} | {r['seconds']} | {r['crashes']} |")
