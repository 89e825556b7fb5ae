#!/usr/bin/env bash
# What the link costs beside what it carries (docs/results.md, "The link's overhead"): the demo
# (star, 50 ms each way, 1 % loss) with the shipped KC-TD3 actor and with the deadband, each
# datagram and byte both ways counted by kind by the bridge device. The counts do not depend on
# the build's speed, so TWINSYNC may be a debug (optimised) binary.
# Usage: tools/bench/link-overhead.sh   (about 2 minutes)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${TWINSYNC:-./target/release/twinsync}
if [ -z "${TWINSYNC:-}" ]; then
    cargo build --release -q --locked --no-default-features -p rt-core -p agent -p bridge -p tools
fi
mkdir -p out/link-overhead docs/data/link-overhead
for run in "kc-td3 20s" "deadband 20s" "deadband 60s"; do
    read -r policy duration <<<"$run"
    name="$policy-$duration"
    "$bin" demo --policy "$policy" --duration "$duration" --seed 1 --out-dir "out/link-overhead/$name" \
        --json "docs/data/link-overhead/$name.json" > "out/link-overhead/$name.txt"
done
python3 tools/bench/link_overhead_table.py docs/data/link-overhead/*.json
