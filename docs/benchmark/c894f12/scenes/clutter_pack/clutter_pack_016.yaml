name: clutter_pack_016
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.4367, -0.4292]
  yaw: 1.2583
  role: pick
- name: n1
  model: ycb/wood_block
  on: pick_table
  xy: [0.5579, -0.3608]
  yaw: 0.1458
  role: clutter
- name: n2
  model: ycb/cracker_box
  on: pick_table
  xy: [0.559, -0.5146]
  yaw: 2.9923
  role: clutter
- name: n3
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.3521, -0.5214]
  yaw: -0.811
  role: clutter
- name: n4
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3299, -0.372]
  yaw: 1.6177
  role: clutter
- name: n5
  model: pybullet/random_urdfs/668
  on: pick_table
  xy: [0.4539, -0.611]
  yaw: -2.9196
  role: clutter
- name: p1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5348, 0.3207]
  yaw: -2.8937
  role: clutter
- name: p2
  model: ycb/pudding_box
  on: place_table
  xy: [0.6566, 0.2755]
  yaw: -1.6703
  role: clutter
- name: p3
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.6241, 0.4259]
  yaw: -2.3637
  role: clutter
- name: p4
  model: ycb/pitcher
  on: place_table
  xy: [0.7463, 0.5409]
  yaw: 1.1328
  role: clutter
- name: p5
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.5011, 0.467]
  yaw: 3.0224
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0281, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 16
