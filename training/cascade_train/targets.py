"""Issue 11's juggler targets for a candidate policy pair, in one command.

`python -m cascade_train.targets DIR` runs every check that decides whether a trained pair may
replace `policies/`: the env errors of both policies on fresh seeds, the 15 target patterns and
`3 4 5 6 --each 15`, the wind figures against the shipped pair's, the issue's tempo grid, the
app's whole tempo range (for information) and the whole 1095-pattern sweep. Each check is one
`npm run -s cli -- ...` command (printed with its result, so any figure can be re-run alone);
they run `--workers` at a time. It prints one table, writes it as JSON with `--out`, and exits 0
when every target is met, 1 when one is not (or a check failed to run), 2 on bad arguments.
"""

from __future__ import annotations

import json
import shlex
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

import tyro

from .paths import POLICIES_DIR, REPO_ROOT, rel

# The issue-5 list: the patterns every shipped pair juggles for 60 s without a drop.
TARGET_PATTERNS = ("3", "4", "5", "6", "7", "441", "531", "51", "423", "5551", "633", "744", "53", "71", "97531")
# The wind figures (pattern, m/s²): a candidate must drop no more than the shipped pair in each.
WIND_CASES = (("3", 10), ("3", -10), ("3", 9), ("3", -9), ("5", 3), ("5", -3), ("7", 2), ("7", -2))
# The tempo grids: common 3-5-ball patterns at each hand period x dwell ratio, 30 s per cell.
GRID_PATTERNS = ("3", "4", "5", "441", "531", "633", "744")
ISSUE_GRID = ("0.35,0.45,0.55,0.65,0.8", "0.4,0.55,0.7,0.85")  # the issue's grid: >= 95 % target
APP_GRID = ("0.3,0.4,0.5,0.6,0.7,0.8,0.9,1.0", "0.3,0.45,0.6,0.75,0.9")  # the app's sliders
SWEEP_CHUNKS = 30  # the sweep as this many interleaved slices (--sweep-every/--sweep-offset)
EVAL_EPISODES, EVAL_SEED = 2000, 31337
# Verdicts that say the pair could not be judged at all (its files, not its juggling).
UNUSABLE = ("no-policy",)
CATCH_SUCCESS_MIN, THROW_ERROR_MAX, ISSUE_GRID_MIN, SWEEP_MIN = 0.99, 0.03, 0.95, 0.99


@dataclass(frozen=True)
class TargetArgs:
    policies: tyro.conf.Positional[Path]
    """the candidate pair: a folder with catch.onnx/.json and throw.onnx/.json"""
    baseline: Path = POLICIES_DIR
    """the pair whose wind figures the candidate must match (the shipped one)"""
    workers: int = 2
    """checks run at once (one core each)"""
    skip_sweep: bool = False
    """leave out the 1095-pattern sweep (about 8 minutes with two workers)"""
    out: Path | None = None
    """write the table as JSON here"""


@dataclass
class Job:
    """One CLI command and its parsed JSON lines."""

    key: str
    argv: list[str]
    lines: list[dict] = field(default_factory=list)
    error: str | None = None
    seconds: float = 0.0

    @property
    def command(self) -> str:
        return "npm run -s cli -- " + " ".join(shlex.quote(a) for a in self.argv)


def plan(a: TargetArgs) -> list[Job]:
    """Every command the targets need, the slow ones first so that the workers stay busy."""
    d, b = rel(a.policies), rel(a.baseline)
    juggle = ["juggle", "--noise", "0", "--json"]
    jobs = []
    if not a.skip_sweep:
        for k in range(SWEEP_CHUNKS):
            sweep = ["--sweep-max-throw", "9", "--sweep-max-period", "5", "--sweep-every", str(SWEEP_CHUNKS)]
            jobs.append(
                Job(f"sweep/{k}", juggle + sweep + ["--sweep-offset", str(k), "--seconds", "60", "--policies", d])
            )
    for name, (periods, dwells) in (("app-grid", APP_GRID), ("issue-grid", ISSUE_GRID)):
        grid = ["--grid-periods", periods, "--grid-dwells", dwells, "--seconds", "30"]
        jobs.append(Job(name, juggle + list(GRID_PATTERNS) + grid + ["--policies", d]))
    for task in ("catch", "throw"):
        ev = ["evaluate", task, "--policy-dir", d, "--episodes", str(EVAL_EPISODES), "--seed", str(EVAL_SEED)]
        jobs.append(Job(f"evaluate/{task}", ev + ["--json"]))
    for p in TARGET_PATTERNS:
        jobs.append(Job(f"pattern/{p}", juggle + ["--seconds", "60", "--policies", d, p]))
    jobs.append(Job("each15", juggle + ["3", "4", "5", "6", "--each", "15", "--policies", d]))
    for who, folder in (("candidate", d), ("baseline", b)):
        for p, w in WIND_CASES:
            jobs.append(
                Job(f"wind/{who}/{p}/{w}", juggle + [p, "--wind", str(w), "--seconds", "60", "--policies", folder])
            )
    return jobs


