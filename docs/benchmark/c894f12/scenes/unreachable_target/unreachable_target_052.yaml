name: unreachable_target_052
suite: unreachable_target
seed: 2024
level: 5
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5204, -0.318]
  yaw: -1.19
  role: pick
- name: c1
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.9343, 0.4613]
  yaw: -2.8522
  role: clutter
- name: c2
  model: ycb/mug
  on: place_table
  xy: [0.6829, 0.524]
  yaw: -0.6479
  role: clutter
- name: c3
  model: ycb/pudding_box
  on: place_table
  xy: [1.013, 0.2633]
  yaw: 2.5689
  role: clutter
- name: c4
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.6895, 0.3226]
  yaw: -1.791
  role: clutter
- name: c5
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.4248, 0.6302]
  yaw: 0.6376
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 52
