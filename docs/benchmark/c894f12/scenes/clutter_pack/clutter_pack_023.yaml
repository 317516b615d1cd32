name: clutter_pack_023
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
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4384, -0.4375]
  yaw: -1.3532
  role: pick
- name: n1
  model: ycb/sugar_box
  on: pick_table
  xy: [0.5624, -0.543]
  yaw: -0.2439
  role: clutter
- name: n2
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.3359, -0.4815]
  yaw: -2.9013
  role: clutter
- name: n3
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.5539, -0.3392]
  yaw: 1.2743
  role: clutter
- name: n4
  model: pybullet/random_urdfs/067
  on: pick_table
  xy: [0.4843, -0.6155]
  yaw: 2.7553
  role: clutter
- name: p1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5721, 0.3347]
  yaw: 0.7628
  role: clutter
- name: p2
  model: ycb/soup_can
  on: place_table
  xy: [0.5119, 0.241]
  yaw: -0.992
  role: clutter
- name: p3
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.3924, 0.2439]
  yaw: 1.9929
  role: clutter
- name: p4
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6742, 0.3891]
  yaw: 0.6825
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9257, 0.15, 0.6471]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 23
