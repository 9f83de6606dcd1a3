"""Command line: `python -m cascade_train train|export|plot ...` (see --help of each)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .env_server import EnvServerDied, EnvServerError
from .spec import SpecMismatch


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m cascade_train", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)

    t = sub.add_parser("train", help="train a policy (and export it to ONNX at the end)")
    t.add_argument("task", help="catch, throw (or test-reach)")
    t.add_argument("--algo", default="td3", choices=["ddpg", "td3", "td3bc"], help="td3bc: TD3+BC (needs --bc)")
    t.add_argument("--steps", type=int, default=300_000, help="total env transitions")
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--envs", type=int, default=16, help="envs per env-server message")
    t.add_argument("--resume", action="store_true", help="continue from the latest checkpoint")
    t.add_argument("--run-dir", type=Path, default=None)
    t.add_argument("--checkpoint-every", type=int, default=20_000)
    t.add_argument("--log-every", type=int, default=2_000)
    t.add_argument("--bc", type=Path, default=None, help="reference dataset (.npz) to behaviour-clone first")
    t.add_argument("--bc-epochs", type=int, default=30)
    t.add_argument("--dagger", type=int, default=0, help="DAgger rounds after cloning (needs --bc)")
    t.add_argument("--dagger-episodes", type=int, default=600)
    t.add_argument("--dagger-epochs", type=int, default=6)
    t.add_argument(
        "--bc-release-weight", type=float, default=1.0, help="throw: weight of the release step in the imitation loss"
    )
    t.add_argument("--config", default="{}", help="env config JSON object")
    t.add_argument("--noise-start", type=float, default=None, help="exploration σ at the start")
    t.add_argument("--noise-end", type=float, default=None, help="exploration σ after the decay")
    t.add_argument("--noise-episodes", type=int, default=None, help="episodes over which σ decays")
    t.add_argument("--gradient-steps", type=int, default=None, help="updates per vectorised step")
    t.add_argument("--learning-starts", type=int, default=None)
    t.add_argument("--actor-freeze", type=int, default=None, help="updates before the actor moves (after --bc)")
    t.add_argument("--no-export", action="store_true")
    t.add_argument("--export-dir", type=Path, default=None)
    t.add_argument("--no-progress", action="store_true")
    t.add_argument("--minutes", type=float, default=None, help="wall-clock budget; stop and export when spent")
    t.add_argument("--td3bc-alpha", type=float, default=None, help="TD3+BC λ: weight of the normalised Q term (2.5)")
    t.add_argument("--actor-lr", type=float, default=None, help="actor learning rate")
    t.add_argument("--critic-lr", type=float, default=None, help="critic learning rate")
    t.add_argument("--target-noise", type=float, default=None, help="TD3 target policy smoothing σ (0.2)")
    t.add_argument("--target-noise-clip", type=float, default=None, help="TD3 target noise clip (0.5)")
    t.add_argument(
        "--relative-release-weight",
        type=float,
        default=0.0,
        help="throw: extra reward −K·relative release velocity error",
    )
    t.add_argument(
        "--bc-replay-labels", action="store_true", help="td3bc: BC term also on reference labels of replay states"
    )
    t.add_argument(
        "--init-from", type=Path, default=None, help="start from a saved model (a run's warmstart/model.zip)"
    )

    e = sub.add_parser("export", help="export a run's latest checkpoint to ONNX + metadata")
    e.add_argument("run_dir", type=Path)
    e.add_argument("--export-dir", type=Path, default=None)
    e.add_argument("--warmstart", action="store_true", help="export the behaviour-cloned actor from before RL")

    pl = sub.add_parser("plot", help="redraw the learning curves of a task")
    pl.add_argument("task")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        if args.command == "train":
            from .train import TrainArgs, train

            try:
                config = json.loads(args.config)
            except json.JSONDecodeError as err:
                print(f"cascade_train: --config is not valid JSON: {err}", file=sys.stderr)
                return 2
            if args.steps <= 0 or args.envs <= 0:
                print("cascade_train: --steps and --envs must be positive", file=sys.stderr)
                return 2
            summary = train(
                TrainArgs(
                    task=args.task,
                    algo=args.algo,
                    steps=args.steps,
                    seed=args.seed,
                    num_envs=args.envs,
                    resume=args.resume,
                    run_dir=args.run_dir,
                    checkpoint_every=args.checkpoint_every,
                    log_every=args.log_every,
                    bc_dataset=args.bc,
                    bc_epochs=args.bc_epochs,
                    dagger_rounds=args.dagger,
                    dagger_episodes=args.dagger_episodes,
                    dagger_epochs=args.dagger_epochs,
                    bc_release_weight=args.bc_release_weight,
                    env_config=config,
                    hp_overrides={
                        "noise_start": args.noise_start,
                        "noise_end": args.noise_end,
                        "noise_decay_episodes": args.noise_episodes,
                        "gradient_steps": args.gradient_steps,
                        "learning_starts": args.learning_starts,
                        "actor_freeze_updates": args.actor_freeze,
                        "td3bc_alpha": args.td3bc_alpha,
                        "actor_lr": args.actor_lr,
                        "critic_lr": args.critic_lr,
                        "target_policy_noise": args.target_noise,
                        "target_noise_clip": args.target_noise_clip,
                    },
                    export=not args.no_export,
                    export_dir=args.export_dir,
                    progress=not args.no_progress,
                    minutes=args.minutes,
                    init_from=args.init_from,
                    relative_release_weight=args.relative_release_weight,
                    bc_replay_labels=args.bc_replay_labels,
                )
            )
            print(json.dumps(summary, default=str))
        elif args.command == "export":
            from .export import export_run

            print(json.dumps(export_run(args.run_dir, args.export_dir, warmstart=args.warmstart)))
        elif args.command == "plot":
            from .paths import RUNS_DIR
            from .plot import plot_learning_curves

            print(plot_learning_curves(args.task, RUNS_DIR))
        return 0
    except (EnvServerDied, EnvServerError, SpecMismatch, FileNotFoundError, ValueError) as err:
        print(f"cascade_train: {err}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
