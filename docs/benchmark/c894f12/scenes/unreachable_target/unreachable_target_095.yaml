name: unreachable_target_095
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.396, -0.4355]
  yaw: 0.0092
  role: pick
- name: c1
  model: ycb/pudding_box
  on: place_table
  xy: [0.7635, 0.4714]
  yaw: 1.3923
  role: clutter
- name: c2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5321, 0.5207]
  yaw: 0.2678
  role: clutter
- name: c3
  model: ycb/soup_can
  on: place_table
  xy: [0.7203, 0.6765]
  yaw: 1.0577
  role: clutter
- name: c4
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.8586, 0.275]
  yaw: -1.4117
  role: clutter
- name: c5
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.9273, 0.4788]
  yaw: 2.93
  role: clutter
- name: c6
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6105, 0.29]
  yaw: 0.1266
  role: clutter
- name: c7
  model: ycb/gelatin_box
  on: place_table
  xy: [1.0, 0.3049]
  yaw: 1.9538
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 95
