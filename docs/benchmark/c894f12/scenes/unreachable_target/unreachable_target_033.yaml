name: unreachable_target_033
suite: unreachable_target
seed: 2024
level: 4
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3632, -0.3203]
  yaw: 1.2133
  role: pick
- name: c1
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.8008, 0.3303]
  yaw: -0.9883
  role: clutter
- name: c2
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.6673, 0.5347]
  yaw: 3.1008
  role: clutter
- name: c3
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.4098, 0.5903]
  yaw: -0.2683
  role: clutter
- name: c4
  model: ycb/pitcher
  on: place_table
  xy: [0.5451, 0.3698]
  yaw: -0.3698
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 33
