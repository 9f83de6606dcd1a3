"""Export a trained actor: `<name>.onnx` (`obs` -> `action`, dynamic batch, opset 17, observation
scaling and action unscaling baked into the graph), `<name>.json` metadata, and
`<name>.golden.json` golden vectors that torch, onnxruntime and onnxruntime-web must all agree on.
"""

from __future__ import annotations

import json
import os
import platform
import warnings
from dataclasses import fields
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import stable_baselines3
import torch as th
from torch import nn

from .algorithms import ALGORITHMS
from .metadata import write_metadata
from .onnx_fold import fold_file
from .paths import POLICIES_DIR
from .settings import command_line, to_argv
from .spec import TEST_ENVS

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


def warmstart_counts(bc: dict, summary: dict) -> dict:
    """Steps, episodes and wall time of the imitation warm start alone (no RL update in it)."""
    rounds = bc.get("dagger") or []
    return {
        # Env transitions the actor was fitted on: the reference's, then those DAgger visited.
        "steps": rounds[-1]["transitions"] if rounds else bc["transitions"],
        "episodes": bc["episodes"] + sum(r["episodes"] for r in rounds),
        "rlUpdates": 0,
        "trainingSeconds": bc["seconds"],
        "runTrainingSeconds": summary["trainingSeconds"],
    }


# TrainArgs fields that say where a run wrote and how it showed progress, not what it trained.
BOOKKEEPING_FIELDS = ("resume", "run_dir", "checkpoint_every", "log_every", "export", "export_dir", "progress")


def train_args_from_saved(args: dict):
    """A run's TrainArgs from its checkpoint's saved `args` (JSON: paths as strings)."""
    from .train_args import TrainArgs

    known = {f.name for f in fields(TrainArgs)}
    return TrainArgs(**{k: v for k, v in args.items() if k in known})


def train_command(args: dict) -> str:
    """`python -m cascade_train train ...` with the options of the saved run that are not defaults."""
    from .train_args import TrainArgs

    t = train_args_from_saved(args)
    base = TrainArgs(task=t.task)
    argv = to_argv(t, base, positional=("task",), ignore=BOOKKEEPING_FIELDS)
    return command_line("training/.venv/bin/python -m cascade_train train", argv)


def reproduce_command(args: dict, bc_command: str | None = None, warm_args: dict | None = None) -> str:
    """The shell command that makes this run again; with `warm_args` (the args of the run whose
    warm start `--init-from` loaded) that run's command comes first."""
    parts = ["bash scripts/setup-python.sh"]
    if bc_command:
        parts.append(bc_command)
    if warm_args is not None:
        parts.append(train_command(warm_args))
    parts.append(train_command(args))
    return " && ".join(parts)


def warm_start_args(summary: dict) -> dict | None:
    """The args of the run whose warm start this run was initialised from (--init-from), if known."""
    run = (summary.get("warmStart") or {}).get("run")
    state_path = Path(run) / "checkpoint" / "state.json" if run else None
    if state_path is None or not state_path.exists():
        return None
    return json.loads(state_path.read_text())["args"]


def export_run(run_dir: Path, export_dir: Path | None = None, warmstart: bool = False) -> dict:
    """Exports the latest checkpoint of a run (its summary.json says what it was), or with
    `warmstart` the behaviour-cloned actor from before any RL update."""
    from .vec_env import EnvServerVecEnv

    summary = json.loads((run_dir / "summary.json").read_text())
    state = json.loads((run_dir / "checkpoint" / "state.json").read_text())
    args = state["args"]
    task, algo = summary["task"], summary["algo"]
    out = Path(export_dir) if export_dir else (run_dir / "export" if task in TEST_ENVS else POLICIES_DIR)
    short_run_dir = run_dir.relative_to(run_dir.parents[2]) if len(run_dir.parents) > 2 else run_dir
    env = EnvServerVecEnv(task, 1, seed=summary["seed"])
    try:
        source = "warmstart" if warmstart else "checkpoint"
        model = ALGORITHMS[algo].load(run_dir / source / "model.zip", env=env, device="cpu")
        model.load_replay_buffer(run_dir / "checkpoint" / "replay.pkl")
        bc = summary.get("behaviourCloning")
        if warmstart:
            weight = (bc or {}).get("releaseStepWeight")
            weighted = f", the release step weighted ×{weight:g} in the loss" if weight else ""
            algorithm = f"behaviour cloning + DAgger of the reference controller{weighted} (no RL updates)"
        elif algo == "td3bc":
            algorithm = (
                f"TD3+BC fine-tuning (SB3 {stable_baselines3.__version__} TD3, BC term in the actor loss) "
                "of the behaviour cloning + DAgger warm start of the reference controller"
            )
        elif bc:
            algorithm = (
                f"{algo.upper()} (stable-baselines3 {stable_baselines3.__version__}), "
                "warm-started by behaviour cloning + DAgger of the reference controller"
            )
        else:
            algorithm = f"{algo.upper()} (stable-baselines3 {stable_baselines3.__version__})"
        meta = {
            "algorithm": algorithm,
            "exportedFrom": source,
            "hyperparameters": summary["hyperparameters"],
            "seed": summary["seed"],
            **(
                warmstart_counts(bc, summary)
                if warmstart
                else {
                    "steps": summary["steps"],
                    "episodes": summary["episodes"],
                    "rlUpdates": summary.get("rlUpdates"),
                    "actorUpdates": summary.get("actorUpdates"),
                    "trainingSeconds": summary["trainingSeconds"],
                }
            ),
            **({"warmStart": summary["warmStart"]} if summary.get("warmStart") else {}),
            # Reward weights etc. the policy was trained with; it runs (and was evaluated) in the
            # default env, whose spec hash is the one above.
            **({"trainingEnvConfig": summary["envConfig"]} if summary.get("envConfig") else {}),
            **(
                {"trainingRelativeReleaseWeight": summary["relativeReleaseWeight"]}
                if summary.get("relativeReleaseWeight")
                else {}
            ),
            "behaviourCloning": summary.get("behaviourCloning"),
            "machine": machine_description(),
            "reproduce": reproduce_command(args, (bc or {}).get("datasetCommand"), warm_start_args(summary))
            + (
                f" && training/.venv/bin/python -m cascade_train export {short_run_dir} --warmstart"
                if warmstart
                else ""
            ),
        }
        return export_model(model, env.spec_entry, task, out, meta)
    finally:
        env.close()
