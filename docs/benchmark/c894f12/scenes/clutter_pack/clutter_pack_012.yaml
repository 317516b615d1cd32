name: clutter_pack_012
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.4661, -0.3582]
  yaw: 2.3713
  role: pick
- name: n1
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.6213, -0.293]
  yaw: 1.0387
  role: clutter
- name: n2
  model: pybullet/random_urdfs/258
  on: pick_table
  xy: [0.4071, -0.5253]
  yaw: -3.0448
  role: clutter
- name: n3
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.5458, -0.2741]
  yaw: 1.3358
  role: clutter
- name: n4
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.329, -0.3219]
  yaw: -3.0448
  role: clutter
- name: n5
  model: ycb/mug
  on: pick_table
  xy: [0.5517, -0.5104]
  yaw: -1.2528
  role: clutter
- name: p1
  model: ycb/pitcher
  on: place_table
  xy: [0.619, 0.4459]
  yaw: 2.6857
  role: clutter
- name: p2
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.4735, 0.5481]
  yaw: 0.2926
  role: clutter
- name: p3
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.5765, 0.6123]
  yaw: -0.5897
  role: clutter
- name: p4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.6253, 0.2753]
  yaw: -0.0136
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9118, 0.15, 0.75]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 12
