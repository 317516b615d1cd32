name: unreachable_target_038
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.3648, -0.4052]
  yaw: 0.4005
  role: pick
- name: c1
  model: ycb/gelatin_box
  on: place_table
  xy: [0.7608, 0.4829]
  yaw: 0.185
  role: clutter
- name: c2
  model: ycb/mug
  on: place_table
  xy: [0.5376, 0.545]
  yaw: -2.3374
  role: clutter
- name: c3
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6385, 0.3289]
  yaw: 2.7152
  role: clutter
- name: c4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.3892, 0.6684]
  yaw: 1.6411
  role: clutter
- name: c5
  model: ycb/soup_can
  on: place_table
  xy: [0.9013, 0.2501]
  yaw: 2.8371
  role: clutter
- name: c6
  model: ycb/sugar_box
  on: place_table
  xy: [0.9195, 0.4196]
  yaw: -2.087
  role: clutter
- name: c7
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.7179, 0.6494]
  yaw: 2.7204
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 38
