name: clutter_pack_024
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.4282, -0.4392]
  yaw: -1.5817
  role: pick
- name: n1
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.578, -0.5383]
  yaw: -3.0152
  role: clutter
- name: n2
  model: ycb/wood_block
  on: pick_table
  xy: [0.5346, -0.3208]
  yaw: -1.8184
  role: clutter
- name: n3
  model: ycb/pitcher
  on: pick_table
  xy: [0.4055, -0.6143]
  yaw: 3.0087
  role: clutter
- name: p1
  model: ycb/pudding_box
  on: place_table
  xy: [0.7354, 0.2817]
  yaw: -3.0459
  role: clutter
- name: p2
  model: ycb/soup_can
  on: place_table
  xy: [0.8582, 0.2207]
  yaw: 2.2633
  role: clutter
- name: p3
  model: ycb/chips_can
  on: place_table
  xy: [0.5952, 0.3095]
  yaw: -2.3693
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.357, 1.0917, 0.15, 0.5477]
  cluster: [p1, p2, p3]
cameras: default
index: 24
