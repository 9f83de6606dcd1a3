"""Training-only reward terms added on the Python side (the env's own reward is unchanged):
`RelativeReleaseReward` pays −K · relative release-velocity error at the end of a throw, the very
quantity `evaluate throw` averages, so the small-speed 1s count as much as the fast 11s."""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.vec_env import VecEnvWrapper


class RelativeReleaseReward(VecEnvWrapper):
    """Adds −weight · ‖v̄ − v‖/‖v̄‖ (the env's `relativeVelocityError` info, dimensionless) to the
    reward of each throw's last step."""

    def __init__(self, venv, weight: float):
        super().__init__(venv)
        self.weight = float(weight)

    def reset(self) -> np.ndarray:
        return self.venv.reset()

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        rewards = rewards.copy()
        for i in np.flatnonzero(dones):
            err = infos[i].get("relativeVelocityError")
            if err is not None:
                rewards[i] -= self.weight * float(err)
        return obs, rewards, dones, infos
