name: unreachable_target_022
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5003, -0.3752]
  yaw: 3.0075
  role: pick
- name: c1
  model: ycb/tumbler
  on: place_table
  xy: [0.9076, 0.408]
  yaw: 2.6702
  role: clutter
- name: c2
  model: ycb/pitcher
  on: place_table
  xy: [0.6437, 0.5933]
  yaw: -0.9529
  role: clutter
- name: c3
  model: ycb/soup_can
  on: place_table
  xy: [0.7538, 0.3626]
  yaw: 1.89
  role: clutter
- name: c4
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.5926, 0.3104]
  yaw: 0.2733
  role: clutter
- name: c5
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.8614, 0.2176]
  yaw: -2.8659
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 22
