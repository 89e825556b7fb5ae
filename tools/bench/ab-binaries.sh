#!/usr/bin/env bash
# The tick's and the link's benchmarks at two builds, alternated in one session on this machine
# (the VM's noise moves absolute times run to run; alternating puts both under the same minutes):
#   tools/bench/ab-binaries.sh OLD_RELEASE_DIR NEW_RELEASE_DIR ROUNDS OUT_DIR
# Each directory is a target's release folder holding rt-bench, frame-probe and link-bench (built
# in a target directory of its own, never in one another revision shares: cargo would rebuild
# the other's workspace crates over it). Per round: rt-bench (30 s loop, 15 s bare publisher) and
# link-bench's sample-to-twin latency against bare UDP (2 rounds of 3 s), OLD then NEW. Writes
# OUT_DIR/rt-bench-ab.json (merge_ab.py) and OUT_DIR/link-{old,new}-ROUND.json. Root.
set -euo pipefail
cd "$(dirname "$0")/../.."
old="$1"; new="$2"; rounds="${3:-2}"; out="${4:-out/ab}"
mkdir -p "$out"
runs=()
for r in $(seq 1 "$rounds"); do
    for side in old new; do
        dir=$old; [ "$side" = new ] && dir=$new
        "$dir/rt-bench" --seconds 30 --reference-seconds 15 --json "$out/rt-$side-$r.json" > /dev/null
        runs+=("$side:$r:$out/rt-$side-$r.json")
        "$dir/link-bench" --rounds 2 --round-seconds 3 --sessions 1 --capacity-seconds 1 --viewer-rounds 0 \
            --flood-rounds 0 --json "$out/link-$side-$r.json" > /dev/null
    done
done
python3 tools/bench/merge_ab.py "$out/rt-bench-ab.json" "tools/bench/ab-binaries.sh $*" "${runs[@]}"
python3 - "$out" "$rounds" <<'PY'
import json, sys
out, rounds = sys.argv[1], int(sys.argv[2])
for side in ("old", "new"):
    for r in range(1, rounds + 1):
        d = json.load(open(f"{out}/link-{side}-{r}.json"))
        s = d.get("sample_to_twin", d)
        print(side, r, json.dumps(s)[:300])
PY
