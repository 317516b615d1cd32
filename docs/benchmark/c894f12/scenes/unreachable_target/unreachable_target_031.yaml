name: unreachable_target_031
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
  xy: [0.5005, -0.3328]
  yaw: 0.1545
  role: pick
- name: c1
  model: ycb/pitcher
  on: place_table
  xy: [0.8122, 0.5852]
  yaw: 0.4983
  role: clutter
- name: c2
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.6674, 0.3769]
  yaw: -3.0977
  role: clutter
- name: c3
  model: ycb/coffee_can
  on: place_table
  xy: [0.954, 0.4094]
  yaw: -1.5208
  role: clutter
- name: c4
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5911, 0.6759]
  yaw: 3.0405
  role: clutter
- name: c5
  model: ycb/pudding_box
  on: place_table
  xy: [0.4236, 0.5376]
  yaw: 2.8691
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 31
