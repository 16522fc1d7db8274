# Starting pose for `dexfg demo author use.start.yaml --out use.demo.yaml`: one-handed use in portrait, right
# hand. The phone lies diagonally across the palm and fingers (palm under the lower right of the back, fingers
# pointing up and to the left), index to little reaching round the left edge, thumb round the right edge with
# its pad on the screen. Made by choosing the palm axes and joints by hand and moving the wrist so the palm
# centre sits under the back.
schema_version: 1
category: phone
instance: 0
hand: human
intent: use
description: 'one-handed use: phone diagonally across the fingers, fingertips round the left edge, thumb pad on the screen'
wrist: {position: [0.012, -0.045, -0.018], quaternion_wxyz: [0.9487, 0.0, 0.0, 0.3162]}
joints: {thumb_cmc_rot: 0.6, thumb_cmc_flex: 0.8, thumb_mcp_abd: 0.0, thumb_mcp_flex: 0.4, thumb_ip_flex: 0.3,
         index_mcp_flex: 0.3, index_pip_flex: 0.6, index_dip_flex: 0.3, middle_mcp_flex: 0.3, middle_pip_flex: 0.6,
         middle_dip_flex: 0.3, ring_mcp_flex: 0.3, ring_pip_flex: 0.7, ring_dip_flex: 0.4, little_mcp_flex: 0.4,
         little_pip_flex: 0.8, little_dip_flex: 0.4}
targets: {thumb_distal_pad: screen, index_distal_pad: back, middle_distal_pad: side_left, ring_distal_pad: side_left,
          little_distal_pad: side_left, palm_center: back}
