#!/usr/bin/env python3
"""The fault campaign's table for docs/reliability.md, from docs/data/fault-campaign.json
(tools/bench/fault-campaign.sh)."""
import json
import sys

path = sys.argv[1] if len(sys.argv) > 1 else "docs/data/fault-campaign.json"
rows = json.load(open(path))["faults"]


def late(r):
    if r.get("late_per_s_during") is None:
        if "late_wakeups" in r:
            return f"{r['late_wakeups']} in {r['ticks']:,} ticks (whole session)"
        return "—"
    return f"{r['late_per_s_during']:.2f} / {r['late_per_s_outside']:.2f}"


def recovery(r):
    f = r["fault"]
    if "resumed_after_restore_ms" in r:
        return f"fell back {r['fell_back_after_ms']} ms after the cut ({r['why']}); plans again {r['resumed_after_restore_ms']} ms after the link came back"
    if "resumed_after_continue_ms" in r:
        return f"fell back at once ({r['fallbacks'][0][1]}); plans again {r['resumed_after_continue_ms']} ms after the twin went on"
    if "resumed_after_new_session_ms" in r:
        return f"fell back ({r['fallbacks'][0][1]}); the twin ended the dead session at its 5 s time-out; plans again {r['resumed_after_new_session_ms']} ms after the new device's session was up ({r['sessions_opened']} sessions)"
    if "gap_frames" in r:
        return f"first file recovered: frames 0–{r['first_file_frames_recovered'] - 1}; second from frame {r['second_file_from']} to the end; gap {r['gap_frames']:,} frames, stated; restart onto the same file: {r['restart_with_same_file']}"
    if "frames_counted_after" in r:
        return f"{r['frames_written']:,} frames written, {r['frames_recovered']:,} recovered from the full disk, {r['frames_counted_after']:,} counted after (= {r['published']:,} published)"
    if "samples_sent" in r:
        return f"{r['samples_sent']:,} samples sent = {r['samples_lost_by_channel']:,} lost by the channel + {r['samples_delivered']:,} delivered = {r['samples_accepted']:,} accepted; N_min {r['n_min']} (probed loss {r['probed_loss']:.2f})"
    if "largest_log_time_step_ms" in r:
        fb = "no fallback" if not r["fallbacks"] else f"{r['fallbacks']} fallbacks in the session"
        return f"{fb}, one session; largest step between the recording's frame times {r['largest_log_time_step_ms']:.0f} ms"
    if f.startswith("rt-core"):
        return f"all {r['frames_recorded']:,} frames published before the kill are recorded"
    return ""


print("| fault | late wake-ups /s during / outside | what happened |")
print("|---|---|---|")
for r in rows:
    print(f"| {r['fault']} | {late(r)} | {recovery(r)} |")
