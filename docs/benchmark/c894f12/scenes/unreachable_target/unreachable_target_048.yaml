name: unreachable_target_048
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.3664, -0.4036]
  yaw: -1.9662
  role: pick
- name: c1
  model: ycb/cracker_box
  on: place_table
  xy: [0.9452, 0.4008]
  yaw: 3.1096
  role: clutter
- name: c2
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.6854, 0.3179]
  yaw: 2.3386
  role: clutter
- name: c3
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.7013, 0.5239]
  yaw: 0.5007
  role: clutter
- name: c4
  model: ycb/pitcher
  on: place_table
  xy: [0.4248, 0.5689]
  yaw: 0.832
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 48
