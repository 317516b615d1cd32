name: clutter_pack_013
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4138, -0.3806]
  yaw: -0.1443
  role: pick
- name: n1
  model: pybullet/random_urdfs/745
  on: pick_table
  xy: [0.4313, -0.5281]
  yaw: 1.283
  role: clutter
- name: n2
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.5824, -0.4667]
  yaw: 1.5497
  role: clutter
- name: n3
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.3428, -0.2785]
  yaw: 2.262
  role: clutter
- name: n4
  model: ycb/pudding_box
  on: pick_table
  xy: [0.5518, -0.3111]
  yaw: -2.4019
  role: clutter
- name: p1
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.4156, 0.6526]
  yaw: -2.0499
  role: clutter
- name: p2
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5598, 0.62]
  yaw: 1.5683
  role: clutter
- name: p3
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.411, 0.4904]
  yaw: 0.0155
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8063, 0.2297, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 13
