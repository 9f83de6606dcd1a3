"""Every place where Cascade relies on Stable-Baselines3's internals rather than its public API.

Four ties, each pinned by a test in tests/test_sb3_ties.py that fails when SB3 changes beneath it
(the version is pinned in pyproject.toml; an upgrade starts by running those tests):

1. `torch_seeded_apart`: SB3 seeds python, numpy and torch in one call while a model is built
   (`stable_baselines3.common.base_class.set_random_seed`); --weights-seed swaps that call.
2. `end_episodes_here`: a callback's `locals` are `OffPolicyAlgorithm.collect_rollouts`'s own
   variables (`new_obs`, `dones`, `infos`), and SB3 stores the transition from those same arrays
   after `on_step`; rewriting them in place is how the later tasks start mid-run.
3. `update_count`: `model._n_updates`, the gradient updates done so far (SB3 logs it, no API).
4. `SplitLearningRates`: `TD3.train` passes `[actor.optimizer, critic.optimizer]`, in this order,
   to `_update_learning_rate`; the mixin gives each its own rate (SB3 has one for both).

When a fifth tie is needed, or SB3 moves two of these at once, an own TD3 loop (about 150 lines:
replay buffer, actor, twin critics, target networks) is the cheaper road (docs/design.md).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.utils import set_random_seed

ROLLOUT_LOCALS = ("new_obs", "dones", "infos")


@contextmanager
def torch_seeded_apart(weights_seed: int | None) -> Iterator[None]:
    """While a model is built, SB3's seeding (python, numpy, torch from the model's seed) seeds
    torch with `weights_seed` instead (None: as SB3 does)."""
    if weights_seed is None:
        yield
        return
    import stable_baselines3.common.base_class as base

    if getattr(base, "set_random_seed", None) is not set_random_seed:
        raise RuntimeError("stable_baselines3.common.base_class no longer seeds through set_random_seed")

    def seed_all_but_torch(seed: int, using_cuda: bool = False) -> None:
        set_random_seed(seed, using_cuda)
        th.manual_seed(weights_seed)

    base.set_random_seed = seed_all_but_torch
    try:
        yield
    finally:
        base.set_random_seed = set_random_seed


def rollout_locals(callback_locals: dict[str, Any]) -> tuple[np.ndarray, np.ndarray, list[dict]]:
    """`new_obs`, `dones` and `infos` of the step a callback is called in (SB3's own arrays)."""
    missing = [k for k in ROLLOUT_LOCALS if k not in callback_locals]
    if missing:
        raise RuntimeError(f"SB3's collect_rollouts no longer has {', '.join(missing)} in a callback's locals")
    return callback_locals["new_obs"], callback_locals["dones"], callback_locals["infos"]


def end_episodes_here(callback_locals: dict[str, Any], start_obs: np.ndarray) -> None:
    """Ends every env's episode at this step, as cut off (truncated: the critic bootstraps from
    where it stopped, and no n-step return reaches across), and makes `start_obs` the first
    observation of the episodes that follow. An episode that ended by itself keeps its own end."""
    new_obs, dones, infos = rollout_locals(callback_locals)
    for i in np.flatnonzero(~dones):
        infos[i]["terminal_observation"] = new_obs[i].copy()
        infos[i]["TimeLimit.truncated"] = True
    dones[:] = True
    new_obs[:] = start_obs


def update_count(model) -> int:
    """Gradient updates the model has made (critic updates: TD3's delayed actor makes fewer)."""
    return int(model._n_updates)


class SplitLearningRates:
    """Mixin for SB3's TD3 and DDPG: the actor and critic optimisers get their own learning rates
    (`actor_lr`, `critic_lr`), constant or falling linearly over the budget to `lr_final` times
    their start."""

    actor_lr: float = 3e-4
    critic_lr: float = 3e-4
    lr_final: float = 1.0

    def _update_learning_rate(self, optimizers: Any) -> None:
        # TD3.train (and so DDPG's) passes [actor.optimizer, critic.optimizer] in this order.
        # SB3 moves _current_progress_remaining from 1 to 0 over the run's total_timesteps.
        scale = self.lr_final + (1.0 - self.lr_final) * self._current_progress_remaining
        rates = (self.actor_lr * scale, self.critic_lr * scale)
        for optimizer, lr in zip(optimizers, rates, strict=True):
            for group in optimizer.param_groups:
                group["lr"] = lr
        self.logger.record("losses/actor_lr", rates[0])
        self.logger.record("losses/critic_lr", rates[1])
