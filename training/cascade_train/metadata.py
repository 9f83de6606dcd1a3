"""Policy metadata files (`<role>.json` beside `<role>.onnx`): the one place that writes them from
Python, and the install step that copies an export into policies/."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from .paths import POLICIES_DIR


def policy_files(role: str) -> list[str]:
    """The files one exported policy consists of."""
    return [f"{role}.onnx", f"{role}.json", f"{role}.golden.json"]


def read_metadata(path: Path) -> dict:
    return json.loads(Path(path).read_text())


def write_metadata(path: Path, meta: dict) -> None:
    """Writes a policy's metadata, written whole to a temporary file and renamed into place."""
    path = Path(path)
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(meta, indent=2) + "\n")
    tmp.replace(path)


def update_metadata(path: Path, **fields) -> dict:
    """Reads, updates and writes back a policy's metadata; returns the new content."""
    meta = {**read_metadata(path), **fields}
    write_metadata(path, meta)
    return meta


def install_policy(export_dir: Path, role: str, policies_dir: Path = POLICIES_DIR) -> list[Path]:
    """Copies an exported policy's files into policies/ (after checking they are all there)."""
    missing = [f for f in policy_files(role) if not (Path(export_dir) / f).exists()]
    if missing:
        raise FileNotFoundError(f"{export_dir} lacks {', '.join(missing)}: nothing installed")
    out = []
    for f in policy_files(role):
        shutil.copyfile(Path(export_dir) / f, policies_dir / f)
        out.append(policies_dir / f)
    return out


def restamp(path: Path, env_spec_hash: str, env_version: str, note: str) -> dict:
    """Moves a policy to a new env spec hash without retraining, for a spec change that leaves
    what the policy sees, does and is evaluated on unchanged (say why in `note`); the old hash
    and the note go into `envSpecHistory`. Re-run the evaluation afterwards."""
    meta = read_metadata(path)
    history = meta.get("envSpecHistory") or [
        {"envSpecHash": meta.get("envSpecHash"), "envVersion": meta.get("envVersion"), "note": "trained on this spec"}
    ]
    history.append({"envSpecHash": env_spec_hash, "envVersion": env_version, "note": note})
    return update_metadata(path, envSpecHash=env_spec_hash, envVersion=env_version, envSpecHistory=history)
