name: clutter_pack_071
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
  xy: [0.338, -0.4831]
  yaw: -2.5876
  role: pick
- name: n1
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.4172, -0.365]
  yaw: -2.3087
  role: clutter
- name: n2
  model: ycb/tumbler
  on: pick_table
  xy: [0.384, -0.6138]
  yaw: 1.6072
  role: clutter
- name: n3
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.4977, -0.4905]
  yaw: 2.9002
  role: clutter
- name: p1
  model: ycb/wood_block
  on: place_table
  xy: [0.6066, 0.429]
  yaw: -2.8686
  role: clutter
- name: p2
  model: ycb/soup_can
  on: place_table
  xy: [0.495, 0.4329]
  yaw: 2.3263
  role: clutter
- name: p3
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.5376, 0.5751]
  yaw: -0.9874
  role: clutter
- name: p4
  model: ycb/coffee_can
  on: place_table
  xy: [0.3935, 0.5111]
  yaw: 1.9479
  role: clutter
- name: p5
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.7359, 0.3626]
  yaw: 0.4442
  role: clutter
- name: p6
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.8825, 0.374]
  yaw: 2.7344
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 71
