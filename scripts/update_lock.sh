#!/usr/bin/env bash
# Refresh requirements/lock.txt: install the newest versions pyproject.toml's ranges allow into a
# fresh temporary venv and freeze them (torch excluded: setup_env.sh pins it on its own), holding
# back what requirements/hold.txt names (each hold with its reason).
# Then run `bash scripts/test.sh` (the new lock) and commit the lock only if the suite passes.
#
#   bash scripts/update_lock.sh [-c EXTRA_CONSTRAINTS.txt]   # e.g. to hold one package back
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
TORCH_SPEC=${DEXFG_TORCH:-torch==2.13.0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$PY" -m venv "$tmp/venv"
PIP=("$tmp/venv/bin/python" -m pip install -q --disable-pip-version-check)
"${PIP[@]}" "$TORCH_SPEC"
"${PIP[@]}" -c requirements/hold.txt "$@" -e ".[test]"
{
  echo "# Exact versions every install gets: pip constraints for scripts/setup_env.sh. Committed only"
  echo "# after \`bash scripts/test.sh\` passed with them."
  echo "# Made by scripts/update_lock.sh on $(date -u +%Y-%m-%d) with $("$tmp/venv/bin/python" --version)," \
       "$(uname -m); torch is pinned by setup_env.sh."
  "$tmp/venv/bin/python" -m pip freeze --exclude-editable --disable-pip-version-check \
    | grep -v -E '^(torch|nvidia-|triton)[=_-]' | LC_ALL=C sort -f
} > requirements/lock.txt.tmp
mv requirements/lock.txt.tmp requirements/lock.txt
echo "update_lock.sh: wrote requirements/lock.txt ($(grep -vc '^#' requirements/lock.txt) packages)"
