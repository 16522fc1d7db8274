# A felt-tip marker (real scan, OCRTOC: ../shared/reference/objects/pen/ocrtoc_black_marker.ply; axis
# along x, the writing tip at -x), held to write: the tripod grasp of the built-in pen demonstration carried
# over by hand (the pen demo's wrist turned 180 degrees about z, since this scan's tip is at -x), then
# authored onto the scan's surface. The scan has no named regions, so the targets use "surface".
schema_version: 1
category: pen
mesh: ../../../shared/reference/objects/pen/ocrtoc_black_marker.ply
hand: human
intent: use
description: tripod writing grasp on a felt-tip marker (real scan)
wrist: {position: [-0.0085, 0.0114, -0.043], quaternion_wxyz: [0.715, 0.4616, -0.516, -0.097]}
joints: {index_dip_flex: 0.0, index_mcp_abd: 0.35, index_mcp_flex: 1.189, index_pip_flex: 0.795, little_cmc_flex: 0.0, little_dip_flex: 0.8,
  little_mcp_abd: 0.0, little_mcp_flex: 1.1, little_pip_flex: 1.4, middle_dip_flex: 0.515, middle_mcp_abd: -0.089,
  middle_mcp_flex: 1.191, middle_pip_flex: 1.327, ring_dip_flex: 0.8, ring_mcp_abd: -0.09, ring_mcp_flex: 1.0, ring_pip_flex: 1.4,
  thumb_cmc_flex: 0.883, thumb_cmc_rot: 0.919, thumb_ip_flex: -0.254, thumb_mcp_abd: 0.252, thumb_mcp_flex: -0.354}
targets: {thumb_distal_pad: surface, index_distal_pad: surface, middle_distal_radial: surface}
