name: unreachable_target_047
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.4999, -0.3101]
  yaw: -0.2222
  role: pick
- name: c1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.8531, 0.4383]
  yaw: 0.9181
  role: clutter
- name: c2
  model: ycb/pitcher
  on: place_table
  xy: [0.5999, 0.5463]
  yaw: 2.6151
  role: clutter
- name: c3
  model: ycb/wood_block
  on: place_table
  xy: [0.7892, 0.2534]
  yaw: -1.6748
  role: clutter
- name: c4
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.6272, 0.331]
  yaw: -1.8
  role: clutter
- name: c5
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.9935, 0.2585]
  yaw: -0.5146
  role: clutter
- name: c6
  model: ycb/sugar_box
  on: place_table
  xy: [0.8467, 0.605]
  yaw: -0.2367
  role: clutter
- name: c7
  model: ycb/softball
  on: place_table
  xy: [0.3822, 0.6191]
  yaw: 2.337
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 47
