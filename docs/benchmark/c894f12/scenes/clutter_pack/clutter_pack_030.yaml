name: clutter_pack_030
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
  model: ycb/mug
  on: pick_table
  xy: [0.4516, -0.3258]
  yaw: 1.6225
  role: pick
- name: n1
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.5257, -0.4988]
  yaw: 0.053
  role: clutter
- name: n2
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.6044, -0.3329]
  yaw: 2.7255
  role: clutter
- name: n3
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.3599, -0.4766]
  yaw: 2.5271
  role: clutter
- name: p1
  model: ycb/chips_can
  on: place_table
  xy: [0.4472, 0.5509]
  yaw: -0.6853
  role: clutter
- name: p2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.543, 0.6333]
  yaw: -2.314
  role: clutter
- name: p3
  model: ycb/wood_block
  on: place_table
  xy: [0.5114, 0.4407]
  yaw: -2.5276
  role: clutter
- name: p4
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.4958, 0.3292]
  yaw: 1.3693
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8087, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 30
