"""CI smoke version of the pipeline: a few hundred training steps, resume, export, parity."""

import json
import shlex

import numpy as np
import onnx
import onnxruntime as ort
import tyro

from cascade_train.train import train
from cascade_train.train_args import TrainArgs


def test_train_resume_export_parity(tmp_path):
    run_dir = tmp_path / "test-reach-td3-s0"
    base = dict(task="test-reach", algo="td3", seed=0, num_envs=8, run_dir=run_dir, progress=False)
    base.update(log_every=100, checkpoint_every=200)
    first = train(TrainArgs(steps=400, export=False, **base))
    assert first["steps"] >= 400
    assert (run_dir / "checkpoint" / "model.zip").exists()
    rows = (run_dir / "charts.csv").read_text().splitlines()
    assert rows[0].startswith("step,episodes,wall_seconds,episode_reward,success_rate")

    # Resume continues from the checkpoint (steps add up, episode count carries over).
    second = train(TrainArgs(steps=800, resume=True, export_dir=tmp_path / "out", **base))
    assert second["steps"] >= 800 and second["episodes"] >= first["episodes"]
    assert len((run_dir / "charts.csv").read_text().splitlines()) > len(rows)
    assert (tmp_path / "learning-curve-test-reach.png").stat().st_size > 1000

    out = tmp_path / "out"
    model = onnx.load(str(out / "test-reach.onnx"))
    assert [i.name for i in model.graph.input] == ["obs"]
    assert [o.name for o in model.graph.output] == ["action"]
    assert model.graph.input[0].type.tensor_type.shape.dim[0].dim_param == "batch"
    assert model.opset_import[0].version == 17

    golden = json.loads((out / "test-reach.golden.json").read_text())
    obs = np.asarray(golden["obs"], np.float32)
    want = np.asarray(golden["action"], np.float32)
    got = ort.InferenceSession(str(out / "test-reach.onnx")).run(["action"], {"obs": obs})[0]
    assert np.max(np.abs(got - want)) <= 1e-5
    assert np.all(np.abs(got) <= 1)

    meta = json.loads((out / "test-reach.json").read_text())
    for key in ("envSpecHash", "algorithm", "hyperparameters", "steps", "trainingSeconds", "machine", "reproduce"):
        assert key in meta, key
    assert meta["hyperparameters"]["gamma"] == 0.95
    # The reproduce line is derived from the run's TrainArgs: only what differs from the defaults
    # (and none of the run's own bookkeeping: run dir, export dir, progress, resume).
    assert meta["reproduce"].endswith("python -m cascade_train train test-reach --steps 800 --envs 8")
    argv = shlex.split(meta["reproduce"].split(" && ")[-1])[4:]
    again = tyro.cli(TrainArgs, args=argv)
    assert (again.task, again.algo, again.steps, again.num_envs, again.seed) == ("test-reach", "td3", 800, 8, 0)
