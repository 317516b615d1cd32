name: clutter_pack_051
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.3759, -0.4802]
  yaw: 2.4421
  role: pick
- name: n1
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.5566, -0.4504]
  yaw: -1.6873
  role: clutter
- name: n2
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3281, -0.3157]
  yaw: 0.1407
  role: clutter
- name: n3
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.5216, -0.5812]
  yaw: 1.0137
  role: clutter
- name: p1
  model: ycb/chips_can
  on: place_table
  xy: [0.5524, 0.5527]
  yaw: -0.071
  role: clutter
- name: p2
  model: ycb/mug
  on: place_table
  xy: [0.4956, 0.6508]
  yaw: -2.5044
  role: clutter
- name: p3
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.6631, 0.489]
  yaw: 2.1193
  role: clutter
- name: p4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.4805, 0.4495]
  yaw: 0.0414
  role: clutter
- name: p5
  model: ycb/tumbler
  on: place_table
  xy: [0.7665, 0.4166]
  yaw: -1.9287
  role: clutter
- name: p6
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.6432, 0.6189]
  yaw: -1.3191
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0029, 0.1802, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 51
