# kitchen knife (paring to chef's): tapered blade with a curved belly, optional bolster, handle; canonical frame: tip +x, spine +z, edge -z
schema_version: 1
name: knife
description: 'kitchen knife (paring to chef''s): tapered blade with a curved belly, optional bolster, handle'
source: procedural (dexfg_framework/objects/generators/knife.py)
mass: {kg: 0.031, source: "YCB 032_knife, 31 g (Calli et al. 2015, object table, as in dm_robotics ycb_object.py)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: blade/handle junction, half height
  up: [0, 0, 1]
  functional: [1, 0, 0]
symmetry_axis: null
generator: {name: knife, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [blade_tip, heel, spine_base, edge_mid, handle_end, handle_top_mid]
regions: [blade, handle, spine]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
shape_training: {warp_prior: registration, w_warp: 20}   # chosen by a settings sweep: docs/correspondence/README.md
