"""Export a trained actor: `<name>.onnx` (`obs` -> `action`, dynamic batch, opset 17, observation
scaling and action unscaling baked into the graph), `<name>.json` metadata, and
`<name>.golden.json` golden vectors that torch, onnxruntime and onnxruntime-web must all agree on.
"""

from __future__ import annotations

import json
import os
import platform
import warnings
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import stable_baselines3
import torch as th
from torch import nn

from .metadata import write_metadata
from .onnx_fold import fold_file

ONNX_OPSET = 17
POLICY_FORMAT = "cascade-policy/1"
# Parity tolerance between torch, onnxruntime and onnxruntime-web (issue 4).
PARITY_MAX_ABS_DIFF = 1e-5
GOLDEN_FROM_BUFFER = 48
GOLDEN_SYNTHETIC = 16


class ExportedActor(nn.Module):
    """Raw observation in, action in the env's action bounds out."""

    def __init__(self, actor: nn.Module, low: np.ndarray, high: np.ndarray):
        super().__init__()
        self.actor = actor
        self.unit_bounds = bool(np.all(low == -1) and np.all(high == 1))
        self.register_buffer("low", th.as_tensor(low, dtype=th.float32))
        self.register_buffer("half_range", th.as_tensor((high - low) / 2, dtype=th.float32))

    def forward(self, obs: th.Tensor) -> th.Tensor:
        a = self.actor(obs)  # tanh output in [-1, 1]
        if self.unit_bounds:
            return a
        return self.low + (a + 1.0) * self.half_range


def machine_description() -> dict:
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "torchThreads": 1,
        "os": platform.platform(),
        "python": platform.python_version(),
        "torch": th.__version__,
        # The kernels' instruction set, pinned for reproducibility (cascade_train/__init__.py).
        "torchCpuCapability": th.backends.cpu.get_cpu_capability(),
        "mklCbwr": os.environ.get("MKL_CBWR"),
        "stableBaselines3": stable_baselines3.__version__,
    }


def golden_observations(model, obs_space, seed: int) -> np.ndarray:
    """Observations the policy really sees (drawn from the replay buffer) plus synthetic ones at
    the bounds, the centre and uniform inside the bounds."""
    rng = np.random.default_rng(seed)
    buf = model.replay_buffer
    size = buf.buffer_size if buf.full else buf.pos
    rows = []
    if size > 0:
        idx = rng.choice(size, size=min(GOLDEN_FROM_BUFFER, size), replace=False)
        rows.append(buf.observations[idx, 0, :].astype(np.float32))
    low = np.where(np.isfinite(obs_space.low), obs_space.low, -10).astype(np.float32)
    high = np.where(np.isfinite(obs_space.high), obs_space.high, 10).astype(np.float32)
    rows.append(np.stack([low, high, (low + high) / 2]))
    rows.append(rng.uniform(low, high, size=(GOLDEN_SYNTHETIC - 3, low.shape[0])).astype(np.float32))
    return np.concatenate(rows).astype(np.float32)


def export_model(model, spec_entry: dict, name: str, out_dir: Path, meta: dict) -> dict:
    """Writes `<name>.onnx/.json/.golden.json` to out_dir and checks torch vs onnxruntime."""
    out_dir.mkdir(parents=True, exist_ok=True)
    obs_space, act_space = model.observation_space, model.action_space
    actor = ExportedActor(model.actor, act_space.low.astype(np.float64), act_space.high.astype(np.float64))
    actor.eval()
    onnx_path = out_dir / f"{name}.onnx"
    dummy = th.zeros(1, obs_space.shape[0])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        th.onnx.export(
            actor,
            (dummy,),
            str(onnx_path),
            input_names=["obs"],
            output_names=["action"],
            dynamic_axes={"obs": {0: "batch"}, "action": {0: "batch"}},
            opset_version=ONNX_OPSET,
            dynamo=False,
        )
    onnx.checker.check_model(onnx.load(str(onnx_path)))
    # One Gemm instead of Cast/Flatten/Sub/Mul/Gemm: same function, a cheaper query (onnx_fold.py).
    fold_file(onnx_path)

    golden_obs = golden_observations(model, obs_space, seed=meta.get("seed", 0))
    with th.no_grad():
        torch_actions = actor(th.as_tensor(golden_obs)).numpy()
    session = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"])
    ort_actions = session.run(["action"], {"obs": golden_obs})[0]
    diff = float(np.max(np.abs(ort_actions - torch_actions)))
    if not diff <= PARITY_MAX_ABS_DIFF:
        raise RuntimeError(f"parity: onnxruntime differs from torch by {diff:.3g} > {PARITY_MAX_ABS_DIFF}")
    golden = {
        "policy": name,
        "tolerance": PARITY_MAX_ABS_DIFF,
        "obsSize": int(obs_space.shape[0]),
        "actionSize": int(act_space.shape[0]),
        "obs": golden_obs.tolist(),
        # Actions computed by torch (float32), the reference for onnxruntime and onnxruntime-web.
        "action": torch_actions.tolist(),
    }
    (out_dir / f"{name}.golden.json").write_text(json.dumps(golden) + "\n")

    metadata = {
        "format": POLICY_FORMAT,
        "name": name,
        "role": spec_entry.get("name", name),
        "onnx": onnx_path.name,
        "golden": f"{name}.golden.json",
        "opset": ONNX_OPSET,
        "inputName": "obs",
        "outputName": "action",
        "envSpecHash": spec_entry.get("hash"),
        "envVersion": spec_entry.get("version"),
        "observation": spec_entry["observation"],
        "action": spec_entry["action"],
        "scaling": (
            "baked into the graph: input is the raw observation, scaled inside by its spec bounds "
            "to [-1, 1]; output is the action in its spec bounds"
        ),
        **meta,
        "parity": {"torchVsOnnxruntimeMaxAbsDiff": diff, "goldenVectors": int(golden_obs.shape[0])},
        "evaluation": None,
    }
    write_metadata(out_dir / f"{name}.json", metadata)
    return {"onnx": str(onnx_path), "parityMaxAbsDiff": diff}
