name: unreachable_target_091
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4893, -0.4063]
  yaw: 0.9631
  role: pick
- name: c1
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.9205, 0.4436]
  yaw: -2.246
  role: clutter
- name: c2
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.7479, 0.3372]
  yaw: -1.4721
  role: clutter
- name: c3
  model: ycb/tumbler
  on: place_table
  xy: [0.983, 0.2529]
  yaw: -2.822
  role: clutter
- name: c4
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.7334, 0.5265]
  yaw: 1.0213
  role: clutter
- name: c5
  model: ycb/sugar_box
  on: place_table
  xy: [0.4862, 0.5783]
  yaw: 1.8753
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 91
