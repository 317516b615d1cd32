name: clutter_pack_036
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.3229, -0.4396]
  yaw: -0.1266
  role: pick
- name: n1
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.4412, -0.3511]
  yaw: 2.0052
  role: clutter
- name: n2
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4577, -0.4883]
  yaw: 2.6979
  role: clutter
- name: n3
  model: ycb/soup_can
  on: pick_table
  xy: [0.345, -0.553]
  yaw: 1.871
  role: clutter
- name: p1
  model: ycb/sugar_box
  on: place_table
  xy: [0.4138, 0.6043]
  yaw: -1.539
  role: clutter
- name: p2
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.5322, 0.5788]
  yaw: 2.4062
  role: clutter
- name: p3
  model: ycb/wood_block
  on: place_table
  xy: [0.6499, 0.6465]
  yaw: -3.0401
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8965, 0.3136, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 36
