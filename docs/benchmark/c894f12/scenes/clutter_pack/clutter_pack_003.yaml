name: clutter_pack_003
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
  xy: [0.4593, -0.3021]
  yaw: -0.8834
  role: pick
- name: n1
  model: ycb/tumbler
  on: pick_table
  xy: [0.5935, -0.4167]
  yaw: -1.3458
  role: clutter
- name: n2
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.432, -0.5087]
  yaw: -0.3703
  role: clutter
- name: n3
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.3107, -0.353]
  yaw: 2.8918
  role: clutter
- name: p1
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.5318, 0.5741]
  yaw: -2.9753
  role: clutter
- name: p2
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.659, 0.6183]
  yaw: -0.9376
  role: clutter
- name: p3
  model: ycb/soup_can
  on: place_table
  xy: [0.791, 0.5761]
  yaw: 0.2504
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.0243, 0.3205, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 3
