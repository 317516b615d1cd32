name: unreachable_target_057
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
  model: ycb/mug
  on: pick_table
  xy: [0.3779, -0.3181]
  yaw: 0.7526
  role: pick
- name: c1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.9705, 0.3799]
  yaw: -2.5856
  role: clutter
- name: c2
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.7327, 0.404]
  yaw: -2.3446
  role: clutter
- name: c3
  model: ycb/pitcher
  on: place_table
  xy: [0.5379, 0.6105]
  yaw: -2.2226
  role: clutter
- name: c4
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.8385, 0.5961]
  yaw: -1.1122
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 57
