name: unreachable_target_092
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
  xy: [0.4474, -0.3962]
  yaw: 0.2079
  role: pick
- name: c1
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.8914, 0.3986]
  yaw: 1.5974
  role: clutter
- name: c2
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.6181, 0.466]
  yaw: 2.7996
  role: clutter
- name: c3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.4239, 0.6441]
  yaw: 1.9393
  role: clutter
- name: c4
  model: ycb/gelatin_box
  on: place_table
  xy: [0.7705, 0.6042]
  yaw: 1.569
  role: clutter
- name: c5
  model: ycb/coffee_can
  on: place_table
  xy: [0.8945, 0.2364]
  yaw: 2.9671
  role: clutter
- name: c6
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6446, 0.2634]
  yaw: -2.8478
  role: clutter
- name: c7
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6148, 0.6692]
  yaw: 0.137
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 92
