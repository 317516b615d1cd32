name: clutter_pack_089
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3693, -0.3463]
  yaw: 0.1954
  role: pick
- name: n1
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.4575, -0.4717]
  yaw: -1.2065
  role: clutter
- name: n2
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.5284, -0.2898]
  yaw: -1.5339
  role: clutter
- name: n3
  model: ycb/soup_can
  on: pick_table
  xy: [0.5304, -0.374]
  yaw: 0.2325
  role: clutter
- name: n4
  model: ycb/tumbler
  on: pick_table
  xy: [0.312, -0.4551]
  yaw: -2.5033
  role: clutter
- name: p1
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.706, 0.2375]
  yaw: 1.717
  role: clutter
- name: p2
  model: ycb/cracker_box
  on: place_table
  xy: [0.8555, 0.2844]
  yaw: 2.3425
  role: clutter
- name: p3
  model: ycb/coffee_can
  on: place_table
  xy: [0.6893, 0.3545]
  yaw: -2.8915
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.4388, 1.1, 0.15, 0.605]
  cluster: [p1, p2, p3]
cameras: default
index: 89
