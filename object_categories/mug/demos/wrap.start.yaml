# Starting pose for `dexfg demo author wrap.start.yaml --out wrap.demo.yaml --starts 6 --steps 800`: a wrap of
# the cup's body with the handle free, for hands whose fingers do not fit through the handle (category.yaml
# synthesis.demos): the palm on the wall of the -x/+y quadrant, the four fingers round the -x and -y sides, the thumb
# along the upper +y wall, its tip outside the rim. Placed by hand: the palm frame x = +z, y = -y, z = +x (a rotation
# of pi about (x + z)/sqrt 2) at (-0.047, 0, 0.025), then pose and position turned -50 degrees about the cup's axis;
# the thumb's joints from a grid search of its pad against the wall (a throwaway script outside DexFG); the fingers'
# a wrap of an 80 mm cylinder. The optimiser then closes the last millimetres.
schema_version: 1
category: mug
instance: 0
hand: human
intent: use
description: 'body wrap, the handle free: palm on the wall, four fingers round one side, thumb along the other
  below the rim'
wrist:
  position: [-0.0302, 0.0360, 0.0250]
  quaternion_wxyz: [0.29884, 0.64086, -0.29884, 0.64086]
joints: {thumb_cmc_rot: -0.49, thumb_cmc_flex: 0.61, thumb_mcp_abd: 0.26, thumb_mcp_flex: 0.42, thumb_ip_flex: 0.3,
  index_mcp_flex: 0.7, index_pip_flex: 0.9, index_dip_flex: 0.5, middle_mcp_flex: 0.7, middle_pip_flex: 0.9,
  middle_dip_flex: 0.5, ring_mcp_flex: 0.7, ring_pip_flex: 0.9, ring_dip_flex: 0.5, little_mcp_flex: 0.7,
  little_pip_flex: 0.9, little_dip_flex: 0.5}
targets: {palm_center: body, index_middle_pad: body, index_distal_pad: body, middle_middle_pad: body,
  middle_distal_pad: body, ring_middle_pad: body, ring_distal_pad: body, little_distal_pad: body,
  thumb_distal_pad: body, thumb_middle_pad: body}
