#!/usr/bin/env bash
# Train and held-out split of the static policies (docs/results.md, "Held-out sessions, one load,
# pooled tails"): exhaustive search (every W from 50 to 100, every n) and the deadband sender
# tuned on star seeds 1-10 at 1/16, 1/8 and 7/16, each scored unchanged on 10 star sessions
# none of them saw (seeds 1001-1010) at the training speed and at twice it, with the Kalman twin
# and with the MLP twin; then with the MLP twin on joint 1 only; then the learners (KC-TD3 on
# 10 seeds at three bounds, its variants and DDPG-Lag at 1/8, the variants at 1/16, DDPG-Lag at
# 1/16 and 7/16, the winning variant on 10 seeds at 1/8, KC-TD3 and DDPG-Lag under loss; all of
# these over the MLP twin), about 6 hours on one core; last, the learners again over the Kalman
# twin (KC-TD3 and the variant forgetting the warm-up: 83 minutes two at a time beside other runs;
# DDPG-Lag: about 35 more).
# Usage: tools/bench/held-out.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release -q -p rt-core -p agent -p bridge -p tools  # the usual set: -p agent alone re-unifies features
mkdir -p out/held-out out/eval12
# the Kalman twin (the default, fed the readings only; re-run 2026-12-21 with two jobs), the filter
# fed every rebuilt slot (the default before; its file is the run of 2026-12-16, which predates the
# guarded deadband), the MLP twin
for p in kalman kalman-every-slot mlp; do
    ./target/release/agent eval --duration-s 10 --seeds 10 --w-step 1 --predictor "$p" --jobs 2 \
        --held-out-seeds 10 --held-out-speed 1,2 --json "docs/data/held-out-$p.json" > "out/held-out/$p.txt"
done
# the paper's own setting: joint 1 only, so the ratios set beside its Table II
./target/release/agent eval --duration-s 10 --seeds 10 --w-step 1 --predictor mlp --joint 1 \
    --held-out-seeds 10 --held-out-speed 1,2 --json docs/data/held-out-mlp-joint1.json > out/held-out/mlp-joint1.txt
# KC-TD3 (the paper's) on the delayed state with the MLP twin: 10 seeds at 1/16, 1/8 and 7/16
# (800 episodes each), its final actors scored on the same held-out sessions and on the two
# shared recordings (about 75 minutes)
rec=(--held-out-trajectory testdata/schunk-run1.csv --held-out-trajectory testdata/unimore-symbol17-rec0-6s.csv@1.43)
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 10 --w-step 1 --predictor mlp \
    --held-out-seeds 10 --held-out-speed 1,2 "${rec[@]}" --out-dir out/eval12/kctd3 \
    --json docs/data/table2-held-out-kctd3.json > out/eval12/kctd3.txt
# its isolating variants and DDPG-Lag, 3 seeds at 1/8 (about 40 minutes)
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 3 --w-step 1 --predictor mlp \
    --constraint-ratio 0.125 --no-kc-td3 --also mean-cost-target --also no-cost-smoothing \
    --also rollout-lambda --also forget-warmup --also ddpg-lag --held-out-seeds 10 --held-out-speed 1,2 \
    --out-dir out/eval12/variants --json docs/data/table2-held-out-variants.json > out/eval12/variants.txt
# DDPG-Lag on 10 seeds at 1/8 (seeds 1-3 are read back from the run above), the recordings too
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 10 --w-step 1 --predictor mlp \
    --constraint-ratio 0.125 --no-kc-td3 --also ddpg-lag --held-out-seeds 10 --held-out-speed 1,2 "${rec[@]}" \
    --out-dir out/eval12/variants --json docs/data/table2-held-out-ddpg-lag.json > out/eval12/ddpg.txt
# the isolating variants again at 1/16, where the bound binds inside the action space (one seed:
# what 2026-12-18's session had the time for; --seeds 3 is the intended run)
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 1 --w-step 1 --predictor mlp \
    --constraint-ratio 0.0625 --no-kc-td3 --also mean-cost-target --also no-cost-smoothing \
    --also rollout-lambda --also forget-warmup --held-out-seeds 10 --held-out-speed 1,2 \
    --out-dir out/eval12/variants --json docs/data/table2-held-out-variants-1_16.json > out/eval12/variants-1_16.txt
# DDPG-Lag on 10 seeds at 1/16 and 7/16, the recordings too, two seeds at a time (about 11
# minutes on two cores; the static rows beside them on the W grid in steps of 5)
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 10 --w-step 5 --predictor mlp \
    --constraint-ratio 0.0625 --constraint-ratio 0.4375 --no-kc-td3 --also ddpg-lag --jobs 2 \
    --held-out-seeds 10 --held-out-speed 1,2 "${rec[@]}" \
    --out-dir out/eval12/ddpg-1_16-7_16 --json docs/data/table2-held-out-ddpg-lag-1_16-7_16.json > out/eval12/ddpg-1_16-7_16.txt
