"""The release-step weight of the throw's imitation loss (bc.sample_weights, fit_actor weights)."""

import numpy as np
import torch as th

from cascade_train.bc import RELEASE_STEP_TIME_LEFT_S, THROW_TIME_LEFT_INDEX, fit_actor, sample_weights


def throw_obs(time_left):
    obs = np.zeros((len(time_left), 17), dtype=np.float32)
    obs[:, THROW_TIME_LEFT_INDEX] = time_left
    return obs


def test_only_the_throws_release_step_is_weighted():
    obs = throw_obs([0.3, 0.02, RELEASE_STEP_TIME_LEFT_S, 0.01, 0.0])
    assert sample_weights("throw", obs, 1.0) is None
    assert sample_weights("catch", obs, 30.0) is None
    assert sample_weights("throw", obs, 30.0).tolist() == [1, 1, 30, 30, 30]


def test_a_weighted_fit_favours_the_weighted_rows():
    # Two groups with the same input and conflicting labels: a constant model can only average
    # them, so the fitted output shows the weight each group had in the loss.
    obs = np.zeros((400, 1), dtype=np.float32)
    labels = np.where(np.arange(400)[:, None] < 200, 0.8, -0.8).astype(np.float32)
    weights = np.where(np.arange(400) < 200, 9.0, 1.0).astype(np.float32)
    outputs = {}
    for name, w in (("plain", None), ("weighted", weights)):
        th.manual_seed(0)
        model = th.nn.Linear(1, 1)
        fit_actor(model, obs, labels, epochs=60, lr=0.05, seed=1, weights=w)
        outputs[name] = float(model(th.zeros(1, 1)))
    assert abs(outputs["plain"]) < 0.15
    # The weighted optimum is (9·0.8 − 0.8)/10 = 0.64.
    assert abs(outputs["weighted"] - 0.64) < 0.15
