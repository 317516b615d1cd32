name: clutter_pack_047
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
  xy: [0.4282, -0.374]
  yaw: 1.4093
  role: pick
- name: n1
  model: ycb/wood_block
  on: pick_table
  xy: [0.4668, -0.5579]
  yaw: -2.1
  role: clutter
- name: n2
  model: ycb/chips_can
  on: pick_table
  xy: [0.5278, -0.4123]
  yaw: 2.2829
  role: clutter
- name: n3
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.5876, -0.3245]
  yaw: 1.0767
  role: clutter
- name: p1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.5124, 0.5854]
  yaw: 1.2887
  role: clutter
- name: p2
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.4395, 0.6747]
  yaw: 2.1284
  role: clutter
- name: p3
  model: ycb/soup_can
  on: place_table
  xy: [0.5858, 0.4721]
  yaw: 1.543
  role: clutter
- name: p4
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.4851, 0.3701]
  yaw: 1.5341
  role: clutter
- name: p5
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.3957, 0.2607]
  yaw: 1.6001
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8194, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 47
