#!/usr/bin/env bash
# Set everything up on a fresh machine and run the main job on built-in defaults: functional grasp
# synthesis of the Shadow hand on the first three mugs (demonstration -> contact diffusion -> mapping
# -> optimisation -> MuJoCo refinement), written to out/shadow_mug/ with a picture per grasp.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup_env.sh
mkdir -p out
.venv/bin/dexfg hands list
.venv/bin/dexfg synth --hand shadow --category mug --objects 3 --render --out out/shadow_mug
.venv/bin/dexfg dataset show out/shadow_mug
