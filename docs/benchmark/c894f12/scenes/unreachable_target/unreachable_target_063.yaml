name: unreachable_target_063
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.4428, -0.2779]
  yaw: 1.263
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.8008, 0.3357]
  yaw: -0.9076
  role: clutter
- name: c2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5573, 0.4169]
  yaw: 2.3877
  role: clutter
- name: c3
  model: ycb/pitcher
  on: place_table
  xy: [0.7788, 0.5996]
  yaw: -2.726
  role: clutter
- name: c4
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.4824, 0.6138]
  yaw: 0.4937
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 63
