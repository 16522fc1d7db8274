schema_version: 1
category: pen
instance: 0
mesh: ../../../shared/reference/objects/pen/ocrtoc_black_marker.ply
mesh_scale: 1.0
hand: human
joints:
  thumb_cmc_rot: 0.88624
  thumb_cmc_flex: 0.8832
  thumb_mcp_abd: 0.252
  thumb_mcp_flex: -0.354
  thumb_ip_flex: -0.2539
  index_mcp_abd: 0.35
  index_mcp_flex: 1.08645
  index_pip_flex: 0.79446
  index_dip_flex: 0.0
  middle_mcp_abd: -0.08951
  middle_mcp_flex: 1.18901
  middle_pip_flex: 1.32691
  middle_dip_flex: 0.51508
  ring_mcp_abd: -0.09
  ring_mcp_flex: 1.0
  ring_pip_flex: 1.4
  ring_dip_flex: 0.8
  little_cmc_flex: 0.0
  little_mcp_abd: 0.0
  little_mcp_flex: 1.1
  little_pip_flex: 1.4
  little_dip_flex: 0.8
wrist:
  position:
  - -0.026386
  - 0.009052
  - -0.046502
  quaternion_wxyz:
  - 0.742903
  - 0.438801
  - -0.495779
  - -0.098754
intent: use
description: tripod writing grasp on a felt-tip marker (real scan)
targets:
  thumb_distal_pad: surface
  index_distal_pad: surface
  middle_distal_radial: surface
authoring:
  steps: 400
  starts: 6
  seed: 0
  loss: 0.004702
  max_penetration_mm: 0.424
  object_in_hand_mm: 0.917
  self_penetration: 0.0
  worst_target_mm: 1.143
  start: marker_ocrtoc.start.yaml
