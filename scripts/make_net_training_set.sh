#!/usr/bin/env bash
# The DexFG-Net training set: `dexfg synth` on the training instances of every category (the
# category's split.test instances are never used), one resumable dataset per (hand, category).
#   bash scripts/make_net_training_set.sh OUT HAND [HAND ...]
# Settings through the environment: INSTANCES (default "0 1 2 3 4 5 6 7"), SEEDS (8), GRASPS (4),
# STEPS (150), THREADS (1), CATEGORIES (all ten built-in).
set -euo pipefail
out=${1:?usage: make_net_training_set.sh OUT HAND [HAND ...]}; shift
instances=${INSTANCES:-0 1 2 3 4 5 6 7}
categories=${CATEGORIES:-mug knife hammer pen key scissors spray_bottle camera flashlight phone}
here=$(cd "$(dirname "$0")/.." && pwd)
dexfg=${DEXFG:-$here/.venv/bin/dexfg}
for hand in "$@"; do
  for category in $categories; do
    # shellcheck disable=SC2086
    "$dexfg" synth --hand "$hand" --category "$category" --instances $instances \
      --seeds "${SEEDS:-8}" --grasps "${GRASPS:-4}" --steps "${STEPS:-150}" --threads "${THREADS:-1}" \
      --out "$out/$hand/$category"
  done
done
