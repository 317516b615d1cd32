name: clutter_pack_028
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
  xy: [0.436, -0.4327]
  yaw: -1.3955
  role: pick
- name: n1
  model: ycb/pitcher
  on: pick_table
  xy: [0.5456, -0.5628]
  yaw: 2.4874
  role: clutter
- name: n2
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.4113, -0.2883]
  yaw: -0.2553
  role: clutter
- name: n3
  model: ycb/wood_block
  on: pick_table
  xy: [0.5454, -0.3096]
  yaw: 2.1645
  role: clutter
- name: p1
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5794, 0.4385]
  yaw: -2.3351
  role: clutter
- name: p2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.5526, 0.3052]
  yaw: -0.156
  role: clutter
- name: p3
  model: ycb/mug
  on: place_table
  xy: [0.3998, 0.3225]
  yaw: 0.6454
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8342, 0.15, 0.692]
  cluster: [p1, p2, p3]
cameras: default
index: 28
