# ballpoint/marker pen: barrel (round or hexagonal), grip, front cone with the tip on +x, end cap, clip on +z; canonical frame: tip at +x, clip on +z
schema_version: 1
name: pen
description: 'ballpoint/marker pen: barrel (round or hexagonal), grip, front cone with the tip on +x, end cap, clip
  on +z'
source: procedural (dexfg_framework/objects/generators/pen.py)
mass: {kg: 0.0158, source: "YCB 040_large_marker, 15.8 g (Calli et al. 2015, object table, as in dm_robotics ycb_object.py)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: middle of the length, on the axis
  up: [0, 0, 1]
  functional: [1, 0, 0]
symmetry_axis: null
generator: {name: pen, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [tip, cap_end_center, clip_top, clip_base, grip_top, grip_bottom]
regions: [tip, grip, barrel, clip, cap_end]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
synthesis:   # over the paper's loss weights; `dexfg synth --paper-weights` leaves them out
  weights: {lambda3: 20}
  why: >-
    The tripod: with the paper's joint-consistency weight (lambda3 5) the contact terms pull the
    thumb out of its opposition and the fingers onto the pen's side, and the lift turns the pen out.
    lambda3 20 holds the mapped gesture. Chosen on training instances 0-5 (30 grasps a hand, SR):
    Schunk SVH 0.27 -> 0.90 (10: 0.40), Allegro 0.67 -> 0.90 (docs/evaluation/failures.md).
shape_training: {warp_prior: registration, w_warp: 20}   # chosen by a settings sweep: docs/correspondence/README.md
