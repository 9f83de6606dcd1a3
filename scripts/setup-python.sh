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
  # torch comes with its CUDA libraries from the package index: the venv takes about 6.2 GiB.
  need_kib=$((6500 * 1024))
  free_kib=$(df -Pk training | awk 'NR == 2 { print $4 }')
  if [ -n "$free_kib" ] && [ "$free_kib" -lt "$need_kib" ]; then
    echo "setup-python: training/.venv needs about 6.5 GiB of disk (torch and its CUDA libraries);" \
      "the disk holding $(pwd)/training has $((free_kib / 1024 / 1024)) GiB free. Free some space and run again." >&2
    exit 1
  fi
  training/.venv/bin/python -m pip install -q --upgrade pip
  # dev (pytest, ruff) and sweep (Ray Tune) are what the tests need; training alone needs neither.
  training/.venv/bin/python -m pip install -q -e 'training[dev,sweep]'
  touch "$stamp"
fi
