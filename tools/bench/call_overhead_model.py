#!/usr/bin/env python3
"""Writes the call-overhead model of tools/bench/predictor-latency.sh: one Relu over the
predictor's input, [N, L_IN] float32 in and out (N free), so that a runtime's time on it is what
one call costs with next to nothing to compute: the binding, the input's copy, the dispatch.
Each runtime's time on it is subtracted from its time on the predictor.

Usage: tools/bench/call_overhead_model.py OUT.onnx L_IN
"""
import sys

import onnx
from onnx import TensorProto, helper


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out, l_in = sys.argv[1], int(sys.argv[2])
    x = helper.make_tensor_value_info("x", TensorProto.FLOAT, ["n", l_in])
    y = helper.make_tensor_value_info("y", TensorProto.FLOAT, ["n", l_in])
    graph = helper.make_graph([helper.make_node("Relu", ["x"], ["y"])], "call-overhead", [x], [y])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    onnx.save(model, out)


if __name__ == "__main__":
    main()
