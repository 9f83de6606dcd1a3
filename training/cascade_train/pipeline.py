"""The whole training of a shipped policy as one timed command, from nothing but the repository:

  python -m cascade_train.pipeline throw [--out DIR] [--install]
  python -m cascade_train.pipeline catch [--out DIR] [--throw-dir DIR] [--install]

throw: the reference controller's dataset, then behaviour cloning + DAgger with the release step
weighted ×20 in the loss (bc.sample_weights; no RL update).
catch: the same for the catch, then two rounds of DAgger on the director's own juggling: the
learned catch and the throw in `--throw-dir` (default: policies/) juggle period-6 patterns, the
reference labels what the catch saw; round 2 adds wind (docs/training.md).

Each stage runs as its own process; its wall clock is printed and recorded. The exported
<role>.json gets `trainingSeconds` = the sum of all stages (the issue-4 budget is 45 minutes),
a `pipeline` record (stage names, commands, seconds) and `reproduce` = this command. `--install`
copies the result into policies/. `--dry-run` prints the stages without running them.
"""

from __future__ import annotations

import argparse
import json
import shlex
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from .metadata import policy_files as metadata_files
from .metadata import write_metadata
from .paths import POLICIES_DIR, REPO_ROOT, RUNS_DIR, rel

PY = "training/.venv/bin/python"


@dataclass
class Stage:
    name: str
    argv: list[str]

    @property
    def command(self) -> str:
        return shlex.join(self.argv)


def policy_files(role: str, folder: str) -> list[str]:
    """The three files of an exported policy (ONNX, metadata, golden vectors) in `folder`."""
    return [f"{folder}/{f}" for f in metadata_files(role)]


def clone_stages(
    role: str,
    o: str,
    run: str,
    export_dir: str,
    *,
    noise: str,
    seed: str,
    bc_epochs: str,
    dagger: str,
    dagger_epochs: str,
    extra: tuple[str, ...] = (),
) -> list[Stage]:
    """The reference's dataset, behaviour cloning + DAgger of it, and the export of that clone."""
    data = f"{o}/data/{role}-ref.bin"
    return [
        Stage(
            "reference dataset",
            [
                "npx",
                "tsx",
                "src/server/referenceDataset.ts",
                "--env",
                role,
                "--episodes",
                "3000",
                "--seed",
                "100",
                "--noise",
                noise,
                "--out",
                data,
            ],
        ),
        Stage(
            "behaviour cloning + DAgger",
            [
                PY,
                "-m",
                "cascade_train",
                "train",
                role,
                "--algo",
                "td3",
                "--steps",
                "16",
                "--seed",
                seed,
                "--envs",
                "16",
                "--bc",
                data,
                "--bc-epochs",
                bc_epochs,
                "--dagger",
                dagger,
                "--dagger-episodes",
                "400",
                "--dagger-epochs",
                dagger_epochs,
                *extra,
                "--run-dir",
                run,
                "--no-export",
                "--no-progress",
            ],
        ),
        Stage("export", [PY, "-m", "cascade_train", "export", run, "--warmstart", "--export-dir", export_dir]),
    ]


def throw_stages(out: Path) -> tuple[list[Stage], Path]:
    o = rel(out)
    stages = clone_stages(
        "throw",
        o,
        f"{o}/throw-bc",
        f"{o}/export",
        noise="0.03",
        seed="2",
        bc_epochs="30",
        dagger="5",
        dagger_epochs="8",
        extra=("--bc-release-weight", "20"),
    )
    return stages, out / "export"


