name: unreachable_target_093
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
  xy: [0.5067, -0.2682]
  yaw: -0.6351
  role: pick
- name: c1
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.7702, 0.4375]
  yaw: -2.2365
  role: clutter
- name: c2
  model: ycb/pitcher
  on: place_table
  xy: [0.5576, 0.628]
  yaw: 0.6296
  role: clutter
- name: c3
  model: ycb/wood_block
  on: place_table
  xy: [0.9538, 0.2531]
  yaw: -1.9622
  role: clutter
- name: c4
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.695, 0.2328]
  yaw: -1.8794
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 93
