"""Command line: `python -m cascade_train plot TASK [--runs DIR] [--out PNG]`, and the index of the
package's commands (each is its own module, `--help` after each):

  python -m cascade_train.rl catch|throw ...   train a policy from the reward alone (TD3 or DDPG)
  python -m cascade_train.targets ...          judge a catch and throw pair on every juggler target
  python -m cascade_train.sweep catch|throw    a recipe's seeds (and a grid) on Ray Tune
  python -m cascade_train.baselines catch|throw  what hold-still, random and the reference score
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import tyro


@dataclass(frozen=True)
class PlotArgs:
    task: tyro.conf.Positional[str]
    """redraw the validation curves of this task's RL runs (curve.csv of rl-<task>-* runs)"""
    runs: Path | None = None
    """the folder holding the runs (default training/runs; e.g. a sweep's folder)"""
    out: Path | None = None
    """the PNG to write (default docs/learning-curve-rl-<task>.png for training/runs)"""


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] != "plot":
        print(__doc__, file=sys.stderr)
        return 2
    from .paths import RUNS_DIR
    from .plot import plot_rl_curves

    a = tyro.cli(PlotArgs, args=argv[1:], prog="python -m cascade_train plot")
    try:
        print(plot_rl_curves(a.task, a.runs or RUNS_DIR, a.out))
    except (FileNotFoundError, ValueError) as err:
        print(f"cascade_train plot: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
