# tapered cup with a hollow and a D-shaped handle on +x; canonical frame: handle towards +x
schema_version: 1
name: mug
description: tapered cup with a hollow and a D-shaped handle on +x
source: procedural (dexfg_framework/objects/generators/mug.py)
mass: {kg: 0.118, source: "YCB 025_mug, 118 g (Calli et al. 2015, IEEE RAM, object table p. 43, as copied in google-deepmind/dm_robotics props/ycb_objects/ycb_object.py)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: centre of the base
  up: [0, 0, 1]
  functional: [1, 0, 0]
symmetry_axis: null
generator: {name: mug, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [base_center, rim_front, rim_back, rim_left, rim_right, handle_outer, handle_upper, handle_lower]
regions: [handle, body, rim]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
synthesis:   # over the paper's loss weights; `dexfg synth --paper-weights` leaves them out
  hands: {schunk_svh: {coverage: 30}}
  why: >-
    The Schunk SVH only: its index and middle fingers go through a handle opening of 12-26 mm with
    16-18 mm links, and with the paper's contact terms the refinement pushes the lost grasps
    further into the cup wall. The coverage term (each segment's mean distance to its whole
    demonstrated region) lifts it; how was not taken apart. On all 36 training instances (180 grasps, SR) the SVH
    goes 0.511 -> 0.639 (recall 0.44 -> 0.52, precision 0.43 both); on instances 0-5 (30 grasps)
    0.37 -> 0.80, where Allegro stays at 0.70, so Allegro keeps the paper's
    (docs/evaluation/failures.md).
