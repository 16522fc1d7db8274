# start: palm on the right of the neck facing +y, thumb up and round the closure, fingers forward round the trigger
schema_version: 1
category: spray_bottle
instance: 0
hand: human
intent: use
description: 'spraying grasp: palm and thumb round the neck from behind, index and middle pads on the trigger'
wrist:
  position: [-0.0344, -0.0187, 0.1898]
  quaternion_wxyz: [0.4304593, -0.5609855, -0.5609855, -0.4304593]
joints: {index_mcp_flex: 0.35, index_pip_flex: 1.3, index_dip_flex: 0.5, middle_mcp_flex: 0.3, middle_pip_flex: 1.3,
  middle_dip_flex: 0.5, ring_mcp_flex: 0.8, ring_pip_flex: 0.9, ring_dip_flex: 0.5, little_cmc_flex: 0.3, little_mcp_flex: 0.7,
  little_pip_flex: 0.9, little_dip_flex: 0.5, thumb_cmc_rot: 0.5, thumb_cmc_flex: 1.0, thumb_mcp_flex: 0.4, thumb_ip_flex: 0.8}
targets: {index_distal_pad: trigger, middle_distal_pad: trigger, palm: neck, thumb_distal_pad: neck,
  little_distal_pad: body}