def catch_stages(out: Path, throw_dir: Path) -> tuple[list[Stage], Path]:
    o = rel(out)
    t = rel(throw_dir)
    warm, r1, r2 = f"{o}/catch-bc", f"{o}/director-r1", f"{o}/director-r2"
    copy_throw = lambda dest: Stage(  # noqa: E731  (the director runs the catch beside this throw)
        f"throw beside it ({t})", ["cp", *policy_files("throw", t), dest]
    )
    director = lambda seed, policies, dest, *extra: [  # noqa: E731
        "npx",
        "tsx",
        "src/server/directorDataset.ts",
        "--out-catch",
        dest,
        "--patterns",
        "300",
        "--seconds",
        "10",
        "--seed",
        str(seed),
        "--policies",
        policies,
        *extra,
    ]
    stages = clone_stages(
        "catch", o, warm, f"{warm}/export", noise="0.1", seed="1", bc_epochs="15", dagger="3", dagger_epochs="5"
    ) + [
        copy_throw(f"{warm}/export/"),
        Stage("director dataset, round 1", director(1, f"{warm}/export", f"{o}/data/director-catch-r1.bin")),
        Stage(
            "director DAgger, round 1",
            [
                PY,
                "-m",
                "cascade_train.director_dagger",
                "catch",
                "--run",
                warm,
                "--ref",
                f"{o}/data/catch-ref.bin",
                "--director",
                f"{o}/data/director-catch-r1.bin",
                "--out-run",
                r1,
                "--export-dir",
                f"{r1}/export",
                "--base-metadata",
                f"{warm}/export/catch.json",
            ],
        ),
        copy_throw(f"{r1}/export/"),
        Stage(
            "director dataset, round 2 (wind)",
            director(2, f"{r1}/export", f"{o}/data/director-catch-r2.bin", "--wind-max", "4"),
        ),
        Stage(
            "director DAgger, round 2",
            [
                PY,
                "-m",
                "cascade_train.director_dagger",
                "catch",
                "--run",
                r1,
                "--ref",
                f"{o}/data/catch-ref.bin",
                "--director",
                f"{o}/data/director-catch-r1.bin",
                f"{o}/data/director-catch-r2.bin",
                "--epochs",
                "2",
                "--lr",
                "2e-4",
                "--dagger",
                "1",
                "--dagger-episodes",
                "400",
                "--dagger-epochs",
                "2",
                "--out-run",
                r2,
                "--export-dir",
                f"{r2}/export",
                "--base-metadata",
                f"{r1}/export/catch.json",
            ],
        ),
    ]
    return stages, out / "director-r2" / "export"


def throw_director_stages(out: Path, base: Path, catch_dir: Path) -> tuple[list[Stage], Path]:
    """Refits the throw of the `throw` pipeline in `base` on the throws the director makes with it
    beside the catch in `catch_dir` (period-6 patterns, reference labels, release step ×20)."""
    o, b, c = rel(out), rel(base), rel(catch_dir)
    stages = [
        Stage(
            "the pair to juggle",
            [
                "bash",
                "-c",
                f"mkdir -p {shlex.quote(o + '/pair')} && "
                + shlex.join(["cp", *policy_files("throw", f"{b}/export"), *policy_files("catch", c), f"{o}/pair/"]),
            ],
        ),
        Stage(
            "director dataset",
            [
                "npx",
                "tsx",
                "src/server/directorDataset.ts",
                "--out-catch",
                f"{o}/data/director-catch.bin",
                "--out-throw",
                f"{o}/data/director-throw.bin",
                "--patterns",
                "300",
                "--seconds",
                "10",
                "--seed",
                "3",
                "--policies",
                f"{o}/pair",
            ],
        ),
        Stage(
            "director DAgger",
            [
                PY,
                "-m",
                "cascade_train.director_dagger",
                "throw",
                "--run",
                f"{b}/throw-bc",
                "--ref",
                f"{b}/data/throw-ref.bin",
                "--director",
                f"{o}/data/director-throw.bin",
                "--release-weight",
                "20",
                "--out-run",
                f"{o}/director",
                "--export-dir",
                f"{o}/export",
                "--base-metadata",
                f"{b}/export/throw.json",
            ],
        ),
    ]
    return stages, out / "export"


def made_by(meta_path: Path) -> tuple[str | None, float]:
    """The pipeline command that made the policy described by `meta_path`, and its seconds."""
    try:
        meta = json.loads(meta_path.read_text())
    except (OSError, ValueError):
        return None, 0.0
    p = meta.get("pipeline") or {}
    return p.get("chain") or p.get("command"), float(p.get("totalSeconds", p.get("seconds", 0.0)))


