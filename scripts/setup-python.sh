#!/usr/bin/env bash
# Creates training/.venv with the pinned training package (torch, stable-baselines3, onnx, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null 2>&1 || PY=python3
if [ ! -x training/.venv/bin/python ]; then
  "$PY" -m venv training/.venv
fi
stamp=training/.venv/.installed-$(sha1sum training/pyproject.toml | cut -c1-12)
if [ ! -f "$stamp" ]; then
  training/.venv/bin/python -m pip install -q --upgrade pip
  # dev (pytest, ruff) and sweep (Ray Tune) are what the tests need; training alone needs neither.
  training/.venv/bin/python -m pip install -q -e 'training[dev,sweep]'
  touch "$stamp"
fi
