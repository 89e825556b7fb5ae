#!/usr/bin/env bash
# The fault campaign (tests/tests/live_fault_campaign.rs, also in CI), run with its figures kept:
# each test prints one `campaign {json}` line; they go to docs/data/fault-campaign.json.
# Usage: tools/bench/fault-campaign.sh   (root: SCHED_FIFO, a tmpfs mount, a wall-clock step)
set -euo pipefail
cd "$(dirname "$0")/../.."
mkdir -p out docs/data
cargo nextest run -p system-tests --features system-tests/franka --test live_fault_campaign --no-fail-fast \
    --no-capture 2> out/fault-campaign.log || { echo "a fault test failed: out/fault-campaign.log"; exit 1; }
grep '^campaign ' out/fault-campaign.log | sed 's/^campaign //' | python3 -c '
import json, sys
rows = [json.loads(l) for l in sys.stdin]
json.dump({"command": "tools/bench/fault-campaign.sh", "faults": rows}, open("docs/data/fault-campaign.json", "w"), indent=1)
print(f"{len(rows)} faults -> docs/data/fault-campaign.json")
'
