name: clutter_pack_033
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
  xy: [0.4587, -0.35]
  yaw: 1.0799
  role: pick
- name: n1
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.6063, -0.3355]
  yaw: -0.4424
  role: clutter
- name: n2
  model: ycb/tumbler
  on: pick_table
  xy: [0.5086, -0.4675]
  yaw: 0.4414
  role: clutter
- name: n3
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.3367, -0.4812]
  yaw: 1.7451
  role: clutter
- name: p1
  model: ycb/sugar_box
  on: place_table
  xy: [0.6206, 0.2165]
  yaw: 2.5664
  role: clutter
- name: p2
  model: ycb/pitcher
  on: place_table
  xy: [0.5243, 0.3556]
  yaw: 1.4771
  role: clutter
- name: p3
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.7422, 0.2305]
  yaw: -3.1097
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9892, 0.15, 0.637]
  cluster: [p1, p2, p3]
cameras: default
index: 33
