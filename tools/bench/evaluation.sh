#!/usr/bin/env bash
# The full evaluation behind docs/results.md, in the order it was run: KC-TD3 on 10 seeds at both
# constraints (800 episodes), DDPG-Lag the same way at 1/8, the ablations and DDPG-Lag (3 seeds, 400 episodes, tight constraint),
# KC-TD3 on the two recordings, the trade-off tables at 1 % and 10 % loss, then the figures.
# Runs already finished in an --out-dir are read back, so a stopped run resumes.
# About 3 hours on 2 cores. Usage: tools/bench/evaluation.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/../.."
jobs=${1:-2}
cargo build --release -p agent --bin agent
cargo build --release -p tools --bin figures
A=./target/release/agent
mkdir -p out/full out/ablations out/recordings out/tradeoff-l0.01 out/tradeoff-l0.1
$A eval --duration-s 10 --episodes 800 --seeds 10 --jobs "$jobs" --w-step 1 --out-dir out/full --json out/full/table2-kctd3.json | tee out/full/eval-report.txt
mkdir -p out/ddpg
$A eval --duration-s 10 --episodes 800 --seeds 10 --jobs "$jobs" --w-step 1 --constraint-ratio 0.125 --no-kc-td3 \
    --also ddpg-lag --out-dir out/ddpg --json out/ddpg/table2-ddpg-lag.json > out/ddpg/eval.txt
common="eval --duration-s 10 --episodes 400 --seeds 3 --jobs 1 --constraint-ratio 0.125 --out-dir out/ablations"
$A $common --also ddpg-lag --also no-double-q --json out/ablations/table2-a.json > out/ablations/eval-a.txt &
$A $common --no-kc-td3 --also no-action-norm --also full-state --json out/ablations/table2-b.json > out/ablations/eval-b.txt
wait
$A eval --trajectory testdata/schunk-run1.csv --episodes 800 --out-dir out/recordings --json out/recordings/schunk.json > out/recordings/schunk.txt &
$A eval --trajectory testdata/unimore-symbol17-rec0-6s.csv --time-scale 1.43 --episodes 800 --out-dir out/recordings --json out/recordings/unimore.json > out/recordings/unimore.txt
wait
for l in 0.01 0.1; do
    $A eval --duration-s 10 --loss $l --w-step 1 --out-dir out/tradeoff-l$l --json out/tradeoff-l$l/table.json > out/tradeoff-l$l/eval.txt
done
$A train-predictor --out out/mlp-predictor.onnx --json out/predictors.json > out/predictors.txt
./target/release/figures --runs out/full --ablations out/ablations --tradeoff out/full --tradeoff out/tradeoff-l0.01 \
    --tradeoff out/tradeoff-l0.1 --predictors out/predictors.json --out docs/figures
# does the twin gain from more data (docs/results.md, "The twin and more data")
tools/bench/n-sweep.sh
# issue 12: held-out splits, one load, pooled tails, the learners re-trained on the delayed state
# (docs/results.md, "Held-out sessions ..." on), then the deadband against the co-design under loss
tools/bench/held-out.sh
tools/bench/loss-tradeoff.sh
# the learned event-triggered sender beside the deadband, without loss and under loss
tools/bench/event-triggered.sh
# the pooled CCDF with its bands, from the committed JSON of the three runs above
./target/release/figures --held-out docs/data/table2-held-out-event-triggered.json \
    --held-out docs/data/table2-held-out-kctd3.json --held-out docs/data/table2-held-out-ddpg-lag.json --out docs/figures
# Table II re-run in full over the default (Kalman) twin (docs/results.md, "Table II, re-run in
# full"): its runs are the last commands of held-out.sh and event-triggered.sh; its table, and the
# pooled CCDF from the same files
python3 tools/bench/held_out_table.py --merge --scored-on training,star --drop deadband-resynced \
    docs/data/table2-held-out-learners-kalman.json docs/data/table2-held-out-ddpg-lag-kalman.json \
    docs/data/table2-held-out-event-triggered-kalman.json docs/data/table2-held-out-event-triggered-kalman-best-feasible.json
./target/release/figures --held-out docs/data/table2-held-out-learners-kalman.json \
    --held-out docs/data/table2-held-out-ddpg-lag-kalman.json --held-out docs/data/table2-held-out-event-triggered-kalman.json \
    --held-out docs/data/table2-held-out-event-triggered-kalman-best-feasible.json --out docs/figures/default-twin
