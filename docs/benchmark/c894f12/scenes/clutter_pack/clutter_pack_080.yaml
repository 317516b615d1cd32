name: clutter_pack_080
suite: clutter_pack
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3838, -0.4114]
  yaw: 2.5564
  role: pick
- name: n1
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3869, -0.2752]
  yaw: -2.6065
  role: clutter
- name: n2
  model: ycb/chips_can
  on: pick_table
  xy: [0.4817, -0.35]
  yaw: -1.8341
  role: clutter
- name: n3
  model: ycb/tumbler
  on: pick_table
  xy: [0.4426, -0.5498]
  yaw: -2.0004
  role: clutter
- name: n4
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.5231, -0.445]
  yaw: 1.4851
  role: clutter
- name: n5
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.3357, -0.5691]
  yaw: 1.7153
  role: clutter
- name: p1
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.7514, 0.2509]
  yaw: 2.6901
  role: clutter
- name: p2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.7045, 0.3981]
  yaw: -0.8438
  role: clutter
- name: p3
  model: ycb/soup_can
  on: place_table
  xy: [0.8801, 0.2928]
  yaw: -1.3459
  role: clutter
- name: p4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.8586, 0.4197]
  yaw: -1.4875
  role: clutter
- name: p5
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.643, 0.2794]
  yaw: -1.9518
  role: clutter
- name: p6
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.9922, 0.4714]
  yaw: -1.0104
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.4018, 1.1, 0.15, 0.7172]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 80
