name: unreachable_target_066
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
  xy: [0.4567, -0.4568]
  yaw: -2.4424
  role: pick
- name: c1
  model: ycb/soup_can
  on: place_table
  xy: [0.9167, 0.4139]
  yaw: -2.185
  role: clutter
- name: c2
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.7583, 0.4347]
  yaw: 3.0051
  role: clutter
- name: c3
  model: ycb/coffee_can
  on: place_table
  xy: [0.6177, 0.5996]
  yaw: 0.3673
  role: clutter
- name: c4
  model: ycb/sugar_box
  on: place_table
  xy: [0.4311, 0.5149]
  yaw: 3.0028
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 66
