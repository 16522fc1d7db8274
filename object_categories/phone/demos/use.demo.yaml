schema_version: 1
category: phone
instance: 0
mesh_scale: 1.0
hand: human
joints:
  thumb_cmc_rot: 0.64497
  thumb_cmc_flex: 0.77724
  thumb_mcp_abd: 9.0e-05
  thumb_mcp_flex: 0.40017
  thumb_ip_flex: 0.2999
  index_mcp_abd: 6.0e-05
  index_mcp_flex: 0.20599
  index_pip_flex: 0.59978
  index_dip_flex: 0.2992
  middle_mcp_abd: -0.00595
  middle_mcp_flex: 0.26966
  middle_pip_flex: 0.59986
  middle_dip_flex: 0.30007
  ring_mcp_abd: 0.03102
  ring_mcp_flex: 0.36167
  ring_pip_flex: 0.70004
  ring_dip_flex: 0.40018
  little_cmc_flex: 0.0219
  little_mcp_abd: 0.00048
  little_mcp_flex: 0.40059
  little_pip_flex: 0.8004
  little_dip_flex: 0.4
wrist:
  position:
  - 0.035887
  - -0.064548
  - -0.0046
  quaternion_wxyz:
  - 0.924212
  - -0.101617
  - -0.048619
  - 0.364886
intent: use
description: 'one-handed use: phone diagonally across the fingers, fingertips round the left edge, thumb pad on
  the screen'
targets:
  thumb_distal_pad: screen
  index_distal_pad: back
  middle_distal_pad: side_left
  ring_distal_pad: side_left
  little_distal_pad: side_left
  palm_center: back
authoring:
  steps: 400
  starts: 6
  seed: 0
  loss: 0.024956
  max_penetration_mm: 0.414
  object_in_hand_mm: 0.868
  self_penetration: 0.0
  worst_target_mm: 6.732
  start: use.start.yaml
