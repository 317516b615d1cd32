name: unreachable_target_025
suite: unreachable_target
seed: 2024
level: 5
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
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.5012, -0.3208]
  yaw: 3.0062
  role: pick
- name: c1
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.6944, 0.6747]
  yaw: -1.1885
  role: clutter
- name: c2
  model: ycb/pudding_box
  on: place_table
  xy: [0.7504, 0.445]
  yaw: -3.0871
  role: clutter
- name: c3
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.5888, 0.2856]
  yaw: 1.7135
  role: clutter
- name: c4
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5079, 0.4742]
  yaw: 0.5429
  role: clutter
- name: c5
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.8125, 0.2565]
  yaw: -1.2326
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 25
