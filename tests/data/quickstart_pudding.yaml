# The quickstart with a pudding box (0.11 × 0.035 × 0.089 m) as the pick object: every method grasps and places it
# (tests/trial/test_run.py); the quickstart's sugar box (0.175 m tall, 0.04 m thin) is the harder case.
name: quickstart_pudding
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
- name: pick
  model: ycb/pudding_box
  on: pick_table
  xy: [0.45, -0.32]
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
cameras: default
