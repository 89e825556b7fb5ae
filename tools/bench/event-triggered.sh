#!/usr/bin/env bash
# The learned event-triggered sender (docs/results.md, "A learned event-triggered sender"):
# KC-TD3's machinery setting the deadband sender's threshold and copies once every 100 ms,
# trained on star seeds 1-10 with the MLP twin (800 episodes a run), scored beside the tuned
# deadband, the guarded deadband and the exhaustive search's plan on the held-out star sessions
# (seeds 1001-1010, at the training speed and at twice it). First without loss at the three
# bounds, then at 1/8 under 1 % and 10 % Bernoulli loss and 10 % loss in bursts of 5 (5 seeds
# each). Runs already finished in out/eval12/event* are read back. Usage:
# tools/bench/event-triggered.sh [JOBS]. Last, the same sender over the Kalman twin.
set -euo pipefail
cd "$(dirname "$0")/../.."
jobs="${1:-2}"
cargo build --release -q -p rt-core -p agent -p bridge -p tools  # the usual set: -p agent alone re-unifies features
mkdir -p out/eval12
# shellcheck disable=SC2054  # "1,2" is one argument: the speeds
common=(--duration-s 10 --episodes 800 --w-step 1 --predictor mlp --no-kc-td3 --event-triggered
    --held-out-seeds 10 --held-out-speed 1,2 --jobs "$jobs")
# the two shared recordings as held-out sessions too (the sessions without loss only)
rec=(--held-out-trajectory testdata/schunk-run1.csv --held-out-trajectory testdata/unimore-symbol17-rec0-6s.csv@1.43)
./target/release/agent eval "${common[@]}" "${rec[@]}" --seeds 10 --out-dir out/eval12/event \
    --json docs/data/table2-held-out-event-triggered.json > out/eval12/event.txt
for setting in "0.01" "0.1" "0.1 5"; do
    read -r loss burst <<< "$setting"
    name="loss${loss}${burst:+-burst$burst}"
    ./target/release/agent eval "${common[@]}" --seeds 5 --constraint-ratio 0.125 --loss "$loss" \
        ${burst:+--burst "$burst"} --out-dir "out/eval12/event-$name" \
        --json "docs/data/event-triggered-$name.json" > "out/eval12/event-$name.txt"
done
# the runaway dual variable at 7/16: the sender trained with lambda from its own rollouts, on
# seeds 2-4 (2 and 3 collapsed into caution above)
./target/release/agent eval --duration-s 10 --episodes 800 --w-step 5 --predictor mlp --no-kc-td3 --event-triggered \
    --event-variant rollout-lambda --seeds 3 --first-seed 2 --constraint-ratio 0.4375 --held-out-seeds 10 \
    --jobs "$jobs" --out-dir out/eval12/event-rollout --json docs/data/event-triggered-rollout-lambda-7_16.json \
    > out/eval12/event-rollout.txt
# the sender over the Kalman twin (the default since 2026-12-21, fed the readings only): 10 seeds
# at the three bounds, held out as above (the static rows on the W grid in steps of 5)
./target/release/agent eval --duration-s 10 --episodes 800 --w-step 5 --predictor kalman --no-kc-td3 --event-triggered \
    --held-out-seeds 10 --held-out-speed 1,2 --jobs "$jobs" "${rec[@]}" --seeds 10 --out-dir out/eval12/event-kalman \
    --json docs/data/table2-held-out-event-triggered-kalman.json > out/eval12/event-kalman.txt
# the same sender keeping its best feasible actor (the same training seed for seed, the actor
# reported the least load that met the bound on its training session of those rolled out every
# 10 episodes): 10 seeds at the three bounds over the Kalman twin, held out as above
./target/release/agent eval --duration-s 10 --episodes 800 --w-step 5 --predictor kalman --no-kc-td3 --event-triggered \
    --event-variant best-feasible --held-out-seeds 10 --held-out-speed 1,2 --jobs "$jobs" \
    "${rec[@]}" --seeds 10 --out-dir out/eval12/event-kalman-best-feasible \
    --json docs/data/table2-held-out-event-triggered-kalman-best-feasible.json > out/eval12/event-kalman-best-feasible.txt
