# trigger spray bottle (~500 ml cleaner): oval body, neck, closure, sprayer shroud, nozzle on +x, trigger; canonical frame: nozzle and trigger towards +x
schema_version: 1
name: spray_bottle
description: 'trigger spray bottle (~500 ml cleaner): oval body, neck, closure, sprayer shroud, nozzle on +x, trigger'
source: procedural (dexfg_framework/objects/generators/spray_bottle.py)
mass: {kg: 1.022, source: "YCB 022_windex_bottle, 1022 g, full (Calli et al. 2015, object table, as in dm_robotics ycb_object.py)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: centre of the base
  up: [0, 0, 1]
  functional: [1, 0, 0]
symmetry_axis: null
generator: {name: spray_bottle, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [nozzle_tip, trigger_tip, trigger_top, head_top, base_center, neck_back, body_front]
regions: [trigger, head, nozzle, neck, body]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
shape_training: {warp_prior: registration, w_warp: 20}   # chosen by a settings sweep: docs/correspondence/README.md
