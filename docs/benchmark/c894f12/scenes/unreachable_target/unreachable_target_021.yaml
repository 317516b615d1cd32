name: unreachable_target_021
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4835, -0.3194]
  yaw: 2.1253
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.8952, 0.3281]
  yaw: -1.0191
  role: clutter
- name: c2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.699, 0.3427]
  yaw: 0.0288
  role: clutter
- name: c3
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.8231, 0.6234]
  yaw: -1.5172
  role: clutter
- name: c4
  model: ycb/pudding_box
  on: place_table
  xy: [0.5546, 0.4934]
  yaw: 2.7686
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 21
