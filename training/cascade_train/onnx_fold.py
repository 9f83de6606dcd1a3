"""Folds the exported actor's observation scaling into its first layer: torch exports
`Cast → Flatten → Sub(center) → Mul(1/half-range) → Gemm(W, b)`, four kernels onnxruntime-web runs
on every query although they are one affine map. `W' = W·diag(1/half-range)`,
`b' = b − W'·center` gives the same function (float rounding apart, ~1e-7) in one Gemm; the policy
query gets ~7 µs cheaper (docs/RESULTS.md, "Speed").

`python -m cascade_train.onnx_fold FILE.onnx...` folds files in place (already folded: unchanged).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper


def _attr(node: onnx.NodeProto, name: str, default):
    for a in node.attribute:
        if a.name == name:
            return helper.get_attribute_value(a)
    return default


def fold_input_scaling(model: onnx.ModelProto) -> bool:
    """Rewrites `model` in place when its graph starts with the exported scaling; True if it did."""
    graph = model.graph
    if len(graph.input) != 1:
        return False
    x = graph.input[0]
    if x.type.tensor_type.elem_type != TensorProto.FLOAT or len(x.type.tensor_type.shape.dim) != 2:
        return False
    init = {t.name: t for t in graph.initializer}
    nodes = list(graph.node)
    i, current = 0, x.name
    # Cast to float of a float input and Flatten(axis 1) of a 2-D input are identities.
    while i < len(nodes) and (
        (nodes[i].op_type == "Cast" and _attr(nodes[i], "to", None) == TensorProto.FLOAT)
        or (nodes[i].op_type == "Flatten" and _attr(nodes[i], "axis", 1) == 1)
    ):
        if list(nodes[i].input) != [current]:
            return False
        current = nodes[i].output[0]
        i += 1
    if i + 3 > len(nodes):
        return False
    sub, mul, gemm = nodes[i], nodes[i + 1], nodes[i + 2]
    if (
        sub.op_type != "Sub"
        or list(sub.input[:1]) != [current]
        or sub.input[1] not in init
        or mul.op_type != "Mul"
        or list(mul.input[:1]) != [sub.output[0]]
        or mul.input[1] not in init
        or gemm.op_type != "Gemm"
        or list(gemm.input[:1]) != [mul.output[0]]
        or len(gemm.input) != 3
        or gemm.input[1] not in init
        or gemm.input[2] not in init
        or _attr(gemm, "transA", 0) != 0
        or _attr(gemm, "transB", 0) != 1
        or _attr(gemm, "alpha", 1.0) != 1.0
        or _attr(gemm, "beta", 1.0) != 1.0
    ):
        return False
    # The intermediate values must feed nothing else.
    inner = {current, sub.output[0], mul.output[0]} - {x.name}
    for other in nodes[i + 3 :]:
        if inner & set(other.input):
            return False
    center = numpy_helper.to_array(init[sub.input[1]]).astype(np.float64)
    scale = numpy_helper.to_array(init[mul.input[1]]).astype(np.float64)
    w = numpy_helper.to_array(init[gemm.input[1]]).astype(np.float64)
    b = numpy_helper.to_array(init[gemm.input[2]]).astype(np.float64)
    d = w.shape[1]
    if center.shape != (d,) or scale.shape != (d,):
        return False
    w_folded = w * scale[None, :]
    b_folded = b - w_folded @ center
    w_name, b_name = f"{gemm.input[1]}.folded", f"{gemm.input[2]}.folded"
    folded = helper.make_node(
        "Gemm", [x.name, w_name, b_name], list(gemm.output), name=gemm.name or "folded_gemm", transB=1
    )
    del graph.node[:]
    graph.node.extend([folded] + nodes[i + 3 :])
    used = {name for n in graph.node for name in n.input}
    kept = [t for t in graph.initializer if t.name in used]
    del graph.initializer[:]
    graph.initializer.extend(
        kept
        + [
            numpy_helper.from_array(w_folded.astype(np.float32), w_name),
            numpy_helper.from_array(b_folded.astype(np.float32), b_name),
        ]
    )
    kept_values = [v for v in graph.value_info if v.name not in inner | {sub.output[0], mul.output[0]}]
    del graph.value_info[:]
    graph.value_info.extend(kept_values)
    onnx.checker.check_model(model)
    return True


def fold_file(path: Path) -> bool:
    model = onnx.load(str(path))
    if not fold_input_scaling(model):
        return False
    onnx.save(model, str(path))
    return True


def main(argv: list[str]) -> int:
    if not argv:
        print("usage: python -m cascade_train.onnx_fold FILE.onnx...", file=sys.stderr)
        return 2
    for name in argv:
        path = Path(name)
        if not path.exists():
            print(f"onnx_fold: {path} does not exist", file=sys.stderr)
            return 1
        print(f"{path}: {'folded' if fold_file(path) else 'unchanged (no exported scaling at its start)'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
