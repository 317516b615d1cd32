name: unreachable_target_039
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
  xy: [0.4979, -0.3712]
  yaw: -1.7408
  role: pick
- name: c1
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.8711, 0.5462]
  yaw: -2.2228
  role: clutter
- name: c2
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.6496, 0.5142]
  yaw: 1.1076
  role: clutter
- name: c3
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.8274, 0.2792]
  yaw: 2.2541
  role: clutter
- name: c4
  model: ycb/pudding_box
  on: place_table
  xy: [0.4221, 0.6189]
  yaw: -0.3767
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 39
