# The quickstart scene as a three-step sequence: step 1 is the quickstart's pick and place of the sugar box, the
# second object stands out of the arm's reach (1.28 m from the base) so step 2 cannot be planned, and step 3 must
# never be tried (tests/test_sequence.py).
name: sequence_stop
suite: examples
seed: 2024
tables:
- name: pick_table
  center: [0.55, -0.45]
  size: [0.6, 0.5]
  top_z: 0.0
- name: place_table
  center: [0.7, 0.45]
  size: [0.8, 0.6]
  top_z: 0.0
objects:
- name: box
  model: ycb/sugar_box
  on: pick_table
  xy: [0.45, -0.32]
  yaw: 0.0
  role: pick
- name: far_can
  model: ycb/soup_can
  on: place_table
  xy: [1.05, 0.70]
  yaw: 0.0
  role: pick
- name: last_box
  model: ycb/pudding_box
  on: pick_table
  xy: [0.70, -0.60]
  yaw: 0.0
  role: pick
- name: c1
  model: ycb/soup_can
  on: place_table
  xy: [0.9, 0.6]
  yaw: 0.0
  role: clutter
- name: c2
  model: ycb/cracker_box
  on: place_table
  xy: [0.45, 0.62]
  yaw: 0.0
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [0.62, 0.42]
    yaw: 0.0
  region: place_table
  sequence: [box, far_can, last_box]
cameras: default
