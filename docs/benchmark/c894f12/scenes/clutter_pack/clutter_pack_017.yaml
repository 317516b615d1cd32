name: clutter_pack_017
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
  xy: [0.4226, -0.4236]
  yaw: -0.4383
  role: pick
- name: n1
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.5154, -0.5457]
  yaw: 1.159
  role: clutter
- name: n2
  model: ycb/wood_block
  on: pick_table
  xy: [0.5511, -0.3245]
  yaw: -1.4553
  role: clutter
- name: n3
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.3682, -0.5524]
  yaw: -2.264
  role: clutter
- name: n4
  model: ycb/chips_can
  on: pick_table
  xy: [0.3481, -0.3071]
  yaw: -2.69
  role: clutter
- name: p1
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.4639, 0.3946]
  yaw: -0.7602
  role: clutter
- name: p2
  model: ycb/coffee_can
  on: place_table
  xy: [0.3957, 0.2678]
  yaw: 2.5376
  role: clutter
- name: p3
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.5719, 0.3061]
  yaw: 2.5633
  role: clutter
- name: p4
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5907, 0.4508]
  yaw: -0.8165
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8458, 0.15, 0.7039]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 17
