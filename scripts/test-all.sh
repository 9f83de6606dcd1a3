#!/usr/bin/env bash
# The one test command (README): installs what the tests need, then runs every test.
# Node modules, the Python venv (training/.venv), Debian's Chromium if missing; then lint, format,
# type checks (eslint, prettier, tsc; ruff for Python), vitest unit/property tests, pytest, and the browser tests.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n== %s ==\n' "$*" >&2; }

step "node modules"
if [ -f package-lock.json ]; then npm ci --no-audit --no-fund; else npm install --no-audit --no-fund; fi

step "python venv (training/.venv)"
bash scripts/setup-python.sh

step "chromium"
if ! command -v chromium >/dev/null 2>&1 && [ ! -x /usr/bin/chromium ]; then
  if [ "$(id -u)" = "0" ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  else
    sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  fi
fi

step "lint, format, types"
npx eslint .
npx prettier --check .
npm run -s typecheck
training/.venv/bin/ruff check training
training/.venv/bin/ruff format --check training

step "env spec is current"
npm run -s cli -- spec --check

step "vitest: unit and property tests"
npx vitest run --project unit

step "pytest: training package"
training/.venv/bin/python -m pytest -q training/tests

step "build (vite) for the browser tests"
npx vite build >/dev/null

step "vitest: browser tests (Chromium)"
npx vitest run --project browser
