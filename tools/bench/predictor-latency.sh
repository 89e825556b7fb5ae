#!/usr/bin/env bash
# Predictor inference latency: tract (predictor-bench) against onnxruntime from PyPI on the same
# ONNX file, alternating rounds of each in one run so both see the same machine (ROUNDS, default
# 6: on this shared VM one round's ratio moves by tens of per cent; the median over rounds is the figure).
# Usage: [ROUNDS=N] tools/bench/predictor-latency.sh [MODEL] [OUT_DIR]   (every round also to docs/data/predictor-latency.json)
set -euo pipefail
cd "$(dirname "$0")/../.."
model=${1:-models/mlp-predictor.onnx}
out=${2:-out/predictor-latency}
mkdir -p "$out"
python3 -c "import onnxruntime, onnx" 2>/dev/null || pip install --quiet onnxruntime numpy onnx
# each runtime's call overhead, measured on a model of one Relu over the same input and taken off
# its figure (tract is called from Rust, onnxruntime from Python: only the second pays the
# interpreter and its bindings)
l_in=$(python3 -c "import onnx,sys; m=onnx.load(sys.argv[1]); print(m.graph.input[0].type.tensor_type.shape.dim[1].dim_value)" "$model")
python3 tools/bench/call_overhead_model.py "$out/call-overhead.onnx" "$l_in"
# the same package set as every other release build here (one feature set, one set of artefacts)
cargo build --release -p rt-core -p agent -p bridge -p tools
rounds=${ROUNDS:-6}
for round in $(seq 1 "$rounds"); do
    ./target/release/predictor-bench --model "$model" --overhead-model "$out/call-overhead.onnx" --json "$out/tract-$round.json" > /dev/null
    python3 tools/bench/onnxruntime_latency.py --model "$model" --overhead-model "$out/call-overhead.onnx" --json "$out/ort-$round.json" > /dev/null
done
python3 - "$out" "$rounds" <<'PY'
import json, statistics, sys
d = sys.argv[1]
R = range(1, int(sys.argv[2]) + 1)
print("| round | runtime | p50 us | p90 us | p99 us | p99.9 us | p50 ratio tract/ort |")
print("|---|---|---:|---:|---:|---:|---:|")
for r in R:
    t = json.load(open(f"{d}/tract-{r}.json")); o = json.load(open(f"{d}/ort-{r}.json"))
    for x in (t, o):
        i = x["inference"]
        ratio = t["inference"]["p50_us"] / o["inference"]["p50_us"]
        print(f"| {r} | {x['runtime']} | {i['p50_us']:.1f} | {i['p90_us']:.1f} | {i['p99_us']:.1f} | {i['p999_us']:.1f} | {ratio:.2f} |")
    if "inference_exact_rows" in t:
        i = t["inference_exact_rows"]
        print(f"| {r} | tract, the plan for exactly 7 rows (before) | {i['p50_us']:.1f} | {i['p90_us']:.1f} | {i['p99_us']:.1f} | {i['p999_us']:.1f} | {i['p50_us'] / o['inference']['p50_us']:.2f} |")
    for k, what in (("inference_exact_rows", "7 rows"), ("inference_padded_to_8", "padded to 8 rows")):
        if k in o:
            i = o[k]
            print(f"| {r} | onnxruntime, {what} | {i['p50_us']:.1f} | {i['p90_us']:.1f} | {i['p99_us']:.1f} | {i['p999_us']:.1f} | |")
    if "inference_new_state_per_call" in t:
        i = t["inference_new_state_per_call"]
        print(f"| {r} | tract, a new state and input per call (before) | {i['p50_us']:.1f} | {i['p90_us']:.1f} | {i['p99_us']:.1f} | {i['p999_us']:.1f} | {i['p50_us'] / o['inference']['p50_us']:.2f} |")
    dev = max(abs(a - b) for a, b in zip(t["first_outputs"], o["first_outputs"]))
    print(f"|   | same outputs (max abs difference on the first row) | {dev:.2e} | | | | |")
    for k in ("predict_call_mlp", "predict_call_kalman"):
        i = t[k]
        print(f"| {r} | tract: whole {k[13:]} predict() call | {i['p50_us']:.1f} | {i['p90_us']:.1f} | {i['p99_us']:.1f} | {i['p999_us']:.1f} | |")
json.dump({"command": "tools/bench/predictor-latency.sh", "rounds": [
    {"round": r, "tract": json.load(open(f"{d}/tract-{r}.json")), "onnxruntime": json.load(open(f"{d}/ort-{r}.json"))}
    for r in R]}, open("docs/data/predictor-latency.json", "w"), indent=1)
ratios = {k: [] for k in ("padded", "exact")}
for r in R:
    t = json.load(open(f"{d}/tract-{r}.json")); o = json.load(open(f"{d}/ort-{r}.json"))
    ratios["padded"].append(t["inference"]["p50_us"] / o["inference"]["p50_us"])
    if "inference_exact_rows" in t:
        ratios["exact"].append(t["inference_exact_rows"]["p50_us"] / o["inference"]["p50_us"])
net = []
for r in R:
    t = json.load(open(f"{d}/tract-{r}.json")); o = json.load(open(f"{d}/ort-{r}.json"))
    if "call_overhead" in t and "call_overhead" in o:
        tn = t["inference"]["p50_us"] - t["call_overhead"]["p50_us"]
        on = o["inference"]["p50_us"] - o["call_overhead"]["p50_us"]
        net.append(tn / on)
        print(f"round {r}: call overhead p50 tract {t['call_overhead']['p50_us']:.2f} us, onnxruntime {o['call_overhead']['p50_us']:.2f} us; "
              f"less its overhead tract {tn:.2f} us, onnxruntime {on:.2f} us, ratio {tn / on:.2f}")
if net:
    ratios["padded, each less its call overhead"] = net
for k, v in ratios.items():
    if v:
        print(f"median over {len(v)} rounds of the p50 ratio tract ({k}) / onnxruntime: {statistics.median(v):.2f} (range {min(v):.2f}-{max(v):.2f})")
PY
