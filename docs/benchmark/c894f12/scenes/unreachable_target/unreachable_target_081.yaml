name: unreachable_target_081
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5449, -0.3227]
  yaw: -0.2009
  role: pick
- name: c1
  model: ycb/pitcher
  on: place_table
  xy: [0.7179, 0.586]
  yaw: -0.3259
  role: clutter
- name: c2
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.792, 0.318]
  yaw: 2.8588
  role: clutter
- name: c3
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.606, 0.3524]
  yaw: -2.7518
  role: clutter
- name: c4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.46, 0.5513]
  yaw: 1.5047
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 81
