"""`python -m cascade_train.baselines catch|throw [--rewards K V ...] [--episodes N]`

What a reward says before anything trains on it: the return and the task metric of a policy that
holds its pose, of uniform random actions, and of the scripted reference controller (the env
server's reference op: this is an evaluation tool, never part of an RL run), under the recipe's
reward weights of cascade_train.rl (or the ones given). A reward is only worth learning from when
the reference scores clearly above holding still and random actions.
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import tyro

from .env_server import EnvServer
from .outcomes import validation_metrics
from .rl import RECIPE_REWARDS
from .spec import committed_entry

# Joint angles sit at these observation indices in both envs (src/env/observations.ts).
JOINT_ANGLE_SLICE = slice(8, 11)


@dataclass(frozen=True)
class BaselineSettings:
    task: Literal["catch", "throw"] = "catch"
    episodes: int = 400
    seed: int = 4242
    """episodes are reset with seeds seed·1000 + i"""
    rewards: dict[str, float] = field(default_factory=dict)
    """reward weights over the recipe's (cascade_train.rl RECIPE_REWARDS)"""
    thesis_rewards: bool = False
    """score under the env's own (thesis) weights instead of the recipe's"""


def hold_actions(obs: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """The action that keeps each joint where it is: its angle mapped from the joint limits
    (the observation bounds of q) to [-1, 1]."""
    q = obs[:, JOINT_ANGLE_SLICE]
    lo, hi = low[JOINT_ANGLE_SLICE], high[JOINT_ANGLE_SLICE]
    return np.clip(2 * (q - lo) / (hi - lo) - 1, -1, 1).astype(np.float32)


def score(server: EnvServer, task: str, seeds: list[int], act) -> dict:
    returns, ends = server.run_episodes(seeds, act)
    m = validation_metrics(task, ends)
    m.pop("score", None)
    return {"return": round(float(np.mean(returns)), 3), **{k: round(v, 4) for k, v in m.items()}}


def run(s: BaselineSettings) -> dict:
    rewards = {} if s.thesis_rewards else {**RECIPE_REWARDS[s.task], **s.rewards}
    config = {"rewards": rewards} if rewards else {}
    entry = committed_entry(s.task)
    low = np.asarray(entry["observation"]["low"], dtype=np.float32)
    high = np.asarray(entry["observation"]["high"], dtype=np.float32)
    seeds = [s.seed * 1000 + i for i in range(s.episodes)]
    rng = np.random.default_rng(s.seed)
    out: dict = {"task": s.task, "episodes": s.episodes, "rewards": rewards or "thesis defaults"}
    with EnvServer(s.task, s.episodes, seed=0, config=config) as server:
        out["hold"] = score(server, s.task, seeds, lambda o: hold_actions(o, low, high))
        out["random"] = score(server, s.task, seeds, lambda o: rng.uniform(-1, 1, (len(o), 3)).astype(np.float32))
        out["reference"] = score(server, s.task, seeds, server.reference)
    return out


def main(argv: list[str] | None = None) -> int:
    s = tyro.cli(BaselineSettings, args=argv, prog="python -m cascade_train.baselines")
    print(json.dumps(run(s)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
