#!/usr/bin/env bash
# Does the twin gain from more data? Every predictor's per-segment error against n at W = 50, 75
# and 100, on star seeds 1-3 (no predictor was tuned or trained on them), paired over segments.
# Writes docs/data/n-sweep.json, then the same for a residual model (about a minute to train). Usage: tools/bench/n-sweep.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -q -p rt-core -p agent -p bridge -p tools  # the usual set: -p agent alone re-unifies features
./target/release/n-sweep --seeds 1,2,3 --json docs/data/n-sweep.json
# the same with a residual model (an MLP trained to correct the Kalman filter's extrapolation,
# default operator, seeded) as the `mlp` rows; its horizon errors: docs/data/residual-predictor.json
mkdir -p out
./target/release/agent train-predictor --residual --out out/residual-predictor.onnx \
    --json docs/data/residual-predictor.json > out/residual-predictor.txt
./target/release/n-sweep --seeds 1,2,3 --model out/residual-predictor.onnx --json docs/data/n-sweep-residual.json
