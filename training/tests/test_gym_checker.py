"""gymnasium's env_checker on a single env-server env, and the SB3 VecEnv contract."""

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from cascade_train.vec_env import EnvServerGymEnv, EnvServerVecEnv


@pytest.mark.parametrize("name", ["test-reach", "catch", "throw"])
def test_env_checker_passes(name):
    env = EnvServerGymEnv(name)
    try:
        check_env(env, skip_render_check=True)
    finally:
        env.close()


def test_vec_env_reports_terminal_observation_and_truncation():
    env = EnvServerVecEnv("test-reach", 2, seed=3)
    try:
        env.seed(11)
        obs = env.reset()
        assert obs.shape == (2, 4)
        for _ in range(60):
            obs, rewards, dones, infos = env.step(np.zeros((2, 2), np.float32))
        assert dones.all()
        for info in infos:
            assert info["TimeLimit.truncated"] is True
            assert info["terminal_observation"].shape == (4,)
    finally:
        env.close()
