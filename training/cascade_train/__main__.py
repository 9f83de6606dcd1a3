"""Command line: `python -m cascade_train train|export|plot ...` (`--help` after each).

`train` is the imitation-era trainer (behaviour cloning, DAgger, TD3+BC, and TD3/DDPG with the
thesis's settings) that made the shipped policies; reinforcement learning from the reward alone is
`python -m cascade_train.rl`. Each command's options come from one dataclass (tyro).
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from pathlib import Path

import tyro

from .env_server import EnvServerDied, EnvServerError, one_line
from .spec import SpecMismatch

USAGE = "usage: python -m cascade_train train|export|plot [--help] ..."


@dataclass(frozen=True)
class ExportArgs:
    run_dir: tyro.conf.Positional[Path]
    """the run whose latest checkpoint is exported"""
    export_dir: Path | None = None
    """where the ONNX model and metadata go (default policies/ for catch/throw)"""
    warmstart: bool = False
    """export the behaviour-cloned actor from before RL"""


@dataclass(frozen=True)
class PlotArgs:
    task: tyro.conf.Positional[str]
    """redraw the learning curves of this task's runs"""
    rl: bool = False
    """the RL runs' validation curves (curve.csv of rl-<task>-* runs) instead of charts.csv"""
    runs: Path | None = None
    """the folder holding the runs (default training/runs; e.g. a sweep's folder)"""
    out: Path | None = None
    """the PNG to write (default docs/learning-curve[-rl]-<task>.png for training/runs)"""


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] not in ("train", "export", "plot"):
        print(USAGE, file=sys.stderr)
        return 2
    command, rest = argv[0], argv[1:]
    prog = f"python -m cascade_train {command}"
    try:
        if command == "train":
            from .train import train
            from .train_args import TrainArgs

            print(json.dumps(train(tyro.cli(TrainArgs, args=rest, prog=prog)), default=str))
        elif command == "export":
            from .export import export_run

            a = tyro.cli(ExportArgs, args=rest, prog=prog)
            print(json.dumps(export_run(a.run_dir, a.export_dir, warmstart=a.warmstart)))
        else:
            from .paths import RUNS_DIR
            from .plot import plot_learning_curves, plot_rl_curves

            a = tyro.cli(PlotArgs, args=rest, prog=prog)
            plot = plot_rl_curves if a.rl else plot_learning_curves
            print(plot(a.task, a.runs or RUNS_DIR, a.out))
        return 0
    except (EnvServerDied, EnvServerError, SpecMismatch, FileNotFoundError, ValueError) as err:
        print(f"cascade_train: {one_line(err)}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
