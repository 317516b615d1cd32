name: clutter_pack_090
suite: clutter_pack
seed: 2024
level: 3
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
  xy: [0.3744, -0.4843]
  yaw: 2.3048
  role: pick
- name: n1
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.4892, -0.5784]
  yaw: 0.4347
  role: clutter
- name: n2
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.4092, -0.3604]
  yaw: 1.5025
  role: clutter
- name: n3
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.5175, -0.4142]
  yaw: 0.1064
  role: clutter
- name: p1
  model: ycb/pitcher
  on: place_table
  xy: [0.419, 0.5694]
  yaw: 2.094
  role: clutter
- name: p2
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6056, 0.5417]
  yaw: -0.5794
  role: clutter
- name: p3
  model: ycb/tumbler
  on: place_table
  xy: [0.3913, 0.3985]
  yaw: 1.3155
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8692, 0.1624, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 90
