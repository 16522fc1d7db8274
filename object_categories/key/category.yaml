# flat pin-tumbler key: superellipse bow with a ring hole, shoulder, bitted blade with grooves; canonical frame: blade towards +x, flat in xy
schema_version: 1
name: key
description: 'flat pin-tumbler key: superellipse bow with a ring hole, shoulder, bitted blade with grooves'
source: procedural (dexfg_framework/objects/generators/key.py)
mass: {kg: 0.0101, source: "YCB 039_key (the padlock's key), 10.1 g (Calli et al. 2015, object table, as in dm_robotics ycb_object.py)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: shoulder, mid blade width and thickness
  up: [0, 0, 1]
  functional: [1, 0, 0]
symmetry_axis: null
generator: {name: key, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [blade_tip, shoulder_top, bow_end, hole_edge, bow_top_face_center]
regions: [bow, blade]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
synthesis:   # over the paper's loss weights; `dexfg synth --paper-weights` leaves them out
  weights: {anchor: 5}
  why: >-
    The lateral pinch: the thumb's pad presses the key's bow against the index finger's side, a
    side contact the paper's anchor alignment (L_A) asks for. With its weight 1 the contact terms
    win and the key is held by fingertips that let it turn out in the lift; anchor 5 keeps the
    side contact. Chosen on training instances 0-5 (30 grasps a hand, SR): Schunk SVH 0.20 -> 0.83,
    Allegro 0.90 -> 1.00; on all 36 training instances the SVH 0.17 -> 0.79
    (docs/evaluation/failures.md).
shape_training: {warp_prior: registration, w_warp: 20}   # chosen by a settings sweep: docs/correspondence/README.md
