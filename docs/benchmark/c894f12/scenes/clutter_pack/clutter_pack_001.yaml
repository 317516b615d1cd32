name: clutter_pack_001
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
  xy: [0.4074, -0.3441]
  yaw: 3.0927
  role: pick
- name: n1
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.3724, -0.4915]
  yaw: -0.6192
  role: clutter
- name: n2
  model: ycb/coffee_can
  on: pick_table
  xy: [0.5365, -0.4472]
  yaw: 2.266
  role: clutter
- name: n3
  model: ycb/soup_can
  on: pick_table
  xy: [0.5316, -0.3097]
  yaw: -0.1255
  role: clutter
- name: p1
  model: ycb/cracker_box
  on: place_table
  xy: [0.6673, 0.3556]
  yaw: -1.1505
  role: clutter
- name: p2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6851, 0.5397]
  yaw: 0.3632
  role: clutter
- name: p3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5454, 0.5211]
  yaw: 1.4266
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9449, 0.15, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 1
