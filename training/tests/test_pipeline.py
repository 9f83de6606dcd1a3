"""The one-command training pipeline: its stages, its refusal without a throw, its metadata."""

import json

from cascade_train import pipeline
from cascade_train.paths import REPO_ROOT


def test_catch_stages_run_the_director_beside_the_given_throw(tmp_path):
    throw_dir = tmp_path / "throws"
    stages, export_dir = pipeline.catch_stages(REPO_ROOT / "training/runs/p", throw_dir)
    names = [s.name for s in stages]
    assert names[0] == "reference dataset" and names[-1] == "director DAgger, round 2"
    # The throw is copied next to the catch before each director dataset that runs them together.
    for i, s in enumerate(stages):
        if s.name.startswith("director dataset"):
            policies = s.argv[s.argv.index("--policies") + 1]
            assert stages[i - 1].argv[0] == "cp" and stages[i - 1].argv[-1].rstrip("/") == policies
            assert all(a.startswith(str(throw_dir)) for a in stages[i - 1].argv[1:-1])
    assert "--wind-max" in stages[names.index("director dataset, round 2 (wind)")].argv
    # Paths inside the repository are written relative to it, so the commands can be re-run.
    assert stages[0].argv[-1] == "training/runs/p/data/catch-ref.bin"
    assert export_dir == REPO_ROOT / "training/runs/p/director-r2/export"


def test_catch_without_a_throw_is_refused(tmp_path, capsys):
    assert pipeline.main(["catch", "--throw-dir", str(tmp_path), "--out", str(tmp_path / "o")]) == 2
    assert "no throw.onnx" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_dry_run_lists_the_stages_and_runs_nothing(tmp_path, capsys):
    assert pipeline.main(["throw", "--out", str(tmp_path / "o"), "--dry-run"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split(":")[0] for line in lines] == [
        "1. reference dataset",
        "2. behaviour cloning + DAgger",
        "3. export",
    ]
    assert not (tmp_path / "o").exists()


def test_record_pipeline_sums_the_stages_into_training_seconds(tmp_path):
    (tmp_path / "throw.json").write_text(json.dumps({"trainingSeconds": 12.0, "trainingSecondsNote": "old", "x": 1}))
    done = [{"name": "a", "seconds": 10.25, "command": "a"}, {"name": "b", "seconds": 5.5, "command": "b"}]
    meta = pipeline.record_pipeline(tmp_path, "throw", "python -m cascade_train.pipeline throw", done)
    saved = json.loads((tmp_path / "throw.json").read_text())
    assert saved == meta
    assert saved["trainingSeconds"] == 15.8 and "trainingSecondsNote" not in saved and saved["x"] == 1
    assert saved["pipeline"]["stages"] == done
    assert saved["reproduce"] == "bash scripts/setup-python.sh && python -m cascade_train.pipeline throw"


def test_a_refit_counts_the_seconds_of_what_it_refits_and_chains_the_commands(tmp_path):
    def policy(name, meta):
        (tmp_path / name).mkdir()
        (tmp_path / name / f"{meta['role']}.json").write_text(json.dumps(meta))
        return tmp_path / name / f"{meta['role']}.json"

    throw = policy("t", {"role": "throw", "pipeline": {"command": "pipe throw", "seconds": 100.0}})
    catch = policy(
        "c",
        {"role": "catch", "pipeline": {"command": "pipe catch", "seconds": 200.0, "chain": "pipe throw && pipe catch"}},
    )
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "throw.json").write_text("{}")
    done = [{"name": "director", "seconds": 40.0, "command": "d"}]
    meta = pipeline.record_pipeline(
        tmp_path / "out", "throw", "pipe throw-director", done, [throw, catch], refits=throw
    )
    assert meta["trainingSeconds"] == 140.0 and meta["pipeline"]["seconds"] == 40.0
    assert meta["reproduce"] == "bash scripts/setup-python.sh && pipe throw && pipe catch && pipe throw-director"


def test_throw_director_without_its_inputs_is_refused(tmp_path, capsys):
    assert (
        pipeline.main(
            ["throw-director", "--base", str(tmp_path), "--catch-dir", str(tmp_path), "--out", str(tmp_path / "o")]
        )
        == 2
    )
    assert "is missing" in capsys.readouterr().err
