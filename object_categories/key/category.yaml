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
shape_training: {warp_prior: registration, w_warp: 20}   # chosen by a settings sweep: docs/correspondence/README.md
