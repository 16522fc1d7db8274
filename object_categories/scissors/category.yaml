# closed office/kitchen scissors lying flat: two blades, pivot screw, thumb and finger rings; canonical frame: blades +x, rings -x, flat in xy
schema_version: 1
name: scissors
description: 'closed office/kitchen scissors lying flat: two blades, pivot screw, thumb and finger rings'
source: procedural (dexfg_framework/objects/generators/scissors.py)
mass: {kg: 0.082, source: "YCB 037_scissors, 82 g (Calli et al. 2015, object table, as in dm_robotics ycb_object.py)"}  # the SR and OD protocols' object mass
canonical_frame:
  origin: the pivot
  up: [0, 0, 1]
  functional: [1, 0, 0]
symmetry_axis: null
generator: {name: scissors, seed: 0, count: 20, extra: 20}
split:
  test: [16, 17, 18, 19]
keypoints: [blade_tip, pivot_top, thumb_ring_inner, thumb_ring_outer, finger_ring_inner, finger_ring_back]
regions: [thumb_ring, finger_ring, blades, pivot]
demos: [demos/use.demo.yaml]
weights: {shape_model: weights/shape_model.safetensors}
synthesis:   # over the paper's loss weights; `dexfg synth --paper-weights` leaves them out
  weights: {anchor: 5}
  why: >-
    The anchor alignment (L_A, the demonstration's side contacts) weighed 5 instead of the paper's 1.
    Why it lifts the scissors was not taken apart; measured on training instances 0-5 (30 grasps a
    hand, SR): Schunk SVH 0.37 -> 0.67, Allegro 1.00 -> 1.00; on all 36 training instances the SVH 0.37 -> 0.71.
    The Schunk SVH also gets the coverage term (each segment's mean distance to its whole
    demonstrated region) at 30: on all 36 training instances (180 grasps) 0.711 -> 1.000, precision
    0.42 -> 0.75, recall 0.24 -> 0.57 (docs/evaluation/failures.md).
  hands: {schunk_svh: {coverage: 30}}
shape_training: {warp_prior: registration, w_warp: 20}   # chosen by a settings sweep: docs/correspondence/README.md
