"""The options of `python -m cascade_train train` as one dataclass: tyro makes the command line
from it, the run saves it, and export.reproduce_command turns it back into the command."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import tyro

from .paths import RUNS_DIR
from .settings import json_object

# TrainArgs fields that override config.py's hyperparameters when given.
HP_OVERRIDE_FIELDS = (
    "noise_start",
    "noise_end",
    "noise_decay_episodes",
    "gradient_steps",
    "learning_starts",
    "actor_freeze_updates",
    "td3bc_alpha",
    "actor_lr",
    "critic_lr",
    "target_policy_noise",
    "target_noise_clip",
)


def _flag(name: str):
    """The flag tyro gives a field (its old, shorter name) instead of the field name."""
    return tyro.conf.arg(name=name)


@dataclass(frozen=True)
class TrainArgs:
    """One run of `python -m cascade_train train`: the fields are the command's options (tyro),
    and export.reproduce_command turns a run's saved TrainArgs back into its command line."""

    task: tyro.conf.Positional[str]
    """env to train on: catch, throw (or test-reach, the pipeline's test env)"""
    algo: Literal["ddpg", "td3", "td3bc"] = "td3"
    """ddpg (thesis Table 1), td3, or td3bc (TD3+BC: needs --bc)"""
    steps: int = 300_000
    """total env transitions (all envs together)"""
    seed: int = 0
    """seeds torch, numpy and the env server (env i gets seed + i)"""
    num_envs: Annotated[int, _flag("envs")] = 16
    """envs stepped together in one env-server message"""
    resume: bool = False
    """continue from the run's latest checkpoint"""
    run_dir: Path | None = None
    """where logs and checkpoints go (default training/runs/<task>-<algo>-s<seed>)"""
    checkpoint_every: int = 20_000
    """transitions between checkpoints"""
    log_every: int = 2_000
    """transitions between rows of charts.csv / losses.csv"""
    bc_dataset: Annotated[Path | None, _flag("bc")] = None
    """warm start: behaviour-clone the actor on this reference (obs, action) dataset first"""
    bc_epochs: int = 30
    """passes over the warm-start dataset"""
    dagger_rounds: Annotated[int, _flag("dagger")] = 0
    """after cloning, DAgger rounds: run the actor, label its states with the reference, refit"""
    dagger_episodes: int = 600
    """episodes the actor runs per DAgger round"""
    dagger_epochs: int = 6
    """passes over the aggregated data per DAgger round"""
    bc_release_weight: float = 1.0
    """throw: weight of the release step's rows in the imitation loss (bc.sample_weights)"""
    noise_start: float | None = None
    """exploration σ at the start (default: config.py's)"""
    noise_end: float | None = None
    """exploration σ after the decay"""
    noise_decay_episodes: Annotated[int | None, _flag("noise-episodes")] = None
    """episodes over which σ decays"""
    gradient_steps: int | None = None
    """updates per vectorised step"""
    learning_starts: int | None = None
    actor_freeze_updates: Annotated[int | None, _flag("actor-freeze")] = None
    """updates before the actor moves (after --bc)"""
    td3bc_alpha: float | None = None
    """TD3+BC λ: weight of the normalised Q term (2.5)"""
    actor_lr: float | None = None
    critic_lr: float | None = None
    target_policy_noise: Annotated[float | None, _flag("target-noise")] = None
    """TD3 target policy smoothing σ (0.2)"""
    target_noise_clip: float | None = None
    """TD3 target noise clip (0.5)"""
    config: str = "{}"
    """env config JSON object passed to every env"""
    export: bool = True
    """export the actor to ONNX at the end"""
    export_dir: Path | None = None
    """where the ONNX model and metadata go (default policies/ for catch/throw)"""
    progress: bool = True
    """show the progress bar"""
    minutes: float | None = None
    """wall-clock budget: stop (checkpoint, plot, export) once the run has trained this long"""
    init_from: Path | None = None
    """start from this saved model (e.g. another run's warmstart/model.zip) instead of cloning"""
    bc_replay_labels: bool = False
    """td3bc: the BC term also fits the reference's labels of the replay batch's states"""
    relative_release_weight: float = 0.0
    """throw: add −K · relative release-velocity error at release to the reward (reward_shaping.py)"""

    @property
    def env_config(self) -> dict:
        return json_object(self.config, "--config")

    def check(self) -> None:
        """Raises ValueError with a one-line message for settings no run can use."""
        if self.steps <= 0 or self.num_envs <= 0:
            raise ValueError("--steps and --envs must be positive")
        self.env_config  # noqa: B018  (parses the JSON: a bad --config stops here)

    @property
    def hp_overrides(self) -> dict:
        """The hyperparameters given on the command line (None: config.py's default)."""
        return {key: getattr(self, key) for key in HP_OVERRIDE_FIELDS}

    def resolved_run_dir(self) -> Path:
        return self.run_dir or RUNS_DIR / f"{self.task}-{self.algo}-s{self.seed}"
