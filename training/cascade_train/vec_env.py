"""Stable-Baselines3 VecEnv and a single Gymnasium Env, both backed by the Node env server.

The server auto-resets ended episodes (docs/env-server.md), which is exactly SB3's VecEnv
convention: the returned obs starts the new episode and `infos[i]["terminal_observation"]` holds
the last one; `TimeLimit.truncated` tells SB3 not to treat a time-out as a terminal state.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices

from .env_server import EnvServer
from .spec import action_space, observation_space, resolve_entry


class EnvServerVecEnv(VecEnv):
    """`num_envs` envs hosted by one env server process, stepped in one message."""

    def __init__(
        self,
        env: str,
        num_envs: int,
        seed: int = 0,
        config: dict | None = None,
        refuse_reference: bool = False,
    ):
        self.refuse_reference = refuse_reference
        # Reference answers of servers this env has replaced (reopen); see `reference_queries`.
        self._replaced_reference_queries = 0
        self.server = EnvServer(env, num_envs, seed=seed, config=config, refuse_reference=refuse_reference)
        try:
            self.spec_entry = resolve_entry(env, self.server.spec["envSpec"])
        except Exception:
            self.server.close()
            raise
        self.render_mode = None
        super().__init__(num_envs, observation_space(self.spec_entry), action_space(self.spec_entry))
        self._actions: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        obs, infos = self.server.reset(list(self._seeds))
        self.reset_infos = infos
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, dtype=np.float32).reshape(self.num_envs, -1)

    def step_wait(self):
        assert self._actions is not None, "step_wait without step_async"
        r = self.server.step(self._actions)
        self._actions = None
        dones = r.terminated | r.truncated
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for i in np.flatnonzero(dones):
            info = dict(r.final_info.get(int(i), {}))
            info["terminal_observation"] = r.final_obs[i]
            info["TimeLimit.truncated"] = bool(r.truncated[i] and not r.terminated[i])
            infos[i] = info
        return r.obs, r.rewards.astype(np.float32), dones, infos

    def close(self) -> None:
        self.server.close()

    @property
    def reference_queries(self) -> int:
        """Reference-action answers received over this env's life, replaced servers included."""
        return self._replaced_reference_queries + self.server.reference_queries

    def reopen(self, config: dict, seed: int) -> None:
        """Replaces the env server by one of the same env with `config`; the next reset() starts
        every env afresh, env i with seed `seed + i`. Episodes in progress are dropped: the caller
        says how the learner should see them end."""
        new = EnvServer(
            self.server.env_name, self.num_envs, seed=seed, config=config, refuse_reference=self.refuse_reference
        )
        self._replaced_reference_queries += self.server.reference_queries
        self.server.close()
        self.server = new
        self.seed(seed)

    def _indices(self, indices: VecEnvIndices) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        if isinstance(indices, int):
            return [indices]
        return list(indices)

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        if attr_name == "render_mode":
            return [None for _ in self._indices(indices)]
        raise AttributeError(f"env server envs have no attribute {attr_name!r} visible from Python")

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        raise AttributeError(f"cannot set {attr_name!r} on env server envs")

    def env_method(self, method_name: str, *args, indices: VecEnvIndices = None, **kwargs) -> list[Any]:
        raise AttributeError(f"env server envs have no method {method_name!r} callable from Python")

    def env_is_wrapped(self, wrapper_class, indices: VecEnvIndices = None) -> list[bool]:
        return [False for _ in self._indices(indices)]


class EnvServerGymEnv(gym.Env):
    """One env over a one-env server, Gymnasium-shaped; for gymnasium's env_checker and tools.

    The server auto-resets; this wrapper hides that by returning the final observation of an
    ended episode, so a caller must reset() after terminated/truncated, as Gymnasium requires.
    """

    metadata = {"render_modes": []}

    def __init__(self, env: str, seed: int = 0, config: dict | None = None):
        super().__init__()
        self.server = EnvServer(env, 1, seed=seed, config=config)
        try:
            self.spec_entry = resolve_entry(env, self.server.spec["envSpec"])
        except Exception:
            self.server.close()
            raise
        self.observation_space = observation_space(self.spec_entry)
        self.action_space = action_space(self.spec_entry)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        obs, infos = self.server.reset([seed])
        return obs[0], dict(infos[0])

    def step(self, action):
        r = self.server.step(np.asarray(action, dtype=np.float32).reshape(1, -1))
        terminated, truncated = bool(r.terminated[0]), bool(r.truncated[0])
        if terminated or truncated:
            return r.final_obs[0], float(r.rewards[0]), terminated, truncated, dict(r.final_info.get(0, {}))
        return r.obs[0], float(r.rewards[0]), False, False, {}

    def close(self) -> None:
        self.server.close()
