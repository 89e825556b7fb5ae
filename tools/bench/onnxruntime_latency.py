#!/usr/bin/env python3
"""Inference latency of an ONNX predictor through onnxruntime (PyPI), timed as predictor-bench
times tract: [7, L_in] float32 in, one thread, the same inputs, perf_counter_ns around each run;
also with the rows padded to 8 (as tract's plan is), and the faster of the two is its figure."""
import argparse
import json
import math
import time

import numpy as np
import onnxruntime as ort


def percentiles(ns):
    ns = sorted(ns)
    q = lambda p: ns[min(max(math.ceil(p * len(ns)), 1), len(ns)) - 1] / 1000.0
    return {"p50_us": q(0.5), "p90_us": q(0.9), "p99_us": q(0.99), "p999_us": q(0.999), "max_us": q(1.0), "calls": len(ns)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", default="models/mlp-predictor.onnx")
    ap.add_argument("--calls", type=int, default=20000)
    ap.add_argument("--warmup", type=int, default=1000)
    ap.add_argument("--json")
    ap.add_argument("--overhead-model", help="a model of the same input whose time is the call's overhead (call_overhead_model.py)")
    a = ap.parse_args()
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    opts.inter_op_num_threads = 1
    opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    sess = ort.InferenceSession(a.model, opts, providers=["CPUExecutionProvider"])
    inp = sess.get_inputs()[0]
    l_in = inp.shape[1]
    joints = 7
    i = np.arange(joints * l_in) % l_in
    inputs = [(0.3 * np.sin(i * 0.05 + k) - 0.3 * math.sin(k)).astype(np.float32).reshape(joints, l_in) for k in range(64)]
    name = inp.name
    sink = 0.0

    def timed(batches, sess=sess, name=name):
        nonlocal sink
        for k in range(a.warmup):
            sess.run(None, {name: batches[k % 64]})
        ns = []
        for k in range(a.calls):
            t = time.perf_counter_ns()
            y = sess.run(None, {name: batches[k % 64]})
            ns.append(time.perf_counter_ns() - t)
            sink += float(y[0][0, 0])
        return percentiles(ns)

    exact = timed(inputs)
    # the same rows padded with zero rows to 8, as tract's plan is (whichever is faster is the
    # reference: each runtime as it is best used)
    padded_inputs = [np.vstack([x, np.zeros((8 - joints, l_in), np.float32)]) for x in inputs]
    padded = timed(padded_inputs)
    best_padded = padded["p50_us"] < exact["p50_us"]
    report = {"runtime": f"onnxruntime {ort.__version__}", "model": a.model, "input": [joints, l_in],
              "inference": padded if best_padded else exact,
              "inference_exact_rows": exact, "inference_padded_to_8": padded,
              "first_outputs": [float(v) for v in sess.run(None, {name: inputs[0]})[0][0, :4]],
              "checksum": sink}
    if a.overhead_model:
        # the same call on the overhead model, with the rows its figure above was timed on
        o = ort.InferenceSession(a.overhead_model, opts, providers=["CPUExecutionProvider"])
        report["call_overhead"] = timed(padded_inputs if best_padded else inputs, o, o.get_inputs()[0].name)
        report["overhead_model"] = a.overhead_model
        report["checksum"] = sink
    print(json.dumps(report, indent=2))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(report, f, indent=2)


if __name__ == "__main__":
    main()
