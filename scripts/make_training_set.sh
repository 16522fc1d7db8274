#!/usr/bin/env bash
# The functional grasp training set (issue 14): `dexfg synth` on every category's training
# instances only (`--split train`: the held-out test instances are never used), 5 refined grasps
# per object, one resumable dataset per (hand, category) under OUT/HAND/CATEGORY, then `dexfg eval`
# on each (its evaluation.jsonl records every grasp's SR outcome, so training can filter) and one
# report over all of them (OUT/report.md: counts, SR, penetration, time per hand and category).
#
#   bash scripts/make_training_set.sh OUT [HAND ...]     # default hands: allegro schunk_svh shadow
#                                                          # hit_dlr_ii barrett parallel_gripper
# Settings through the environment: WORKERS (local worker processes, default 2), GRASPS (5),
# SEEDS (5), STEPS (200), CATEGORIES (all ten built-in), FREE_FINGER_WEIGHT (1), CLOSE_DEG (0) and
# CATEGORY_WEIGHTS (0). The last three keep the committed training set's settings (the paper's
# mapping, no closing step, the paper's loss weights for every category; `dexfg synth` defaults to
# 0.2, 30 and each category's own weights since), so that it resumes with the same config hash; a
# new set made with today's defaults: FREE_FINGER_WEIGHT=0.2 CLOSE_DEG=30 CATEGORY_WEIGHTS=1 and
# another OUT.
# Stop it at any time; run it again to resume.
set -euo pipefail
out=${1:?usage: make_training_set.sh OUT [HAND ...]}; shift
hands=${*:-allegro schunk_svh shadow hit_dlr_ii barrett parallel_gripper}
categories=${CATEGORIES:-mug knife hammer pen key scissors spray_bottle camera flashlight phone}
here=$(cd "$(dirname "$0")/.." && pwd)
dexfg=${DEXFG:-$here/.venv/bin/dexfg}
workers=${WORKERS:-2}
paper_weights=--paper-weights
[ "${CATEGORY_WEIGHTS:-0}" = 1 ] && paper_weights=
for hand in $hands; do
  for category in $categories; do
    "$dexfg" synth --hand "$hand" --category "$category" --split train --grasps "${GRASPS:-5}" \
      --seeds "${SEEDS:-5}" --steps "${STEPS:-200}" --free-finger-weight "${FREE_FINGER_WEIGHT:-1}" \
      --close-deg "${CLOSE_DEG:-0}" $paper_weights --threads 1 --executor local --workers "$workers" \
      --out "$out/$hand/$category"
    "$dexfg" eval "$out/$hand/$category" --workers "$workers" --threads 1 > /dev/null
  done
done
"$dexfg" eval "$out"/*/* --workers "$workers" --threads 1 --report "$out/report.md" --json > "$out/summary.json"
echo "make_training_set.sh: $out/report.md"
