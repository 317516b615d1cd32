name: clutter_pack_010
suite: clutter_pack
seed: 2024
level: 5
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
  xy: [0.4321, -0.335]
  yaw: 0.8104
  role: pick
- name: n1
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5382, -0.4486]
  yaw: -0.9987
  role: clutter
- name: n2
  model: ycb/pudding_box
  on: pick_table
  xy: [0.5433, -0.2757]
  yaw: -2.4689
  role: clutter
- name: n3
  model: ycb/tumbler
  on: pick_table
  xy: [0.3243, -0.3303]
  yaw: -1.2896
  role: clutter
- name: n4
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3424, -0.4351]
  yaw: -0.1199
  role: clutter
- name: n5
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.5923, -0.349]
  yaw: -2.7143
  role: clutter
- name: p1
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.5969, 0.4168]
  yaw: 1.0905
  role: clutter
- name: p2
  model: ycb/gelatin_box
  on: place_table
  xy: [0.6163, 0.3047]
  yaw: -0.2124
  role: clutter
- name: p3
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.4991, 0.2276]
  yaw: 0.0423
  role: clutter
- name: p4
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.4659, 0.3787]
  yaw: 1.1015
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8608, 0.15, 0.6762]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 10
