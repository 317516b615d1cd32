name: clutter_pack_097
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
  xy: [0.3879, -0.397]
  yaw: -2.2187
  role: pick
- name: n1
  model: ycb/mug
  on: pick_table
  xy: [0.5224, -0.4252]
  yaw: 1.3673
  role: clutter
- name: n2
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.3946, -0.5564]
  yaw: 1.5441
  role: clutter
- name: n3
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.3647, -0.2756]
  yaw: -1.3104
  role: clutter
- name: n4
  model: ycb/soup_can
  on: pick_table
  xy: [0.4865, -0.276]
  yaw: 2.4366
  role: clutter
- name: p1
  model: ycb/pudding_box
  on: place_table
  xy: [0.5166, 0.5174]
  yaw: -3.0414
  role: clutter
- name: p2
  model: ycb/sugar_box
  on: place_table
  xy: [0.4191, 0.6073]
  yaw: 1.6273
  role: clutter
- name: p3
  model: ycb/pitcher
  on: place_table
  xy: [0.4999, 0.3812]
  yaw: -1.9395
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.7782, 0.15, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 97
