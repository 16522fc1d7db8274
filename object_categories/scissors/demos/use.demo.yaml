schema_version: 1
category: scissors
instance: 0
mesh_scale: 1.0
hand: human
joints:
  thumb_cmc_rot: 1.047
  thumb_cmc_flex: 0.99457
  thumb_mcp_abd: 0.25269
  thumb_mcp_flex: -0.27498
  thumb_ip_flex: -0.34498
  index_mcp_abd: 0.17632
  index_mcp_flex: 0.86244
  index_pip_flex: 0.53319
  index_dip_flex: 0.23
  middle_mcp_abd: -0.04818
  middle_mcp_flex: 1.19767
  middle_pip_flex: 0.61198
  middle_dip_flex: 0.3
  ring_mcp_abd: 0.00099
  ring_mcp_flex: 1.16
  ring_pip_flex: 0.53492
  ring_dip_flex: 0.3
  little_cmc_flex: 0.0
  little_mcp_abd: 0.0
  little_mcp_flex: 1.4
  little_pip_flex: 1.3
  little_dip_flex: 0.7
wrist:
  position:
  - -0.056488
  - 0.032706
  - 0.045276
  quaternion_wxyz:
  - 0.131427
  - -0.987146
  - -0.083558
  - -0.035888
intent: use
description: 'cutting grasp: thumb through the thumb ring, middle and ring fingers through the finger ring, index
  outside it against its front, steadying it'
targets:
  thumb_distal_pad: thumb_ring
  middle_middle_pad: finger_ring
  ring_middle_pad: finger_ring
  index_middle: finger_ring
authoring:
  steps: 300
  starts: 6
  seed: 0
  loss: 0.004196
  max_penetration_mm: 0.24
  object_in_hand_mm: 0.45
  self_penetration: 0.0
  worst_target_mm: 1.252
  start: use.start.yaml
