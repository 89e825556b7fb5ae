#!/usr/bin/env bash
# How the bank controller's parameters were chosen (docs/results.md, "The calibrated sender told
# what every threshold would have cost"): on the tuning sessions alone, star seeds 1-10 at the
# speed it was tuned on, each variant told the bound as a fraction of the Baseline (1/16, 1/8,
# 7/16) and as one absolute bound, without loss; the chosen one and its loss variants at 10 %
# Bernoulli loss and at 1 % in bursts of mean length 5; the ratio controller beside each. The
# held-out families are never run here.
# Usage: tools/bench/bank-grid.sh   (about 5 minutes; CALIBRATED_BOUNDS may be a debug binary,
# the dev profile is optimised)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${CALIBRATED_BOUNDS:-./target/release/calibrated-bounds}
if [ -z "${CALIBRATED_BOUNDS:-}" ]; then
    cargo build --release -q --locked -p rt-core -p agent -p bridge -p tools
fi
out=docs/data/bank-grid
mkdir -p "$out"
tuning=(--first-seed 1 --seeds 10 --speed 1)
# name, condition, then flags
variants=(
    "ratio|none|--controller ratio"
    "first|none|--controller bank --bank-quantile 0.9 --bank-history 10 --bank-start 0 --bank-floor-tolerance 0"
    "mean-h200|none|--controller bank --bank-start 0 --bank-floor-tolerance 0"
    "start-middle|none|--controller bank --bank-floor-tolerance 0"
    "chosen|none|--controller bank"
    "floor-tolerance-0.1|none|--controller bank --bank-floor-tolerance 0.1"
    "floor-tolerance-1|none|--controller bank --bank-floor-tolerance 1"
    "horizon-80|none|--controller bank --bank-horizon 80"
    "quantile-0.9|none|--controller bank --bank-quantile 0.9"
    "loss-ratio|none|--controller bank --bank-loss-ratio"
    "ratio|loss0.1|--controller ratio --loss 0.1"
    "chosen|loss0.1|--controller bank --loss 0.1"
    "bank-lossless|loss0.1|--controller bank --loss 0.1 --bank-lossless"
    "lossy-mean|loss0.1|--controller bank --loss 0.1 --bank-lossy-quantile mean"
    "lossy-quantile-0.97|loss0.1|--controller bank --loss 0.1 --bank-lossy-quantile 0.97"
    "lossy-margin-0.05|loss0.1|--controller bank --loss 0.1 --bank-lossy-margin 0.05"
    "ratio|burst|--controller ratio --loss 0.01 --burst 5"
    "chosen|burst|--controller bank --loss 0.01 --burst 5"
    "bank-lossless|burst|--controller bank --loss 0.01 --burst 5 --bank-lossless"
)
run() {
    local name=${1%%|*} rest=${1#*|}
    local cond=${rest%%|*} flags=${rest#*|}
    # shellcheck disable=SC2086 # the flags are words
    "$bin" "${tuning[@]}" $flags --json "$out/$name-$cond.json" > /dev/null
}
# two at a time: the machine has two cores
for ((i = 0; i < ${#variants[@]}; i += 2)); do
    run "${variants[i]}" &
    if ((i + 1 < ${#variants[@]})); then run "${variants[i + 1]}" & fi
    wait
done
python3 tools/bench/bank_grid_table.py "$out"
