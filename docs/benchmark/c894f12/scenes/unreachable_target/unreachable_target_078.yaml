name: unreachable_target_078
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.5312, -0.2863]
  yaw: -2.7326
  role: pick
- name: c1
  model: ycb/pudding_box
  on: place_table
  xy: [0.8025, 0.3505]
  yaw: 3.0507
  role: clutter
- name: c2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.6063, 0.2626]
  yaw: 2.6279
  role: clutter
- name: c3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.5919, 0.467]
  yaw: 1.956
  role: clutter
- name: c4
  model: ycb/sugar_box
  on: place_table
  xy: [0.8628, 0.5325]
  yaw: 2.339
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 78
