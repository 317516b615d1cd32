name: unreachable_target_062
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4278, -0.447]
  yaw: -1.8136
  role: pick
- name: c1
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.6968, 0.6354]
  yaw: -1.953
  role: clutter
- name: c2
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.9036, 0.4948]
  yaw: -3.0337
  role: clutter
- name: c3
  model: ycb/softball
  on: place_table
  xy: [0.7526, 0.4562]
  yaw: 2.6004
  role: clutter
- name: c4
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.482, 0.5859]
  yaw: -0.0201
  role: clutter
- name: c5
  model: ycb/soup_can
  on: place_table
  xy: [0.5833, 0.4284]
  yaw: -1.8521
  role: clutter
- name: c6
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.859, 0.276]
  yaw: 1.7743
  role: clutter
- name: c7
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.6534, 0.2052]
  yaw: -3.1011
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 62
