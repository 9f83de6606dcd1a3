"""DAgger on the juggler: refits a shipped behaviour-cloned policy on the states the *director*
visits with the learned policies in the loop (src/server/directorDataset.ts labels them with the
reference controller), together with its original reference data, then runs the usual env DAgger
rounds (bc.dagger) so the env's own distribution is not forgotten, and exports it.

Why: the env episodes start from sampled arm states; in the juggler the catch starts where the
learned throw left the arm and the throw where the learned catch left it. Patterns with `11` or
fast throws beside 1s reach states the envs rarely give (docs/RESULTS.md, "Juggling").

  python -m cascade_train.director_dagger catch --run training/runs/catch-td3-s1 \
      --ref training/runs/data/catch-ref.bin --director training/runs/data/director-catch-r1.bin \
      --out-run training/runs/catch-director-r1 [--export-dir policies]
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import torch as th

from .algorithms import ALGORITHMS
from .bc import dagger, fit_actor, load_dataset, read_header_and_floats, sample_weights
from .export import export_model, machine_description
from .paths import POLICIES_DIR
from .spec import committed_entry

LABELS_FORMAT = "cascade-labels-dataset/1"


def load_labels(path: Path) -> tuple[np.ndarray, np.ndarray, dict]:
    """Reads a labels dataset: a JSON header line, then float32 obs and reference_action arrays."""
    header, floats = read_header_and_floats(path)
    if header.get("format") != LABELS_FORMAT:
        raise ValueError(f"{path}: format {header.get('format')!r}, expected {LABELS_FORMAT!r}")
    n, d, a = header["rows"], header["obsSize"], header["actionSize"]
    if floats.size != n * (d + a):
        raise ValueError(f"{path}: {floats.size} floats after the header, expected {n * (d + a)} for {n} rows")
    return floats[: n * d].reshape(n, d).copy(), floats[n * d :].reshape(n, a).copy(), header


DIRECTOR_PHRASE = "DAgger on the director's own juggling (learned policies in the loop, reference labels)"


def director_algorithm(base: str, rounds: int) -> str:
    """The base algorithm's text with "then N round(s) of DAgger on the director's juggling"."""
    head = base.split("; then ")[0] if DIRECTOR_PHRASE in base else base
    return f"{head}; then {rounds} round{'s' if rounds > 1 else ''} of {DIRECTOR_PHRASE}"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cascade_train.director_dagger", description=__doc__.split("\n\n")[0])
    p.add_argument("role", choices=["catch", "throw"])
    p.add_argument("--run", type=Path, required=True, help="run whose warmstart/model.zip is refitted")
    p.add_argument("--ref", type=Path, required=True, help="its reference dataset (.bin)")
    p.add_argument("--director", type=Path, nargs="+", required=True, help="labels datasets from directorDataset.ts")
    p.add_argument("--epochs", type=int, default=4, help="epochs on reference + director data first")
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--dagger", type=int, default=2, help="env DAgger rounds after that")
    p.add_argument("--dagger-episodes", type=int, default=400)
    p.add_argument("--dagger-epochs", type=int, default=3)
    p.add_argument("--seed", type=int, default=5)
    p.add_argument(
        "--release-weight",
        type=float,
        default=1.0,
        help="throw: weight of the release step in the loss (bc.sample_weights)",
    )
    p.add_argument("--out-run", type=Path, required=True)
    p.add_argument("--export-dir", type=Path, default=POLICIES_DIR)
    p.add_argument(
        "--base-metadata",
        type=Path,
        default=None,
        help="metadata of the policy being refitted (default policies/<role>.json)",
    )
    args = p.parse_args(argv)

    th.set_num_threads(1)  # the machine's other core runs the env server (and other work)
    th.manual_seed(args.seed)
    started = time.time()
    base_meta_path = args.base_metadata or (POLICIES_DIR / f"{args.role}.json")
    base_meta = json.loads(base_meta_path.read_text())
    summary_in = json.loads((args.run / "summary.json").read_text())
    model = ALGORITHMS[summary_in["algo"]].load(args.run / "warmstart" / "model.zip", device="cpu")

    ref = load_dataset(args.ref)
    obs, labels = [ref["obs"]], [ref["reference_action"]]
    director_headers = []
    for path in args.director:
        o, a, h = load_labels(path)
        if h["role"] != args.role or o.shape[1] != ref["obs"].shape[1]:
            raise ValueError(f"{path}: a {h['role']} dataset of {o.shape[1]} observations, not {args.role}")
        obs.append(o)
        labels.append(a)
        director_headers.append(
            {
                k: h[k]
                for k in ("rows", "patterns", "period", "seed", "sustained", "drops", "wallSeconds", "command")
                if k in h
            }
        )
    obs_all, labels_all = np.concatenate(obs), np.concatenate(labels)
    print(
        f"director_dagger: {ref['obs'].shape[0]} reference rows + "
        f"{obs_all.shape[0] - ref['obs'].shape[0]} director rows",
        flush=True,
    )
    mse = fit_actor(
        model.actor,
        obs_all,
        labels_all,
        epochs=args.epochs,
        lr=args.lr,
        seed=args.seed,
        weights=sample_weights(args.role, obs_all, args.release_weight),
    )
    print(f"director_dagger: fitted, held-out action MSE {mse:.6f}", flush=True)
    rounds = (
        dagger(
            model,
            args.role,
            obs_all,
            labels_all,
            rounds=args.dagger,
            episodes=args.dagger_episodes,
            epochs=args.dagger_epochs,
            seed=args.seed,
            release_weight=args.release_weight,
        )
        if args.dagger > 0
        else []
    )
    model.actor_target.load_state_dict(model.actor.state_dict())
    seconds = round(time.time() - started, 1)

    (args.out_run / "warmstart").mkdir(parents=True, exist_ok=True)
    model.save(args.out_run / "warmstart" / "model.zip")
    collect_seconds = sum(h.get("wallSeconds", 0.0) for h in director_headers)
    command = "training/.venv/bin/python -m cascade_train.director_dagger " + " ".join(
        shlex.quote(a) for a in (argv if argv is not None else sys.argv[1:])
    )
    record = {
        "from": str(base_meta_path),
        "fromRun": str(args.run),
        "directorDatasets": director_headers,
        "referenceRows": int(ref["obs"].shape[0]),
        "directorRows": int(obs_all.shape[0] - ref["obs"].shape[0]),
        "epochs": args.epochs,
        "learningRate": args.lr,
        "heldOutActionMse": round(mse, 6),
        **({"releaseStepWeight": args.release_weight} if args.release_weight != 1.0 else {}),
        "dagger": rounds,
        "seconds": seconds,
        "collectSeconds": collect_seconds,
        "command": command,
    }
    (args.out_run / "summary.json").write_text(
        json.dumps({**summary_in, "directorDagger": record}, indent=2, default=str) + "\n"
    )
    keep = ("hyperparameters", "seed", "steps", "episodes", "rlUpdates", "behaviourCloning", "warmStart")
    previous = base_meta.get("directorDagger") or []
    meta = {
        **{k: base_meta[k] for k in keep if k in base_meta},
        "algorithm": director_algorithm(base_meta["algorithm"], len(previous) + 1),
        "exportedFrom": "director-dagger",
        "trainingSeconds": round(float(base_meta.get("trainingSeconds", 0.0)) + seconds + collect_seconds, 1),
        "directorDagger": list(previous) + [record],
        "machine": machine_description(),
        "reproduce": " && ".join(
            [base_meta["reproduce"]]
            + [h["command"] for h in director_headers if h["command"] not in base_meta["reproduce"]]
            + [command]
        ),
    }
    # The golden vectors come from states the policy really sees (export draws them from a replay
    # buffer; this refit has none, so it gets the rows it was fitted on).
    model.replay_buffer = SimpleNamespace(
        buffer_size=obs_all.shape[0], full=True, pos=0, observations=obs_all[:, None, :]
    )
    print(json.dumps(export_model(model, committed_entry(args.role), args.role, args.export_dir, meta)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
