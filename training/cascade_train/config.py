"""Hyperparameters per algorithm, in one place (exported into each policy's metadata JSON).

DDPG is the thesis's Table 1. TD3 keeps the same network, learning rates, γ and buffer, and adds
SB3's TD3 defaults (clipped double Q, delayed actor updates, target smoothing). Both update the
networks `gradient_steps` times per vectorised step of `num_envs` transitions: the update budget,
not the env, is what costs time on this 2-core machine (~6 ms per 512/256 update at batch 256).
"""

from __future__ import annotations

from typing import Any

from .algorithms import TABLE1


def hyperparameters(algo: str, num_envs: int, overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """The run's hyperparameters; `overrides` (from the command line) replace single entries."""
    hp: dict[str, Any] = {
        **TABLE1,
        "batch_size": 256,
        "tau": 0.005,
        "learning_starts": 2_000,
        # One update per 4 transitions: with 16 envs, 4 updates per vectorised step.
        "gradient_steps": max(1, num_envs // 4),
        "num_envs": num_envs,
    }
    if algo in ("td3", "td3bc"):
        hp.update(policy_delay=2, target_policy_noise=0.2, target_noise_clip=0.5)
    if algo == "td3bc":
        # λ of TD3+BC (Fujimoto & Gu 2021; the paper's value): weight of the normalised Q term.
        hp["td3bc_alpha"] = 2.5
    for key, value in (overrides or {}).items():
        if value is None:
            continue
        if key not in hp and key not in ("actor_freeze_updates", "td3bc_alpha"):
            raise ValueError(f"unknown hyperparameter {key!r}")
        hp[key] = value
    return hp
