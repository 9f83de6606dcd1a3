"""TD3+BC (algorithms.CascadeTD3BC): the actor objective is −λ·Q1/mean|Q1| + BC MSE, and with
λ = 0 the actor update is pure behaviour cloning: it moves towards the dataset's actions."""

import numpy as np
import pytest
import torch as th

from cascade_train.algorithms import CascadeTD3BC, make_model
from cascade_train.config import hyperparameters
from cascade_train.vec_env import EnvServerVecEnv


@pytest.fixture
def env():
    env = EnvServerVecEnv("test-reach", 2)
    yield env
    env.close()


def _model(env, alpha: float):
    hp = hyperparameters("td3bc", 2, {"learning_starts": 10, "td3bc_alpha": alpha})
    model = make_model("td3bc", env, seed=0, hp=hp, tensorboard_log=None)
    assert isinstance(model, CascadeTD3BC)
    model.learn(64)  # fills the replay buffer with a few transitions
    return model


def _bc_data(env, n: int = 512):
    rng = np.random.default_rng(1)
    obs = rng.uniform(env.observation_space.low, env.observation_space.high, size=(n, env.observation_space.shape[0]))
    # Targets away from where a fresh or lightly trained actor points.
    actions = np.tile(np.array([0.6, -0.4, 0.3][: env.action_space.shape[0]], np.float32), (n, 1))
    return obs.astype(np.float32), actions


def _q1_and_bc(model, batch, obs, actions, seed: int, bc_batch: int):
    """The policy's actions on `batch`, Q1 of them through the critic's own forward, and the BC MSE
    on the batch the objective draws from the dataset (the same generator seed, the same draw)."""
    pi = model.actor(batch)
    idx = th.randint(0, obs.shape[0], (bc_batch,), generator=th.Generator().manual_seed(seed))
    q = th.cat(model.critic(batch, pi), dim=1)[:, :1]
    bc = th.mean((model.actor(th.as_tensor(obs)[idx]) - th.as_tensor(actions)[idx]) ** 2)
    return pi, q, bc


def test_actor_objective_is_normalised_q_minus_bc_mse(env):
    model = _model(env, alpha=0.7)
    obs, actions = _bc_data(env)
    model.set_bc_data(obs, actions, seed=5)
    model.bc_batch_size = 32
    batch = th.as_tensor(obs[:16])
    with th.no_grad():
        objective = model.critic.q1_forward(batch, model.actor(batch))
        _, q, bc = _q1_and_bc(model, batch, obs, actions, seed=5, bc_batch=32)
        want = 0.7 * q / q.abs().mean() - bc
    np.testing.assert_allclose(objective.numpy(), want.numpy(), rtol=1e-5, atol=1e-6)
    # SB3's actor loss is −mean of it: −λ·mean Q/mean|Q| + BC MSE.
    np.testing.assert_allclose(-float(objective.mean()), float(-0.7 * q.mean() / q.abs().mean() + bc), rtol=1e-5)


def test_with_alpha_zero_the_actor_update_moves_towards_the_dataset_actions(env):
    model = _model(env, alpha=0.0)
    obs, actions = _bc_data(env)
    model.set_bc_data(obs, actions)
    model.actor_lr = 1e-3
    x, y = th.as_tensor(obs), th.as_tensor(actions)
    with th.no_grad():
        before = float(th.mean((model.actor(x) - y) ** 2))
    model.train(gradient_steps=200, batch_size=32)  # 100 actor updates (policy delay 2)
    with th.no_grad():
        after = float(th.mean((model.actor(x) - y) ** 2))
    assert after < 0.1 * before, (before, after)


def test_without_bc_data_it_is_plain_td3(env):
    model = _model(env, alpha=2.5)
    batch = th.as_tensor(_bc_data(env)[0][:8])
    with th.no_grad():
        pi = model.actor(batch)
        np.testing.assert_allclose(
            model.critic.q1_forward(batch, pi).numpy(), th.cat(model.critic(batch, pi), dim=1)[:, :1].numpy(), rtol=1e-6
        )


def test_replay_labels_join_the_bc_term(env):
    model = _model(env, alpha=0.7)
    obs, actions = _bc_data(env)
    model.set_bc_data(obs, actions, seed=5)
    model.bc_batch_size = 32
    label = np.array([-0.5, 0.2, 0.1][: env.action_space.shape[0]], np.float32)
    model.bc_labeller = lambda o: np.tile(label, (o.shape[0], 1))
    batch = th.as_tensor(obs[:16])
    with th.no_grad():
        objective = model.critic.q1_forward(batch, model.actor(batch))
        pi, q, bc = _q1_and_bc(model, batch, obs, actions, seed=5, bc_batch=32)
        on_replay = th.mean((pi - th.as_tensor(label)) ** 2)
        want = 0.7 * q / q.abs().mean() - 0.5 * (bc + on_replay)
    np.testing.assert_allclose(objective.numpy(), want.numpy(), rtol=1e-5, atol=1e-6)
