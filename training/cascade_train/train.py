"""`python -m cascade_train train catch|throw [--algo ddpg|td3] [--steps N] [--seed S] [--resume]`

Readable top to bottom: arguments -> seeding -> env server -> model (or checkpoint) -> learn with a
progress bar, CSV + TensorBoard logs (charts/, losses/) and periodic checkpoints -> learning curve
-> ONNX export. An interrupted run (Ctrl-C, SIGTERM) writes a checkpoint before it stops, and
`--resume` continues from the latest one with its replay buffer and exploration schedule.
"""

from __future__ import annotations

import csv
import json
import os
import signal
import time
from collections import deque
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch as th
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import configure
from stable_baselines3.common.utils import set_random_seed
from tqdm import tqdm

from .algorithms import ALGORITHMS, make_model
from .config import hyperparameters
from .outcomes import episode_success
from .train_args import TrainArgs
from .vec_env import EnvServerVecEnv


def attach_bc_data(model, args: TrainArgs, server=None) -> None:
    """TD3+BC: the reference dataset's (obs, clean reference action) pairs feed the BC term, and
    with --bc-replay-labels the env server's reference labels of replay states too."""
    if args.algo != "td3bc":
        return
    if args.bc_replay_labels:
        model.bc_labeller = server.reference
    if args.bc_dataset is None:
        raise ValueError("--algo td3bc needs --bc DATASET (its reference actions are the BC targets)")
    from .bc import load_dataset

    data = load_dataset(args.bc_dataset)
    model.set_bc_data(data["obs"], data["reference_action"], seed=args.seed)


def warm_start_record(init_from: Path) -> dict:
    """What the model loaded by --init-from is: its file and, if it is a run's warmstart, that run's
    behaviour-cloning summary (its wall time counts towards this policy's training time)."""
    record: dict = {"from": str(init_from)}
    summary_path = Path(init_from).parent.parent / "summary.json"
    if summary_path.exists():
        summary = json.loads(summary_path.read_text())
        record["run"] = str(summary_path.parent)
        record["behaviourCloning"] = summary.get("behaviourCloning")
        record["seconds"] = (summary.get("behaviourCloning") or {}).get("seconds", 0.0)
    return record


class TrainingMonitor(BaseCallback):
    """Per-episode reward/success, the progress bar, charts.csv/losses.csv, and checkpoints."""

    def __init__(self, args: TrainArgs, run_dir: Path, state: dict):
        super().__init__()
        self.args, self.run_dir, self.state = args, run_dir, state
        self.returns = deque(maxlen=100)
        self.successes = deque(maxlen=100)
        self.episode_return: np.ndarray | None = None
        self.bar: tqdm | None = None
        self.last_log = self.last_ckpt = 0
        self.started = time.monotonic()

    def _on_training_start(self) -> None:
        self.episode_return = np.zeros(self.training_env.num_envs)
        self.last_log = self.last_ckpt = self.num_timesteps
        self.started = time.monotonic()
        self.bar = tqdm(
            total=self.args.steps,
            initial=self.num_timesteps,
            unit="step",
            disable=not self.args.progress,
            dynamic_ncols=True,
        )

    def wall_seconds(self) -> float:
        return self.state["wall_seconds"] + (time.monotonic() - self.started)

    def _on_step(self) -> bool:
        rewards, dones, infos = self.locals["rewards"], self.locals["dones"], self.locals["infos"]
        self.episode_return += rewards
        for i in np.flatnonzero(dones):
            self.returns.append(float(self.episode_return[i]))
            self.episode_return[i] = 0.0
            s = episode_success(infos[i])
            if s is not None:
                self.successes.append(s)
            self.state["episodes"] += 1
        n = self.training_env.num_envs
        assert self.bar is not None
        self.bar.update(n)
        if self.num_timesteps - self.last_log >= self.args.log_every:
            self.last_log = self.num_timesteps
            self._log_row()
        if self.num_timesteps - self.last_ckpt >= self.args.checkpoint_every:
            self.last_ckpt = self.num_timesteps
            save_checkpoint(self.model, self.run_dir, self.state, self.wall_seconds())
        if self.args.minutes is not None and self.wall_seconds() >= 60 * self.args.minutes:
            self._log_row()
            return False  # budget spent: SB3 stops learning; train() checkpoints and exports
        return True

    def _log_row(self) -> None:
        reward = float(np.mean(self.returns)) if self.returns else float("nan")
        success = float(np.mean(self.successes)) if self.successes else float("nan")
        sigma = float(getattr(self.model.action_noise, "sigma", float("nan")))
        values = self.model.logger.name_to_value
        losses = {
            "actor_loss": values.get("train/actor_loss", float("nan")),
            # SB3's critic loss: the two critics' mean squared TD errors, summed.
            "critic_loss": values.get("train/critic_loss", float("nan")),
        }
        if self.args.algo == "td3bc":
            for key in ("q_term", "bc_loss", "q_abs_mean"):
                losses[key] = values.get(f"train/{key}", float("nan"))
        row = {
            "step": self.num_timesteps,
            "episodes": self.state["episodes"],
            "wall_seconds": round(self.wall_seconds(), 1),
            "episode_reward": reward,
            "success_rate": success,
            "noise_sigma": sigma,
        }
        append_csv(self.run_dir / "charts.csv", row)
        append_csv(self.run_dir / "losses.csv", {"step": self.num_timesteps, **losses})
        for key in ("episode_reward", "success_rate", "noise_sigma"):
            self.logger.record(f"charts/{key}", row[key])
        for key, value in losses.items():
            self.logger.record(f"losses/{key}", value)
        self.logger.dump(self.num_timesteps)
        assert self.bar is not None
        self.bar.set_postfix(reward=f"{reward:.3f}", success=f"{success:.2f}", sigma=f"{sigma:.2f}")

    def _on_training_end(self) -> None:
        if self.bar is not None:
            self.bar.close()


