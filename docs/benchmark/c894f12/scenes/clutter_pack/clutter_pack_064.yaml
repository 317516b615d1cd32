name: clutter_pack_064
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3429, -0.4981]
  yaw: 2.8396
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.453, -0.4258]
  yaw: 0.1174
  role: clutter
- name: n2
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.3404, -0.3698]
  yaw: 0.6786
  role: clutter
- name: n3
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.4426, -0.5929]
  yaw: 2.299
  role: clutter
- name: p1
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.6011, 0.2947]
  yaw: 1.4594
  role: clutter
- name: p2
  model: ycb/chips_can
  on: place_table
  xy: [0.4893, 0.3963]
  yaw: 2.6319
  role: clutter
- name: p3
  model: ycb/gelatin_box
  on: place_table
  xy: [0.5524, 0.4586]
  yaw: -1.1566
  role: clutter
- name: p4
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.4552, 0.2801]
  yaw: 1.9372
  role: clutter
- name: p5
  model: ycb/pudding_box
  on: place_table
  xy: [0.744, 0.2445]
  yaw: -1.2325
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9788, 0.15, 0.7031]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 64
