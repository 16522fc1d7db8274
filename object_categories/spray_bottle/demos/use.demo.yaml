schema_version: 1
category: spray_bottle
instance: 0
mesh_scale: 1.0
hand: human
joints:
  thumb_cmc_rot: 0.39165
  thumb_cmc_flex: 1.00255
  thumb_mcp_abd: 0.00011
  thumb_mcp_flex: 0.39991
  thumb_ip_flex: 0.8
  index_mcp_abd: 4.0e-05
  index_mcp_flex: 0.31379
  index_pip_flex: 1.11725
  index_dip_flex: 0.50005
  middle_mcp_abd: -0.00018
  middle_mcp_flex: 0.37693
  middle_pip_flex: 1.33589
  middle_dip_flex: 0.50016
  ring_mcp_abd: -2.0e-05
  ring_mcp_flex: 0.79983
  ring_pip_flex: 0.89998
  ring_dip_flex: 0.49996
  little_cmc_flex: 0.14821
  little_mcp_abd: -0.00017
  little_mcp_flex: 0.4155
  little_pip_flex: 0.89973
  little_dip_flex: 0.49976
wrist:
  position:
  - -0.023643
  - -0.024418
  - 0.16931
  quaternion_wxyz:
  - 0.365918
  - -0.515277
  - -0.604932
  - -0.484407
intent: use
description: 'spraying grasp: palm and thumb round the neck from behind, index and middle pads on the trigger'
targets:
  index_distal_pad: trigger
  middle_distal_pad: trigger
  palm: neck
  thumb_distal_pad: neck
  little_distal_pad: body
authoring:
  steps: 500
  starts: 8
  seed: 0
  loss: 0.023731
  max_penetration_mm: 0.401
  object_in_hand_mm: 1.459
  self_penetration: 0.0
  worst_target_mm: 2.796
  start: use.start.yaml
