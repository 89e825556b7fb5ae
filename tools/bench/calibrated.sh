#!/usr/bin/env bash
# The self-calibrating sender (docs/results.md, "A sender tuned on nothing"):
# 1. its parameters chosen on star seeds 1-10 alone (calibration-grid; no held-out family read);
# 2. scored with the static senders tuned on star seeds 1-10 (exhaustive search on the W grid
#    in steps of 5, the three deadbands) on the held-out families: 10 unseen star sessions
#    (seeds 1001-1010), the same at twice the speed, the two shared recordings, each at 1/16, 1/8
#    and 7/16 of its own Baseline; every held-out row with the oracle's load (the least static
#    choice tuned on that very session that meets its bound);
# 3. the same under 10 % Bernoulli loss and under 1 % loss in bursts of mean length 5.
# Usage: tools/bench/calibrated.sh   (about 40 minutes on two cores)
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -q --locked -p rt-core -p agent -p bridge -p tools  # the usual set: -p agent alone re-unifies features
mkdir -p out/calibrated
./target/release/calibration-grid --json docs/data/calibration-grid.json > out/calibrated/grid.txt
rec=(--held-out-trajectory testdata/schunk-run1.csv --held-out-trajectory testdata/unimore-symbol17-rec0-6s.csv@1.43)
common=(--duration-s 10 --seeds 10 --w-step 5 --predictor kalman --no-kc-td3 --calibrated --jobs 2
    --held-out-seeds 10 --held-out-speed "1,2" "${rec[@]}")
./target/release/agent eval "${common[@]}" --json docs/data/calibrated-held-out.json > out/calibrated/held-out.txt
./target/release/agent eval "${common[@]}" --loss 0.1 --json docs/data/calibrated-held-out-loss0.1.json \
    > out/calibrated/held-out-loss0.1.txt
./target/release/agent eval "${common[@]}" --loss 0.01 --burst 5 \
    --json docs/data/calibrated-held-out-burst0.01x5.json > out/calibrated/held-out-burst.txt
python3 tools/bench/calibrated_table.py docs/data/calibrated-held-out.json \
    docs/data/calibrated-held-out-loss0.1.json docs/data/calibrated-held-out-burst0.01x5.json
