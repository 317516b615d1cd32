name: unreachable_target_085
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
  xy: [0.293, -0.4491]
  yaw: -1.5057
  role: pick
- name: c1
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.8688, 0.4998]
  yaw: 0.0342
  role: clutter
- name: c2
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.8935, 0.3378]
  yaw: 1.5004
  role: clutter
- name: c3
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.6716, 0.3738]
  yaw: -1.3691
  role: clutter
- name: c4
  model: ycb/pudding_box
  on: place_table
  xy: [0.6604, 0.5972]
  yaw: -0.2485
  role: clutter
- name: c5
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.4947, 0.4972]
  yaw: 1.9471
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 85
