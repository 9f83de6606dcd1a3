"""The Ray Tune sweep over the RL command: a tiny two-trial sweep on a local Ray, each trial its
own rl process with its own env servers, results gathered into one table."""

import csv

from cascade_train import sweep


def test_grid_and_commands():
    s = sweep.SweepSettings(task="catch", seeds=(0, 1), algos=("td3", "ddpg"), grid=("actor-lr=1e-4,3e-4",))
    grid = sweep.trials(s)
    assert len(grid) == 8
    assert grid[0] == {"seed": "0", "algo": "td3", "actor_lr": "1e-4"}
    argv = sweep.trial_command("catch", grid[0], sweep.Path("/tmp/x"), ("--steps", "1000"))
    assert argv[1:4] == ["-m", "cascade_train.rl", "catch"]
    assert argv[-6:] == ["--seed", "0", "--algo", "td3", "--actor-lr", "1e-4"]


def test_two_trial_sweep_on_local_ray(tmp_path, capsys):
    code = sweep.main(
        [
            "test-reach",
            "--seeds",
            "0",
            "1",
            "--algos",
            "td3",
            "--out",
            str(tmp_path),
            "--",
            "--steps",
            "3000",
            "--num-envs",
            "8",
            "--eval-every",
            "1000",
        ]
    )
    table = capsys.readouterr().out
    assert code == 0, table
    with (tmp_path / "results.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [r["trial"] for r in rows] == ["seed0-td3", "seed1-td3"]
    assert all(r["exit_code"] == "0" and float(r["rl_updates"]) > 0 for r in rows)
    assert all((tmp_path / f"rl-test-reach-{r['trial']}" / "export" / "test-reach.onnx").exists() for r in rows)
    assert "| seed0-td3 |" in table
