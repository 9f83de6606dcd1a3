"""The pieces added around SB3's TD3 and DDPG: the fixed input layers taken from the spec bounds
(part of the exported graph) and the algorithms' registry."""

import numpy as np
import torch as th
from gymnasium import spaces

from cascade_train.algorithms import ALGORITHMS, FEATURES, BoundsScaler, CascadeDDPG, CascadeTD3, ReleaseFeatures


def test_bounds_scaler_maps_spec_bounds_to_unit_range():
    box = spaces.Box(low=np.array([-2, 0, -np.inf], np.float32), high=np.array([2, 10, np.inf], np.float32))
    out = BoundsScaler(box)(th.tensor([[-2.0, 10.0, 3.0], [2.0, 5.0, -1.0]]))
    np.testing.assert_allclose(out.numpy(), [[-1, 1, 3], [1, 0, -1]])


def test_release_features_add_the_wanted_minus_palm_velocity_gap():
    n = 17
    box = spaces.Box(low=np.full(n, -1, np.float32), high=np.full(n, 1, np.float32))
    obs = th.zeros(1, n)
    obs[0, ReleaseFeatures.HAND_V] = th.tensor([0.25, 1.0])
    obs[0, ReleaseFeatures.WANT_V] = th.tensor([0.5, 3.0])
    out = ReleaseFeatures(box)(obs)
    assert out.shape == (1, n + 2)
    np.testing.assert_allclose(out[0, -2:].numpy(), [0.25, 2.0])
    np.testing.assert_allclose(out[0, :n].numpy(), obs[0].numpy())


def test_registry_has_td3_and_the_thesis_ddpg_only():
    assert ALGORITHMS == {"td3": CascadeTD3, "ddpg": CascadeDDPG}
    assert set(FEATURES) == {"bounds", "release"}


def test_update_bench_times_sb3_and_a_plain_torch_update():
    from cascade_train.bench import BenchSettings, bench

    out = bench(BenchSettings(sizes=("16x16",), updates=5, repeats=1))
    row = out["msPerUpdate"]["16x16"]
    assert set(row) == {"sb3TD3", "sb3DDPG", "plainTorchTD3"}
    assert all(v > 0 for v in row.values())
