name: clutter_pack_074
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.3974, -0.3461]
  yaw: -2.8082
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.4316, -0.4871]
  yaw: 2.5581
  role: clutter
- name: n2
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.5292, -0.425]
  yaw: 1.7399
  role: clutter
- name: n3
  model: ycb/coffee_can
  on: pick_table
  xy: [0.5083, -0.284]
  yaw: -2.5977
  role: clutter
- name: p1
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.5473, 0.4896]
  yaw: -1.1977
  role: clutter
- name: p2
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.5604, 0.3573]
  yaw: 0.4821
  role: clutter
- name: p3
  model: ycb/pitcher
  on: place_table
  xy: [0.6966, 0.4667]
  yaw: 1.4847
  role: clutter
- name: p4
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.4144, 0.3422]
  yaw: -2.6075
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9574, 0.15, 0.7495]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 74
