name: clutter_pack_081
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3864, -0.4791]
  yaw: -2.3552
  role: pick
- name: n1
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3442, -0.3583]
  yaw: 2.9042
  role: clutter
- name: n2
  model: ycb/soup_can
  on: pick_table
  xy: [0.5102, -0.5083]
  yaw: -0.5891
  role: clutter
- name: n3
  model: ycb/tumbler
  on: pick_table
  xy: [0.4454, -0.3699]
  yaw: -1.9862
  role: clutter
- name: p1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.5809, 0.5301]
  yaw: 1.6767
  role: clutter
- name: p2
  model: ycb/wood_block
  on: place_table
  xy: [0.4336, 0.5697]
  yaw: 0.6245
  role: clutter
- name: p3
  model: ycb/pitcher
  on: place_table
  xy: [0.4804, 0.3813]
  yaw: -0.996
  role: clutter
- name: p4
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.7195, 0.5857]
  yaw: 1.7656
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9742, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 81
