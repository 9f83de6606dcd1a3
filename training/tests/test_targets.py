"""The shipping check of a candidate pair: its plan, its table, its bad input, and the CLI's JSON
that the table reads (tiny versions of each kind of command, on the committed pair)."""

import json
from pathlib import Path

from cascade_train import targets
from cascade_train.paths import POLICIES_DIR


def test_plan_has_every_check_once():
    jobs = targets.plan(targets.TargetArgs(policies=POLICIES_DIR))
    keys = [j.key for j in jobs]
    assert len(keys) == len(set(keys))
    assert sum(k.startswith("sweep/") for k in keys) == targets.SWEEP_CHUNKS
    assert {f"pattern/{p}" for p in targets.TARGET_PATTERNS} <= set(keys)
    assert sum(k.startswith("wind/baseline/") for k in keys) == len(targets.WIND_CASES)
    assert {"evaluate/catch", "evaluate/throw", "each15", "issue-grid", "app-grid"} <= set(keys)
    no_sweep = targets.plan(targets.TargetArgs(policies=POLICIES_DIR, skip_sweep=True))
    assert not any(j.key.startswith("sweep/") for j in no_sweep)


def fake_results(drops_7_wind: int = 0, sweep_failures: int = 0) -> dict[str, targets.Job]:
    """Finished jobs as the CLI would print them: a pair that meets everything but what is asked."""
    jobs = {j.key: j for j in targets.plan(targets.TargetArgs(policies=POLICIES_DIR))}
    for key, job in jobs.items():
        if key == "evaluate/catch":
            job.lines = [{"successRate": 0.995}]
        elif key == "evaluate/throw":
            job.lines = [{"relativeVelocityError": {"mean": 0.022}, "aimedVelocityError": {"mean": 0.012}}]
        elif key.endswith("grid"):
            job.lines = [{"grid": {"withinReach": 140, "sustainedWithinReach": 135}}]
        elif key.startswith("sweep/"):
            k = int(key.split("/")[1])
            job.lines = [{"patterns": [f"p{k}-{i}"], "verdict": "sustained"} for i in range(36)]
            failures = []
            if k < sweep_failures:
                job.lines[0]["verdict"] = "dropped"
                failures = [{"pattern": f"p{k}-0", "verdict": "dropped", "reason": ""}]
            job.lines.append({"sweep": {"patterns": 36, "sustained": 36 - len(failures), "failures": failures}})
        elif key == "wind/candidate/7/2":
            job.lines = [{"drops": drops_7_wind, "verdict": "dropped" if drops_7_wind else "sustained"}]
        else:
            job.lines = [{"drops": 0, "verdict": "sustained"}]
    return jobs


def test_table_marks_each_target():
    rows = targets.summarise(fake_results())
    assert all(r.met in (True, None) for r in rows), [r for r in rows if r.met is False]
    assert [r.target for r in rows if r.met is None] == ["app tempo range (within reach)"]
    assert any(r.value.startswith("1080 of 1080") for r in rows)

    rows = targets.summarise(fake_results(drops_7_wind=3, sweep_failures=12))
    missed = {r.target: r.value for r in rows if r.met is False}
    assert missed == {
        "wind 7 at +2 m/s^2": "3 drops",
        "the sweep (max throw 9, period <= 5, 60 s)": missed["the sweep (max throw 9, period <= 5, 60 s)"],
    }
    assert missed["the sweep (max throw 9, period <= 5, 60 s)"].startswith("1068 of 1080 (98.89%)")


def test_missing_policy_file_is_one_line(tmp_path: Path, capsys):
    (tmp_path / "catch.onnx").write_bytes(b"")
    assert targets.main([str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "catch.json is missing" in err[0]


def test_the_cli_prints_what_the_table_reads():
    d = targets.rel(POLICIES_DIR)
    tiny = {
        "evaluate/catch": ["evaluate", "catch", "--policy-dir", d, "--episodes", "4", "--json"],
        "evaluate/throw": ["evaluate", "throw", "--policy-dir", d, "--episodes", "4", "--json"],
        "pattern/3": ["juggle", "--noise", "0", "--json", "--seconds", "2", "--policies", d, "3"],
        "each15": ["juggle", "--noise", "0", "--json", "3", "4", "--each", "1", "--policies", d],
        "wind/candidate/3/-2": ["juggle", "--noise", "0", "--json", "3", "--wind", "-2", "--seconds", "2"],
        "issue-grid": ["juggle", "--noise", "0", "--json", "3", "--grid-periods", "0.5", "--grid-dwells", "0.7"]
        + ["--seconds", "2", "--policies", d],
        "sweep/0": ["juggle", "--noise", "0", "--json", "--sweep-max-throw", "3", "--sweep-max-period", "2"]
        + ["--sweep-every", "2", "--sweep-offset", "0", "--seconds", "2", "--policies", d],
    }
    out = {k: targets.run_job(targets.Job(k, argv)) for k, argv in tiny.items()}
    assert all(j.error is None for j in out.values()), [j.error for j in out.values()]
    assert 0 <= out["evaluate/catch"].lines[-1]["successRate"] <= 1
    throw = out["evaluate/throw"].lines[-1]
    assert throw["relativeVelocityError"]["mean"] >= 0 and throw["aimedVelocityError"]["mean"] >= 0
    for k in ("pattern/3", "each15", "wind/candidate/3/-2"):
        assert out[k].lines[-1]["drops"] == 0, k
    grid = out["issue-grid"].lines[-1]["grid"]
    assert grid["withinReach"] == 1 and grid["sustainedWithinReach"] == 1
    patterns = [r for r in out["sweep/0"].lines if "sweep" not in r]
    assert patterns and all(r["verdict"] == "sustained" and r["patterns"] for r in patterns)
    summary = out["sweep/0"].lines[-1]["sweep"]
    assert summary["patterns"] == len(patterns) == summary["sustained"] and summary["failures"] == []
    for k in ("pattern/3", "each15"):
        assert targets.sustained(out[k].lines[-1]), k


def test_a_pair_that_cannot_be_used_is_an_error_not_a_drop(tmp_path: Path):
    for f in POLICIES_DIR.iterdir():
        (tmp_path / f.name).write_bytes(f.read_bytes())
    meta = json.loads((tmp_path / "catch.json").read_text())
    meta["envSpecHash"] = "0" * 64
    (tmp_path / "catch.json").write_text(json.dumps(meta))
    job = targets.run_job(
        targets.Job(
            "pattern/3", ["juggle", "--noise", "0", "--json", "--seconds", "2", "--policies", str(tmp_path), "3"]
        )
    )
    assert job.error is not None and "no-policy" in job.error and "env spec" in job.error


def test_a_policy_handed_to_the_reference_is_not_sustained():
    assert targets.sustained({"drops": 0, "verdict": "sustained", "policyNotices": []})
    replaced = {"drops": 0, "verdict": "sustained", "policyNotices": ["the throw policy was replaced"]}
    assert not targets.sustained(replaced)
    assert not targets.sustained({"drops": 2, "verdict": "dropped"})
