#!/usr/bin/env bash
# Does the twin gain from more data? Every predictor's per-segment error against n at W = 50, 75
# and 100, on star seeds 1-3 (no predictor was tuned or trained on them), paired over segments.
# Writes docs/data/n-sweep.json; a second or so in release. Usage: tools/bench/n-sweep.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -q -p agent --bin n-sweep
./target/release/n-sweep --seeds 1,2,3 --json docs/data/n-sweep.json
