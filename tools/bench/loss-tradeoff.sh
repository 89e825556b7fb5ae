#!/usr/bin/env bash
# The deadband sender against the co-design under loss, fairly (docs/results.md, "Loss, fairly"):
# exhaustive search (N_min from the outage equation), the bare deadband, the deadband with a
# heartbeat and loss-aware redundancy and the deadband with a heartbeat and a mirror rebuilt from
# the twin's receive reports (resynchronised; added 2026-12-21), each tuned on star seeds 1-10 (MLP twin, 10 s) at 1/16,
# 1/8 and 7/16 of the Baseline and scored unchanged on held-out seeds 1001-1010, under no loss,
# 1 % and 10 % Bernoulli loss and 1 % and 10 % bursty loss (Gilbert's chain, bursts of 5 packets
# on average). JSON: docs/data/loss-*.json. About 30 minutes on one core.
# Usage: tools/bench/loss-tradeoff.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -q -p rt-core -p agent -p bridge -p tools
mkdir -p out/loss
run() {
    local predictor=$1 name=$2
    shift 2
    ./target/release/agent eval --duration-s 10 --seeds 10 --w-step 5 --predictor "$predictor" \
        --held-out-seeds 10 "$@" --json "docs/data/loss-$name.json" > "out/loss/$name.txt"
}
# the MLP twin (2026-12-19), then the Kalman twin (the default since 2026-12-21, fed the readings
# only; its files loss-kalman-*.json)
for p in mlp kalman; do
    prefix=""
    [ "$p" = kalman ] && prefix="kalman-"
    run "$p" "${prefix}none"
    run "$p" "${prefix}bernoulli-1pct" --loss 0.01
    run "$p" "${prefix}bernoulli-10pct" --loss 0.1
    run "$p" "${prefix}burst5-1pct" --loss 0.01 --burst 5
    run "$p" "${prefix}burst5-10pct" --loss 0.1 --burst 5
done
# what a burst does, window by window: held-out session 1005 at 1 %, bursts of 5 (the worst of the
# resynchronised sender's at 1/8), each sender at the threshold it was tuned to on star seed 1
./target/release/burst-outage --seed 1005 --loss 0.01 --burst 5 \
    --threshold-deg 0.4002984885056371,0.39297129081168186 --json docs/data/burst-outage-1005.json
