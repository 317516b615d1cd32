name: clutter_pack_070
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
  model: ycb/mug
  on: pick_table
  xy: [0.4973, -0.3309]
  yaw: -0.7673
  role: pick
- name: n1
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.5999, -0.4503]
  yaw: -0.3242
  role: clutter
- name: n2
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4532, -0.5372]
  yaw: 0.8396
  role: clutter
- name: n3
  model: ycb/coffee_can
  on: pick_table
  xy: [0.6645, -0.2746]
  yaw: -1.3637
  role: clutter
- name: n4
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.3913, -0.4465]
  yaw: 1.6913
  role: clutter
- name: p1
  model: ycb/pitcher
  on: place_table
  xy: [0.5713, 0.3869]
  yaw: -1.5141
  role: clutter
- name: p2
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6646, 0.5297]
  yaw: 2.6907
  role: clutter
- name: p3
  model: ycb/sugar_box
  on: place_table
  xy: [0.6385, 0.6602]
  yaw: 2.8876
  role: clutter
- name: p4
  model: ycb/pudding_box
  on: place_table
  xy: [0.7043, 0.2509]
  yaw: -0.5371
  role: clutter
- name: p5
  model: ycb/soup_can
  on: place_table
  xy: [0.7521, 0.6864]
  yaw: -3.0219
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3127, 0.9855, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 70