def run_job(job: Job) -> Job:
    start = time.monotonic()
    tsx = REPO_ROOT / "node_modules" / ".bin" / "tsx"
    proc = subprocess.run(
        [str(tsx), "src/cli/main.ts", *job.argv], cwd=REPO_ROOT, capture_output=True, text=True, check=False
    )
    job.seconds = round(time.monotonic() - start, 1)
    # Exit 1 is a verdict (a drop), not a failure: the JSON says what happened. 2 is bad usage.
    if proc.returncode not in (0, 1):
        last = (proc.stderr.strip().splitlines() or [f"exit code {proc.returncode}"])[-1]
        job.error = f"`{job.command}` failed: {last}"
        return job
    try:
        job.lines = [json.loads(line) for line in proc.stdout.splitlines() if line.strip()]
    except json.JSONDecodeError as err:
        job.error = f"`{job.command}` printed a line that is not JSON: {err}"
        return job
    if not job.lines:
        last = (proc.stderr.strip().splitlines() or ["no output"])[-1]
        job.error = f"`{job.command}` printed nothing: {last}"
    unusable = [r for r in job.lines if r.get("verdict") in UNUSABLE]
    if unusable:
        job.error = f"`{job.command}`: {unusable[0]['verdict']}: {' '.join(unusable[0].get('reasons', []))[-300:]}"
    return job


def sustained(result: dict) -> bool:
    """The CLI's own rule (sustainedAsAsked, src/control/verdictRun.ts): sustained, and no policy
    handed over to the reference controller on the way."""
    return result["verdict"] == "sustained" and not result.get("policyNotices")


@dataclass
class Row:
    target: str
    goal: str
    value: str
    met: bool | None  # None: for information, no target
    command: str


