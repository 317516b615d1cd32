name: unreachable_target_012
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.5032, -0.2554]
  yaw: -2.5954
  role: pick
- name: c1
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.8244, 0.3988]
  yaw: 0.0863
  role: clutter
- name: c2
  model: ycb/pitcher
  on: place_table
  xy: [0.5788, 0.5269]
  yaw: 0.3194
  role: clutter
- name: c3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [1.007, 0.266]
  yaw: -0.0736
  role: clutter
- name: c4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.7875, 0.6474]
  yaw: 1.0255
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 12
