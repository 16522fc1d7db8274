#!/usr/bin/env bash
# Create a virtual environment (if missing) and install DexFG into it, editable, with its test extras.
#
#   bash scripts/setup_env.sh            # .venv, the exact versions of requirements/lock.txt
#   bash scripts/setup_env.sh --latest   # .venv-latest, the newest versions pyproject.toml's ranges allow
#
# DEXFG_VENV=PATH picks the environment's folder (.ci/run uses a fresh temporary one).
# torch is installed first from an exact pin (default: the CPU wheel torch==2.13.0) and is not in
# the lock, so neither mode ever pulls a multi-GB CUDA build; on a GPU machine set
# DEXFG_TORCH="torch==2.13.0" (or another spec, e.g. with --index-url) to choose the build you want.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=locked
if [ "${1:-}" = "--latest" ]; then
  mode=latest
  shift
fi
if [ $# -gt 0 ]; then
  echo "setup_env.sh: unknown argument '$1' (usage: setup_env.sh [--latest])" >&2
  exit 2
fi
PY=${PYTHON:-python3}
TORCH_SPEC=${DEXFG_TORCH:-torch==2.13.0}
if [ "$mode" = latest ]; then
  VENV=${DEXFG_VENV:-.venv-latest}
else
  VENV=${DEXFG_VENV:-.venv}
fi
if [ ! -x "$VENV/bin/python" ]; then
  "$PY" -m venv "$VENV"
fi
PIP=("$VENV/bin/python" -m pip install -q --disable-pip-version-check)
if [ "$mode" = locked ] && ! grep -q "with Python $("$VENV/bin/python" -c 'import sys; print("%d.%d" % sys.version_info[:2])')\." requirements/lock.txt; then
  echo "setup_env.sh: warning: requirements/lock.txt was made with another Python ($(grep -o 'Python [0-9.]*' requirements/lock.txt));" \
       "if pip cannot satisfy it here, use PYTHON=python3.11 or 'bash scripts/test.sh --latest'" >&2
fi
"${PIP[@]}" "$TORCH_SPEC"
if [ "$mode" = latest ]; then
  # keep the torch build just installed; everything else moves to the newest release in range
  "${PIP[@]}" --upgrade --upgrade-strategy eager -e ".[test]" "$TORCH_SPEC"
else
  "${PIP[@]}" -c requirements/lock.txt -e ".[test]"
fi
echo "setup_env.sh: $mode install in $VENV: $("$VENV/bin/python" -c \
  'from dexfg_framework.versions import versions_line; print(versions_line())')"
