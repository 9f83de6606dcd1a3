"""The env spec: the committed policies/env-spec.json entry of an env, checked against the live server.

Spaces for training are built from the committed spec; a server whose spec hash differs (the TS env
changed and the spec was not regenerated) is refused with a message saying how to fix it.
"""

from __future__ import annotations

import json
import os
import sys
from typing import Any

import numpy as np
from gymnasium import spaces

from .paths import ENV_SPEC_PATH

# Envs that exist only to test the trainer: their spec comes from the server, not the file.
TEST_ENVS = {"test-reach"}


class SpecMismatch(RuntimeError):
    """The committed env spec and the running env disagree."""


def committed_entry(env: str) -> dict[str, Any]:
    """The env's entry in policies/env-spec.json, with the file's hash."""
    if not ENV_SPEC_PATH.exists():
        raise SpecMismatch(f"{ENV_SPEC_PATH} is missing: run `npm run -s cli -- spec` to generate it")
    data = json.loads(ENV_SPEC_PATH.read_text())
    envs = data.get("envs", data)
    if env not in envs:
        raise SpecMismatch(f"{ENV_SPEC_PATH} has no entry for env {env!r} (has: {sorted(envs)})")
    # One SHA-256 covers the whole file (both envs and the juggler def): policies record it.
    return {"name": env, "dtS": data.get("dtS"), **envs[env], "hash": envs[env].get("hash", data.get("sha256"))}


def resolve_entry(env: str, server_entry: dict[str, Any]) -> dict[str, Any]:
    """The spec entry to train against: the committed one, after checking the server agrees."""
    if env in TEST_ENVS:
        return server_entry
    if os.environ.get("CASCADE_ALLOW_STALE_SPEC") == "1":
        # Development only: train against the live env while its spec is still changing. The
        # policy records the live hash, so a stale policies/env-spec.json will refuse it later.
        print(f"cascade_train: CASCADE_ALLOW_STALE_SPEC=1: using the live {env} spec", file=sys.stderr)
        return server_entry
    entry = committed_entry(env)
    if entry.get("hash") != server_entry.get("hash"):
        raise SpecMismatch(
            f"env {env!r}: policies/env-spec.json has hash {entry.get('hash')}, the env server "
            f"{server_entry.get('hash')}; regenerate it with `npm run -s cli -- spec`"
        )
    return entry


def observation_space(entry: dict[str, Any]) -> spaces.Box:
    obs = entry["observation"]
    return spaces.Box(
        low=np.asarray(obs["low"], dtype=np.float32),
        high=np.asarray(obs["high"], dtype=np.float32),
        dtype=np.float32,
    )


def action_space(entry: dict[str, Any]) -> spaces.Box:
    act = entry["action"]
    return spaces.Box(
        low=np.asarray(act["low"], dtype=np.float32),
        high=np.asarray(act["high"], dtype=np.float32),
        dtype=np.float32,
    )
