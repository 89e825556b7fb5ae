#!/usr/bin/env python3
"""A small seed for the onnx_model fuzz target from a shipped model: the same graph, metadata,
inputs and outputs, its hidden layers cut to HIDDEN units (weights seeded, not trained).

The shipped predictor is 229 kB, almost all of it weights: nearly every byte a mutation touches
is a float that changes no path through the loaders, and every execution decodes and packs them.
The shrunk copy keeps what the loaders read (the graph's structure, the conventions in its
metadata, the input and output widths) in a few kB.

  tools/fuzz/shrink_onnx_seed.py IN.onnx OUT.onnx [--hidden 4] [--seed 1]
Needs the `onnx` and `numpy` Python packages (an independent writer of the format)."""
import argparse

import numpy as np
import onnx
from onnx import numpy_helper

ap = argparse.ArgumentParser()
ap.add_argument("src")
ap.add_argument("dst")
ap.add_argument("--hidden", type=int, default=4)
ap.add_argument("--seed", type=int, default=1)
a = ap.parse_args()

m = onnx.load(a.src)
g = m.graph
ends = set()
for v in list(g.input) + list(g.output):
    ends.update(d.dim_value for d in v.type.tensor_type.shape.dim if d.dim_value)
# the hidden widths: the dimensions of the weight matrices that are neither the input's nor the
# output's width
hidden = {d for t in g.initializer if len(t.dims) == 2 for d in t.dims if d not in ends}
if not hidden:
    raise SystemExit(f"{a.src}: no hidden layer found to shrink")
rng = np.random.default_rng(a.seed)
for i, t in enumerate(g.initializer):
    if not any(d in hidden for d in t.dims):
        continue
    dims = [a.hidden if d in hidden else d for d in t.dims]
    w = (rng.standard_normal(dims) * 0.5).astype(numpy_helper.to_array(t).dtype)
    g.initializer[i].CopyFrom(numpy_helper.from_array(w, t.name))
onnx.checker.check_model(m)
onnx.save(m, a.dst)
print(f"{a.dst}: hidden {sorted(hidden)} -> {a.hidden}, {m.ByteSize()} bytes")
