#!/usr/bin/env bash
# The actors shipped in models/ (models/README.md, models/provenance.json), trained over the twin's
# default predictor (the Kalman filter fed the readings only, since 2026-12-21): KC-TD3 on star
# seed 1 at 1/16, 1/8 and 7/16 and on seeds 2 and 3 at 1/8 (of the three 1/8 actors the one that
# met the bound on its own session is shipped), and the learned event-triggered sender on seed 1
# at 1/8. Then the shipped files are written and their figures recorded. About 12 minutes on two
# cores. Usage: tools/bench/shipped-actors.sh [SEED_OF_THE_1_8_ACTOR]
set -euo pipefail
cd "$(dirname "$0")/../.."
pick=${1:-3}
cargo build --release -q -p rt-core -p agent -p bridge -p tools  # the usual set: -p agent alone re-unifies features
A=./target/release/agent
O=out/shipped-actors
mkdir -p "$O"
$A eval --duration-s 10 --episodes 800 --out-dir "$O/kc" --json docs/data/shipped-actors-kc-td3-seed-1.json > "$O/kc.txt" 2>&1 &
$A eval --duration-s 10 --seeds 1 --episodes 800 --predictor kalman --no-kc-td3 --event-triggered \
    --constraint-ratio 0.125 --out-dir "$O/et" --json docs/data/shipped-actors-event-triggered.json > "$O/et.txt" 2>&1
wait
$A eval --duration-s 10 --episodes 800 --first-seed 2 --seeds 2 --jobs 2 --constraint-ratio 0.125 \
    --out-dir "$O/kc23" --json docs/data/shipped-actors-kc-td3-1_8-seeds-2-3.json > "$O/kc23.txt" 2>&1
if [ "$pick" = 1 ]; then d=kc; else d=kc23; fi
$A export-actor --checkpoint "$O/$d/star-seed-$pick-10-s_kc-td3_c0.125_s$pick.actor.json" \
    --out models/kc-td3-actor-star-bound-1_8.onnx
$A export-actor --checkpoint "$O/kc/star-seed-1-10-s_kc-td3_c0.4375_s1.actor.json" \
    --out models/kc-td3-actor-star-bound-7_16.onnx
cp "$O/et/star-seed-1-10-s_event-triggered_c0.125_s1.actor.onnx" models/event-triggered-actor-star-bound-1_8.onnx
cargo run -q --locked -p agent --example record_model_figures
