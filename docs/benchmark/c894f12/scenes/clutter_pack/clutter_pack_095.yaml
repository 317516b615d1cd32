name: clutter_pack_095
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
  xy: [0.4221, -0.2862]
  yaw: 1.0446
  role: pick
- name: n1
  model: ycb/chips_can
  on: pick_table
  xy: [0.5215, -0.3777]
  yaw: 1.4077
  role: clutter
- name: n2
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.3298, -0.4401]
  yaw: -1.4402
  role: clutter
- name: n3
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.4475, -0.4202]
  yaw: -1.1376
  role: clutter
- name: p1
  model: ycb/soup_can
  on: place_table
  xy: [0.6898, 0.2385]
  yaw: -3.0655
  role: clutter
- name: p2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.806, 0.3067]
  yaw: 2.4423
  role: clutter
- name: p3
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.5818, 0.2759]
  yaw: -1.2541
  role: clutter
- name: p4
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.4655, 0.3957]
  yaw: 0.0621
  role: clutter
- name: p5
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.8761, 0.3858]
  yaw: -2.1625
  role: clutter
- name: p6
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.9355, 0.2558]
  yaw: 0.392
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.6451]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 95
