name: unreachable_target_099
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
  model: ycb/coffee_can
  on: pick_table
  xy: [0.4583, -0.3776]
  yaw: -3.1242
  role: pick
- name: c1
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.701, 0.5421]
  yaw: 2.3802
  role: clutter
- name: c2
  model: ycb/wood_block
  on: place_table
  xy: [0.416, 0.6101]
  yaw: -0.0598
  role: clutter
- name: c3
  model: ycb/mug
  on: place_table
  xy: [0.7227, 0.3062]
  yaw: 1.0013
  role: clutter
- name: c4
  model: ycb/pitcher
  on: place_table
  xy: [0.9602, 0.355]
  yaw: -0.0176
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 99
