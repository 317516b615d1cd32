name: clutter_pack_045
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.475, -0.3758]
  yaw: 1.6136
  role: pick
- name: n1
  model: ycb/pitcher
  on: pick_table
  xy: [0.4016, -0.5532]
  yaw: -2.3245
  role: clutter
- name: n2
  model: ycb/sugar_box
  on: pick_table
  xy: [0.4011, -0.2477]
  yaw: -2.9916
  role: clutter
- name: n3
  model: ycb/soup_can
  on: pick_table
  xy: [0.6009, -0.4283]
  yaw: -0.4092
  role: clutter
- name: p1
  model: ycb/pudding_box
  on: place_table
  xy: [0.6428, 0.3249]
  yaw: -0.85
  role: clutter
- name: p2
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.7005, 0.4178]
  yaw: 2.955
  role: clutter
- name: p3
  model: ycb/mug
  on: place_table
  xy: [0.8031, 0.3381]
  yaw: -2.4373
  role: clutter
- name: p4
  model: ycb/tumbler
  on: place_table
  xy: [0.8034, 0.4875]
  yaw: 2.9092
  role: clutter
- name: p5
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.922, 0.4237]
  yaw: 2.8354
  role: clutter
- name: p6
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [1.0074, 0.3106]
  yaw: -2.2712
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3934, 1.1, 0.15, 0.7234]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 45
