"""Where a learned throw loses accuracy: its mean relative release-velocity error when the
reference controller takes over the last k steps of each throw (k = 0: the policy alone).

  python -m cascade_train.release_diagnostic training/runs/pipeline-throw/export [--episodes 600]

If handing over only the last step already brings the error to the reference's, the stroke is
fine and the release step is what the clone gets wrong (docs/training.md, "Why the release step
is weighted").
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from .bc import THROW_TIME_LEFT_INDEX
from .env_server import EnvServer
from .spec import committed_entry


def mean_error(session, last_steps: int | None, episodes: int, seed: int, num_envs: int = 32) -> float:
    """Mean relative velocity error over `episodes` throws; the reference acts when the time left
    is at most `last_steps` control steps (None: the reference throughout)."""
    dt_s = committed_entry("throw")["dtS"]
    server = EnvServer("throw", num_envs, seed=seed)
    try:
        obs, _ = server.reset([seed + i for i in range(num_envs)])
        errors: list[float] = []
        while len(errors) < episodes:
            if last_steps is None:
                action = server.reference(obs)
            else:
                action = session.run(None, {"obs": obs.astype(np.float32)})[0]
                late = obs[:, THROW_TIME_LEFT_INDEX] <= last_steps * dt_s + 1e-6
                if last_steps > 0 and late.any():
                    action[late] = server.reference(obs[late])
            step = server.step(action)
            errors += [float(info["relativeVelocityError"]) for info in step.final_info.values()]
            obs = step.obs
        return float(np.mean(errors[:episodes]))
    finally:
        server.close()


def main(argv: list[str] | None = None) -> int:
    import onnxruntime as ort

    p = argparse.ArgumentParser(prog="python -m cascade_train.release_diagnostic", description=__doc__.split("\n\n")[0])
    p.add_argument("policy_dir", type=Path, help="folder with throw.onnx")
    p.add_argument("--episodes", type=int, default=600)
    p.add_argument("--seed", type=int, default=7919)
    p.add_argument("--steps", type=int, nargs="+", default=[0, 1, 2, 5])
    args = p.parse_args(argv)
    model = args.policy_dir / "throw.onnx"
    if not model.exists():
        print(f"release_diagnostic: no throw.onnx in {args.policy_dir}", file=sys.stderr)
        return 2
    session = ort.InferenceSession(str(model))
    rows = {
        f"reference for the last {k} steps" if k else "policy alone": mean_error(session, k, args.episodes, args.seed)
        for k in args.steps
    }
    rows["reference alone"] = mean_error(session, None, args.episodes, args.seed)
    print(
        json.dumps(
            {
                "policyDir": str(args.policy_dir),
                "episodes": args.episodes,
                "seed": args.seed,
                "meanRelativeVelocityError": {k: round(v, 4) for k, v in rows.items()},
            },
            indent=2,
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
