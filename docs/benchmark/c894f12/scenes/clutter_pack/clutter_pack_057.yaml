name: clutter_pack_057
suite: clutter_pack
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.4042, -0.3932]
  yaw: 2.7472
  role: pick
- name: n1
  model: ycb/mug
  on: pick_table
  xy: [0.5048, -0.5388]
  yaw: 3.0381
  role: clutter
- name: n2
  model: ycb/tumbler
  on: pick_table
  xy: [0.4976, -0.2868]
  yaw: 3.135
  role: clutter
- name: n3
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.5787, -0.4475]
  yaw: 1.3344
  role: clutter
- name: n4
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.594, -0.3482]
  yaw: 1.2216
  role: clutter
- name: p1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5556, 0.506]
  yaw: -2.142
  role: clutter
- name: p2
  model: ycb/sugar_box
  on: place_table
  xy: [0.5963, 0.6097]
  yaw: -0.3815
  role: clutter
- name: p3
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.6893, 0.4648]
  yaw: 1.2362
  role: clutter
- name: p4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.8615, 0.5232]
  yaw: -0.6174
  role: clutter
- name: p5
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.9058, 0.3586]
  yaw: 0.7988
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 57
