"""Each tie to Stable-Baselines3's internals (cascade_train/sb3_ties.py), checked against the SB3
that is installed: these fail when an SB3 upgrade moves what the trainer relies on."""

import numpy as np
import pytest
import torch as th
from stable_baselines3.common.callbacks import BaseCallback

from cascade_train import rl
from cascade_train.sb3_ties import end_episodes_here, rollout_locals, torch_seeded_apart, update_count
from cascade_train.vec_env import EnvServerVecEnv


@pytest.fixture
def env():
    e = EnvServerVecEnv("test-reach", 4, seed=0, refuse_reference=True)
    yield e
    e.close()


def settings(algo: str = "td3", **kw) -> rl.RLSettings:
    return rl.replace(rl.RECIPES["test-reach"], algo=algo, num_envs=4, progress=False, **kw)


def test_seeding_goes_through_the_call_the_patch_swaps(env):
    """Tie 1: SB3 seeds torch while building a model through base_class.set_random_seed."""
    import stable_baselines3.common.base_class as base

    calls = []
    real = base.set_random_seed
    base.set_random_seed = lambda seed, using_cuda=False: calls.append(seed) or real(seed, using_cuda)
    try:
        rl.make_model(settings(seed=3), env)
    finally:
        base.set_random_seed = real
    assert calls == [3]
    with torch_seeded_apart(5):
        assert base.set_random_seed is not real
    assert base.set_random_seed is real


def test_weights_seed_gives_the_networks_of_that_seed(env):
    a = rl.make_model(settings(seed=1, weights_seed=0), env).actor.state_dict()
    b = rl.make_model(settings(seed=0), env).actor.state_dict()
    assert all(th.equal(a[k], b[k]) for k in a)


class Rewrite(BaseCallback):
    """At one step, ends every episode through end_episodes_here with a known start observation."""

    def __init__(self, at_call: int):
        super().__init__()
        self.at_call, self.calls, self.seen = at_call, 0, None

    def _on_step(self) -> bool:
        self.calls += 1
        if self.calls == self.at_call:
            new_obs, dones, _ = rollout_locals(self.locals)
            self.seen = (new_obs.copy(), dones.copy())
            self.pos = self.model.replay_buffer.pos
            end_episodes_here(self.locals, np.full_like(new_obs, 0.125))
        return True


def test_rewritten_locals_are_what_sb3_stores_and_continues_from(env):
    """Tie 2: the transition of the rewritten step is stored as cut off (a timeout, not a
    terminal state), and the next step starts from the observation written into new_obs."""
    model = rl.make_model(settings(learning_starts=10_000), env)
    cb = Rewrite(at_call=3)
    model.learn(total_timesteps=4 * 4, callback=cb)
    buf = model.replay_buffer
    new_obs, dones = cb.seen
    pos = cb.pos  # where SB3 stored the rewritten step
    for i in np.flatnonzero(~dones):
        assert buf.timeouts[pos, i] == 1 and buf.dones[pos, i] == 1
        np.testing.assert_array_equal(buf.next_observations[pos, i], new_obs[i])
    # The step after starts from the written observation.
    np.testing.assert_array_equal(buf.observations[pos + 1], np.full_like(new_obs, 0.125))


def test_rollout_locals_names_what_is_missing():
    with pytest.raises(RuntimeError, match="new_obs, infos"):
        rollout_locals({"dones": np.zeros(2, bool)})


@pytest.mark.parametrize("algo", ["td3", "ddpg"])
def test_update_count_counts_the_gradient_steps(env, algo):
    """Tie 3: _n_updates is the number of critic updates: updates_per_step per vectorised step
    once learning has started."""
    model = rl.make_model(settings(algo, learning_starts=8, updates_per_step=2), env)
    model.learn(total_timesteps=4 * 5)
    # 5 vectorised steps; the first two fill learning_starts (8 transitions), three train.
    assert update_count(model) == 3 * 2


@pytest.mark.parametrize("algo", ["td3", "ddpg"])
def test_learning_rates_reach_actor_and_critic_in_sb3s_order(env, algo):
    """Tie 4: TD3.train hands _update_learning_rate [actor.optimizer, critic.optimizer]."""
    model = rl.make_model(settings(algo, learning_starts=4, actor_lr=1e-4, critic_lr=1e-3), env)
    handed = []
    real = type(model)._update_learning_rate

    def record(self, optimizers):
        handed.append(list(optimizers))
        real(self, optimizers)

    type(model)._update_learning_rate = record
    try:
        model.learn(total_timesteps=4 * 3)
    finally:
        type(model)._update_learning_rate = real
    assert handed and all(o[0] is model.actor.optimizer and o[1] is model.critic.optimizer for o in handed)
    assert model.actor.optimizer.param_groups[0]["lr"] == 1e-4
    assert model.critic.optimizer.param_groups[0]["lr"] == 1e-3
    # lr_final: both rates fall linearly with SB3's progress (1 at the start, 0 at the end).
    model.lr_final, model._current_progress_remaining = 0.1, 0.5
    model._update_learning_rate([model.actor.optimizer, model.critic.optimizer])
    assert np.isclose(model.actor.optimizer.param_groups[0]["lr"], 1e-4 * 0.55)
    assert np.isclose(model.critic.optimizer.param_groups[0]["lr"], 1e-3 * 0.55)
