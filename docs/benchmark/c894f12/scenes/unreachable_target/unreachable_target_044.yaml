name: unreachable_target_044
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.4434, -0.3498]
  yaw: 1.4594
  role: pick
- name: c1
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.8131, 0.3857]
  yaw: 1.8249
  role: clutter
- name: c2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6571, 0.5734]
  yaw: -0.1577
  role: clutter
- name: c3
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.5837, 0.3822]
  yaw: -2.7044
  role: clutter
- name: c4
  model: ycb/sugar_box
  on: place_table
  xy: [0.4543, 0.4928]
  yaw: 0.5223
  role: clutter
- name: c5
  model: ycb/wood_block
  on: place_table
  xy: [0.838, 0.5738]
  yaw: 2.9282
  role: clutter
- name: c6
  model: ycb/softball
  on: place_table
  xy: [0.4021, 0.6617]
  yaw: -1.2448
  role: clutter
- name: c7
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.8732, 0.2252]
  yaw: 0.3368
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 44
