name: unreachable_target_087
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
  model: ycb/mug
  on: pick_table
  xy: [0.3894, -0.4968]
  yaw: -2.449
  role: pick
- name: c1
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.8662, 0.3301]
  yaw: 0.14
  role: clutter
- name: c2
  model: ycb/tumbler
  on: place_table
  xy: [0.874, 0.5452]
  yaw: 0.4387
  role: clutter
- name: c3
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.6596, 0.3273]
  yaw: 2.519
  role: clutter
- name: c4
  model: ycb/chips_can
  on: place_table
  xy: [0.6948, 0.5068]
  yaw: 3.071
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 87
