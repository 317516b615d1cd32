name: unreachable_target_090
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.3541, -0.5043]
  yaw: -2.4515
  role: pick
- name: c1
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.7261, 0.4466]
  yaw: -2.7505
  role: clutter
- name: c2
  model: ycb/tumbler
  on: place_table
  xy: [0.641, 0.6622]
  yaw: 2.781
  role: clutter
- name: c3
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5209, 0.4715]
  yaw: 2.5567
  role: clutter
- name: c4
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.951, 0.2356]
  yaw: -2.5252
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 90
