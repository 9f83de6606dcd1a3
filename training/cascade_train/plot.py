"""Learning curves (the thesis's Fig. 8 and 9, for our runs): the deterministic actor's validation
figures of every RL run of a task on one plot, against env steps and wall clock, so seeds and
algorithms compare directly. Reads each run's curve.csv (written by cascade_train.rl)."""

from __future__ import annotations

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .paths import DOCS_DIR, RUNS_DIR  # noqa: E402
from .spec import TEST_ENVS  # noqa: E402


def save_figure(fig, out: Path) -> Path:
    """Lays out, writes (creating the folder) and closes a figure; returns its path."""
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def read_curve(path: Path) -> dict[str, list[float]]:
    cols: dict[str, list[float]] = {}
    with path.open() as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                cols.setdefault(k, []).append(float(v))
    return cols


# Per task: (curve.csv column, title, target line, log scale) of each panel row.
RL_METRICS = {
    "catch": [
        ("success", "validation success", 0.99, False),
        # catch-v3 runs only: how far the catches end outside the throw env's starts.
        ("handover_distance", "validation mean handover distance (src/env/handover.ts)", None, False),
    ],
    "throw": [
        ("aimed_velocity_error", "validation mean aimed release-velocity error", 0.03, True),
        ("relative_velocity_error", "validation mean relative release-velocity error", 0.03, True),
        ("position_error_m", "validation mean release position error (m)", None, True),
    ],
}


def rl_curve_name(task: str) -> str:
    """The file name of a task's RL curves (in docs/, or beside the runs they show)."""
    return f"learning-curve-rl-{task}.png"


def plot_rl_curves(task: str, runs_dir: Path, out: Path | None = None) -> Path:
    """The deterministic actor's validation metrics of every `rl-<task>-*` run (curve.csv), against
    env steps and against wall clock: solid the actor, dashed the average of its weights."""
    if out is None:
        official = task not in TEST_ENVS and runs_dir.resolve() == RUNS_DIR.resolve()
        out = (DOCS_DIR if official else runs_dir) / rl_curve_name(task)
    metrics = RL_METRICS.get(task, [("success", "validation success", None, False)])
    runs = sorted(p for p in runs_dir.glob(f"rl-{task}-*") if (p / "curve.csv").exists())
    fig, axes = plt.subplots(len(metrics), 2, figsize=(12, 4 * len(metrics)), squeeze=False)
    for row, (key, title, target, log) in enumerate(metrics):
        ax_steps, ax_wall = axes[row]
        for run in runs:
            c = read_curve(run / "curve.csv")
            if not c.get(key):
                continue
            label = run.name.removeprefix(f"rl-{task}-")
            steps, minutes = [x / 1000 for x in c["env_steps"]], [x / 60 for x in c["wall_seconds"]]
            (line,) = ax_steps.plot(steps, c[key], marker=".", ms=3, label=f"{label} actor")
            ax_wall.plot(minutes, c[key], marker=".", ms=3, color=line.get_color(), label=f"{label} actor")
            if c.get(f"average_{key}"):
                for ax, x in ((ax_steps, steps), (ax_wall, minutes)):
                    ax.plot(x, c[f"average_{key}"], ls="--", color=line.get_color(), label=f"{label} average")
        ax_steps.set(title=f"{task}: {title}", xlabel="env steps (thousands)", ylabel=key)
        ax_wall.set(title="the same against wall clock", xlabel="minutes (2-core machine)", ylabel=key)
        for ax in (ax_steps, ax_wall):
            ax.grid(alpha=0.3)
            if log:
                ax.set_yscale("log")
            if target is not None:
                ax.axhline(target, color="k", lw=0.8, ls="--")
            if runs:
                ax.legend(fontsize=6)
    return save_figure(fig, out)
