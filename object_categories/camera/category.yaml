# compact / mirrorless camera: rounded body, front grip at +x, lens along -y, shutter and dial on top; canonical frame: lens towards +y, grip and shutter at +x
schema_version: 1
name: camera
description: 'compact / mirrorless camera: rounded body, front grip at +x, lens along -y, shutter and dial on top'
source: procedural (dexfg_framework/objects/generators/camera.py)
mass: {kg: 0.182, source: "Canon PowerShot SX620 HS compact camera, 182 g (dslrcamerasearch.com spec listing)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: centre of the base
  up: [0, 0, 1]
  functional: [0, 1, 0]
symmetry_axis: null
generator: {name: camera, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [shutter_top, lens_front_center, grip_front, base_center, top_left_corner]
regions: [shutter, grip, body, lens, top]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
shape_training: {warp_prior: registration, w_warp: 20, steps: 3000}   # chosen by a settings sweep: docs/correspondence/README.md
