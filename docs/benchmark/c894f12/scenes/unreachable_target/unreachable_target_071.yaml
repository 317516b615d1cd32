name: unreachable_target_071
suite: unreachable_target
seed: 2024
level: 7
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
  model: ycb/coffee_can
  on: pick_table
  xy: [0.4379, -0.2971]
  yaw: -0.5936
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.8271, 0.4505]
  yaw: -0.7118
  role: clutter
- name: c2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.6725, 0.3255]
  yaw: -1.2721
  role: clutter
- name: c3
  model: ycb/sugar_box
  on: place_table
  xy: [1.0143, 0.2533]
  yaw: -2.6952
  role: clutter
- name: c4
  model: ycb/wood_block
  on: place_table
  xy: [0.804, 0.6621]
  yaw: 1.1164
  role: clutter
- name: c5
  model: ycb/tumbler
  on: place_table
  xy: [0.6684, 0.5526]
  yaw: -2.7947
  role: clutter
- name: c6
  model: ycb/softball
  on: place_table
  xy: [0.4888, 0.6715]
  yaw: -0.6537
  role: clutter
- name: c7
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.4397, 0.4974]
  yaw: -0.7885
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 71
