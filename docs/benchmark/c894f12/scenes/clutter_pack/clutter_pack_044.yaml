name: clutter_pack_044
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.4502, -0.3192]
  yaw: -2.7463
  role: pick
- name: n1
  model: ycb/cracker_box
  on: pick_table
  xy: [0.5862, -0.3627]
  yaw: -1.8975
  role: clutter
- name: n2
  model: ycb/soup_can
  on: pick_table
  xy: [0.3311, -0.3879]
  yaw: -1.9066
  role: clutter
- name: n3
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.4361, -0.4835]
  yaw: -0.0381
  role: clutter
- name: n4
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3391, -0.2706]
  yaw: -2.2391
  role: clutter
- name: p1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5523, 0.4809]
  yaw: -1.5311
  role: clutter
- name: p2
  model: ycb/mug
  on: place_table
  xy: [0.4591, 0.3282]
  yaw: -1.3538
  role: clutter
- name: p3
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.702, 0.3903]
  yaw: 0.5885
  role: clutter
- name: p4
  model: ycb/wood_block
  on: place_table
  xy: [0.433, 0.4624]
  yaw: 1.7925
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9662, 0.15, 0.729]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 44
