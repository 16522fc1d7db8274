schema_version: 1
category: key
instance: 0
mesh_scale: 1.0
hand: human
joints:
  thumb_cmc_rot: 0.25811
  thumb_cmc_flex: 0.53341
  thumb_mcp_abd: 0.00058
  thumb_mcp_flex: 0.52517
  thumb_ip_flex: 0.30002
  index_mcp_abd: 0.0013
  index_mcp_flex: 1.01829
  index_pip_flex: 1.30012
  index_dip_flex: 0.5
  middle_mcp_abd: 0.0
  middle_mcp_flex: 1.29988
  middle_pip_flex: 1.5
  middle_dip_flex: 0.8
  ring_mcp_abd: 0.0
  ring_mcp_flex: 1.4
  ring_pip_flex: 1.5
  ring_dip_flex: 0.8
  little_cmc_flex: 0.0
  little_mcp_abd: 0.0
  little_mcp_flex: 1.4
  little_pip_flex: 1.5
  little_dip_flex: 0.8
wrist:
  position:
  - -0.053553
  - 0.008873
  - -0.0441
  quaternion_wxyz:
  - 0.205891
  - -0.610908
  - -0.371184
  - -0.668299
intent: use
description: 'lateral pinch to turn the key: thumb pad on the bow, the bow against the side of the curled index
  finger'
targets:
  thumb_distal_pad: bow
  index_middle_radial: bow
authoring:
  steps: 400
  starts: 6
  seed: 0
  loss: 0.010161
  max_penetration_mm: 0.0
  object_in_hand_mm: 0.609
  self_penetration: 0.0
  worst_target_mm: 0.977
  start: use.start.yaml
