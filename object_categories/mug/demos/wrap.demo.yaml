schema_version: 1
category: mug
instance: 0
mesh_scale: 1.0
hand: human
joints:
  thumb_cmc_rot: -0.49008
  thumb_cmc_flex: 0.60966
  thumb_mcp_abd: 0.26
  thumb_mcp_flex: 0.18733
  thumb_ip_flex: 0.29956
  index_mcp_abd: -0.00107
  index_mcp_flex: 0.69997
  index_pip_flex: 0.52716
  index_dip_flex: 0.49399
  middle_mcp_abd: 0.00023
  middle_mcp_flex: 0.70751
  middle_pip_flex: 0.89845
  middle_dip_flex: 0.49897
  ring_mcp_abd: 0.00039
  ring_mcp_flex: 0.7306
  ring_pip_flex: 0.89999
  ring_dip_flex: 0.4999
  little_cmc_flex: 0.0
  little_mcp_abd: -0.00034
  little_mcp_flex: 0.61311
  little_pip_flex: 0.89989
  little_dip_flex: 0.49927
wrist:
  position:
  - -0.01807
  - 0.043153
  - 0.025622
  quaternion_wxyz:
  - 0.350911
  - 0.689099
  - -0.136775
  - 0.619109
intent: use
description: 'body wrap, the handle free: palm on the wall, four fingers round one side, thumb along the other
  below the rim'
targets:
  palm_center: body
  index_middle_pad: body
  index_distal_pad: body
  middle_middle_pad: body
  middle_distal_pad: body
  ring_middle_pad: body
  ring_distal_pad: body
  little_distal_pad: body
  thumb_distal_pad: body
  thumb_middle_pad: body
authoring:
  steps: 800
  starts: 6
  seed: 0
  loss: 0.070263
  max_penetration_mm: 0.605
  object_in_hand_mm: 1.175
  self_penetration: 0.0
  worst_target_mm: 9.735
  start: wrap.start.yaml