# the isolating variants on 10 seeds at 1/16, the recordings too, two seeds at a time (the
# static rows on the W grid in steps of 5)
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 10 --w-step 5 --predictor mlp \
    --constraint-ratio 0.0625 --no-kc-td3 --also mean-cost-target --also no-cost-smoothing \
    --also rollout-lambda --also forget-warmup --jobs 2 --held-out-seeds 10 --held-out-speed 1,2 "${rec[@]}" \
    --out-dir out/eval12/variants-1_16-10 --json docs/data/table2-held-out-variants-1_16-10-seeds.json \
    > out/eval12/variants-1_16-10.txt
# the variant that won at 1/16 (forgetting the warm-up) on 10 seeds at 1/8 too, the recordings too,
# two seeds at a time (the static rows on the W grid in steps of 5)
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 10 --w-step 5 --predictor mlp \
    --constraint-ratio 0.125 --no-kc-td3 --also forget-warmup --jobs 2 --held-out-seeds 10 --held-out-speed 1,2 \
    "${rec[@]}" --out-dir out/eval12/forget-warmup-1_8 --json docs/data/table2-held-out-forget-warmup-1_8.json \
    > out/eval12/forget-warmup-1_8.txt
# and at 7/16, where the corner (W = 100, n = 2) already meets the bound: the variant on the same
# 10 seeds, so that it has a row at every bound (the recordings too)
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 10 --w-step 5 --predictor mlp \
    --constraint-ratio 0.4375 --no-kc-td3 --also forget-warmup --jobs 2 --held-out-seeds 10 --held-out-speed 1,2 \
    "${rec[@]}" --out-dir out/eval12/forget-warmup-7_16 --json docs/data/table2-held-out-forget-warmup-7_16.json \
    > out/eval12/forget-warmup-7_16.txt
# the learners under loss: KC-TD3 and DDPG-Lag trained under 1 % and 10 % Bernoulli loss on 5 seeds
# at 1/8 (N_min 4 and 7), scored held out beside the static senders tuned on the same sessions
# (about 35 and 40 minutes on one core beside other work)
for l in 0.01 0.1; do
    ./target/release/agent eval --duration-s 10 --episodes 800 --seeds 5 --w-step 5 --predictor mlp \
        --constraint-ratio 0.125 --also ddpg-lag --loss "$l" --held-out-seeds 10 \
        --out-dir "out/eval12/learners-loss$l" --json "docs/data/table2-held-out-learners-loss$l.json" \
        > "out/eval12/learners-loss$l.txt"
done
# and at 1/16 under 10 % loss, where the bound binds inside the action space (two seeds at a time)
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 5 --w-step 5 --predictor mlp \
    --constraint-ratio 0.0625 --also ddpg-lag --loss 0.1 --jobs 2 --held-out-seeds 10 \
    --out-dir out/eval12/learners-loss0.1-1_16 --json docs/data/table2-held-out-learners-loss0.1-1_16.json \
    > out/eval12/learners-loss0.1-1_16.txt
# the learners over the Kalman twin (the default since 2026-12-21, fed the readings only): KC-TD3
# (the paper's) and the variant that won (forgetting the warm-up) on 10 seeds at 1/16, 1/8 and
# 7/16, then DDPG-Lag the same way, the recordings too, two seeds at a time (the static rows on the
# W grid in steps of 5)
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 10 --w-step 5 --predictor kalman \
    --also forget-warmup --jobs 2 --held-out-seeds 10 --held-out-speed 1,2 "${rec[@]}" \
    --out-dir out/eval12/learners-kalman --json docs/data/table2-held-out-learners-kalman.json \
    > out/eval12/learners-kalman.txt
./target/release/agent eval --duration-s 10 --episodes 800 --seeds 10 --w-step 5 --predictor kalman \
    --no-kc-td3 --also ddpg-lag --jobs 2 --held-out-seeds 10 --held-out-speed 1,2 "${rec[@]}" \
    --out-dir out/eval12/ddpg-kalman --json docs/data/table2-held-out-ddpg-lag-kalman.json \
    > out/eval12/ddpg-kalman.txt
# the static senders alone with exhaustive search over every W (the learners' runs above take the
# W grid in steps of 5): its rows sit beside the coarse grid's in Table II (held_out_table.py
# --full-grid; 8 minutes on one core)
./target/release/agent eval --duration-s 10 --seeds 10 --w-step 1 --predictor kalman --no-kc-td3 \
    --held-out-seeds 10 --held-out-speed 1,2 "${rec[@]}" \
    --json docs/data/table2-held-out-static-full-grid-kalman.json > out/held-out/static-full-grid-kalman.txt
