#!/usr/bin/env bash
# KC-TD3 training speed against a reference build, in the same run on the same machine
# (docs/benchmarks.md, "Training throughput"). The reference is training-bench built from REF (by
# default f03215f, the commit before the optimiser, bias and ReLU changes) in a git worktree that
# shares this checkout's target directory, so only the workspace crates are rebuilt. ROUNDS rounds
# alternate the reference and the current build over EPISODES episodes each, then the current
# build trains the full 800 episodes once. JSON: docs/data/training-speed.json.
# Usage: tools/bench/training-speed.sh [ROUNDS] [EPISODES] [REF]   (about 6 minutes)
set -euo pipefail
cd "$(dirname "$0")/../.."
rounds=${1:-2}
episodes=${2:-150}
ref=${3:-f03215f}
out=out/training-speed
mkdir -p "$out"
pkgs=(-p rt-core -p agent -p bridge -p tools)
if [ ! -x "$out/training-bench-$ref" ]; then
    wt=$(mktemp -d)/ref
    git worktree add -q "$wt" "$ref"
    (target="$PWD/target" && cd "$wt" && CARGO_TARGET_DIR="$target" cargo build --release -q "${pkgs[@]}")
    cp target/release/training-bench "$out/training-bench-$ref"
    git worktree remove --force "$wt"
fi
cargo build --release -q "${pkgs[@]}"
for r in $(seq 1 "$rounds"); do
    "$out/training-bench-$ref" --episodes "$episodes" > "$out/reference-$r.json"
    ./target/release/training-bench --episodes "$episodes" > "$out/current-$r.json"
done
./target/release/training-bench --episodes 800 > "$out/current-800.json"
python3 - "$out" "$rounds" "$ref" "$episodes" <<'PY'
import json, sys, statistics
out, rounds, ref, episodes = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
load = lambda p: json.load(open(f"{out}/{p}.json"))
pairs = [(load(f"reference-{r}"), load(f"current-{r}")) for r in range(1, rounds + 1)]
full = load("current-800")
result = {
    "reference_commit": ref,
    "episodes_per_round": episodes,
    "rounds": [
        {
            "reference_updates_per_s": a["training_updates_per_s"],
            "current_updates_per_s": b["training_updates_per_s"],
            "speedup": b["training_updates_per_s"] / a["training_updates_per_s"],
            "reference_environment_steps_per_s": a["environment_only_steps_per_s"],
            "current_environment_steps_per_s": b["environment_only_steps_per_s"],
        }
        for a, b in pairs
    ],
    "full_run_800_episodes": {
        "training_seconds": full["training_seconds"],
        "updates": full["training_updates"],
        "updates_per_s": full["training_updates_per_s"],
        "environment_steps_per_s_alone": full["environment_only_steps_per_s"],
    },
}
result["median_speedup"] = statistics.median(r["speedup"] for r in result["rounds"])
json.dump(result, open("docs/data/training-speed.json", "w"), indent=1)
print(json.dumps(result, indent=1))
PY
