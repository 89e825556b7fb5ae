#!/usr/bin/env bash
# The demo's default against KC-TD3 (docs/results.md, "The calibrated sender as the demo's
# default"): `twinsync demo` as a user runs it (star, 50 ms each way, 1 % loss, every link
# setting at its default: D_max's margin 10 ms for a sender that decides per reading, 2 ms for
# KC-TD3's plans) on seeds 1-3, for the calibrated sender at the shipped KC-TD3 actor's bound and
# at 1/8 of the Baseline it measures online, each with the ratio controller and with the bank
# controller, and KC-TD3 itself. Each calibrated run is also walked offline over 8 channel seeds
# (the demo's `offline_seeds`), the spread a live run of a closed loop is judged against.
# Usage: tools/bench/calibrated-default.sh   (about 10 minutes; TWINSYNC may be a debug binary,
# the dev profile is optimised)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${TWINSYNC:-./target/release/twinsync}
if [ -z "${TWINSYNC:-}" ]; then
    cargo build --release -q --locked --no-default-features -p rt-core -p agent -p bridge -p tools
fi
out=out/calibrated-default data=docs/data/calibrated-default
mkdir -p "$out" "$data"
# name, policy, then the run's own flags
runs=(
    "calibrated calibrated"
    "calibrated-fraction calibrated --bound-fraction 0.125"
    "calibrated-bank calibrated --calibrator bank"
    "calibrated-bank-fraction calibrated --calibrator bank --bound-fraction 0.125"
    "kc-td3 kc-td3"
)
for run in "${runs[@]}"; do
    read -r name policy extra <<<"$run"
    for seed in 1 2 3; do
        tag="$name-seed$seed"
        # shellcheck disable=SC2086  # $extra is zero or more words
        "$bin" demo --policy "$policy" $extra --seed "$seed" --out-dir "$out/$tag" --json "$data/$tag.json" \
            > "$out/$tag.txt"
        # what the twin dropped as stale (a sample older than D_max when it arrived)
        python3 -c 'import json,sys; t=json.load(open(sys.argv[1])); print(t["drops_total"]["stale"])' \
            "$out/$tag/twin.json" > "$data/$tag.stale"
    done
done
python3 tools/bench/calibrated_default_table.py "$data"/*.json
