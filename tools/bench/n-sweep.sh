#!/usr/bin/env bash
# Does the twin gain from more data? Every predictor's per-segment error against n at W = 50, 75
# and 100 (n = 2, 3, 5, 10, 25 and W), paired over segments (docs/results.md, "The twin and more
# data"). First the Kalman filter's tuning on star seeds 101-110 (docs/data/kalman-tuning.json,
# under a minute), then every predictor on star seeds 1-3 (no predictor was tuned or trained on
# them), the filter as it was before its fix on the same, the filter and the MLP on seeds 4-10 and
# on the two shared recordings, then the same for a residual model (about a minute to train).
# The residual model corrects the filter fed every slot (KalmanCa::every_slot). Usage: tools/bench/n-sweep.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -q -p rt-core -p agent -p bridge -p tools  # the usual set: -p agent alone re-unifies features
S=./target/release/n-sweep
# the twin's default filter, fed only the readings as tuned (KalmanCa::default); the "before the
# fix" rows are the filter fed every rebuilt slot (KalmanCa::every_slot, the default before
# 2026-12-21)
T=()
python3 tools/bench/kalman_tuning.py --sweep "$S" --out docs/data/kalman-tuning.json > /dev/null
$S --seeds 1,2,3 "${T[@]}" --json docs/data/n-sweep.json
$S --seeds 1,2,3 --only kalman --kalman-window 60 --kalman-fade 10 --kalman-readings-only false \
    --json docs/data/n-sweep-kalman-before-fix.json
$S --seeds 4,5,6,7,8,9,10 --only kalman,mlp "${T[@]}" --json docs/data/n-sweep-seeds-4-10.json
$S --seeds none --trajectory testdata/unimore-symbol17-rec0-6s.csv@1.43 --only hold,kalman,mlp "${T[@]}" \
    --json docs/data/n-sweep-unimore.json
$S --seeds none --trajectory testdata/schunk-run1.csv --only hold,kalman,mlp "${T[@]}" \
    --json docs/data/n-sweep-schunk.json
# the same with a residual model (an MLP trained to correct the Kalman filter's extrapolation,
# default operator, seeded) as the `mlp` rows; its horizon errors: docs/data/residual-predictor.json
mkdir -p out
./target/release/agent train-predictor --residual --out out/residual-predictor.onnx \
    --json docs/data/residual-predictor.json > out/residual-predictor.txt
$S --seeds 1,2,3 --model out/residual-predictor.onnx --json docs/data/n-sweep-residual.json
