#!/usr/bin/env bash
# The calibrated sender live against the same sender offline on the frames the live session
# recorded, over the same channel (docs/results.md, "The calibrated sender live"): the demo
# (star, 50 ms each way, 1 % loss, the shipped KC-TD3 actor's bound) on seeds 1-3, with the
# twin's feedback coalesced over 100 ms (the default) and a datagram per close (0), with D_max's
# margin at its default (2 ms) and at 10 ms (the margin the system tests run with).
# Usage: tools/bench/calibrated-live.sh   (about 3 minutes; TWINSYNC may be a debug binary,
# the dev profile is optimised)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${TWINSYNC:-./target/release/twinsync}
if [ -z "${TWINSYNC:-}" ]; then
    cargo build --release -q --locked --no-default-features -p rt-core -p agent -p bridge -p tools
fi
mkdir -p out/calibrated-live docs/data/calibrated-live
for run in "100 2" "0 2" "100 10"; do
    read -r interval margin <<<"$run"
    for seed in 1 2 3; do
        name="interval$interval-margin$margin-seed$seed"
        "$bin" demo --policy calibrated --feedback-interval-ms "$interval" --d-max-margin-ms "$margin" --seed "$seed" \
            --out-dir "out/calibrated-live/$name" --json "docs/data/calibrated-live/$name.json" \
            > "out/calibrated-live/$name.txt"
        # what the twin dropped as stale (a sample older than D_max when it arrived)
        python3 -c 'import json,sys; t=json.load(open(sys.argv[1])); print(t["drops_total"]["stale"])' \
            "out/calibrated-live/$name/twin.json" > "docs/data/calibrated-live/$name.stale"
    done
done
python3 tools/bench/calibrated_live_table.py docs/data/calibrated-live/*.json
