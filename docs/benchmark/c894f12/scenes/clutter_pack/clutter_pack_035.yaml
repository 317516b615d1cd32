name: clutter_pack_035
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4627, -0.3927]
  yaw: 1.1622
  role: pick
- name: n1
  model: ycb/pudding_box
  on: pick_table
  xy: [0.6299, -0.2826]
  yaw: 0.1708
  role: clutter
- name: n2
  model: ycb/coffee_can
  on: pick_table
  xy: [0.5543, -0.5494]
  yaw: 3.1194
  role: clutter
- name: n3
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.5988, -0.4101]
  yaw: -0.1338
  role: clutter
- name: n4
  model: ycb/sugar_box
  on: pick_table
  xy: [0.308, -0.4843]
  yaw: -1.6605
  role: clutter
- name: p1
  model: ycb/soup_can
  on: place_table
  xy: [0.5667, 0.4418]
  yaw: -0.9165
  role: clutter
- name: p2
  model: ycb/chips_can
  on: place_table
  xy: [0.4886, 0.385]
  yaw: -3.0087
  role: clutter
- name: p3
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.624, 0.3113]
  yaw: 0.981
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9007, 0.15, 0.6752]
  cluster: [p1, p2, p3]
cameras: default
index: 35
