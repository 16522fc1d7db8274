# Starting pose for `dexfg demo author use.start.yaml --out use.demo.yaml`: lateral (key) pinch. The key lies
# in the palm's y-z plane (palm x = key +z), its blade pointing away from the hand (distally and a little
# palmar); the bow between the thumb pad above (+z face) and the radial side of the curled index finger's
# middle phalanx below (-z face); middle, ring and little curled into the palm. Made by choosing the palm
# axes and the joints by hand and moving the wrist so the mean of the two pinching anchors sits on the bow.
schema_version: 1
category: key
instance: 0
hand: human
intent: use
description: 'lateral pinch to turn the key: thumb pad on the bow, the bow against the side of the curled index finger'
wrist: {position: [-0.0609, 0.009, -0.0411], quaternion_wxyz: [0.3003, -0.6402, -0.3003, -0.6402]}
joints: {thumb_cmc_rot: 0.1, thumb_cmc_flex: 0.5, thumb_mcp_abd: 0.0, thumb_mcp_flex: 0.3, thumb_ip_flex: 0.3,
         index_mcp_flex: 1.0, index_pip_flex: 1.3, index_dip_flex: 0.5, middle_mcp_flex: 1.3, middle_pip_flex: 1.5,
         middle_dip_flex: 0.8, ring_mcp_flex: 1.4, ring_pip_flex: 1.5, ring_dip_flex: 0.8, little_mcp_flex: 1.4,
         little_pip_flex: 1.5, little_dip_flex: 0.8}
targets: {thumb_distal_pad: bow, index_middle_radial: bow}
