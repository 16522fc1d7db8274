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
synthesis:   # over the paper's loss weights; `dexfg synth --paper-weights` leaves them out
  hands: {schunk_svh: {anchor: 5}}
  why: >-
    The Schunk SVH only: with the paper's anchor weight 1 its fingertips press the camera onto the
    table and the un-opposed thumb cannot hold it from below, so it is lost in the lift; anchor 5
    keeps the demonstration's side contacts. On all 36 training instances (180 grasps, SR) the SVH
    goes 0.744 -> 0.839 (lost in the lift 44 -> 22); on instances 0-5 (30 grasps) 0.50 -> 0.80,
    where Allegro goes 0.93 -> 0.77, so Allegro keeps the paper's (docs/evaluation/failures.md).
shape_training: {warp_prior: registration, w_warp: 20, steps: 3000}   # chosen by a settings sweep: docs/correspondence/README.md
