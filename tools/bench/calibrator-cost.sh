#!/usr/bin/env bash
# What the calibrated sender's controller costs the agent per frame (docs/benchmarks.md, "The
# calibrated sender's controllers per frame"): the ratio model and the bank of what-if senders
# beside the fixed-threshold deadband sender's own decision, in the same run, on star seed 1 for
# 20 s, 3 rounds in turn. Release build (CALIBRATOR_COST may name another binary, e.g. the optimised
# dev profile's target/debug/calibrator-cost); JSON in docs/data/calibrator-cost.json.
# Usage: tools/bench/calibrator-cost.sh   (about a minute after the build)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${CALIBRATOR_COST:-./target/release/calibrator-cost}
if [ -z "${CALIBRATOR_COST:-}" ]; then
    cargo build --release -q --locked -p agent --bin calibrator-cost
fi
"$bin" --seed 1 --duration-s 20 --rounds 3 --json docs/data/calibrator-cost.json
python3 tools/bench/calibrator_cost_table.py docs/data/calibrator-cost.json
