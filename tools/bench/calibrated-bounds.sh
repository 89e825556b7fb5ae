#!/usr/bin/env bash
# The self-calibrating sender told its bound as a user gives it (docs/results.md, "The bound as a
# user gives it, held out"): on the held-out families of tools/bench/calibrated.sh (star seeds
# 1001-1010 at 1x and 2x, the two shared recordings), as a fraction of the Baseline it measures
# as the session goes (1/16, 1/8, 7/16) and as one absolute bound (the shipped KC-TD3 actor's,
# 7.008e-2 deg^2), without loss, at 10 % Bernoulli loss and at 1 % in bursts of mean length 5;
# each fraction row beside the oracle of the same session, bound and loss from calibrated.sh's
# files; each with the ratio controller and with the bank controller. Nothing is tuned here: the
# parameters are calibration-grid's (ratio) and bank-grid.sh's (bank).
# Usage: tools/bench/calibrated-bounds.sh   (about 10 minutes; CONTROLLERS="ratio" or "bank" runs
# one; CALIBRATED_BOUNDS may be a debug binary, the dev profile is optimised)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${CALIBRATED_BOUNDS:-./target/release/calibrated-bounds}
if [ -z "${CALIBRATED_BOUNDS:-}" ]; then
    # the usual set: -p agent alone re-unifies features
    cargo build --release -q --locked -p rt-core -p agent -p bridge -p tools
fi
mkdir -p out/calibrated-bounds
rec=(--trajectory testdata/schunk-run1.csv --trajectory testdata/unimore-symbol17-rec0-6s.csv@1.43)
# each controller of the threshold: the ratio model (files without a suffix) and the bank of
# what-if senders (-bank); two runs at a time, the machine has two cores
for controller in ${CONTROLLERS:-ratio bank}; do
    suffix=$([ "$controller" = ratio ] && echo "" || echo "-$controller")
    c=(--controller "$controller")
    "$bin" "${rec[@]}" "${c[@]}" --json "docs/data/calibrated-bounds$suffix.json" \
        > "out/calibrated-bounds/none$suffix.txt" &
    "$bin" "${rec[@]}" "${c[@]}" --loss 0.1 --json "docs/data/calibrated-bounds$suffix-loss0.1.json" \
        > "out/calibrated-bounds/loss0.1$suffix.txt" &
    wait
    "$bin" "${rec[@]}" "${c[@]}" --loss 0.01 --burst 5 --json "docs/data/calibrated-bounds$suffix-burst0.01x5.json" \
        > "out/calibrated-bounds/burst$suffix.txt"
    python3 tools/bench/calibrated_bounds_table.py \
        "docs/data/calibrated-bounds$suffix.json" docs/data/calibrated-held-out.json \
        "docs/data/calibrated-bounds$suffix-loss0.1.json" docs/data/calibrated-held-out-loss0.1.json \
        "docs/data/calibrated-bounds$suffix-burst0.01x5.json" docs/data/calibrated-held-out-burst0.01x5.json
done
