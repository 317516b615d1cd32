name: clutter_pack_031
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5311, -0.2823]
  yaw: -1.0931
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.503, -0.4052]
  yaw: 0.3465
  role: clutter
- name: n2
  model: ycb/cracker_box
  on: pick_table
  xy: [0.7087, -0.3888]
  yaw: 2.5622
  role: clutter
- name: n3
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.4156, -0.3182]
  yaw: -1.2357
  role: clutter
- name: p1
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.589, 0.2656]
  yaw: -1.8388
  role: clutter
- name: p2
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.4429, 0.3113]
  yaw: -2.2904
  role: clutter
- name: p3
  model: ycb/chips_can
  on: place_table
  xy: [0.4718, 0.4383]
  yaw: 1.6813
  role: clutter
- name: p4
  model: ycb/soup_can
  on: place_table
  xy: [0.7038, 0.2041]
  yaw: 0.9221
  role: clutter
- name: p5
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.7376, 0.3237]
  yaw: 2.6714
  role: clutter
- name: p6
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.8802, 0.4245]
  yaw: -1.9337
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.6842]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 31