def append_csv(path: Path, row: dict) -> None:
    new = not path.exists()
    with path.open("a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(row))
        if new:
            w.writeheader()
        w.writerow(row)


def save_checkpoint(model, run_dir: Path, state: dict, wall_seconds: float) -> None:
    """Writes model, replay buffer and state; the state file is renamed into place last, so a
    checkpoint is either complete or the previous one is still there."""
    ckpt = run_dir / "checkpoint"
    ckpt.mkdir(parents=True, exist_ok=True)
    model.save(ckpt / "model.tmp.zip")
    model.save_replay_buffer(ckpt / "replay.tmp.pkl")
    os.replace(ckpt / "model.tmp.zip", ckpt / "model.zip")
    os.replace(ckpt / "replay.tmp.pkl", ckpt / "replay.pkl")
    out = {**state, "wall_seconds": wall_seconds, "steps": int(model.num_timesteps)}
    (ckpt / "state.tmp.json").write_text(json.dumps(out, indent=2))
    os.replace(ckpt / "state.tmp.json", ckpt / "state.json")


class _Interrupted(Exception):
    pass


def train(args: TrainArgs) -> dict:
    """Runs (or resumes) one training run; returns a summary dict (also written to summary.json)."""
    if args.algo not in ALGORITHMS:
        raise ValueError(f"unknown --algo {args.algo!r} (choose from {', '.join(ALGORITHMS)})")
    args.check()
    run_dir = args.resolved_run_dir()
    run_dir.mkdir(parents=True, exist_ok=True)

    # Seeding, and one thread: the machine has 2 cores shared by everything.
    th.set_num_threads(1)
    set_random_seed(args.seed)

    env = EnvServerVecEnv(args.task, args.num_envs, seed=args.seed, config=args.env_config)
    server = env.server
    if args.relative_release_weight:
        from .reward_shaping import RelativeReleaseReward

        env = RelativeReleaseReward(env, args.relative_release_weight)
    hp = hyperparameters(args.algo, args.num_envs, args.hp_overrides)
    state = {"episodes": 0, "wall_seconds": 0.0, "args": json.loads(json.dumps(asdict(args), default=str))}
    ckpt = run_dir / "checkpoint"
    try:
        if args.resume and (ckpt / "state.json").exists():
            saved = json.loads((ckpt / "state.json").read_text())
            state.update({k: v for k, v in saved.items() if k not in ("steps", "args")})
            model = ALGORITHMS[args.algo].load(ckpt / "model.zip", env=env, device="cpu")
            model.load_replay_buffer(ckpt / "replay.pkl")
            attach_bc_data(model, args, server)
            print(f"resuming {run_dir.name} at step {model.num_timesteps}", flush=True)
        else:
            if args.resume:
                print(f"no checkpoint in {ckpt}; starting fresh", flush=True)
            for stale in ("charts.csv", "losses.csv"):
                (run_dir / stale).unlink(missing_ok=True)
            model = make_model(args.algo, env, seed=args.seed, hp=hp, tensorboard_log=None)
            if args.init_from is not None:
                model.set_parameters(str(args.init_from), exact_match=True, device="cpu")
                model.actor_target.load_state_dict(model.actor.state_dict())
                state["warmStart"] = warm_start_record(args.init_from)
                print(f"initialised from {args.init_from}", flush=True)
            if args.bc_dataset is not None:
                from .bc import behaviour_clone

                # The dataset's rewards are the default weights': with other reward weights they
                # would be wrong in the replay buffer, so the critic then learns from rollouts only.
                prefill = "rewards" not in args.env_config and not args.relative_release_weight
                if not prefill:
                    print("non-default rewards: the reference transitions stay out of the replay buffer", flush=True)
                bc = behaviour_clone(
                    model,
                    args.bc_dataset,
                    epochs=0 if args.init_from is not None else args.bc_epochs,
                    seed=args.seed,
                    task=args.task,
                    dagger_rounds=0 if args.init_from is not None else args.dagger_rounds,
                    dagger_episodes=args.dagger_episodes,
                    dagger_epochs=args.dagger_epochs,
                    prefill=prefill,
                    release_weight=args.bc_release_weight,
                )
                attach_bc_data(model, args, server)
                state["behaviourCloning"] = bc
                print(f"behaviour cloning: {bc}", flush=True)
                # Kept apart so the warm start alone can be exported and compared with the
                # fine-tuned actor (`python -m cascade_train export RUN --warmstart`).
                (run_dir / "warmstart").mkdir(exist_ok=True)
                model.save(run_dir / "warmstart" / "model.zip")
        model.set_logger(configure(str(run_dir / "tb"), ["tensorboard"]))

        monitor = TrainingMonitor(args, run_dir, state)

        def on_sigterm(_sig, _frame):
            raise _Interrupted()

        previous = signal.signal(signal.SIGTERM, on_sigterm)
        remaining = max(0, args.steps - model.num_timesteps)
        interrupted = False
        try:
            if remaining > 0:
                model.learn(
                    total_timesteps=remaining,
                    callback=monitor,
                    reset_num_timesteps=False,
                    log_interval=None,
                )
        except (KeyboardInterrupt, _Interrupted):
            interrupted = True
            print("\ninterrupted: writing a checkpoint", flush=True)
        finally:
            signal.signal(signal.SIGTERM, previous)
        wall = monitor.wall_seconds() if remaining > 0 else state["wall_seconds"]
        state["wall_seconds"] = wall
        save_checkpoint(model, run_dir, state, wall)
    finally:
        env.close()

    bc_seconds = (state.get("behaviourCloning") or {}).get("seconds", 0.0)
    bc_seconds += (state.get("warmStart") or {}).get("seconds", 0.0)
    summary = {
        "task": args.task,
        "algo": args.algo,
        "seed": args.seed,
        "steps": int(model.num_timesteps),
        "episodes": state["episodes"],
        # Wall clock of the whole run, behaviour cloning included (the dataset's own time is in it).
        "trainingSeconds": round(
            wall + bc_seconds + (state.get("behaviourCloning") or {}).get("datasetSeconds", 0.0), 1
        ),
        "interrupted": interrupted,
        "rlUpdates": int(model._n_updates),
        # Actor updates: every policy_delay-th update once the freeze is over (TD3 and TD3+BC).
        "actorUpdates": max(0, int(model._n_updates) - int(getattr(model, "actor_freeze_updates", 0)))
        // int(getattr(model, "policy_delay", 1)),
        "envConfig": args.env_config,
        "relativeReleaseWeight": args.relative_release_weight,
        "bcReplayLabels": args.bc_replay_labels,
        "warmStart": state.get("warmStart"),
        "hyperparameters": hp,
        "behaviourCloning": state.get("behaviourCloning"),
        "runDir": str(run_dir),
    }
    (run_dir / "summary.json").write_text(json.dumps(summary, indent=2, default=str))
    if interrupted:
        return summary

    from .plot import plot_learning_curves

    summary["learningCurve"] = str(plot_learning_curves(args.task, run_dir.parent))
    if args.export:
        from .export import export_run

        summary["export"] = export_run(run_dir, args.export_dir)
    return summary