def summarise(jobs: dict[str, Job]) -> list[Row]:
    """The table, from the finished jobs (their last JSON line is each command's result)."""
    rows: list[Row] = []

    def last(key: str) -> dict:
        return jobs[key].lines[-1]

    c = last("evaluate/catch")
    rows.append(
        Row(
            f"catch success ({EVAL_EPISODES} episodes, seed {EVAL_SEED})",
            f">= {CATCH_SUCCESS_MIN}",
            f"{c['successRate']:.4f}",
            c["successRate"] >= CATCH_SUCCESS_MIN,
            jobs["evaluate/catch"].command,
        )
    )
    t = last("evaluate/throw")
    rel_err, aimed = t["relativeVelocityError"]["mean"], t["aimedVelocityError"]["mean"]
    rows.append(
        Row(
            "throw mean relative velocity error",
            f"<= {THROW_ERROR_MAX}",
            f"{rel_err:.4f} (aimed {aimed:.4f})",
            rel_err <= THROW_ERROR_MAX,
            jobs["evaluate/throw"].command,
        )
    )
    dropped = [p for p in TARGET_PATTERNS if not sustained(last(f"pattern/{p}"))]
    rows.append(
        Row(
            "the 15 target patterns, 60 s each",
            "no drop",
            f"{len(TARGET_PATTERNS) - len(dropped)} of {len(TARGET_PATTERNS)}"
            + (f" (drop: {' '.join(dropped)})" if dropped else ""),
            not dropped,
            jobs["pattern/3"].command.rsplit(" ", 1)[0] + " PATTERN",
        )
    )
    e = last("each15")
    rows.append(Row("3 4 5 6 --each 15", "no drop", f"{e['drops']} drops", sustained(e), jobs["each15"].command))
    for p, w in WIND_CASES:
        cand, base = last(f"wind/candidate/{p}/{w}"), last(f"wind/baseline/{p}/{w}")
        rows.append(
            Row(
                f"wind {p} at {w:+d} m/s^2",
                f"<= baseline ({base['drops']} drops)",
                f"{cand['drops']} drops" + (" (a policy was replaced)" if cand.get("policyNotices") else ""),
                cand["drops"] <= base["drops"] and not cand.get("policyNotices"),
                jobs[f"wind/candidate/{p}/{w}"].command,
            )
        )
    for key, goal in (("issue-grid", ISSUE_GRID_MIN), ("app-grid", None)):
        g = last(key)["grid"]
        n, ok = g["withinReach"], g["sustainedWithinReach"]
        label = "issue tempo grid (within reach)" if goal else "app tempo range (within reach)"
        rows.append(
            Row(
                label,
                f">= {goal:.0%}" if goal else "(information)",
                f"{ok} of {n} ({ok / max(n, 1):.1%})",
                ok / max(n, 1) >= goal if goal else None,
                jobs[key].command,
            )
        )
    # Each slice ends with the CLI's summary of it ({"sweep": ...}): its count is the one judged.
    slices = [last(k)["sweep"] for k in jobs if k.startswith("sweep/")]
    if slices:
        n, ok = sum(x["patterns"] for x in slices), sum(x["sustained"] for x in slices)
        failed = [f["pattern"] for x in slices for f in x["failures"]]
        rows.append(
            Row(
                "the sweep (max throw 9, period <= 5, 60 s)",
                f">= {SWEEP_MIN:.0%}",
                f"{ok} of {n} ({ok / max(n, 1):.2%})"
                + (f"; not sustained: {' '.join(failed[:12])}{' ...' if len(failed) > 12 else ''}" if failed else ""),
                ok / max(n, 1) >= SWEEP_MIN,
                jobs["sweep/0"].command.replace("--sweep-offset 0", "--sweep-offset K"),
            )
        )
    return rows


def check_folder(p: Path) -> str | None:
    for role in ("catch", "throw"):
        for ext in ("onnx", "json"):
            if not (p / f"{role}.{ext}").is_file():
                return f"targets: {p / f'{role}.{ext}'} is missing (a policy folder has catch and throw .onnx/.json)"
    return None


def main(argv: list[str] | None = None) -> int:
    a = tyro.cli(TargetArgs, args=argv, prog="python -m cascade_train.targets")
    for p in (a.policies, a.baseline):
        problem = check_folder(p)
        if problem:
            print(problem, file=sys.stderr)
            return 2
    if a.workers < 1:
        print("targets: --workers must be at least 1", file=sys.stderr)
        return 2
    jobs = plan(a)
    start = time.monotonic()
    print(f"targets: {len(jobs)} commands on {rel(a.policies)}, {a.workers} at a time", file=sys.stderr, flush=True)
    done: dict[str, Job] = {}
    with ThreadPoolExecutor(max_workers=a.workers) as pool:
        futures = [pool.submit(run_job, j) for j in jobs]
        for i, fut in enumerate(as_completed(futures), 1):
            job = fut.result()
            if job.error:  # a pair that cannot be judged: say why now, not after every other check
                for f in futures:
                    f.cancel()
                print(f"targets: {job.error}", file=sys.stderr)
                return 1
            done[job.key] = job
            print(
                f"[{i}/{len(jobs)}, {time.monotonic() - start:.0f} s] {job.key}: {job.seconds} s",
                file=sys.stderr,
                flush=True,
            )
    rows = summarise(done)
    width = max(len(r.target) for r in rows)
    for r in rows:
        mark = {True: "met", False: "NOT MET", None: ""}[r.met]
        print(f"{r.target:<{width}}  {r.value}  [{r.goal}] {mark}")
    print("\neach figure alone:")
    for r in rows:
        print(f"  {r.target}: {r.command}")
    missed = [r for r in rows if r.met is False]
    print(f"targets: {'all met' if not missed else f'{len(missed)} not met'} in {time.monotonic() - start:.0f} s")
    if a.out:
        table = {
            "policies": rel(a.policies),
            "baseline": rel(a.baseline),
            "rows": [r.__dict__ for r in rows],
            "allMet": not missed,
        }
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(json.dumps(table, indent=1) + "\n")
    return 0 if not missed else 1


if __name__ == "__main__":
    sys.exit(main())
