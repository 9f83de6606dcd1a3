"""onnx_fold: folding the exported observation scaling into the first Gemm keeps the function
(golden vectors within 1e-5), removes the scaling kernels, and leaves other graphs alone."""

import json
import shutil

import numpy as np
import onnx
import onnxruntime as ort
import pytest
from onnx import TensorProto, helper

from cascade_train.onnx_fold import fold_file, fold_input_scaling
from cascade_train.paths import POLICIES_DIR


def run(path, obs):
    return ort.InferenceSession(str(path), providers=["CPUExecutionProvider"]).run(["action"], {"obs": obs})[0]


def unfolded_copy(name, tmp_path):
    """The shipped model with the torch-export scaling put back in front (if it was folded)."""
    path = tmp_path / f"{name}.onnx"
    shutil.copy(POLICIES_DIR / f"{name}.onnx", path)
    model = onnx.load(str(path))
    if model.graph.node[0].op_type == "Sub" or any(n.op_type == "Sub" for n in model.graph.node[:4]):
        return path
    # Prepend a scaling like the torch export's (random center and scale): folding must keep the outputs.
    d = model.graph.input[0].type.tensor_type.shape.dim[1].dim_value
    first = model.graph.node[0]
    x = model.graph.input[0].name
    pre = [
        helper.make_node("Cast", [x], ["c0"], to=TensorProto.FLOAT),
        helper.make_node("Flatten", ["c0"], ["f0"], axis=1),
        helper.make_node("Sub", ["f0", "center"], ["s0"]),
        helper.make_node("Mul", ["s0", "scale"], ["m0"]),
    ]
    first.input[0] = "m0"
    nodes = pre + list(model.graph.node)
    del model.graph.node[:]
    model.graph.node.extend(nodes)
    rng = np.random.default_rng(0)
    model.graph.initializer.extend(
        [
            onnx.numpy_helper.from_array(rng.normal(size=d).astype(np.float32), "center"),
            onnx.numpy_helper.from_array(rng.uniform(0.5, 2, size=d).astype(np.float32), "scale"),
        ]
    )
    onnx.save(model, str(path))
    return path


@pytest.mark.parametrize("name", ["catch", "throw"])
def test_folding_keeps_the_function_and_drops_the_scaling_kernels(name, tmp_path):
    path = unfolded_copy(name, tmp_path)
    obs = np.asarray(json.loads((POLICIES_DIR / f"{name}.golden.json").read_text())["obs"], np.float32)
    before = run(path, obs)
    ops_before = [n.op_type for n in onnx.load(str(path)).graph.node]
    assert "Sub" in ops_before and "Mul" in ops_before
    assert fold_file(path) is True
    ops_after = [n.op_type for n in onnx.load(str(path)).graph.node]
    assert ops_after == ["Gemm", "Relu", "Gemm", "Relu", "Gemm", "Tanh"]
    assert float(np.max(np.abs(run(path, obs) - before))) <= 1e-5
    assert fold_file(path) is False  # already folded: unchanged


def test_a_graph_without_the_scaling_is_left_alone():
    x = helper.make_tensor_value_info("obs", TensorProto.FLOAT, ["batch", 3])
    y = helper.make_tensor_value_info("action", TensorProto.FLOAT, ["batch", 3])
    graph = helper.make_graph([helper.make_node("Tanh", ["obs"], ["action"])], "g", [x], [y])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    assert fold_input_scaling(model) is False
    assert [n.op_type for n in model.graph.node] == ["Tanh"]