def record_pipeline(
    export_dir: Path, role: str, command: str, done: list[dict], before: list[Path] = (), refits: Path | None = None
) -> dict:
    """Writes trainingSeconds, the stage record and the reproduce command into <role>.json.

    `before`: metadata of the policies this pipeline started from (the throw beside a catch; the
    throw and catch of a director round); the commands that made them head the reproduce chain.
    `refits`: the one of them (in `before`) this pipeline goes on training; its seconds count in
    trainingSeconds."""
    meta_path = export_dir / f"{role}.json"
    meta = json.loads(meta_path.read_text())
    own = round(sum(s["seconds"] for s in done), 1)
    chain: list[str] = []
    refit_seconds = 0.0
    for path in before:
        cmd, seconds = made_by(path)
        if path == refits:
            refit_seconds = seconds
        for part in (cmd or "").split(" && "):
            if part and part not in chain:
                chain.append(part)
    total = round(own + refit_seconds, 1)
    meta["trainingSeconds"] = total
    meta.pop("trainingSecondsNote", None)
    full = " && ".join(chain + [command])
    meta["pipeline"] = {"command": command, "stages": done, "seconds": own, "totalSeconds": total, "chain": full}
    meta["reproduce"] = f"bash scripts/setup-python.sh && {full}"
    write_metadata(meta_path, meta)
    return meta


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cascade_train.pipeline", description=__doc__.split("\n\n")[0])
    p.add_argument("role", choices=["throw", "catch", "throw-director"])
    p.add_argument("--out", type=Path, default=None, help="work directory (default training/runs/pipeline-<role>)")
    p.add_argument("--throw-dir", type=Path, default=POLICIES_DIR, help="catch: the throw the director runs beside it")
    p.add_argument(
        "--catch-dir", type=Path, default=POLICIES_DIR, help="throw-director: the catch the director runs beside it"
    )
    p.add_argument(
        "--base",
        type=Path,
        default=RUNS_DIR / "pipeline-throw",
        help="throw-director: the throw pipeline's work directory",
    )
    p.add_argument("--install", action="store_true", help="copy the exported policy into policies/")
    p.add_argument("--dry-run", action="store_true", help="print the stages, run nothing")
    args = p.parse_args(argv)
    out = (args.out or RUNS_DIR / f"pipeline-{args.role}").resolve()
    role = "throw" if args.role == "throw-director" else args.role
    before: list[Path] = []
    refits = None
    extra: list[str] = []
    if args.role == "throw":
        stages, export_dir = throw_stages(out)
    elif args.role == "catch":
        if not (args.throw_dir / "throw.onnx").exists():
            print(
                f"pipeline: no throw.onnx in {args.throw_dir} (--throw-dir): the director needs a throw",
                file=sys.stderr,
            )
            return 2
        stages, export_dir = catch_stages(out, args.throw_dir)
        before = [args.throw_dir / "throw.json"]
        if args.throw_dir != POLICIES_DIR:
            extra = ["--throw-dir", rel(args.throw_dir)]
    else:
        for need in (
            args.base / "export" / "throw.onnx",
            args.base / "throw-bc" / "warmstart" / "model.zip",
            args.catch_dir / "catch.onnx",
        ):
            if not need.exists():
                print(
                    f"pipeline: {rel(need)} is missing: throw-director refits the `throw` pipeline's output (--base) "
                    f"juggled beside a catch (--catch-dir)",
                    file=sys.stderr,
                )
                return 2
        stages, export_dir = throw_director_stages(out, args.base, args.catch_dir)
        before = [args.base / "export" / "throw.json", args.catch_dir / "catch.json"]
        refits = args.base / "export" / "throw.json"
        extra = (["--catch-dir", rel(args.catch_dir)] if args.catch_dir != POLICIES_DIR else []) + (
            ["--base", rel(args.base)] if args.base != RUNS_DIR / "pipeline-throw" else []
        )
    command = shlex.join(
        ["training/.venv/bin/python", "-m", "cascade_train.pipeline", args.role]
        + ([] if args.out is None else ["--out", rel(out)])
        + extra
        + (["--install"] if args.install else [])
    )
    if args.dry_run:
        for i, s in enumerate(stages, 1):
            print(f"{i}. {s.name}: {s.command}")
        return 0
    (out / "data").mkdir(parents=True, exist_ok=True)
    done: list[dict] = []
    for i, s in enumerate(stages, 1):
        print(f"[{i}/{len(stages)}] {s.name}", flush=True)
        start = time.monotonic()
        code = subprocess.call(s.argv, cwd=REPO_ROOT)
        seconds = round(time.monotonic() - start, 1)
        if code != 0:
            print(
                f"pipeline: stage {i} ({s.name}) failed with exit code {code} after {seconds} s:\n  {s.command}",
                file=sys.stderr,
            )
            return 1
        done.append({"name": s.name, "seconds": seconds, "command": s.command})
        print(f"[{i}/{len(stages)}] {s.name}: {seconds} s (total {sum(d['seconds'] for d in done):.1f} s)", flush=True)
    meta = record_pipeline(export_dir, role, command, done, before, refits)
    print(f"pipeline: {role} trained in {meta['trainingSeconds']} s; exported to {rel(export_dir)}")
    if args.install:
        for f in policy_files(role, str(export_dir)):
            shutil.copy(f, POLICIES_DIR)
        print(f"pipeline: installed into {rel(POLICIES_DIR)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
