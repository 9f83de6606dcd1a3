"""The shipped policies under policies/: onnxruntime (Python) reproduces the golden torch actions,
and each model records the env spec hash it was trained on and the command that reproduces it."""

import json

import numpy as np
import onnx
import onnxruntime as ort
import pytest

from cascade_train.paths import ENV_SPEC_PATH, POLICIES_DIR

SHIPPED = ["catch", "throw"]


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_policy_matches_its_golden_vectors(name):
    onnx_path = POLICIES_DIR / f"{name}.onnx"
    assert onnx_path.exists(), f"{onnx_path} missing: train and export it (docs/training.md)"
    golden = json.loads((POLICIES_DIR / f"{name}.golden.json").read_text())
    obs = np.asarray(golden["obs"], np.float32)
    want = np.asarray(golden["action"], np.float32)
    got = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"]).run(["action"], {"obs": obs})[0]
    assert got.shape == want.shape
    assert float(np.max(np.abs(got - want))) <= golden["tolerance"] <= 1e-5


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_policy_metadata(name):
    meta = json.loads((POLICIES_DIR / f"{name}.json").read_text())
    spec = json.loads(ENV_SPEC_PATH.read_text())
    assert meta["envSpecHash"] == spec["sha256"], "policy trained on another env spec: retrain"
    assert meta["observation"] == spec["envs"][name]["observation"]
    assert meta["action"] == spec["envs"][name]["action"]
    for key in ("algorithm", "hyperparameters", "steps", "trainingSeconds", "machine", "reproduce", "evaluation"):
        assert meta.get(key) is not None, key
    model = onnx.load(str(POLICIES_DIR / f"{name}.onnx"))
    assert model.opset_import[0].version == meta["opset"]
    assert [i.name for i in model.graph.input] == ["obs"] and [o.name for o in model.graph.output] == ["action"]


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_rl_policy_reproduce_line_gives_its_settings(name):
    """The shipped policy's `reproduce` command, parsed as the trainer would, gives back the
    settings it was trained with (so a change to the recipe or the flags cannot orphan it)."""
    import shlex

    from cascade_train import rl

    meta = json.loads((POLICIES_DIR / f"{name}.json").read_text())
    words = shlex.split(meta["reproduce"])
    if "cascade_train.rl" not in words:
        pytest.skip("not trained by cascade_train.rl")
    settings = rl.parse(words[words.index("cascade_train.rl") + 1 :])
    got = rl.recorded_settings(settings)
    trained = meta["hyperparameters"]
    for key in rl.BOOKKEEPING:
        got.pop(key, None)
        trained.pop(key, None)
    # Settings added after the policy was trained: it had their default.
    defaults = rl.recorded_settings(rl.RLSettings())
    for key in set(got) - set(trained):
        assert got.pop(key) == defaults[key], key
    assert got == trained
