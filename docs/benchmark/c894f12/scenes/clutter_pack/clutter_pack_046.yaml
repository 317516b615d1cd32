name: clutter_pack_046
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
  model: ycb/mug
  on: pick_table
  xy: [0.4489, -0.3627]
  yaw: -0.4235
  role: pick
- name: n1
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.5022, -0.5314]
  yaw: -2.5506
  role: clutter
- name: n2
  model: ycb/soup_can
  on: pick_table
  xy: [0.34, -0.4349]
  yaw: -2.8873
  role: clutter
- name: n3
  model: ycb/pudding_box
  on: pick_table
  xy: [0.3052, -0.3009]
  yaw: 1.7136
  role: clutter
- name: n4
  model: pybullet/random_urdfs/072
  on: pick_table
  xy: [0.6235, -0.3664]
  yaw: 1.161
  role: clutter
- name: p1
  model: ycb/chips_can
  on: place_table
  xy: [0.561, 0.5432]
  yaw: 2.3049
  role: clutter
- name: p2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6577, 0.4542]
  yaw: -2.5366
  role: clutter
- name: p3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.6788, 0.2937]
  yaw: -0.6244
  role: clutter
- name: p4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.4385, 0.5248]
  yaw: -2.5581
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9278, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 46
