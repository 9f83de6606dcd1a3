"""RelativeReleaseReward adds −K·relativeVelocityError at a throw's release and nothing before."""

import numpy as np

from cascade_train.reward_shaping import RelativeReleaseReward
from cascade_train.vec_env import EnvServerVecEnv


def test_relative_release_term_is_added_at_release_only():
    plain, shaped = (
        EnvServerVecEnv("throw", 1, seed=4),
        RelativeReleaseReward(EnvServerVecEnv("throw", 1, seed=4), 30.0),
    )
    try:
        plain.reset(), shaped.reset()
        action = np.zeros((1, 3), np.float32)
        for _ in range(200):
            plain.step_async(action)
            shaped.step_async(action)
            _, r0, d0, i0 = plain.step_wait()
            _, r1, d1, i1 = shaped.step_wait()
            assert d0[0] == d1[0]
            if d0[0]:
                err = i0[0]["relativeVelocityError"]
                assert err > 0
                np.testing.assert_allclose(r1[0], r0[0] - 30.0 * err, rtol=1e-5)
                return
            assert r1[0] == r0[0]
        raise AssertionError("the throw never ended")
    finally:
        plain.close(), shaped.close()
