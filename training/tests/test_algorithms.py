"""The pieces added around SB3: decaying exploration noise, split learning rates, input scaling,
and the behaviour-cloning warm start from the reference controller's dataset."""

import subprocess

import numpy as np
import torch as th
from gymnasium import spaces

from cascade_train.algorithms import TABLE1, BoundsScaler, EpisodeDecayNoise, make_model
from cascade_train.bc import behaviour_clone, load_dataset
from cascade_train.config import hyperparameters
from cascade_train.env_server import node_executable
from cascade_train.paths import REPO_ROOT
from cascade_train.vec_env import EnvServerVecEnv


def test_noise_decays_linearly_per_finished_episode():
    noise = EpisodeDecayNoise(3, 4, start=1.0, end=0.2, decay_episodes=8000)
    assert noise.sigma == 1.0
    noise.reset()  # learning (re)starts: not an episode
    assert noise.episodes == 0
    for _ in range(1000):
        noise.reset([0, 1])
    assert noise.episodes == 2000
    assert abs(noise.sigma - 0.8) < 1e-12
    noise.episodes = 10_000
    assert abs(noise.sigma - 0.2) < 1e-12
    assert noise().shape == (4, 3)


def test_table1_ddpg_configuration():
    hp = hyperparameters("ddpg", 16)
    assert hp["net_arch"] == [512, 256] and hp["gamma"] == 0.95 and hp["buffer_size"] == 100_000
    assert (hp["actor_lr"], hp["critic_lr"]) == (1e-4, 1e-3)
    assert (hp["noise_start"], hp["noise_end"], hp["noise_decay_episodes"]) == (1.0, 0.2, 8000)
    assert TABLE1["net_arch"] == [512, 256]


def test_models_get_separate_actor_and_critic_learning_rates():
    env = EnvServerVecEnv("test-reach", 2)
    try:
        for algo in ("ddpg", "td3"):
            model = make_model(
                algo, env, seed=0, hp=hyperparameters(algo, 2, {"learning_starts": 10}), tensorboard_log=None
            )
            model.learn(16)
            assert model.actor.optimizer.param_groups[0]["lr"] == 1e-4
            assert model.critic.optimizer.param_groups[0]["lr"] == 1e-3
            assert model.actor.mu[0].in_features == 4 and model.actor.mu[0].out_features == 512
            # lr_final: both rates fall linearly with SB3's progress (1 at the start, 0 at the end).
            model.lr_final, model._current_progress_remaining = 0.1, 0.5
            model._update_learning_rate([model.actor.optimizer, model.critic.optimizer])
            assert np.isclose(model.actor.optimizer.param_groups[0]["lr"], 1e-4 * 0.55)
            assert np.isclose(model.critic.optimizer.param_groups[0]["lr"], 1e-3 * 0.55)
    finally:
        env.close()


def test_bounds_scaler_maps_spec_bounds_to_unit_range():
    box = spaces.Box(low=np.array([-2, 0, -np.inf], np.float32), high=np.array([2, 10, np.inf], np.float32))
    out = BoundsScaler(box)(th.tensor([[-2.0, 10.0, 3.0], [2.0, 5.0, -1.0]]))
    np.testing.assert_allclose(out.numpy(), [[-1, 1, 3], [1, 0, -1]])


def test_behaviour_cloning_from_a_reference_dataset(tmp_path):
    path = tmp_path / "catch-ref.bin"
    subprocess.run(
        [
            node_executable(),
            "--import",
            "tsx",
            "src/server/referenceDataset.ts",
            "--env",
            "catch",
            "--episodes",
            "6",
            "--out",
            str(path),
        ],
        cwd=REPO_ROOT,
        check=True,
        capture_output=True,
    )
    data = load_dataset(path)
    n = data["header"]["transitions"]
    assert data["obs"].shape == (n, 15) and data["reference_action"].shape == (n, 3)
    assert data["terminated"].sum() + data["truncated"].sum() == 6
    env = EnvServerVecEnv("catch", 2)
    try:
        model = make_model("td3", env, seed=0, hp=hyperparameters("td3", 2), tensorboard_log=None)
        with th.no_grad():
            before = float(
                th.mean((model.actor(th.as_tensor(data["obs"])) - th.as_tensor(data["reference_action"])) ** 2)
            )
        summary = behaviour_clone(
            model, path, epochs=30, seed=0, task="catch", dagger_rounds=1, dagger_episodes=4, dagger_epochs=1
        )
        with th.no_grad():
            after = float(
                th.mean((model.actor(th.as_tensor(data["obs"])) - th.as_tensor(data["reference_action"])) ** 2)
            )
        assert after < before / 2
        assert summary["replayPrefill"] > 0 and model.replay_buffer.pos > 0
        assert summary["dagger"][0]["transitions"] > n
        for p, q in zip(model.actor.parameters(), model.actor_target.parameters(), strict=True):
            assert th.equal(p, q)
    finally:
        env.close()
