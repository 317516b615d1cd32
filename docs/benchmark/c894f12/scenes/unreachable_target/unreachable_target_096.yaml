name: unreachable_target_096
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
  xy: [0.4567, -0.3547]
  yaw: -2.8623
  role: pick
- name: c1
  model: ycb/pudding_box
  on: place_table
  xy: [0.8874, 0.5128]
  yaw: -2.5996
  role: clutter
- name: c2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.6575, 0.3135]
  yaw: -1.7229
  role: clutter
- name: c3
  model: ycb/sugar_box
  on: place_table
  xy: [0.9454, 0.2999]
  yaw: 1.5601
  role: clutter
- name: c4
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5746, 0.6163]
  yaw: 3.1261
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 96
