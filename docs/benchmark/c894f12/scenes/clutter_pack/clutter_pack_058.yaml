name: clutter_pack_058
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.4795, -0.2804]
  yaw: 3.1273
  role: pick
- name: n1
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.5022, -0.4126]
  yaw: -2.8339
  role: clutter
- name: n2
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.5731, -0.333]
  yaw: 1.0528
  role: clutter
- name: n3
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.381, -0.4219]
  yaw: -3.0378
  role: clutter
- name: n4
  model: ycb/sugar_box
  on: pick_table
  xy: [0.3302, -0.2919]
  yaw: -0.4904
  role: clutter
- name: p1
  model: ycb/gelatin_box
  on: place_table
  xy: [0.4995, 0.5095]
  yaw: -2.8054
  role: clutter
- name: p2
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.4559, 0.6359]
  yaw: -3.0705
  role: clutter
- name: p3
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.4004, 0.4251]
  yaw: 2.9266
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.7442, 0.1702, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 58
