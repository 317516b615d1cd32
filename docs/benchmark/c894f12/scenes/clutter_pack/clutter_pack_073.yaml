name: clutter_pack_073
suite: clutter_pack
seed: 2024
level: 5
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
  xy: [0.3654, -0.4088]
  yaw: 0.8925
  role: pick
- name: n1
  model: ycb/cracker_box
  on: pick_table
  xy: [0.3706, -0.5834]
  yaw: 2.3779
  role: clutter
- name: n2
  model: ycb/pudding_box
  on: pick_table
  xy: [0.5442, -0.4181]
  yaw: -2.7192
  role: clutter
- name: n3
  model: ycb/soup_can
  on: pick_table
  xy: [0.5078, -0.3408]
  yaw: 0.0434
  role: clutter
- name: n4
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.3859, -0.2548]
  yaw: -2.8349
  role: clutter
- name: n5
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.4722, -0.4916]
  yaw: 0.7901
  role: clutter
- name: p1
  model: ycb/wood_block
  on: place_table
  xy: [0.6161, 0.51]
  yaw: -1.0948
  role: clutter
- name: p2
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.5226, 0.6264]
  yaw: 0.0843
  role: clutter
- name: p3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.5064, 0.4432]
  yaw: -1.1062
  role: clutter
- name: p4
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5606, 0.3351]
  yaw: 2.6671
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8734, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 73
