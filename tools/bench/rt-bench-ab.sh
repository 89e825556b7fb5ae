#!/usr/bin/env bash
# rt-bench at two revisions of the tick, alternated in one session on this machine (the VM's
# noise moves absolute times run to run; alternating puts both under the same minutes):
#   tools/bench/rt-bench-ab.sh OLD_REV NEW_REV ROUNDS OUT.json
# Builds each revision's rt-bench (release, in a worktree with a target directory of its own under
# target/ab/: one shared with the main build would have cargo rebuild the other's crates over it), then
# runs OLD, NEW, OLD, NEW, ... for ROUNDS rounds (60 s loop + 30 s bare publisher each) and
# merges every run's JSON into OUT.json under runs[] with its revision and round. Root.
set -euo pipefail
cd "$(dirname "$0")/../.."
old="$1"; new="$2"; rounds="${3:-2}"; out="${4:-out/rt-bench-ab.json}"
work="$(mktemp -d)"; repo="$PWD"
for rev in "$old" "$new"; do
    git worktree add -f --detach "$work/$rev" "$rev" >/dev/null
    (cd "$work/$rev" && CARGO_TARGET_DIR="$repo/target/ab/$rev" cargo build --release --locked -p tools --bin rt-bench --bin frame-probe)
    git worktree remove --force "$work/$rev"
done
runs=()
for r in $(seq 1 "$rounds"); do
    for rev in "$old" "$new"; do
        # rt-bench finds frame-probe beside itself, in its own target directory
        "target/ab/$rev/release/rt-bench" --seconds 60 --reference-seconds 30 --json "$work/$rev-$r.json"
        runs+=("$rev:$r:$work/$rev-$r.json")
    done
done
python3 tools/bench/merge_ab.py "$out" "tools/bench/rt-bench-ab.sh $*" "${runs[@]}"
