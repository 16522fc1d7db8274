# claw hammer: oval handle, head with a round striking face (+z) and a curved split claw (-z); canonical frame: head at +x, face +z, claw -z
schema_version: 1
name: hammer
description: 'claw hammer: oval handle, head with a round striking face (+z) and a curved split claw (-z)'
source: procedural (dexfg_framework/objects/generators/hammer.py)
mass: {kg: 0.665, source: "YCB 048_hammer, 665 g (Calli et al. 2015, object table, as in dm_robotics ycb_object.py)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: butt of the handle, on its axis
  up: [0, 0, 1]
  functional: [1, 0, 0]
symmetry_axis: null
generator: {name: hammer, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [butt_center, grip_top, handle_neck, face_center, head_top, claw_tip]
regions: [handle, grip, head, face, claw]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
