"""The algorithms as configured for Cascade: SB3's DDPG (thesis Table 1) and TD3, with the pieces
SB3 lacks as small extensions: separate actor/critic learning rates, exploration noise that decays
linearly per finished episode, a fixed input scaling layer taken from the env spec bounds, and
TD3+BC (Fujimoto & Gu 2021): SB3's TD3 with a behaviour-cloning term in the actor loss.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3 import DDPG, TD3
from stable_baselines3.common.noise import NormalActionNoise, VectorizedActionNoise
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor

# Thesis Table 1 (Chemin 2019): the DDPG configuration reproduced for parity.
TABLE1 = {
    "net_arch": [512, 256],
    "actor_lr": 1e-4,
    "critic_lr": 1e-3,
    "gamma": 0.95,
    "buffer_size": 100_000,
    "noise_start": 1.0,
    "noise_end": 0.2,
    "noise_decay_episodes": 8000,
}


class BoundsScaler(BaseFeaturesExtractor):
    """Maps each observation component from its spec range [low, high] to about [-1, 1].

    Fixed (not learned), so it is part of the exported graph: the ONNX model takes raw observations.
    Components with an infinite bound pass through unscaled.
    """

    def __init__(self, observation_space: spaces.Box):
        super().__init__(observation_space, features_dim=int(np.prod(observation_space.shape)))
        low = np.asarray(observation_space.low, dtype=np.float64).reshape(-1)
        high = np.asarray(observation_space.high, dtype=np.float64).reshape(-1)
        finite = np.isfinite(low) & np.isfinite(high) & (high > low)
        center = np.where(finite, (low + high) / 2, 0.0)
        inv_half = np.where(finite, 2.0 / np.where(finite, high - low, 1.0), 1.0)
        self.register_buffer("center", th.as_tensor(center, dtype=th.float32))
        self.register_buffer("inv_half_range", th.as_tensor(inv_half, dtype=th.float32))

    def forward(self, observations: th.Tensor) -> th.Tensor:
        return (observations.flatten(1) - self.center) * self.inv_half_range


class ReleaseFeatures(BoundsScaler):
    """The throw's scaled observation plus the gap between the wanted release velocity and the
    palm's velocity (arm frame, m/s, unscaled): the quantity the release must bring to zero,
    given at a scale where 0.1 m/s (2 % of a 5 m/s throw) is 0.1 rather than 0.007. Fixed, so it
    is part of the exported graph like the scaling."""

    # Observation indices (src/env/observations.ts): palm velocity and wanted release velocity.
    HAND_V = slice(2, 4)
    WANT_V = slice(15, 17)

    def __init__(self, observation_space: spaces.Box):
        super().__init__(observation_space)
        self._features_dim = int(np.prod(observation_space.shape)) + 2

    def forward(self, observations: th.Tensor) -> th.Tensor:
        raw = observations.flatten(1)
        gap = raw[:, self.WANT_V] - raw[:, self.HAND_V]
        return th.cat([(raw - self.center) * self.inv_half_range, gap], dim=1)


FEATURES = {"bounds": BoundsScaler, "release": ReleaseFeatures}


class EpisodeDecayNoise(VectorizedActionNoise):
    """Gaussian exploration noise whose σ falls linearly from `start` to `end` over `decay_episodes`
    finished episodes (counted over all envs), then stays at `end`. σ is in normalised action units.
    """

    def __init__(self, action_dim: int, n_envs: int, start: float, end: float, decay_episodes: int):
        base = NormalActionNoise(np.zeros(action_dim), np.full(action_dim, start))
        super().__init__(base, n_envs)
        self.action_dim, self.start, self.end = action_dim, start, end
        self.decay_episodes = max(1, decay_episodes)
        self.episodes = 0

    @property
    def sigma(self) -> float:
        frac = min(1.0, self.episodes / self.decay_episodes)
        return self.start + (self.end - self.start) * frac

    def reset(self, indices=None) -> None:
        # SB3 calls reset(indices=[i]) when env i's episode ends, and reset() with no indices
        # when learning (re)starts: only the former is an episode.
        if indices is not None:
            self.episodes += len(list(indices))

    def __call__(self) -> np.ndarray:
        return np.random.normal(0.0, self.sigma, size=(self.n_envs, self.action_dim)).astype(np.float32)


class _SplitLearningRates:
    """Mixin: actor and critic optimisers get their own learning rates (SB3 has one), constant or
    falling linearly over the budget to `lr_final` times their start."""

    actor_lr: float = TABLE1["actor_lr"]
    critic_lr: float = TABLE1["critic_lr"]
    lr_final: float = 1.0
    # After a behaviour-cloning warm start the actor stays put (lr 0) for this many updates, so
    # the critic learns the cloned policy's value before the actor follows its gradient.
    actor_freeze_updates: int = 0

    def _update_learning_rate(self, optimizers: Any) -> None:
        # TD3.train passes [actor.optimizer, critic.optimizer] in this order.
        # SB3 moves _current_progress_remaining from 1 to 0 over the run's total_timesteps.
        scale = self.lr_final + (1.0 - self.lr_final) * self._current_progress_remaining
        actor_lr = 0.0 if self._n_updates < self.actor_freeze_updates else self.actor_lr * scale
        critic_lr = self.critic_lr * scale
        for optimizer, lr in zip(optimizers, (actor_lr, critic_lr), strict=True):
            for group in optimizer.param_groups:
                group["lr"] = lr
        self.logger.record("losses/actor_lr", actor_lr)
        self.logger.record("losses/critic_lr", critic_lr)


class CascadeTD3(_SplitLearningRates, TD3):
    pass


class CascadeDDPG(_SplitLearningRates, DDPG):
    pass


class CascadeTD3BC(CascadeTD3):
    """TD3+BC (Fujimoto & Gu 2021) on SB3's TD3: the actor minimises

        -λ · mean Q1(s, π(s)) / mean|Q1(s, π(s))|  +  mean ‖π(s_bc) − a_bc‖²

    with s from the replay batch and (s_bc, a_bc) a batch of the reference dataset (the
    behaviour-cloning labels); with a `bc_labeller` the BC term also fits the reference's own
    actions on the replay batch's states (π(s) against the env server's labels). The Q term's
    scale is divided out (its magnitude detached), so λ
    alone sets how far the actor may leave the reference. SB3's critic update, delayed actor
    updates and target networks are untouched: TD3.train builds its actor loss as
    −critic.q1_forward(s, π(s)).mean(), so q1_forward is wrapped to return the per-sample value
    whose negated mean is the loss above. Nothing else in TD3.train calls q1_forward.
    Without a dataset (set_bc_data not called) it is plain TD3.
    """

    td3bc_alpha: float = 2.5
    bc_batch_size: int = 256

    def _setup_model(self) -> None:
        super()._setup_model()
        self.bc_obs: th.Tensor | None = None
        self.bc_actions: th.Tensor | None = None
        # obs (numpy) -> reference actions; set to the env server's reference op to label states.
        self.bc_labeller: Callable[[np.ndarray], np.ndarray] | None = None
        self._bc_generator = th.Generator().manual_seed(0)
        self._td3bc_terms: dict[str, list[float]] = {"q_term": [], "bc_loss": [], "q_abs_mean": []}
        original_q1 = self.critic.q1_forward

        def actor_objective(obs: th.Tensor, actions: th.Tensor) -> th.Tensor:
            q = original_q1(obs, actions)
            if self.bc_obs is None or self.bc_actions is None:
                return q
            idx = th.randint(0, self.bc_obs.shape[0], (self.bc_batch_size,), generator=self._bc_generator)
            bc_loss = th.mean((self.actor(self.bc_obs[idx]) - self.bc_actions[idx]) ** 2)
            if self.bc_labeller is not None:
                # Online DAgger-style labels: the reference's actions on the replay batch's states
                # (those the fine-tuned actor and its exploration visit), averaged with the above.
                labels = th.as_tensor(np.clip(self.bc_labeller(obs.detach().numpy()), -1, 1))
                bc_loss = 0.5 * (bc_loss + th.mean((actions - labels) ** 2))
            q_scale = q.abs().mean().detach().clamp_min(1e-6)
            q_term = self.td3bc_alpha * q / q_scale
            self._td3bc_terms["q_term"].append(float(q_term.mean().detach()))
            self._td3bc_terms["bc_loss"].append(float(bc_loss.detach()))
            self._td3bc_terms["q_abs_mean"].append(float(q_scale))
            # −mean(q_term − bc_loss) = −λ·mean Q/mean|Q| + bc_loss
            return q_term - bc_loss

        # An instance attribute: the critic module's own method stays what SB3 saves and loads.
        self.critic.q1_forward = actor_objective  # type: ignore[method-assign]

    def set_bc_data(self, obs: np.ndarray, actions: np.ndarray, seed: int = 0) -> None:
        """The (observation, reference action) pairs the BC term samples from."""
        self.bc_obs = th.as_tensor(np.array(obs, dtype=np.float32))
        self.bc_actions = th.as_tensor(np.clip(actions, -1, 1), dtype=th.float32)
        self._bc_generator = th.Generator().manual_seed(seed)

    def train(self, gradient_steps: int, batch_size: int = 100) -> None:
        super().train(gradient_steps, batch_size)
        for key, values in self._td3bc_terms.items():
            if values:
                self.logger.record(f"train/{key}", float(np.mean(values)))
            values.clear()

    def _excluded_save_params(self) -> list[str]:
        # The dataset is reattached after loading (set_bc_data), not stored in every checkpoint.
        return [
            *super()._excluded_save_params(),
            "bc_obs",
            "bc_actions",
            "bc_labeller",
            "_bc_generator",
            "_td3bc_terms",
        ]


ALGORITHMS = {"ddpg": CascadeDDPG, "td3": CascadeTD3, "td3bc": CascadeTD3BC}


def make_model(
    algo: str,
    env,
    *,
    seed: int,
    hp: dict[str, Any],
    tensorboard_log: str | None,
):
    """Builds the SB3 model for `algo` with hyperparameters `hp` (see config.py)."""
    cls = ALGORITHMS[algo]
    policy_kwargs = {
        "net_arch": {"pi": list(hp["net_arch"]), "qf": list(hp["net_arch"])},
        "features_extractor_class": BoundsScaler,
    }
    kwargs: dict[str, Any] = {
        "learning_rate": hp["critic_lr"],
        "buffer_size": hp["buffer_size"],
        "learning_starts": hp["learning_starts"],
        "batch_size": hp["batch_size"],
        "tau": hp["tau"],
        "gamma": hp["gamma"],
        "train_freq": (1, "step"),
        "gradient_steps": hp["gradient_steps"],
        "action_noise": EpisodeDecayNoise(
            env.action_space.shape[0],
            env.num_envs,
            hp["noise_start"],
            hp["noise_end"],
            hp["noise_decay_episodes"],
        ),
        "policy_kwargs": policy_kwargs,
        "tensorboard_log": tensorboard_log,
        "seed": seed,
        "device": "cpu",
        "verbose": 0,
    }
    if algo in ("td3", "td3bc"):
        kwargs.update(
            policy_delay=hp["policy_delay"],
            target_policy_noise=hp["target_policy_noise"],
            target_noise_clip=hp["target_noise_clip"],
        )
    model = cls("MlpPolicy", env, **kwargs)
    model.actor_lr = float(hp["actor_lr"])
    model.critic_lr = float(hp["critic_lr"])
    model.actor_freeze_updates = int(hp.get("actor_freeze_updates", 0))
    if algo == "td3bc":
        model.td3bc_alpha = float(hp["td3bc_alpha"])
    return model
