# smartphone: rounded slab (screen +z), camera bump on the back near +y, power +x, volume -x; canonical frame: screen +z, long axis y, power key +x
schema_version: 1
name: phone
description: 'smartphone: rounded slab (screen +z), camera bump on the back near +y, power +x, volume -x'
source: procedural (dexfg_framework/objects/generators/phone.py)
mass: {kg: 0.171, source: "Apple iPhone 15, 171 g (en.wikipedia.org/wiki/IPhone_15 specifications)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: centre of the body
  up: [0, 0, 1]
  functional: [0, 1, 0]
symmetry_axis: null
generator: {name: phone, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [screen_center, back_center, top_edge_center, bottom_edge_center, power_button, camera_bump]
regions: [screen, back, side_left, side_right, top_edge, bottom_edge]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
