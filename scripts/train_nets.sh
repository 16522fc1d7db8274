#!/usr/bin/env bash
# Train the shipped DexFG-Net weights of a hand on the training set of make_net_training_set.sh:
#   bash scripts/train_nets.sh DATA HAND [SAMPLER_STEPS] [REFINE_STEPS]
# writes hand_descriptions/HAND/nets/{sampler,refine}.safetensors (seed 0, 1 torch thread; the
# command, settings, data and time are recorded in each file: `dexfg nets list`).
set -euo pipefail
data=${1:?usage: train_nets.sh DATA HAND [SAMPLER_STEPS] [REFINE_STEPS]}
hand=${2:?usage: train_nets.sh DATA HAND [SAMPLER_STEPS] [REFINE_STEPS]}
here=$(cd "$(dirname "$0")/.." && pwd)
dexfg=${DEXFG:-$here/.venv/bin/dexfg}
out=$here/hand_descriptions/$hand/nets
kind=${KIND:-both}
if [ "$kind" != refine ]; then
  "$dexfg" train sampler --hand "$hand" --dataset "$data/$hand"/* --steps "${3:-1000}" --seed 0 --threads 1 \
    --out "$out/sampler.safetensors" --force
fi
if [ "$kind" != sampler ]; then
  "$dexfg" train refine --hand "$hand" --dataset "$data/$hand"/* --steps "${4:-400}" --seed 0 --threads 1 \
    --out "$out/refine.safetensors" --force
fi
