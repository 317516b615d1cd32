name: unreachable_target_084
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
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.5853, -0.2707]
  yaw: -1.68
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.7694, 0.4741]
  yaw: -0.6858
  role: clutter
- name: c2
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.5745, 0.5269]
  yaw: -2.2182
  role: clutter
- name: c3
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6217, 0.267]
  yaw: 2.3635
  role: clutter
- name: c4
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.9757, 0.368]
  yaw: 2.2748
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 84
