# Starting pose for `dexfg demo author use.start.yaml --out use.demo.yaml`: the cutting grasp. The hand
# is on the +z side of the (flat) scissors, palm facing -z, fingers pointing -y, blades along the knuckle line
# (+x); the thumb's distal phalanx passes down through the thumb ring (pad on its lower inner edge), the middle
# and ring fingers' middle phalanges through the finger ring (pads on its upper inner edge), the index just in
# front of the finger ring, its middle phalanx against the ring's front, the little finger curled behind.
# Found by searching thumb/finger joint angles for an opposition where both ring holes can be threaded,
# then fitting anchors to points in the ring holes (throwaway scripts outside DexFG). use.demo.yaml is
# `dexfg demo author use.start.yaml --out use.demo.yaml --steps 300` (two-sided penetration).
schema_version: 1
category: scissors
instance: 0
hand: human
intent: use
description: 'cutting grasp: thumb through the thumb ring, middle and ring fingers through the finger ring, index
  outside it against its front, steadying it'
wrist:
  position: [-0.05522, 0.03374, 0.04516]
  quaternion_wxyz: [0.12072, -0.98701, -0.10365, -0.02233]
joints: {thumb_cmc_rot: 1.047, thumb_cmc_flex: 1.002, thumb_mcp_abd: 0.253, thumb_mcp_flex: -0.275, thumb_ip_flex: -0.345,
  index_mcp_abd: 0.182, index_mcp_flex: 0.852, index_pip_flex: 0.533, index_dip_flex: 0.23, middle_mcp_abd: -0.055,
  middle_mcp_flex: 1.172, middle_pip_flex: 0.612, middle_dip_flex: 0.3, ring_mcp_abd: 0.001, ring_mcp_flex: 1.159,
  ring_pip_flex: 0.535, ring_dip_flex: 0.3, little_mcp_flex: 1.4, little_pip_flex: 1.3, little_dip_flex: 0.7}
targets: {thumb_distal_pad: thumb_ring, middle_middle_pad: finger_ring, ring_middle_pad: finger_ring, index_middle: finger_ring}
