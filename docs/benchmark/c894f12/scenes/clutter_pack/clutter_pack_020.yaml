name: clutter_pack_020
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
  xy: [0.4015, -0.3001]
  yaw: 1.5118
  role: pick
- name: n1
  model: ycb/soup_can
  on: pick_table
  xy: [0.4735, -0.4171]
  yaw: -2.5103
  role: clutter
- name: n2
  model: ycb/wood_block
  on: pick_table
  xy: [0.5605, -0.2834]
  yaw: -0.7444
  role: clutter
- name: n3
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.3843, -0.4796]
  yaw: 2.447
  role: clutter
- name: p1
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5701, 0.4961]
  yaw: -1.4044
  role: clutter
- name: p2
  model: ycb/pitcher
  on: place_table
  xy: [0.608, 0.3432]
  yaw: -2.0971
  role: clutter
- name: p3
  model: ycb/tumbler
  on: place_table
  xy: [0.7052, 0.474]
  yaw: -1.7287
  role: clutter
- name: p4
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.7751, 0.3695]
  yaw: 1.5095
  role: clutter
- name: p5
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.596, 0.637]
  yaw: -0.8166
  role: clutter
- name: p6
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.8891, 0.4178]
  yaw: -1.3853
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3068, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 20
