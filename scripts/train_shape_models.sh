#!/usr/bin/env bash
# Train the shape model of every built-in category with `dexfg train shape` on its defaults and
# write object_categories/<name>/weights/shape_model.safetensors (each file records the command,
# seed, steps and wall time that made it). Pass category names to train only those.
set -euo pipefail
cd "$(dirname "$0")/.."
DEXFG=${DEXFG:-.venv/bin/dexfg}
cats=("$@")
if [ ${#cats[@]} -eq 0 ]; then
  cats=(mug spray_bottle knife pen key camera phone flashlight hammer scissors)
fi
for c in "${cats[@]}"; do
  "$DEXFG" train shape --category "$c" --seed 0 --force
done
