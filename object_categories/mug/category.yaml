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
demos: [demos/use.demo.yaml, demos/wrap.demo.yaml]  # the first is the category's own; wrap: see synthesis.demos
weights: {shape_model: weights/shape_model.safetensors}
synthesis:   # over the paper's loss weights; `dexfg synth --paper-weights` leaves them out
  hands: {schunk_svh: {coverage: 30}}
  demos: {schunk_svh: demos/wrap.demo.yaml}   # `dexfg synth --demo use` for the drinking grasp
  why: >-
    The Schunk SVH grasps the mug's body (demos/wrap.demo.yaml), not through its handle: its index
    and middle links are 16-18 mm thick, as the demonstrator's, and the handles' openings 12-27 mm
    (mid-height, narrower above and below), and its thumb cannot press the handle's top as the
    demonstration's does (its opposition is coupled to the palm's cupping). Through the handle the
    SVH holds 0.639 of 180 grasps on the 36 training instances (coverage 30, which lifted it from
    0.511) and 0.50 on the test instances, the outcome flipping per instance with any change of the
    losses; with the wrap 0.822 on the same training instances (its thumb's tip inside the cup in
    28 of the 180). Allegro (objects x1.25) and Shadow keep the drinking grasp
    (docs/evaluation/failures.md).
