name: clutter_pack_065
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3747, -0.3849]
  yaw: 2.3155
  role: pick
- name: n1
  model: ycb/chips_can
  on: pick_table
  xy: [0.5016, -0.3089]
  yaw: 1.2482
  role: clutter
- name: n2
  model: pybullet/random_urdfs/347
  on: pick_table
  xy: [0.5347, -0.4515]
  yaw: 0.451
  role: clutter
- name: n3
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.3808, -0.5415]
  yaw: 2.3073
  role: clutter
- name: p1
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.4981, 0.595]
  yaw: 0.7517
  role: clutter
- name: p2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.3869, 0.5133]
  yaw: -2.8084
  role: clutter
- name: p3
  model: ycb/sugar_box
  on: place_table
  xy: [0.4378, 0.3833]
  yaw: -1.6052
  role: clutter
- name: p4
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.6135, 0.6892]
  yaw: 1.7289
  role: clutter
- name: p5
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.4556, 0.2857]
  yaw: -1.5001
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8757, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 65
