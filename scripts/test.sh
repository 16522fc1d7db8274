#!/usr/bin/env bash
# Set everything up on a fresh machine, type-check the package (mypy) and run the test suite (slow
# tests excluded; see pyproject).
#
#   bash scripts/test.sh [PYTEST ARGS]            # the locked install (.venv): what CI runs
#   bash scripts/test.sh --latest [PYTEST ARGS]   # the newest versions in range (.venv-latest):
#                                                 # an upstream break shows up here first
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--latest" ]; then
  shift
  export DEXFG_VENV=${DEXFG_VENV:-.venv-latest}
  export DEXFG_INSTALL=latest
  bash scripts/setup_env.sh --latest
else
  export DEXFG_VENV=${DEXFG_VENV:-.venv}
  export DEXFG_INSTALL=locked
  bash scripts/setup_env.sh
fi
# the static checker first (settings: [tool.mypy] in pyproject.toml), then the tests
"$DEXFG_VENV/bin/python" -m mypy
"$DEXFG_VENV/bin/python" -m pytest -q --durations=25 "$@"  # the slowest tests listed: the suite must stay under 15 min
