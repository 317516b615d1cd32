name: unreachable_target_006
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.5405, -0.3536]
  yaw: 0.502
  role: pick
- name: c1
  model: ycb/soup_can
  on: place_table
  xy: [0.6115, 0.6383]
  yaw: -0.1127
  role: clutter
- name: c2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5815, 0.3908]
  yaw: -2.9973
  role: clutter
- name: c3
  model: ycb/pudding_box
  on: place_table
  xy: [0.7941, 0.5291]
  yaw: -0.6246
  role: clutter
- name: c4
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.7478, 0.2333]
  yaw: 2.3659
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 6
