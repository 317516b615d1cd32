name: clutter_pack_094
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
  xy: [0.4154, -0.2963]
  yaw: -2.3996
  role: pick
- name: n1
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.4057, -0.4965]
  yaw: -0.4305
  role: clutter
- name: n2
  model: ycb/pudding_box
  on: pick_table
  xy: [0.5483, -0.3738]
  yaw: 0.3343
  role: clutter
- name: n3
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.6041, -0.2863]
  yaw: -0.4345
  role: clutter
- name: p1
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6121, 0.294]
  yaw: -3.0215
  role: clutter
- name: p2
  model: ycb/chips_can
  on: place_table
  xy: [0.7202, 0.3879]
  yaw: 0.4169
  role: clutter
- name: p3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.6039, 0.4282]
  yaw: -1.784
  role: clutter
- name: p4
  model: ycb/pitcher
  on: place_table
  xy: [0.721, 0.5636]
  yaw: 2.1033
  role: clutter
- name: p5
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.4579, 0.3652]
  yaw: 1.857
  role: clutter
- name: p6
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.3882, 0.2592]
  yaw: -1.9337
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0068, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 94
