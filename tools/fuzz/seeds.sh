#!/usr/bin/env bash
# The fuzzers' seeds that are files of the project (the wire's, the FCI's and the pose streams'
# are written by their crates' tests: TWINSYNC_WRITE_FUZZ_SEEDS=1 cargo test -p bridge -p sim-backend fuzz_seed).
# A recording is cut from a demo's (make one with `twinsync demo --out-dir out/seed-demo`).
set -euo pipefail
cd "$(dirname "$0")/../.."
s=fuzz/seeds
mkdir -p $s/session_toml $s/trajectory_csv $s/mcap_replay $s/onnx_model
# session files: the documented example and the demo's own
sed -n '/^\/\/! ```toml/,/^\/\/! ```$/p' rt-core/src/session_config.rs | sed '1d;$d' | sed 's#^//! \{0,1\}##' > $s/session_toml/documented.toml
demo=$(ls -d out/seed-demo 2>/dev/null || true)
if [ -n "$demo" ]; then
    grep -v '^key-file\|^model' "$demo/session.toml" > $s/session_toml/demo.toml
    head -c 60000 "$demo/recording.mcap" > $s/mcap_replay/demo-cut.mcap
fi
# a joint trajectory: the head of the shared Schunk recording (CC0), and a t_s,q1..q7 one
head -n 40 testdata/schunk-run1.csv > $s/trajectory_csv/schunk-head.csv
printf 't_s,q1,q2,q3,q4,q5,q6,q7\n0,0,-0.785,0,-2.356,0,1.571,0.785\n0.5,0.1,-0.7,0,-2.3,0,1.6,0.8\n1,0.2,-0.6,0.1,-2.2,0,1.7,0.8\n' > $s/trajectory_csv/panda.csv
# the shipped models
cp models/kc-td3-actor-star-bound-1_8.onnx $s/onnx_model/actor.onnx
cp models/mlp-predictor.onnx $s/onnx_model/mlp-predictor.onnx
cp models/event-triggered-actor-star-bound-1_8.onnx $s/onnx_model/event-actor.onnx
# and each with its hidden layers cut to 4 units, so that mutations land on the graph rather than
# on weights (needs Python's onnx and numpy: python3 -m pip install onnx)
for m in actor event-actor mlp-predictor; do
    python3 tools/fuzz/shrink_onnx_seed.py $s/onnx_model/$m.onnx $s/onnx_model/small-$m.onnx --hidden 4 --seed 1
done
ls -R $s | head -40
