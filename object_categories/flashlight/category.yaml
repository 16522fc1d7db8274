# handheld LED torch: barrel, wider head with recessed lens on +x, tail cap, push switch on +z; canonical frame: lens at +x, switch on +z
schema_version: 1
name: flashlight
description: 'handheld LED torch: barrel, wider head with recessed lens on +x, tail cap, push switch on +z'
source: procedural (dexfg_framework/objects/generators/flashlight.py)
mass: {kg: 0.087, source: "a handheld flashlight, 87 g, measured (Robo-Touch/PoseIt dataset README)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: middle of the length, on the axis
  up: [0, 0, 1]
  functional: [1, 0, 0]
symmetry_axis: null
generator: {name: flashlight, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [lens_center, tail_center, switch_top, head_rim_top, head_rim_bottom, barrel_mid_bottom]
regions: [head, barrel, switch, tail]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
shape_training: {warp_prior: registration, w_warp: 20}   # chosen by a settings sweep: docs/correspondence/README.md
